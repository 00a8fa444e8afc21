// RunCache: the routes and road solve()'s runs share are the ones each run would build.
#include <stdexcept>

#include <gtest/gtest.h>

#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/run_cache.hpp>

#include "../support/test_support.hpp"
#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

TEST(RunCache, AnalysesEachProblemsRouteOnceAsAFreshAnalysisWould) {
    const auto s = frenetix::test::straight_road_scenario(true);
    const auto& p = s.planning_problems().front();
    const PlannerSetup setup = test::shipped_setup();
    RunCache cache;
    const auto first = cache.route(s, p, setup.route);
    const auto again = cache.route(s, p, setup.route);
    EXPECT_EQ(first.get(), again.get());  // not analysed twice
    const auto fresh = curvilinear::analyze_route(s, p, setup.route);
    ASSERT_TRUE(first->frame && fresh.frame);
    EXPECT_EQ(first->route.lanelets, fresh.route.lanelets);
    EXPECT_EQ(first->reference_length_m, fresh.reference_length_m);
    EXPECT_EQ(first->max_curvature, fresh.max_curvature);
    EXPECT_EQ(first->frame->length(), fresh.frame->length());
    const Vec2 probe{55.0, 1.2};
    EXPECT_EQ(first->frame->to_frenet(probe).s, fresh.frame->to_frenet(probe).s);
    EXPECT_EQ(first->frame->to_frenet(probe).d, fresh.frame->to_frenet(probe).d);
    const auto& road = cache.road(s, setup.planner.road);
    EXPECT_EQ(&road, &cache.road(s, setup.planner.road));
}

TEST(RunCache, RefusesAnotherScenarioOrRoadAndKeepsRoutesPerSettings) {
    const auto s = frenetix::test::straight_road_scenario(false);
    const auto& p = s.planning_problems().front();
    const PlannerSetup setup = test::shipped_setup();
    RunCache cache;
    (void)cache.route(s, p, setup.route);
    (void)cache.road(s, setup.planner.road);
    auto other = s.data();
    other.meta.benchmark_id = "ZAM_Other-1_1_T-1";
    const auto t = scenario::Scenario::create(std::move(other));
    EXPECT_THROW((void)cache.route(t, t.planning_problems().front(), setup.route),
                 std::logic_error);
    EXPECT_THROW((void)cache.road(t, setup.planner.road), std::logic_error);
    // Other route settings get their own route (runs may follow another continuation), never
    // the one analysed under the first settings.
    curvilinear::RouteSettings finer = setup.route;
    finer.reference_path.spacing_m = 0.25;
    const auto coarse_route = cache.route(s, p, setup.route);
    const auto finer_route = cache.route(s, p, finer);
    EXPECT_NE(coarse_route.get(), finer_route.get());
    EXPECT_EQ(finer_route.get(), cache.route(s, p, finer).get());
    EXPECT_EQ(coarse_route.get(), cache.route(s, p, setup.route).get());
    const auto fresh = curvilinear::analyze_route(s, p, finer);
    ASSERT_TRUE(finer_route->frame && fresh.frame);
    EXPECT_EQ(finer_route->frame->length(), fresh.frame->length());
    checks::RoadConfig every_lanelet = setup.planner.road;
    every_lanelet.excluded_types.clear();
    EXPECT_THROW((void)cache.road(s, every_lanelet), std::logic_error);
}

TEST(RunCache, RunsSharingItPlanExactlyAsRunsWithout) {
    const auto s = frenetix::test::straight_road_scenario(true);
    PlannerSetup plain = test::shipped_setup();
    PlannerSetup shared = plain;
    shared.cache = std::make_shared<RunCache>();
    const ScenarioRun alone = plan_scenario(s, plain);
    ASSERT_GT(alone.problems.front().states.size(), 10u);
    for (int run = 0; run < 2; ++run) {  // the second run takes everything from the cache
        const ScenarioRun with = plan_scenario(s, shared);
        EXPECT_EQ(with.solution, alone.solution) << run;
        EXPECT_EQ(with.problems.front().status, alone.problems.front().status) << run;
    }
}

}  // namespace
}  // namespace frenetix::planner
