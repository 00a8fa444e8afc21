// On every corpus scenario: a route and a reference path exist for every planning problem, and
// the initial position and the goal lie in the frame's domain. Exceptions are listed with reasons.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/corpus/manifest.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::curvilinear {
namespace {

TEST(CorpusRoutes, EveryPlanningProblemHasARouteAndADomainCoveringStartAndGoal) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const RouteSettings settings = load_route_settings(FRENETIX_TEST_CONFIG_DIR "/route.yaml");
    std::size_t problems = 0;
    std::vector<std::string> exceptions;
    std::mt19937 rng(9);
    double worst_round_trip = 0.0;
    std::size_t expected_problems = 0;
    for (const auto& row : corpus::read_manifest(*dir / "MANIFEST.tsv")) {
        expected_problems += row.planning_problems;
        const auto s = scenario::read_scenario(row.scenario_file(*dir));
        for (const auto& p : s.planning_problems()) {
            ++problems;
            // Every continuation `plan` may follow (they differ only for goals without position).
            for (const Continuation c : settings.route.continuations) {
                RouteSettings each = settings;
                each.route.continuation = c;
                const bool positioned = std::any_of(
                    p.goal_states.begin(), p.goal_states.end(),
                    [](const scenario::GoalState& g) { return g.position.has_value(); });
                if (c != settings.route.continuation && positioned)
                    continue;
                const RouteReport r = analyze_route(s, p, each);
                if (!r.frame || !r.initial_in_domain || !r.goal_covered) {
                    exceptions.push_back(row.benchmark_id + " problem " + std::to_string(p.id) +
                                         " (" + std::string(to_string(c)) + "): " + r.reason);
                    continue;
                }
                // The round trip holds on the real paths too, up to the domain boundary.
                const auto& f = *r.frame;
                std::uniform_real_distribution<double> us(0.0, f.length()), ud(-20.0, 20.0);
                for (int i = 0; i < 2000; ++i) {
                    const double sv = us(rng), dv = ud(rng);
                    Vec2 xy{};
                    if (f.to_cartesian(sv, dv, xy) != FrameStatus::ok)
                        continue;
                    const FrenetPoint back = f.to_frenet(xy);
                    ASSERT_EQ(back.status, FrameStatus::ok)
                        << row.benchmark_id << " s=" << sv << " d=" << dv;
                    const double err = std::abs(back.s - sv) + std::abs(back.d - dv);
                    EXPECT_LT(err, 1e-6) << row.benchmark_id << " problem " << p.id << " s=" << sv
                                         << " d=" << dv << " -> s=" << back.s << " d=" << back.d;
                    worst_round_trip = std::max(worst_round_trip, err);
                }
            }
        }
    }
    EXPECT_EQ(problems, expected_problems);  // every problem of every manifest row was analysed
    // No exceptions are expected: every corpus goal is drivable. Any that appear are listed.
    EXPECT_TRUE(exceptions.empty()) << [&] {
        std::string all;
        for (const auto& e : exceptions)
            all += "\n  " + e;
        return all;
    }();
    EXPECT_LT(worst_round_trip, 1e-6);
    std::cout << "[ corpus ] " << problems << " planning problems, worst round trip "
              << worst_round_trip << " m\n";
}

// FRA_Miramas-9's goal is a time (step 33) and no position. At the junction ahead the longest
// continuation is a U-turn (radius about 5 m) onto the road back: planned so, the ego braked from
// 15 to 1.4 m/s for it and TR1 was 6.85 (FRENETIX 3.26). Straight on along the main road it is
// 1.38. Through that junction the route must keep heading west, as the ego starts (the next
// junction, 80 m on, has only turns).
TEST(CorpusRoutes, TimeOnlyGoalKeepsStraightOnInsteadOfAUTurn) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const auto file = *dir / "noninteractive" / "FRA_Miramas-9_1_T-1.xml";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << file << " is not in this corpus";
    const auto s = scenario::read_scenario(file);
    const RouteSettings settings = load_route_settings(FRENETIX_TEST_CONFIG_DIR "/route.yaml");
    const scenario::PlanningProblem& p = s.planning_problems()[0];
    ASSERT_FALSE(p.goal_states.at(0).position.has_value());
    const RouteReport r = analyze_route(s, p, settings);
    ASSERT_TRUE(r.route.found) << r.reason;
    ASSERT_GE(r.route.lanelets.size(), 2U);
    const std::vector<Vec2>& end = s.find_lanelet(r.route.lanelets[1])->center;
    const Vec2 tangent = end.back() - end[end.size() - 2];
    const double turned =
        wrap_to_pi(std::atan2(tangent.y, tangent.x) - p.initial_state.orientation.value());
    EXPECT_LT(std::abs(turned), 0.5)
        << "past the first junction the route heads " << turned << " rad off the start's heading";
}

}  // namespace
}  // namespace frenetix::curvilinear
