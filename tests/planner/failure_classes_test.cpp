// Constructed situations of issue 33's failure classes: a 7 m radius corner taken at the
// traffic's 6 m/s with a recorded car close behind (which will not brake for the ego), and the
// corner line's runs beside the centre lines' (curvilinear/line_optimiser), and a time-only goal
// whose straight branch is blocked while the traffic behind goes the other way (rightmost), and a
// zipper merge to be taken before the car beside the ego (the hurry retry), and a recorded car
// closing on a slow ego in a single lane, or on one in a dead end (the yield retry).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/collision_kind.hpp>
#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/planner/plan_config.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix::planner {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 7.0, kHalfWidth = 1.75, kStraight = 60.0;

/// The lane's centre line at arc length s: kStraight m east from the origin, a left quarter
/// circle of radius 7 m, then north.
Vec2 centre_at(double s, double& heading) {
    const double arc = kRadius * 0.5 * kPi;
    if (s <= kStraight) {
        heading = 0.0;
        return {s, 0.0};
    }
    if (s <= kStraight + arc) {
        const double phi = (s - kStraight) / kRadius;
        heading = phi;
        return {kStraight + kRadius * std::sin(phi), kRadius * (1.0 - std::cos(phi))};
    }
    heading = 0.5 * kPi;
    return {kStraight + kRadius, kRadius + (s - kStraight - arc)};
}

scenario::Lanelet lanelet(int id, double s0, double s1, int points) {
    scenario::Lanelet l;
    l.id = id;
    for (int i = 0; i <= points; ++i) {
        double heading = 0.0;
        const Vec2 c = centre_at(s0 + (s1 - s0) * i / points, heading);
        const Vec2 n{-std::sin(heading), std::cos(heading)};
        l.left.points.push_back(c + kHalfWidth * n);
        l.right.points.push_back(c - kHalfWidth * n);
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

/// The corner road (lanelets 1 -> 2 -> 3), the ego at s = 20 m with 6 m/s, the goal 40..60 m up
/// the northbound straight within 20 s; a recorded car `gap` m behind at `follower_speed`
/// along the centre line (none when the gap is 0).
scenario::Scenario corner_scenario(double gap, double follower_speed) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_TightCorner-1_1_T-1";
    const double arc = kRadius * 0.5 * kPi;
    d.lanelets = {lanelet(1, 0.0, kStraight, 30), lanelet(2, kStraight, kStraight + arc, 44),
                  lanelet(3, kStraight + arc, kStraight + arc + 80.0, 40)};
    d.lanelets[0].successors = {2};
    d.lanelets[1].predecessors = {1};
    d.lanelets[1].successors = {3};
    d.lanelets[2].predecessors = {2};
    if (gap > 0.0) {
        std::vector<scenario::State> states;
        for (int k = 0; k <= 200; ++k) {
            double heading = 0.0;
            const Vec2 c = centre_at(20.0 - gap + follower_speed * 0.1 * k, heading);
            states.push_back(scenario::exact_state(c, heading, follower_speed, k));
        }
        d.obstacles.push_back(
            scenario::rectangle_obstacle(60, scenario::ObstacleRole::dynamic_obstacle,
                                         scenario::ObstacleType::car, 4.5, 1.8, std::move(states)));
    }
    scenario::PlanningProblem p = test::planning_problem(1, {20.0, 0.0}, 0.0, 6.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 200);
    g.position = scenario::GoalRegion{
        {}, {scenario::Rectangle{20.0, 3.5, {kStraight + kRadius, kRadius + 50.0}, 0.5 * kPi}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

PlanConfig shipped() {
    return load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
}

/// The slowest executed speed while the ego's centre is in the corner (x > kStraight - 2 and
/// y < kRadius).
double slowest_in_corner(const scenario::Solution& solution) {
    double slowest = 1e9;
    for (const auto& st : solution.problems.front().states) {
        if (st.x > kStraight - 2.0 && st.y < kRadius)
            slowest = std::min(slowest, st.velocity);
    }
    return slowest;
}

const std::filesystem::path kVehicles =
    std::filesystem::path(FRENETIX_TEST_CONFIG_DIR) / "vehicles";

TEST(TightCorner, TheTrafficsSpeedWithACarCloseBehind) {
    // CHN_Sha-12's pattern: a 7 m radius corner, and a recorded car 9 m behind (4.5 m bumper to
    // bumper) that takes it at 6 m/s on the centre line and will not brake for the ego. The
    // tracked, checked candidates keep close to 6 m/s through the corner (5.25 m/s at the
    // slowest when this was written), never slow enough to be run into.
    const scenario::Scenario s = corner_scenario(9.0, 6.0);
    const Solved r = solve(s, shipped());
    ASSERT_TRUE(r.judgement.verdict.valid()) << r.continuation;
    EXPECT_GE(slowest_in_corner(r.run.solution), 5.0);
    // Alone on the road, the regular run on the centre line keeps 6 m/s.
    PlannerSetup centre = shipped().setup;
    centre.route.reference_path.line.trigger_curvature = 0.0;
    const scenario::Scenario alone = corner_scenario(0.0, 0.0);
    const ScenarioRun run = plan_scenario(alone, centre);
    EXPECT_TRUE(checks::check_solution(alone, run.solution, kVehicles, {}).valid());
    EXPECT_GE(slowest_in_corner(run.solution), 5.9);
}

TEST(TightCorner, TheCornerLineIsPlannedBesideTheCentreLines) {
    // A route through a corner tighter than line_optimiser.trigger_curvature gets runs on the
    // corner line after the centre-line runs (every one competing on TR1); a straight road none.
    auto names = [](const Solved& r) {
        std::size_t centre = 0, line = 0;
        for (const RunRecord& run : r.runs) {
            const bool on_line = run.continuation.find("corner line") != std::string::npos;
            (on_line ? line : centre) += run.retry == "none" ? 1 : 0;
            if (on_line) {
                EXPECT_EQ(run.retry, "none");  // the retries keep the centre lines
            }
        }
        return std::pair{centre, line};
    };
    const PlanConfig cfg = shipped();
    const std::size_t regular = cfg.setup.planner.loop.approach_speed_factors.size() *
                                cfg.setup.planner.loop.longitudinal_jerk_factors.size();
    const auto [centre, line] = names(solve(corner_scenario(0.0, 0.0), cfg));
    EXPECT_EQ(centre, regular);
    EXPECT_EQ(line, regular);
    const auto [straight_centre, straight_line] =
        names(solve(test::straight_road_scenario(false), cfg));
    EXPECT_EQ(straight_centre, regular);
    EXPECT_EQ(straight_line, 0u);
    PlanConfig off = cfg;
    off.setup.route.reference_path.line.trigger_curvature = 0.0;
    EXPECT_EQ(names(solve(corner_scenario(0.0, 0.0), off)).second, 0u);
}

/// One straight lane along x (0..500 m), the ego at x = 30 with 6 m/s, a recorded car that does
/// not brake 20 m behind (15.5 m bumper to bumper) at 12 m/s, the goal at x 400..440 within 40 s.
scenario::Scenario follower_scenario() {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_Follower-1_1_T-1";
    scenario::Lanelet l;
    l.id = 1;
    for (int i = 0; i <= 100; ++i) {
        l.left.points.push_back({5.0 * i, kHalfWidth});
        l.right.points.push_back({5.0 * i, -kHalfWidth});
    }
    l.types = {scenario::LaneletType::urban};
    d.lanelets = {l};
    std::vector<scenario::State> states;
    for (int k = 0; k <= 400; ++k)
        states.push_back(scenario::exact_state({10.0 + 1.2 * k, 0.0}, 0.0, 12.0, k));
    d.obstacles.push_back(scenario::rectangle_obstacle(60, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, 4.5, 1.8,
                                                       std::move(states)));
    scenario::PlanningProblem p = test::planning_problem(1, {30.0, 0.0}, 0.0, 6.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 400);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{40.0, 3.5, {420.0, 0.0}, 0.0}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

TEST(FollowerClosing, EveryRunSpeedsUpAheadOfACarThatWillNotBrake) {
    // No lane to move aside into: the ego must reach the follower's 12 m/s before it closes the
    // 15.5 m, whatever its approach factor wishes (0.25 x the current speed would stop it). The
    // collision check against the recorded path over the horizon is what makes it: every regular
    // run is valid, and the follower's front stays behind the ego's rear.
    const scenario::Scenario s = follower_scenario();
    const Solved r = solve(s, shipped());
    ASSERT_TRUE(r.judgement.verdict.valid());
    std::size_t regular = 0;
    for (const RunRecord& run : r.runs) {
        if (run.retry == "none") {
            ++regular;
            EXPECT_EQ(run.status, "solved") << run.approach_speed_factor;
        }
    }
    EXPECT_GT(regular, 1u);
    double closest = 1e9;  // follower front to ego rear, m (a solution's x is the box centre)
    const double half_length = shipped().setup.vehicle.length / 2.0;
    for (const auto& st : r.run.solution.problems.front().states) {
        const double follower_front = 10.0 + 1.2 * st.time + 2.25;
        closest = std::min(closest, st.x - half_length - follower_front);
    }
    EXPECT_GT(closest, 0.0);
    RecordProperty("closest_gap_m", std::to_string(closest));
}

/// A dead end with a lane beside its first part: lanelet 1 (y = 0) runs x 0..120 and ends there,
/// lanelet 2 (y = 3.5, same direction, adjacent left) only x 0..50. The ego starts at x = 30 with
/// 8 m/s; a recorded car drives lanelet 1 from x = 5 at 12 m/s, never braking, to its end (step
/// 94, then the recording ends). The goal: lanelet 1 at x 95..115 at steps 150..170, after the car
/// has gone. Anywhere in lanelet 1 before step 94 the car hits the ego from behind, and by the
/// time it is close enough for the horizon to see it, lanelet 2 has ended: only moving aside early
/// and letting it pass solves it.
scenario::Scenario dead_end_scenario() {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_DeadEnd-1_1_T-1";
    auto straight = [](int id, double y, double length) {
        scenario::Lanelet l;
        l.id = id;
        for (int i = 0; i <= static_cast<int>(length / 5.0); ++i) {
            l.left.points.push_back({5.0 * i, y + kHalfWidth});
            l.right.points.push_back({5.0 * i, y - kHalfWidth});
        }
        l.types = {scenario::LaneletType::urban};
        return l;
    };
    d.lanelets = {straight(1, 0.0, 120.0), straight(2, 2.0 * kHalfWidth, 50.0)};
    d.lanelets[0].adjacent_left = scenario::Adjacent{2, scenario::DrivingDirection::same};
    d.lanelets[1].adjacent_right = scenario::Adjacent{1, scenario::DrivingDirection::same};
    std::vector<scenario::State> states;
    for (int k = 0; k <= 94; ++k)
        states.push_back(scenario::exact_state({5.0 + 1.2 * k, 0.0}, 0.0, 12.0, k));
    d.obstacles.push_back(scenario::rectangle_obstacle(60, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, 4.5, 1.8,
                                                       std::move(states)));
    scenario::PlanningProblem p = test::planning_problem(1, {30.0, 0.0}, 0.0, 8.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(150, 170);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{20.0, 3.5, {105.0, 0.0}, 0.0}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

/// Whether the judged solution's first collision is with a car coming from behind.
bool hit_from_behind(const scenario::Scenario& s, const Solved& r) {
    const auto& hit = r.judgement.verdict.first_collision;
    if (!hit)
        return false;
    for (const auto& st : r.run.solution.problems.front().states) {
        if (st.time == hit->step) {
            const auto kind = checks::classify_collision(s, *hit, st);
            return kind && kind->from_behind;
        }
    }
    return false;
}

/// The shipped config with one regular run (first factors, centre lines) and, of the retries,
/// only the yield run: what a test of the yield needs, at a tenth of the runs.
PlanConfig one_run_and_the_yield() {
    PlanConfig c = shipped();
    LoopConfig& loop = c.setup.planner.loop;
    loop.approach_speed_factors = {loop.approach_speed_factors.front()};
    loop.longitudinal_jerk_factors = {loop.longitudinal_jerk_factors.front()};
    c.setup.route.reference_path.line.trigger_curvature = 0.0;
    RetryConfig& r = c.setup.planner.retry;
    r.accel_up_fraction = 0.0;
    r.lateral_span_m = 0.0;
    r.lateral_delays_s.clear();
    r.initial_steering = false;
    r.goal_search_level_max = 0;
    r.hurry_speed_factor = 0.0;
    r.goal_dash_accel_fractions.clear();
    return c;
}

TEST(FollowerClosing, TheYieldRunLetsACarThatWillNotBrakePassBeforeTheDeadEnd) {
    const scenario::Scenario s = dead_end_scenario();
    PlanConfig no_yield = one_run_and_the_yield();
    no_yield.setup.planner.retry.yield_hold_s = 0.0;
    const Solved before = solve(s, no_yield);
    ASSERT_EQ(before.runs.size(), 1u);
    EXPECT_FALSE(before.judgement.verdict.valid());
    EXPECT_TRUE(hit_from_behind(s, before));
    // Every run of the shipped config but the yield run collides (each approach factor, jerk
    // factor and retry variant), and the yield run solves it.
    const Solved after = solve(s, shipped());
    ASSERT_TRUE(after.judgement.verdict.valid());
    EXPECT_EQ(after.retry, "yield_hold_s 5");
    for (const RunRecord& run : after.runs) {
        if (run.retry != "yield_hold_s 5" && run.retry != "goal_dash") {
            EXPECT_EQ(run.status, "collision") << run.retry << " " << run.approach_speed_factor;
        }
    }
    // The car passed it beside: at every step where the two are level (centres within 5 m along
    // x, while the car exists), the ego's centre is in lanelet 2 (y > 1.75); and they were level.
    std::size_t level = 0;
    for (const auto& st : after.run.solution.problems.front().states) {
        if (st.time <= 94 && std::abs(5.0 + 1.2 * st.time - st.x) < 5.0) {
            ++level;
            EXPECT_GT(st.y, kHalfWidth) << "step " << st.time;
        }
    }
    EXPECT_GT(level, 0u);
}

TEST(FollowerClosing, CHNSha12StopsOutOfTheWayOfTheCarBehind) {
    // CHN_Sha-12: no forward path takes the corner (tests/checks/box_reach_test.cpp), so every
    // run stops in it and car 314, a recording, drives into the ego from behind at step 147. The
    // yield run stops in the opposite lane 12 short of the corner instead and lets 314 pass: still
    // no solution (the goal needs a reversing turn), but no collision. (The corpus batch with the
    // shipped config gives the same: goal not reached, 165 steps, by the yield run.)
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const scenario::Scenario s =
        scenario::read_scenario(*dir / "noninteractive" / "CHN_Sha-12_2_T-1.xml");
    PlanConfig no_yield = one_run_and_the_yield();
    no_yield.setup.planner.retry.yield_hold_s = 0.0;
    const Solved before = solve(s, no_yield);
    EXPECT_TRUE(hit_from_behind(s, before));
    const Solved after = solve(s, one_run_and_the_yield());
    ASSERT_EQ(after.runs.size(), 2u);
    EXPECT_EQ(after.retry, "yield_hold_s 5");
    EXPECT_TRUE(after.judgement.verdict.collision_free);
    EXPECT_FALSE(after.judgement.verdict.valid());
    int last = 0;
    for (const auto& st : after.run.solution.problems.front().states)
        last = std::max(last, st.time);
    EXPECT_EQ(last, 165);  // it drove to the goal's time, not a trivial run
}

TEST(BlockedBranch, ATimeOnlyGoalTakesTheOtherBranchOfTheFork) {
    // ESP_SantBoideLlobregat-4: a goal of one time step, no position. The straightest
    // continuation runs into a truck turning across it, car 343 closes from 10 m behind at
    // 16.9 m/s and rear-ends every braking run; it goes right at the fork, and so can the ego.
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const scenario::Scenario s =
        scenario::read_scenario(*dir / "noninteractive" / "ESP_SantBoideLlobregat-4_1_T-1.xml");
    PlanConfig two = shipped();
    two.setup.route.route.continuations = {curvilinear::Continuation::straightest,
                                           curvilinear::Continuation::longest};
    two.setup.planner.retry.goal_dash_accel_fractions.clear();  // this test is about the routes
    const Solved before = solve(s, two);
    EXPECT_FALSE(before.judgement.verdict.valid());  // the retry variants included
    const Solved after = solve(s, shipped());
    ASSERT_TRUE(after.judgement.verdict.valid());
    EXPECT_EQ(after.continuation, "rightmost");
}

TEST(ZipperMerge, TheHurryRetryMergesBeforeTheCarBeside) {
    // ZAM_Zip-1_6: the goal lanelet after the merge within 8.4-8.5 s. Every run that only meets
    // the deadline's speed reaches the merge beside car 3 and queues behind it, 15.6 m short;
    // desired speed 1.5 x the current one (up to the limit) merges first.
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const scenario::Scenario s =
        scenario::read_scenario(*dir / "noninteractive" / "ZAM_Zip-1_6_T-1.xml");
    PlanConfig calm = shipped();
    calm.setup.planner.retry.hurry_speed_factor = 0.0;
    calm.setup.planner.retry.goal_dash_accel_fractions.clear();  // this test is about the hurry
    const Solved before = solve(s, calm);
    EXPECT_FALSE(before.judgement.verdict.valid());
    const Solved after = solve(s, shipped());
    ASSERT_TRUE(after.judgement.verdict.valid());
    EXPECT_EQ(after.retry, "approach_speed_factor 1.5, accel_up_fraction 0.5");
    EXPECT_DOUBLE_EQ(after.approach_speed_factor, 1.5);
}

}  // namespace
}  // namespace frenetix::planner
