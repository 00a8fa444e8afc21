#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/planner/projection_memo.hpp>

#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

void expect_same(const curvilinear::FrenetPoint& a, const curvilinear::FrenetPoint& b) {
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.s, b.s);  // bit-identical, not close
    EXPECT_EQ(a.d, b.d);
}

TEST(ProjectionMemo, AnswersAsTheFrameForRepeatedAndMovedCentres) {
    const auto& frame = test::arc();
    ProjectionMemo memo(frame);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-20.0, 320.0), y(-30.0, 120.0), nudge(-1e-9, 1e-9);
    std::vector<Vec2> centres;
    for (int k = 0; k < 200; ++k)
        centres.push_back({x(rng), y(rng)});
    // Sliding windows of steps, as consecutive cycles ask; half the centres move a hair (a
    // re-prediction) at every step, so both remembered and new entries are answered.
    for (int cycle = 0; cycle < 20; ++cycle) {
        memo.drop_before(cycle);
        for (int step = cycle; step < cycle + 10; ++step) {
            for (std::size_t k = 0; k < centres.size(); ++k) {
                Vec2 c = centres[k];
                if (k % 2 == 1 && cycle % 3 == 2)
                    c = {c.x + nudge(rng), c.y};
                expect_same(memo.at(step, c), frame.to_frenet(c));
            }
        }
        // Old steps are forgotten: per step of the window the centres and at most 4 rounds of
        // moved halves (a window spans 10 cycles, every third nudges).
        EXPECT_LE(memo.size(), 10 * (centres.size() + 4 * centres.size() / 2));
    }
}

TEST(ProjectionMemo, ForgetsStepsBeforeTheCycle) {
    ProjectionMemo memo(test::arc());
    (void)memo.at(3, {10.0, 1.0});
    (void)memo.at(4, {10.0, 1.0});
    (void)memo.at(5, {12.0, 1.0});
    EXPECT_EQ(memo.size(), 3u);
    memo.drop_before(5);
    EXPECT_EQ(memo.size(), 1u);
}

}  // namespace
}  // namespace frenetix::planner
