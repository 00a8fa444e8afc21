#pragma once

#include <optional>

#include <frenetix/common/clock.hpp>

namespace frenetix::cli {

/// How long past its budget share a scenario may run before it is killed: the planning cycle
/// that is running when the share ends finishes first (the slowest seen takes a few seconds).
inline constexpr double kBudgetGraceS = 10.0;

/// What a scenario started under a batch budget gets: its planning time limit (the child's
/// `--time-limit`) and when it is killed (the share plus the grace, at most the timeout).
struct JobLimits {
    std::optional<double> share_s;  ///< none without a budget
    double kill_after_s = 0.0;
};

/// The batch's wall-clock safety net: the whole batch within `budget_s` (none: no budget), every
/// scenario within `timeout_s`. The time comes from the caller's clock, read only here.
class BatchBudget {
  public:
    BatchBudget(std::optional<double> budget_s, double timeout_s, int jobs, SecondsClock clock);
    /// Limits for the next scenario to start, with `unfinished` scenarios (this one included)
    /// not finished yet; none when the budget is used up (nothing more may start). Each gets a
    /// fair share of what is left: left x jobs / unfinished, at most what is left.
    [[nodiscard]] std::optional<JobLimits> admit(double unfinished) const;
    /// Seconds since the batch began.
    [[nodiscard]] double elapsed() const { return clock_() - start_; }
    /// The clock's current reading (for a job's start).
    [[nodiscard]] double now() const { return clock_(); }

  private:
    std::optional<double> budget_s_;
    double timeout_s_;
    int jobs_;
    SecondsClock clock_;
    double start_;
};

}  // namespace frenetix::cli
