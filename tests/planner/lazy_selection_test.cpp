// The lazy selection (goal test batch by batch, skipped where the goal is out of reach) against
// the exhaustive reference search, on every planning cycle of real corpus runs: the same rung,
// the same counts, the same plan, the same fate for every candidate.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"
#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

const std::string kConfigs = FRENETIX_TEST_CONFIG_DIR;

PlannerSetup setup() {
    PlannerSetup s = test::shipped_setup();
    s.planner.loop.cycle_budget_work = 0;  // the ladder climbs as far as the situation needs
    return s;
}

void expect_same_cycle(const CycleResult& lazy, const CycleResult& reference,
                       const std::string& where) {
    ASSERT_EQ(lazy.rung, reference.rung) << where;
    ASSERT_EQ(lazy.reaches_goal, reference.reaches_goal) << where;
    ASSERT_EQ(lazy.margin_m, reference.margin_m) << where;
    ASSERT_EQ(lazy.rungs.size(), reference.rungs.size()) << where;
    for (std::size_t k = 0; k < lazy.rungs.size(); ++k) {
        const RungLog &a = lazy.rungs[k], &b = reference.rungs[k];
        ASSERT_EQ(a.name, b.name) << where;
        ASSERT_EQ(a.sampled, b.sampled) << where << " " << a.name;
        ASSERT_EQ(a.feasible, b.feasible) << where << " " << a.name;
        ASSERT_EQ(a.colliding, b.colliding) << where << " " << a.name;
        ASSERT_EQ(a.off_road, b.off_road) << where << " " << a.name;
        ASSERT_EQ(a.chosen, b.chosen) << where << " " << a.name;
    }
    // Bit-identical plans: the same candidate was chosen.
    ASSERT_EQ(lazy.plan.x, reference.plan.x) << where;
    ASSERT_EQ(lazy.plan.y, reference.plan.y) << where;
    ASSERT_EQ(lazy.plan.v, reference.plan.v) << where;
}

// Scenarios with goal-reaching cycles of several kinds: an urban junction, a highway, a
// T-junction, a lane change into the goal lanelet (goal search over denser levels), a stop, a
// merge whose goal no candidate reaches (every margin of the goal search, cycle after cycle) and
// a start that leaves the road (the road verdicts kept across the ladder).
TEST(LazySelection, ChoosesAsTheExhaustiveSearchOnEveryCorpusCycle) {
    const auto dir = frenetix::test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    std::size_t cycles = 0, goal_cycles = 0;
    for (const char* id :
         {"DEU_Flensburg-56_1_T-1", "USA_US101-13_2_T-1", "ZAM_Tjunction-1_277_T-1",
          "USA_US101-1_1_S-1", "ZAM_Merge-1_1_T-1", "ESP_Ceuta-11_1_T-1"}) {
        const auto s =
            scenario::read_scenario(*dir / "noninteractive" / (std::string(id) + ".xml"));
        PlannerSetup with_probe = setup();
        with_probe.probe = [&](PlanningCycle& cycle, const CycleRequest& q,
                               const prediction::Occupancy& world) {
            cycle.set_exhaustive_selection(true);
            const CycleResult reference = cycle.plan(q, world);
            const std::vector<CandidateFate> reference_fates = cycle.fates();
            cycle.set_exhaustive_selection(false);
            const CycleResult lazy = cycle.plan(q, world);
            const std::string where = std::string(id) + " step " + std::to_string(q.step);
            expect_same_cycle(lazy, reference, where);
            EXPECT_EQ(cycle.fates(), reference_fates) << where;
            ++cycles;
            goal_cycles += reference.reaches_goal ? 1 : 0;
        };
        const ScenarioRun run = plan_scenario(s, with_probe);
        ASSERT_FALSE(run.problems.empty()) << id;
        if (HasFatalFailure())
            return;
    }
    EXPECT_GT(cycles, 100u);
    EXPECT_GT(goal_cycles, 4u);  // the goal pass decided some of them
}

}  // namespace
}  // namespace frenetix::planner
