// The batch's time budget on a fake clock: shares and kill limits by hand, nothing read from the
// machine's clock.
#include "batch_budget.hpp"

#include <gtest/gtest.h>

namespace frenetix::cli {
namespace {

TEST(BatchBudget, SharesWhatIsLeftFairlyAndStopsWhenItIsUsedUp) {
    double now = 100.0;  // the fake clock: any origin
    const BatchBudget b(60.0, 600.0, 2, [&now] { return now; });
    // 6 scenarios on 2 lanes at the start: 60 x 2 / 6 = 20 s each, killed 10 s later.
    auto l = b.admit(6.0);
    ASSERT_TRUE(l.has_value());
    EXPECT_DOUBLE_EQ(*l->share_s, 20.0);
    EXPECT_DOUBLE_EQ(l->kill_after_s, 30.0);
    // 45 s later, 15 s left for 1 unfinished: 15 x 2 / 1 = 30, capped at the 15 s left.
    now += 45.0;
    EXPECT_DOUBLE_EQ(b.elapsed(), 45.0);
    l = b.admit(1.0);
    ASSERT_TRUE(l.has_value());
    EXPECT_DOUBLE_EQ(*l->share_s, 15.0);
    EXPECT_DOUBLE_EQ(l->kill_after_s, 25.0);
    // Used up: nothing starts, however much is unfinished.
    now += 15.0;
    EXPECT_FALSE(b.admit(1.0).has_value());
    now += 1000.0;
    EXPECT_FALSE(b.admit(3.0).has_value());
}

TEST(BatchBudget, TheTimeoutCapsTheKillLimitAndWithoutABudgetIsTheOnlyLimit) {
    double now = 0.0;
    const BatchBudget tight(100.0, 12.0, 1, [&now] { return now; });
    const auto l = tight.admit(2.0);  // 50 s share, but the timeout is 12 s
    ASSERT_TRUE(l.has_value());
    EXPECT_DOUBLE_EQ(*l->share_s, 50.0);
    EXPECT_DOUBLE_EQ(l->kill_after_s, 12.0);
    const BatchBudget none(std::nullopt, 600.0, 2, [&now] { return now; });
    now = 1e9;  // no budget to use up
    const auto u = none.admit(5.0);
    ASSERT_TRUE(u.has_value());
    EXPECT_FALSE(u->share_s.has_value());
    EXPECT_DOUBLE_EQ(u->kill_after_s, 600.0);
}

TEST(BatchBudget, AZeroBudgetStartsNothing) {
    const BatchBudget b(0.0, 600.0, 2, [] { return 5.0; });
    EXPECT_FALSE(b.admit(1.0).has_value());
}

TEST(BatchBudget, ReadsOnlyTheClockItIsGiven) {
    int reads = 0;
    const BatchBudget b(10.0, 600.0, 2, [&reads] {
        ++reads;
        return 0.0;
    });
    const int at_start = reads;
    (void)b.admit(4.0);
    (void)b.elapsed();
    EXPECT_EQ(reads, at_start + 2);
    EXPECT_DOUBLE_EQ(*b.admit(4.0)->share_s, 5.0);  // the fake clock stands still: 10 x 2 / 4
}

}  // namespace
}  // namespace frenetix::cli
