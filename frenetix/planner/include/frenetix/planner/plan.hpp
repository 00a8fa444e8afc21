#pragma once

#include <cstddef>
#include <vector>

namespace frenetix::planner {

/// A chosen trajectory of the KS reference point (rear axle), one value per step from the cycle's
/// start state (index 0) on.
struct Plan {
    std::vector<double> x, y, theta, v, a, kappa;
    [[nodiscard]] std::size_t size() const { return x.size(); }
    [[nodiscard]] bool empty() const { return x.empty(); }
};

}  // namespace frenetix::planner
