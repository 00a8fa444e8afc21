#pragma once

#include <ctime>
#include <functional>

namespace frenetix {

/// Seconds on a monotonic clock, from an arbitrary origin. Code whose subject is time (a wall-clock
/// safety net: a run's time limit, a batch's budget, a timeout) takes one from its caller, so that
/// tests drive it with a fake clock; planning itself never reads a clock.
using SecondsClock = std::function<double()>;

/// The steady clock as a SecondsClock.
[[nodiscard]] double steady_seconds();

/// `clock`, or the steady clock when it is empty.
[[nodiscard]] inline SecondsClock or_steady(const SecondsClock& clock) {
    return clock ? clock : SecondsClock(steady_seconds);
}

/// The time a written file records (a solution's `date`, a scenario's): SOURCE_DATE_EPOCH when
/// set, as reproducible-build tools expect, else now. Throws std::invalid_argument when
/// SOURCE_DATE_EPOCH is set but not a non-negative whole number of seconds.
[[nodiscard]] std::time_t file_timestamp();

}  // namespace frenetix
