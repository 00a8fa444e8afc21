#pragma once

#include <algorithm>

namespace frenetix::scenario {

/// A CommonRoad value: either `<exact>v</exact>` or `<intervalStart>a</intervalStart>
/// <intervalEnd>b</intervalEnd>`. Both forms are kept as a closed interval [start, end] plus a
/// flag, so a writer reproduces the form it read and a consumer never has to branch on the form.
template <class T>
struct Range {
    T start{};
    T end{};
    bool exact = true;

    [[nodiscard]] static constexpr Range of(T v) { return {v, v, true}; }
    [[nodiscard]] static constexpr Range between(T a, T b) { return {a, b, false}; }

    /// Closed-interval membership (the CommonRoad checker counts the boundary as inside).
    [[nodiscard]] constexpr bool contains(T v) const { return start <= v && v <= end; }
    /// The representative value: the exact value, or the interval's midpoint.
    [[nodiscard]] constexpr T value() const { return exact ? start : start + (end - start) / 2; }
    friend constexpr bool operator==(const Range&, const Range&) = default;
};

using RealRange = Range<double>;
using StepRange = Range<int>;

}  // namespace frenetix::scenario
