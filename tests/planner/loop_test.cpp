// The receding-horizon loop: tracking inputs, goal aim, whole runs judged by the checker.
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/corpus/manifest.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/goal_aim.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/tracking.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"
#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

const std::string kConfigs = FRENETIX_TEST_CONFIG_DIR;

VehicleParameters ford() {
    return load_vehicle(kConfigs + "/vehicles", 1);
}

PlannerSetup setup() {
    PlannerSetup s = test::shipped_setup();
    return s;
}

checks::SolutionVerdict judge(const scenario::Scenario& s, const ScenarioRun& run) {
    return checks::check_solution(s, run.solution, kConfigs + "/vehicles", checks::RoadConfig{});
}

std::string reasons(const checks::SolutionVerdict& v) {
    std::string all;
    for (const auto& r : v.reasons)
        all += "\n  " + r;
    return all;
}

TEST(Tracking, ClampsSteeringRateAndAngleWithMargin) {
    const auto p = ford();
    const KsState s{0, 0, 0.0, 10.0, 0};
    const KsInput u = clamp_input(p, s, {5.0, 0.0}, 0.1, 0.01);
    EXPECT_NEAR(u.v_delta, 0.99 * p.v_delta_max, 1e-12);
    // Near the steering limit the rate may only take it up to 99 % of the limit (at walking
    // speed, where the friction circle allows full lock).
    const KsState edge{0, 0, 0.99 * p.delta_max - 0.01, 1.0, 0};
    EXPECT_NEAR(clamp_input(p, edge, {p.v_delta_max, 0.0}, 0.1, 0.01).v_delta, 0.1, 1e-9);
    const KsState at_limit{0, 0, 0.99 * p.delta_max, 1.0, 0};
    EXPECT_EQ(clamp_input(p, at_limit, {p.v_delta_max, 0.0}, 0.1, 0.01).v_delta, 0.0);
}

TEST(Tracking, SteeringStaysInsideTheFrictionCircleOfTheNextState) {
    const auto p = ford();
    // At 20 m/s the circle allows tan(delta) <= 0.99 a_max l / v^2; steering further is cut.
    const KsState s{0, 0, 0.0, 20.0, 0};
    const double room = std::atan(0.99 * p.a_max * p.wheelbase() / 400.0);
    const KsInput u = clamp_input(p, {0, 0, room - 0.01, 20.0, 0}, {p.v_delta_max, 0.0}, 0.1);
    EXPECT_NEAR(u.v_delta, 0.1, 1e-9);  // exactly up to the room
    EXPECT_NEAR(clamp_input(p, s, {0.0, 0.0}, 0.1).v_delta, 0.0, 1e-12);
}

TEST(Tracking, AccelerationRespectsFrictionCircleVSwitchAndNoReversing) {
    const auto p = ford();
    // Lateral acceleration v^2 tan(delta) / l = 0.8 a_max leaves sqrt(0.99^2 - 0.8^2) a_max.
    const double v = 10.0;
    const double delta = std::atan(0.8 * p.a_max * p.wheelbase() / (v * v));
    const KsState turning{0, 0, delta, v, 0};
    const double room = std::sqrt(0.99 * 0.99 - 0.8 * 0.8) * p.a_max;
    EXPECT_NEAR(clamp_input(p, turning, {0.0, -50.0}, 0.1).a, -room, 1e-9);
    EXPECT_NEAR(clamp_input(p, turning, {0.0, 50.0}, 0.1).a,
                std::min(room, 0.99 * p.max_acceleration(v)), 1e-9);
    // Above v_switch the positive limit shrinks (a_max v_switch / v).
    const KsState fast{0, 0, 0.0, 2.0 * p.v_switch, 0};
    EXPECT_NEAR(clamp_input(p, fast, {0.0, 50.0}, 0.1).a, 0.99 * 0.5 * p.a_max, 1e-9);
    // Braking never makes the speed negative within the step.
    const KsState slow{0, 0, 0.0, 0.3, 0};
    EXPECT_NEAR(clamp_input(p, slow, {0.0, -50.0}, 0.1).a, -3.0, 1e-9);
}

TEST(Tracking, InputReachesTheTargetSteeringAngleAndSpeed) {
    const auto p = ford();
    const KsState s{0, 0, 0.01, 10.0, 0};
    const TrackingTarget t{1.0, 0.0, 0.0, 10.5, std::tan(0.02) / p.wheelbase()};
    const KsInput u = tracking_input(p, s, t, 0.1);
    EXPECT_NEAR(u.v_delta, 0.1, 1e-9);  // (0.02 - 0.01) / 0.1
    EXPECT_NEAR(u.a, 5.0, 1e-9);        // (10.5 - 10) / 0.1
}

// Property: whatever the targets, states driven by clamped tracking inputs through the model pass
// the checker's per-pair KS test (the loop's solutions are feasible by construction).
TEST(Tracking, ExecutedStatesAreKsFeasibleForRandomTargets) {
    const auto p = ford();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> kappa(-0.6, 0.6), speed(0.0, 30.0);
    KsState s{0, 0, 0.0, 8.0, 0.3};
    std::vector<scenario::SolutionState> states;
    auto push = [&](int t) { states.push_back(scenario::solution_state_of(p, s, t)); };
    push(0);
    for (int k = 1; k <= 300; ++k) {
        const TrackingTarget t{0, 0, 0, speed(rng), kappa(rng)};
        s = ks_integrate(p, s, tracking_input(p, s, t, 0.1), 0.1);
        push(k);
    }
    const auto v = checks::check_ks_trajectory(p, states, 0.1);
    EXPECT_TRUE(v.feasible) << v.reason << " at " << v.first_infeasible_time;
}

// Property: the tracked ego's rear axle never gets farther from its start than |v0| t +
// a_max t^2 / 2, whatever the targets (tracking clamps the acceleration to a_max): the bound by
// which a cycle skips a goal search that cannot reach the goal.
TEST(Tracking, TrackedEgoMovesNoFartherThanTheReachBound) {
    const auto p = ford();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> kappa(-0.6, 0.6), speed(0.0, 60.0), start(0.0, 36.0);
    double tightest = 1e300;
    for (int run = 0; run < 400; ++run) {
        const double v0 = run % 10 == 0 ? 0.0 : start(rng);
        KsState s{0.0, 0.0, 0.0, v0, kappa(rng)};
        const bool full_throttle = run % 4 == 0;
        for (int k = 1; k <= 30; ++k) {
            const TrackingTarget t{0, 0, 0, full_throttle ? 60.0 : speed(rng), kappa(rng)};
            s = ks_integrate(p, s, tracking_input(p, s, t, 0.1), 0.1);
            const double time = 0.1 * k;
            const double bound = v0 * time + 0.5 * p.a_max * time * time;
            const double moved = std::hypot(s.x, s.y);
            EXPECT_LE(moved, bound) << "run " << run << " step " << k;
            tightest = std::min(tightest, bound - moved);
        }
    }
    EXPECT_LT(tightest, 0.05);  // full throttle from standstill comes close: the bound is tight
}

// A goal the ego cannot reach within the horizon is not searched for; one it can reach is.
TEST(Planner, SearchesForTheGoalOnlyWhereItCanBeReachedWithinTheHorizon) {
    for (const double goal_x : {110.0, 50.0}) {
        auto d = frenetix::test::straight_road_scenario(false).data();
        auto& g = d.planning_problems[0].goal_states[0];
        g.time = scenario::StepRange::between(0, 20);  // due within the first cycle's horizon
        g.position =
            scenario::GoalRegion{{}, {scenario::Rectangle{20.0, 7.0, {goal_x, 1.75}, 0.0}}, {}};
        const auto s = scenario::Scenario::create(std::move(d));
        PlannerSetup cfg = setup();
        cfg.planner.loop.cycle_budget_work = 0;
        bool searched = false;
        auto observe = [&](int step, const PlanningCycle&, const CycleResult& r) {
            for (const RungLog& log : r.rungs)
                searched = searched || log.name.find("(goal") != std::string::npos;
            return step < 0;  // the first cycle only
        };
        (void)plan_scenario(s, cfg, observe);
        // 10 m/s for 3 s at up to a_max = 11.5 m/s^2: at most 81.75 m from the rear axle, which
        // starts about 11 m behind x = 10 + 81.75 - the goal from x = 100 is out of reach.
        EXPECT_EQ(searched, goal_x < 100.0) << goal_x;
    }
}

/// A goal region from s = 100 to 120 m along the reference, open from step 50 to 100.
GoalAim region_100_to_120_m_steps_50_to_100() {
    GoalAim aim;
    aim.has_position = true;
    aim.s_lo = 100.0;
    aim.s_hi = 120.0;
    aim.t_lo = 50;
    aim.t_hi = 100;
    return aim;
}

TEST(GoalAim, DesiredSpeedMeetsBothDeadlinesClosestToTheCurrentSpeed) {
    GoalAim aim = region_100_to_120_m_steps_50_to_100();
    LoopConfig c;
    c.goal_position_margin_m = 2.0;  // margins 1 s and 2 m: the figures below
    // Enter 102 m by 9 s (11.33 m/s); do not pass 118 m before 6 s (19.67 m/s).
    EXPECT_NEAR(desired_speed(aim, 0.0, 10.0, 0, 0.1, 30.0, 3.0, c), 102.0 / 9.0, 1e-9);
    EXPECT_NEAR(desired_speed(aim, 0.0, 15.0, 0, 0.1, 30.0, 3.0, c), 15.0, 1e-9);
    EXPECT_NEAR(desired_speed(aim, 0.0, 25.0, 0, 0.1, 30.0, 3.0, c), 118.0 / 6.0, 1e-9);
    // The speed limit caps, unless the deadline needs more.
    EXPECT_NEAR(desired_speed(aim, 0.0, 15.0, 0, 0.1, 12.0, 3.0, c), 12.0, 1e-9);
    EXPECT_NEAR(desired_speed(aim, 0.0, 15.0, 0, 0.1, 10.0, 3.0, c), 102.0 / 9.0, 1e-9);
    // Short intervals shrink the margins to a quarter: window 0.4 s -> 0.1 s.
    aim.t_lo = 6;
    aim.t_hi = 10;
    EXPECT_NEAR(desired_speed(aim, 90.0, 5.0, 0, 0.1, 30.0, 3.0, c), 12.0 / 0.9, 1e-9);
    // The goal's velocity interval applies near the goal (inner 80 %).
    aim.velocity = scenario::RealRange::between(20.0, 30.0);
    EXPECT_NEAR(desired_speed(aim, 90.0, 5.0, 0, 0.1, 40.0, 3.0, c), 21.0, 1e-9);
}

TEST(GoalAim, ApproachSpeedFactorSlowsAsFarAsTheDeadlineAllows) {
    GoalAim aim = region_100_to_120_m_steps_50_to_100();
    LoopConfig c;
    c.goal_position_margin_m = 2.0;  // the figures below
    c.approach_speed_factor = 0.5;
    // 15 m/s wishes 7.5, but entering 102 m by 9 s needs 11.33 m/s.
    EXPECT_NEAR(desired_speed(aim, 0.0, 15.0, 0, 0.1, 30.0, 3.0, c), 102.0 / 9.0, 1e-9);
    // 30 m/s wishes 15, which meets both deadlines (11.33 .. 19.67).
    EXPECT_NEAR(desired_speed(aim, 0.0, 30.0, 0, 0.1, 40.0, 3.0, c), 15.0, 1e-9);
    // Without a goal position nothing bounds it: half the current speed.
    GoalAim free;
    EXPECT_NEAR(desired_speed(free, 0.0, 12.0, 0, 0.1, 30.0, 3.0, c), 6.0, 1e-9);
}

TEST(GoalAim, WindowShiftsTheRegionToTheRearAxleAndTheTimesToTheCycle) {
    GoalAim aim = region_100_to_120_m_steps_50_to_100();
    LoopConfig c;
    c.goal_position_margin_m = 2.0;  // the figures below
    const costs::GoalWindow w = goal_window(aim, 20, 0.1, 1.5, c);
    EXPECT_NEAR(w.s_lo, 100.5, 1e-12);  // + 2 m margin - 1.5 m
    EXPECT_NEAR(w.s_hi, 116.5, 1e-12);
    EXPECT_NEAR(w.t_early, 4.0, 1e-12);  // (50 - 20) * 0.1 + 1
    EXPECT_NEAR(w.t_late, 7.0, 1e-12);   // (100 - 20) * 0.1 - 1
    // Without a goal position the window checks nothing: both times lie before the plan.
    aim.has_position = false;
    const costs::GoalWindow none = goal_window(aim, 20, 0.1, 1.5, c);
    EXPECT_LT(none.t_early, 0.0);
    EXPECT_LT(none.t_late, 0.0);
}

TEST(GoalAim, RegionIntervalIsWhereTheReferenceRunsInsideTheGoal) {
    const auto s = frenetix::test::straight_road_scenario(false);
    const auto rs = curvilinear::load_route_settings(kConfigs + "/route.yaml");
    const auto& p = s.planning_problems()[0];
    const auto r = curvilinear::analyze_route(s, p, rs);
    ASSERT_TRUE(r.frame);
    const GoalAim aim = make_goal_aim(s, p, *r.frame);
    ASSERT_TRUE(aim.has_position);
    // The goal spans x in [100, 120]; the reference starts at x = 0 (no lead-in on this road)
    // extended by 50 m, so s = x + 50 within the 0.5 m vertex spacing.
    const double s0 = r.frame->to_frenet({0.0, 0.0}).s;
    EXPECT_NEAR(aim.s_lo - s0, 100.0, 0.5);
    EXPECT_NEAR(aim.s_hi - s0, 120.0, 0.5);
    EXPECT_EQ(aim.t_lo, 0);
    EXPECT_EQ(aim.t_hi, 120);
}

TEST(DefaultScenario, ReferenceLineBoxesLieOnTheRoad) {
    const auto s = scenario::make_default_scenario();
    const auto rs = curvilinear::load_route_settings(kConfigs + "/route.yaml");
    const auto& p = s.planning_problems()[0];
    const auto r = curvilinear::analyze_route(s, p, rs);
    ASSERT_TRUE(r.frame);
    const auto road = checks::DrivableArea::build(s, checks::RoadConfig::competition());
    for (double sv = 70.0; sv < 300.0; sv += 1.0) {
        const auto ref = r.frame->at(sv);
        EXPECT_TRUE(road.contains(OrientedBox(ref.position, ref.theta, 4.3, 1.7)))
            << "off road at s = " << sv << " (" << ref.position.x << ", " << ref.position.y << ")";
    }
}

TEST(Planner, SolvesTheDefaultScenario) {
    const auto s = scenario::make_default_scenario();
    const ScenarioRun run = plan_scenario(s, setup());
    ASSERT_EQ(run.problems.size(), 1u);
    EXPECT_EQ(run.problems[0].status, RunStatus::goal_reached) << run.problems[0].message;
    const auto v = judge(s, run);
    EXPECT_TRUE(v.valid()) << reasons(v);
    EXPECT_EQ(run.problems[0].cycles, run.problems[0].states.size() - 1);  // replans every step
    EXPECT_EQ(run.problems[0].cycle_ms.size(), run.problems[0].cycles);
}

// A spent cycle budget stops the ladder climbing: the first level is always tried, then only the
// cheap rungs (emergency stop, manoeuvres); without a budget no cycle is cut. A budget far below
// a cycle's time makes every fallback cycle a cut one. Both lanes blocked by standing cars: the
// ego has to stop, which the ladder decides.
TEST(Planner, SpentCycleBudgetStopsTheLadderClimbing) {
    auto d = frenetix::test::straight_road_scenario(true).data();
    d.obstacles.push_back(scenario::rectangle_obstacle(
        61, scenario::ObstacleRole::static_obstacle, scenario::ObstacleType::parked_vehicle, 4.5,
        1.8, {scenario::exact_state({60.0, 3.5}, 0.0, 0.0, 0)}));
    const auto s = scenario::Scenario::create(std::move(d));
    for (const std::uint64_t budget : {std::uint64_t{0}, std::uint64_t{1}}) {
        PlannerSetup limited = setup();
        limited.planner.loop.cycle_budget_work = budget;
        std::size_t cut = 0, climbed = 0;
        const std::string first = "level " + std::to_string(limited.planner.sampling.level_min);
        auto observe = [&](int, const PlanningCycle&, const CycleResult& r) {
            bool cheap_only = true;
            for (const RungLog& g : r.rungs) {
                cheap_only = cheap_only && (g.name == first || g.name.rfind("emergency", 0) == 0 ||
                                            g.name.rfind("manoeuvre", 0) == 0);
            }
            climbed += cheap_only ? 0 : 1;
            cut += r.over_budget ? 1 : 0;
            EXPECT_TRUE(!r.over_budget || cheap_only);
            return true;
        };
        const ScenarioRun run = plan_scenario(s, limited, observe);
        EXPECT_EQ(run.problems[0].over_budget, cut);
        if (budget == 0) {
            EXPECT_EQ(cut, 0u);
            EXPECT_GT(climbed, 0u);  // without a budget the ladder does climb here
        } else {
            EXPECT_GT(cut, 0u);
            EXPECT_EQ(climbed, 0u);
        }
    }
}

TEST(Planner, LogsIntoTheLoggerItIsGivenNotTheDefaultOne) {
    std::ostringstream given_text, default_text;
    auto given = std::make_shared<spdlog::logger>(
        "given", std::make_shared<spdlog::sinks::ostream_sink_st>(given_text));
    given->set_level(spdlog::level::debug);
    const auto previous = spdlog::default_logger();
    auto other = std::make_shared<spdlog::logger>(
        "default", std::make_shared<spdlog::sinks::ostream_sink_st>(default_text));
    other->set_level(spdlog::level::debug);
    spdlog::set_default_logger(other);
    PlannerSetup with_logger = setup();
    with_logger.logger = given;
    const auto s = scenario::make_default_scenario();
    const ScenarioRun run = plan_scenario(s, with_logger);
    spdlog::set_default_logger(previous);
    ASSERT_EQ(run.problems[0].status, RunStatus::goal_reached);
    given->flush();
    other->flush();
    // Every cycle's rungs at debug level went to the given logger; nothing to the default one.
    EXPECT_NE(given_text.str().find("step 0: level 2: sampled"), std::string::npos);
    EXPECT_EQ(default_text.str(), "");
}

TEST(Planner, OvertakesOrStopsForAStandingCar) {
    const auto s = frenetix::test::straight_road_scenario(true);
    const ScenarioRun run = plan_scenario(s, setup());
    EXPECT_EQ(run.problems[0].status, RunStatus::goal_reached) << run.problems[0].message;
    const auto v = judge(s, run);
    EXPECT_TRUE(v.valid()) << reasons(v);
}

// Non-interactive traffic does not react: a faster follower in the ego's lane drives into an ego
// that keeps its slow speed. The planner checks obstacles behind as well as ahead and must get
// out of the way (accelerate or change lanes).
TEST(Planner, AvoidsARearEndCollisionWithAFasterFollower) {
    auto d = frenetix::test::straight_road_scenario(false).data();
    d.planning_problems[0].initial_state.position = {40.0, 0.0};
    d.planning_problems[0].initial_state.velocity = scenario::RealRange::of(5.0);
    scenario::Obstacle f;
    f.id = 60;
    f.role = scenario::ObstacleRole::dynamic_obstacle;
    f.type = scenario::ObstacleType::car;
    f.shape = {scenario::Rectangle{4.5, 1.8, {}, 0.0}};
    for (int k = 0; k <= 120; ++k) {
        scenario::State st;
        st.position = {15.0 + 14.0 * 0.1 * k, 0.0};
        st.orientation = scenario::RealRange::of(0.0);
        st.velocity = scenario::RealRange::of(14.0);
        st.time = scenario::StepRange::of(k);
        if (k == 0)
            f.initial_state = st;
        else
            f.trajectory.push_back(st);
    }
    d.obstacles.push_back(f);
    const auto s = scenario::Scenario::create(std::move(d));
    const ScenarioRun run = plan_scenario(s, setup());
    const auto v = judge(s, run);
    EXPECT_TRUE(v.collision_free) << reasons(v);
    EXPECT_TRUE(v.valid()) << reasons(v);
}

// In a co-simulation the world of a step predicts where the traffic will be; the executed state
// is judged against where it went. Here every step's world predicts a wide car standing on the
// ego from the next step on, which the next step's world (the traffic as it went) does not have:
// the run must not stop on that predicted collision (it stopped after the first step before).
TEST(Planner, JudgesTheExecutedStateAgainstTheWorldOfItsStepNotThePrediction) {
    const auto s = frenetix::test::straight_road_scenario(true);
    const auto& p = s.planning_problems().front();
    const PlannerSetup cfg = setup();
    const auto road = checks::DrivableArea::build(s, cfg.planner.road);
    const WorldSource phantom = [&](int step, int steps, const prediction::ReachFilter& reach) {
        const std::vector<scenario::Obstacle> ahead{scenario::rectangle_obstacle(
            99, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car, 30.0, 20.0,
            {scenario::exact_state(reach.center, 0.0, 0.0, step + 1)})};
        return prediction::Occupancy::build(ahead, s.dt(), step, steps, cfg.planner.prediction);
    };
    const ProblemRun run = run_problem(s, p, cfg, road, phantom);
    EXPECT_NE(run.status, RunStatus::collision) << run.message;
    EXPECT_GT(run.states.size(), 10u) << run.message;
    // The same world as it went, with the car there at the step itself: that is a collision.
    const WorldSource there = [&](int step, int steps, const prediction::ReachFilter& reach) {
        const std::vector<scenario::Obstacle> on{scenario::rectangle_obstacle(
            99, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car, 30.0, 20.0,
            {scenario::exact_state(reach.center, 0.0, 0.0, step)})};
        return prediction::Occupancy::build(on, s.dt(), step, steps, cfg.planner.prediction);
    };
    const ProblemRun hit = run_problem(s, p, cfg, road, there);
    EXPECT_EQ(hit.status, RunStatus::collision) << hit.message;
    EXPECT_EQ(hit.states.size(), 2u);  // the initial state and the first executed one
}

// A few corpus scenarios of different kinds (urban junction, highway, cooperative, a lane change
// into the goal lanelet within 1 s: the goal search over denser levels); each solution
// must be valid by the checker. Skipped without the corpus.
TEST(Planner, SolvesCorpusScenarios) {
    const auto dir = frenetix::test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    for (const char* id : {"DEU_Flensburg-56_1_T-1", "USA_US101-13_2_T-1", "C-DEU_B471-1_3_T-1",
                           "ZAM_Tjunction-1_277_T-1", "USA_US101-1_1_S-1"}) {
        const auto s =
            scenario::read_scenario(*dir / "noninteractive" / (std::string(id) + ".xml"));
        const ScenarioRun run = plan_scenario(s, setup());
        const auto v = judge(s, run);
        EXPECT_TRUE(v.valid()) << id << reasons(v);
    }
}

// ESP_Ceuta-11 starts 0.16 rad off a connector that curves at radius 4 m, 8.6 m/s, no steering
// angle given: from delta0 = 0 every plan leaves the road; starting steered as the reference
// curves (as far as the friction circle allows at 8.6 m/s) it stays on.
TEST(Planner, StartsSteeredAsTheReferenceCurvesWhenAsked) {
    const auto dir = frenetix::test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const auto s = scenario::read_scenario(*dir / "noninteractive" / "ESP_Ceuta-11_1_T-1.xml");
    PlannerSetup steered = setup();
    steered.planner.loop.initial_steering_from_reference = true;
    const ScenarioRun run = plan_scenario(s, steered);
    const auto v = judge(s, run);
    EXPECT_TRUE(v.valid()) << reasons(v);
    const auto& p = ford();
    const double v0 = s.planning_problems()[0].initial_state.velocity->value();
    const double friction = std::atan(0.99 * p.a_max * p.wheelbase() / (v0 * v0));
    const auto& problem = s.planning_problems()[0];
    const auto r = curvilinear::analyze_route(s, problem, steered.route.route,
                                              steered.route.reference_path, steered.route.frame);
    ASSERT_TRUE(r.frame);
    const auto f = r.frame->to_frenet(problem.initial_state.position);
    const double wanted = std::atan(p.wheelbase() * r.frame->at(f.s).kappa);
    EXPECT_GT(wanted, 0.3);  // a left curve, radius about 7 m where the ego stands
    ASSERT_FALSE(run.problems[0].states.empty());
    EXPECT_NEAR(run.problems[0].states[0].steering_angle, std::min(wanted, friction), 1e-9);
    PlannerSetup unsteered = setup();
    unsteered.planner.loop.initial_steering_from_reference = false;
    const ScenarioRun straight = plan_scenario(s, unsteered);
    EXPECT_DOUBLE_EQ(straight.problems[0].states[0].steering_angle, 0.0);
    EXPECT_FALSE(judge(s, straight).on_road);
}

}  // namespace
}  // namespace frenetix::planner
