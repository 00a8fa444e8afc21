// solve(): the runs `frenetix plan` makes per scenario (approach factors, then retry variants).
#include <algorithm>

#include <gtest/gtest.h>

#include <frenetix/planner/plan_config.hpp>
#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

#include "../support/test_support.hpp"

namespace frenetix::planner {
namespace {

/// Runs solve() and counts its receding-horizon runs (cycles planned at the initial step).
std::size_t runs_of(const scenario::Scenario& s, Solved& out) {
    PlanConfig cfg = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    const int first = s.planning_problems().front().initial_state.time.start;
    std::size_t runs = 0;
    cfg.setup.probe = [&](PlanningCycle&, const CycleRequest& q, const prediction::Occupancy&) {
        runs += q.step == first ? 1 : 0;
    };
    out = solve(s, cfg);
    // A goal-dash run plans no cycle: it drives open-loop from the initial state.
    runs += static_cast<std::size_t>(
        std::count_if(out.runs.begin(), out.runs.end(),
                      [](const RunRecord& r) { return r.retry == "goal_dash"; }));
    // Every run made is recorded, in order: the approach factors, then the retry variants.
    EXPECT_EQ(out.runs.size(), runs);
    const auto& loop = cfg.setup.planner.loop;
    const auto variants =
        cfg.setup.planner.retry.variants(cfg.setup.planner.sampling, loop.goal_search_level_max,
                                         loop.steered(loop.approach_speed_factors.front()));
    const auto& factors = loop.approach_speed_factors;
    const auto& jerks = loop.longitudinal_jerk_factors;
    const std::size_t regular = factors.size() * jerks.size();
    for (std::size_t i = 0; i < out.runs.size(); ++i) {
        const RunRecord& r = out.runs[i];
        EXPECT_GE(r.seconds, 0.0);
        EXPECT_EQ(r.tr1.has_value(), r.status == "solved") << i;
        if (i < regular) {  // each jerk factor with every approach factor, in that order
            EXPECT_EQ(r.retry, "none") << i;
            EXPECT_EQ(r.approach_speed_factor, factors[i % factors.size()]) << i;
            EXPECT_EQ(r.longitudinal_jerk_factor, jerks[i / factors.size()]) << i;
        } else {
            EXPECT_EQ(r.longitudinal_jerk_factor, jerks.front()) << i;
            const std::size_t v = i - regular;
            EXPECT_LT(v, variants.size());
            EXPECT_EQ(r.retry, v < variants.size() ? variants[v].name : "") << i;
        }
    }
    return runs;
}

/// The runs of a scenario whose goal has a position (one continuation) when one is valid.
std::size_t regular_runs() {
    const PlanConfig cfg = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    const auto& loop = cfg.setup.planner.loop;
    return loop.approach_speed_factors.size() * loop.longitudinal_jerk_factors.size();
}

/// Every run a scenario that fails without a collision gets: the regular ones and every retry
/// variant but the yield run (which only follows a collision).
std::size_t all_runs() {
    const PlanConfig cfg = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    const auto& loop = cfg.setup.planner.loop;
    const auto variants =
        cfg.setup.planner.retry.variants(cfg.setup.planner.sampling, loop.goal_search_level_max,
                                         loop.steered(loop.approach_speed_factors.front()));
    return regular_runs() +
           static_cast<std::size_t>(std::count_if(variants.begin(), variants.end(),
                                                  [](const auto& v) { return !v.end_hold; }));
}

TEST(Solve, AnInitialStateThatAlreadyCollidesCostsOneRun) {
    auto d = test::straight_road_scenario(false).data();
    // A parked car where the ego starts (its box centre is b_r ahead of the rear axle: overlap
    // either way).
    d.obstacles.push_back(scenario::rectangle_obstacle(
        61, scenario::ObstacleRole::static_obstacle, scenario::ObstacleType::parked_vehicle, 4.5,
        1.8, {scenario::exact_state({11.0, 0.0}, 0.0, 0.0, 0)}));
    const auto s = scenario::Scenario::create(std::move(d));
    Solved got;
    EXPECT_EQ(runs_of(s, got), 1u);
    EXPECT_FALSE(got.judgement.verdict.valid());
    EXPECT_FALSE(got.judgement.verdict.collision_free);
    EXPECT_EQ(got.retry, "none");
    ASSERT_EQ(got.runs.size(), 1u);
    EXPECT_EQ(got.runs[0].status, "collision");
    EXPECT_EQ(got.runs[0].steps + 1, got.run.problems.front().states.size());
}

TEST(Solve, AnUnsolvableButNotDoomedScenarioTriesEveryVariant) {
    // The goal's time window closes before the ego can get there: every run fails, none from
    // its first state, so every factor and every retry variant is tried (but the yield run: no
    // run collides).
    auto d = test::straight_road_scenario(false).data();
    d.planning_problems[0].goal_states[0].time = scenario::StepRange::between(0, 5);
    const auto s = scenario::Scenario::create(std::move(d));
    Solved got;
    EXPECT_EQ(runs_of(s, got), all_runs());
    EXPECT_GT(all_runs(), 2u);
    EXPECT_FALSE(got.judgement.verdict.valid());
    EXPECT_TRUE(got.judgement.verdict.collision_free);
}

TEST(Solve, ASolvableScenarioRunsEachApproachFactorOnly) {
    Solved got;
    const std::size_t runs = runs_of(test::straight_road_scenario(true), got);
    EXPECT_TRUE(got.judgement.verdict.valid()) << got.judgement.reasons.size();
    EXPECT_EQ(runs, regular_runs());
    // The kept one is the run with the lowest TR1, and says which factors made it.
    const auto lowest = std::min_element(got.runs.begin(), got.runs.end(), [](auto& a, auto& b) {
        return a.tr1.value_or(1e300) < b.tr1.value_or(1e300);
    });
    ASSERT_TRUE(lowest->tr1.has_value());
    EXPECT_EQ(got.judgement.cost.total, *lowest->tr1);
    EXPECT_EQ(got.approach_speed_factor, lowest->approach_speed_factor);
    EXPECT_EQ(got.longitudinal_jerk_factor, lowest->longitudinal_jerk_factor);
    EXPECT_EQ(got.continuation, "straightest");
}

// A jerk factor scales costs.longitudinal_jerk for its runs only: with one factor of 1 and one
// of 0.1, the runs of 0.1 are exactly the runs of a configuration whose weight is a tenth.
TEST(Solve, AJerkFactorScalesTheLongitudinalJerkWeightOfItsRuns) {
    const auto s = test::straight_road_scenario(true);
    PlanConfig cfg = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    cfg.setup.planner.loop.approach_speed_factors = {1.0};
    cfg.setup.planner.loop.longitudinal_jerk_factors = {1.0, 0.1};
    const Solved both = solve(s, cfg);
    ASSERT_EQ(both.runs.size(), 2u);
    PlanConfig tenth = cfg;
    tenth.setup.planner.loop.longitudinal_jerk_factors = {1.0};
    tenth.setup.planner.costs.longitudinal_jerk *= 0.1;
    const Solved alone = solve(s, tenth);
    ASSERT_EQ(alone.runs.size(), 1u);
    ASSERT_TRUE(alone.runs[0].tr1 && both.runs[1].tr1);
    EXPECT_EQ(*both.runs[1].tr1, *alone.runs[0].tr1);
    EXPECT_EQ(both.runs[1].longitudinal_jerk_factor, 0.1);
    EXPECT_EQ(both.runs[1].steps, alone.runs[0].steps);
}

// The wall-clock safety net reads the clock it is given: a fake one that advances 1 s per reading
// ends the first run at loop.wall_time_limit_s after as many steps as readings fit, the same every
// time, and leaves the later runs out when the time limit is used up; the result says so.
TEST(Solve, TheTimeLimitRunsOnTheGivenClockAndTheResultSaysItWasHit) {
    PlanConfig cfg = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    double now = 0.0;
    cfg.setup.clock = [&now] { return now += 1.0; };
    cfg.setup.planner.loop.wall_time_limit_s = 5.0;
    const auto s = test::straight_road_scenario(true);
    const Solved a = solve(s, cfg, 8.0);
    now = 0.0;
    const Solved b = solve(s, cfg, 8.0);
    EXPECT_TRUE(a.time_limit_hit);
    ASSERT_FALSE(a.runs.empty());
    EXPECT_EQ(a.runs[0].status, "time_limit");
    EXPECT_LT(a.runs.size(), regular_runs());
    // The loop reads the clock once per step (and once at its start): a limit of 5 s with one
    // second per reading stops it after 5 steps.
    EXPECT_EQ(a.runs[0].steps, 5u);
    EXPECT_EQ(b.runs.size(), a.runs.size());
    EXPECT_EQ(b.run.problems[0].states.size(), a.run.problems[0].states.size());
    // Without a limit that binds, the same scenario says it was not hit.
    PlanConfig free = load_plan_config(FRENETIX_TEST_CONFIG_DIR "/planner.yaml", 0);
    free.setup.clock = [] { return 0.0; };  // time stands still
    const Solved c = solve(s, free, 8.0);
    EXPECT_FALSE(c.time_limit_hit);
    EXPECT_TRUE(c.judgement.verdict.valid());
}

}  // namespace
}  // namespace frenetix::planner
