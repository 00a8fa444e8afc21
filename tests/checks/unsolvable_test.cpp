// The corpus scenarios the README calls unsolvable, proven from the files: every proof in
// tests/data/corpus_unsolvable.tsv must hold for every start the checker's tolerance allows.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/corpus/manifest.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

constexpr double kLength = 4.298, kWidth = 1.674;  // vehicle type 1 (configs/vehicles)

struct Proof {
    std::string benchmark_id, kind, reason;
    int problem = 0;
};

std::vector<Proof> read_proofs() {
    std::ifstream in(FRENETIX_TEST_DATA_DIR "/corpus_unsolvable.tsv");
    EXPECT_TRUE(in) << "tests/data/corpus_unsolvable.tsv missing";
    std::vector<Proof> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream f(line);
        Proof p;
        std::string problem;
        std::getline(f, p.benchmark_id, '\t');
        std::getline(f, problem, '\t');
        std::getline(f, p.kind, '\t');
        std::getline(f, p.reason);
        p.problem = std::stoi(problem);
        out.push_back(p);
    }
    return out;
}

/// The farthest any point of the box can move when the first solution state differs from the
/// initial state by the checker's tolerance (atol 0.1 + rtol 1e-5 |value| in x, y and heading).
double tolerance_reach(const scenario::State& s) {
    const double tx = 0.1 + 1e-5 * std::abs(s.position.x);
    const double ty = 0.1 + 1e-5 * std::abs(s.position.y);
    const double tpsi = 0.1 + 1e-5 * std::abs(s.orientation.value());
    return std::hypot(tx, ty) + std::hypot(kLength / 2, kWidth / 2) * tpsi;
}

TEST(ToleranceReach, IsTheTranslationPlusTheRotationOfTheFarthestCorner) {
    scenario::State s;
    s.position = {0.0, 0.0};
    s.orientation = scenario::RealRange::of(0.0);
    // hypot(0.1, 0.1) + hypot(2.149, 0.837) * 0.1
    EXPECT_NEAR(tolerance_reach(s), 0.141421356 + 0.230625, 1e-6);
}

/// The box every start within the tolerance contains: the initial box eroded by the reach.
OrientedBox robust_box(const scenario::State& s) {
    const double e = tolerance_reach(s);
    return {s.position, s.orientation.value(), kLength - 2 * e, kWidth - 2 * e};
}

TEST(CorpusUnsolvable, EveryProofHoldsForEveryStartTheCheckerAccepts) {
    const auto dir = test::corpus_dir();
    if (!dir)
        GTEST_SKIP()
            << "scenario corpus not found: set FRENETIX_SCENARIOS or provide ../shared/scenarios";
    const auto proofs = read_proofs();
    ASSERT_FALSE(proofs.empty());
    const auto manifest = corpus::read_manifest(*dir / "MANIFEST.tsv");
    for (const Proof& proof : proofs) {
        SCOPED_TRACE(proof.benchmark_id + " problem " + std::to_string(proof.problem) + " " +
                     proof.kind);
        const corpus::ManifestRow* row = nullptr;
        for (const auto& r : manifest) {
            if (r.benchmark_id == proof.benchmark_id)
                row = &r;
        }
        ASSERT_NE(row, nullptr) << "not in MANIFEST.tsv";
        const auto s = scenario::read_scenario(row->scenario_file(*dir));
        const scenario::PlanningProblem* p = nullptr;
        for (const auto& q : s.planning_problems()) {
            if (q.id == proof.problem)
                p = &q;
        }
        ASSERT_NE(p, nullptr) << "no such planning problem";
        const auto& init = p->initial_state;
        if (proof.kind == "no_goal") {
            EXPECT_TRUE(p->goal_states.empty());
        } else if (proof.kind == "start_collision") {
            const OrientedBox box = robust_box(init);
            const int t0 = init.time.start;
            const auto world =
                prediction::Occupancy::build(s, t0, 1, prediction::PredictionConfig{});
            const double x[1] = {init.position.x}, y[1] = {init.position.y},
                         th[1] = {init.orientation.value()};
            const EgoFootprint eroded{2 * box.half_length(), 2 * box.half_width(), 0.0};
            EXPECT_TRUE(first_collision(world, t0, x, y, th, eroded).has_value());
        } else if (proof.kind == "start_off_road") {
            const DrivableArea road = DrivableArea::build(s, RoadConfig{});  // the checker's
            EXPECT_FALSE(road.contains(robust_box(init)));
        } else {
            ADD_FAILURE() << "unknown proof kind";
        }
    }
}

}  // namespace
}  // namespace frenetix::checks
