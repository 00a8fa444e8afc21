// Fail-closed checks: a NaN or infinite value in a state, a query or an obstacle makes every
// check that reads it say "invalid" (with the value named where a reason is given), never
// "valid". Every comparison with NaN is false, so a check written as "beyond the limit" passes
// NaN; these tests feed NaN and both infinities into each field of each check.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

const std::filesystem::path kVehicles = FRENETIX_TEST_CONFIG_DIR "/vehicles";
const double kInf = std::numeric_limits<double>::infinity();
const double kBad[] = {std::nan(""), kInf, -kInf};

/// 10 m/s straight along lanelet 1 from the initial state to past the goal (valid).
scenario::Solution straight() {
    const VehicleParameters p = load_vehicle(kVehicles, 1);
    KsState s = centre_to_rear(p, 10.0, 0.0, 0.0, 10.0, 0.0);
    scenario::PlanningProblemSolution pp;
    pp.planning_problem_id = 7;
    pp.states.push_back(scenario::solution_state_of(p, s, 0));
    for (int k = 1; k <= 100; ++k) {
        s = ks_integrate(p, s, KsInput{}, 0.1, 20);
        pp.states.push_back(scenario::solution_state_of(p, s, k));
    }
    scenario::Solution sol;
    sol.scenario_id = "ZAM_CheckTest-1_1_T-1";
    sol.problems.push_back(pp);
    return sol;
}

double& field(scenario::SolutionState& st, int f) {
    double* fields[] = {&st.x, &st.y, &st.orientation, &st.velocity, &st.steering_angle};
    return *fields[f];
}
const char* const kFieldNames[] = {"x", "y", "orientation", "velocity", "steering_angle"};

std::string joined(const SolutionVerdict& v) {
    std::string all;
    for (const auto& r : v.reasons)
        all += r + "\n";
    return all;
}

TEST(NonFinite, EverySolutionRuleFailsAStateWithABadValueAndNamesIt) {
    const auto s = test::straight_road_scenario(false);
    ASSERT_TRUE(check_solution(s, straight(), kVehicles, RoadConfig{}).valid());
    for (int f = 0; f < 5; ++f) {
        for (const double bad : kBad) {
            for (const std::size_t at : {std::size_t{0}, std::size_t{40}, std::size_t{100}}) {
                scenario::Solution sol = straight();
                field(sol.problems[0].states[at], f) = bad;
                const SolutionVerdict v = check_solution(s, sol, kVehicles, RoadConfig{});
                const std::string why = joined(v);
                EXPECT_FALSE(v.valid()) << kFieldNames[f] << " " << bad << " at " << at;
                EXPECT_FALSE(v.feasible) << kFieldNames[f] << " " << bad << " at " << at;
                EXPECT_NE(why.find(std::string("infinite ") + kFieldNames[f]), std::string::npos)
                    << why;
                if (f <= 2) {  // the pose: the box is nowhere, so neither clear nor on the road
                    EXPECT_FALSE(v.collision_free) << why;
                    EXPECT_FALSE(v.on_road) << why;
                }
                const auto tr1 = costs::compute_tr1(s, sol.problems[0].states, 1.674, {});
                EXPECT_FALSE(tr1.computed);
                EXPECT_NE(tr1.reason.find(kFieldNames[f]), std::string::npos) << tr1.reason;
            }
        }
    }
}

TEST(NonFinite, KsPairFailsEitherStateAndNamesTheValue) {
    const VehicleParameters p = load_vehicle(kVehicles, 1);
    const auto states = straight().problems[0].states;
    ASSERT_TRUE(check_ks_pair(p, states[3], states[4], 0.1).feasible);
    for (int f = 0; f < 5; ++f) {
        for (const double bad : kBad) {
            for (const bool first : {true, false}) {
                auto a = states[3], b = states[4];
                field(first ? a : b, f) = bad;
                const PairVerdict v = check_ks_pair(p, a, b, 0.1);
                EXPECT_FALSE(v.feasible) << kFieldNames[f] << " " << bad;
                EXPECT_NE(v.reason.find(kFieldNames[f]), std::string::npos) << v.reason;
            }
        }
    }
}

TEST(NonFinite, CollisionCheckReportsABadPoseEvenWithoutObstacles) {
    const auto s = test::straight_road_scenario(false);  // no obstacle at all
    const auto world = prediction::Occupancy::build(s, 0, 5, {});
    const EgoFootprint box{4.3, 1.7, 0.0};
    for (int f = 0; f < 3; ++f) {
        for (const double bad : kBad) {
            std::vector<double> x{10, 11, 12}, y{0, 0, 0}, th{0, 0, 0};
            std::vector<double>* ch[] = {&x, &y, &th};
            (*ch[f])[1] = bad;
            const auto hit = first_collision(world, 0, x, y, th, box);
            ASSERT_TRUE(hit.has_value()) << f << " " << bad;
            EXPECT_TRUE(hit->not_finite);
            EXPECT_EQ(hit->step, 1);
            EXPECT_NE(hit->describe().find("NaN or infinite"), std::string::npos);
        }
    }
}

TEST(NonFinite, AnObstacleWithABadValueCannotBeBuiltIntoAnOccupancy) {
    // Obstacles built by a library user or from a simulator's numbers: the occupancy refuses a
    // shape it could not check, naming the obstacle and the step.
    for (int f = 0; f < 5; ++f) {
        for (const double bad : kBad) {
            double v[] = {60.0, 0.0, 0.0, 4.5, 1.8};  // x, y, orientation, length, width
            v[f] = bad;
            auto d = test::straight_road_scenario(false).data();
            std::vector<scenario::State> states;
            for (int k = 0; k <= 5; ++k) {
                const double x = k == 3 && f == 0 ? v[0] : 60.0 + k * (f == 0 ? 1.0 : 0.0);
                states.push_back(
                    scenario::exact_state({x, k == 3 ? v[1] : 0.0}, k == 3 ? v[2] : 0.0, 0.0, k));
            }
            d.obstacles.push_back(scenario::rectangle_obstacle(
                50, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car,
                f == 3 ? v[3] : 4.5, f == 4 ? v[4] : 1.8, std::move(states)));
            try {
                (void)prediction::Occupancy::build(d.obstacles, 0.1, 0, 6, {});
                ADD_FAILURE() << "accepted field " << f << " = " << bad;
            } catch (const std::invalid_argument& e) {
                const std::string what = e.what();
                EXPECT_NE(what.find("obstacle 50"), std::string::npos) << what;
                if (f < 3) {
                    EXPECT_NE(what.find("time step 3"), std::string::npos) << what;
                }
            }
        }
    }
}

TEST(NonFinite, BoxesWithANaNPositionOverlapEverything) {
    // The primitives themselves: a NaN centre or heading makes every overlap test report
    // contact (the AABB and separating-axis tests are written as "not separated").
    const OrientedBox ego({10.0, 0.0}, 0.0, 4.3, 1.7);
    const double nan = std::nan("");
    for (const OrientedBox& other :
         {OrientedBox({nan, nan}, 0.0, 4.0, 1.8), OrientedBox({500.0, 500.0}, nan, 4.0, 1.8)}) {
        EXPECT_TRUE(ego.overlaps(other));
        EXPECT_TRUE(other.overlaps(ego));
    }
    EXPECT_TRUE(ego.overlaps_circle({nan, nan}, 1.0));
    EXPECT_TRUE(ego.overlaps_circle({500.0, 500.0}, nan));
    for (const double bad : kBad) {
        const std::vector<Vec2> far{{500, 500}, {501, 500}, {bad, 501}};
        EXPECT_TRUE(ego.overlaps_polygon(far)) << bad;
    }
    EXPECT_TRUE(Aabb({nan, nan, nan, nan}).overlaps(Aabb{100.0, 100.0, 101.0, 101.0}));
    EXPECT_FALSE(ego.overlaps(OrientedBox({500.0, 500.0}, 0.0, 4.0, 1.8)));  // finite: clear
}

TEST(NonFinite, RoadAndGoalNeverContainABadQuery) {
    const auto s = test::straight_road_scenario(false);
    const DrivableArea road = DrivableArea::build(s, RoadConfig{});
    const auto& problem = s.planning_problems().front();
    const PreparedGoal prepared(problem, s);
    ASSERT_TRUE(road.contains(Vec2{50.0, 0.0}));
    ASSERT_TRUE(is_goal_reached({{110.0, 0.0}, 0.0, 10.0, 50}, problem, s));
    for (const double bad : kBad) {
        EXPECT_FALSE(road.contains(Vec2{bad, 0.0}));
        EXPECT_FALSE(road.contains(Vec2{50.0, bad}));
        for (int f = 0; f < 3; ++f) {
            double v[] = {50.0, 0.0, 0.0};
            v[f] = bad;
            EXPECT_FALSE(road.contains(OrientedBox({v[0], v[1]}, v[2], 4.3, 1.7))) << f << bad;
        }
        for (int f = 0; f < 4; ++f) {
            double v[] = {110.0, 0.0, 0.0, 10.0};
            v[f] = bad;
            const GoalQuery q{{v[0], v[1]}, v[2], v[3], 50};
            EXPECT_FALSE(is_goal_reached(q, problem, s)) << f << " " << bad;
            EXPECT_FALSE(prepared.reached(q)) << f << " " << bad;
        }
    }
    // Far but finite: no overflow in the grid lookups, simply off the road.
    EXPECT_FALSE(road.contains(OrientedBox({1e300, -1e300}, 0.0, 4.3, 1.7)));
    EXPECT_FALSE(road.contains(Vec2{1e300, 1e300}));
}

}  // namespace
}  // namespace frenetix::checks
