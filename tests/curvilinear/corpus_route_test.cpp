// On every corpus scenario: a route and a reference path exist for every planning problem, and
// the initial position and the goal lie in the frame's domain. Exceptions are listed with reasons.
#include <random>

#include <gtest/gtest.h>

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
            const RouteReport r = analyze_route(s, p, settings);
            if (!r.frame || !r.initial_in_domain || !r.goal_covered) {
                exceptions.push_back(row.benchmark_id + " problem " + std::to_string(p.id) + ": " +
                                     r.reason);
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

}  // namespace
}  // namespace frenetix::curvilinear
