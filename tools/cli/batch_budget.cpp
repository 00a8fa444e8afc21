#include "batch_budget.hpp"

#include <algorithm>

namespace frenetix::cli {

BatchBudget::BatchBudget(std::optional<double> budget_s, double timeout_s, int jobs,
                         SecondsClock clock)
    : budget_s_(budget_s),
      timeout_s_(timeout_s),
      jobs_(jobs),
      clock_(std::move(clock)),
      start_(clock_()) {}

std::optional<JobLimits> BatchBudget::admit(double unfinished) const {
    if (!budget_s_)
        return JobLimits{std::nullopt, timeout_s_};
    const double left = *budget_s_ - elapsed();
    if (left <= 0.0)
        return std::nullopt;
    const double share = std::min(left * static_cast<double>(jobs_) / unfinished, left);
    return JobLimits{share, std::min(timeout_s_, share + kBudgetGraceS)};
}

}  // namespace frenetix::cli
