#pragma once
// Analytic reference curves sampled for the frame tests.

#include <cmath>
#include <vector>

#include <frenetix/common/vec2.hpp>

namespace frenetix::test {

inline std::vector<Vec2> straight_line(double length, double spacing, double heading = 0.3) {
    std::vector<Vec2> pts;
    const int n = static_cast<int>(std::round(length / spacing));
    for (int i = 0; i <= n; ++i) {
        const double s = length * i / n;
        pts.push_back({5.0 + s * std::cos(heading), -3.0 + s * std::sin(heading)});
    }
    return pts;
}

/// Counter-clockwise arc of radius r (centre at the origin) over `angle` radians.
inline std::vector<Vec2> circle_arc(double r, double angle, double spacing) {
    std::vector<Vec2> pts;
    const int n = static_cast<int>(std::ceil(r * angle / spacing));
    for (int i = 0; i <= n; ++i) {
        const double phi = -0.5 * angle + angle * i / n;
        pts.push_back({r * std::cos(phi), r * std::sin(phi)});
    }
    return pts;
}

/// Clothoid-like curve: straight 20 m, then curvature rising linearly (kappa = c s) for `length`
/// metres, integrated with a fine midpoint rule (error far below the tests' tolerances).
inline std::vector<Vec2> clothoid(double c, double length, double spacing) {
    std::vector<Vec2> pts;
    Vec2 p{0.0, 0.0};
    double theta = 0.0;
    const int sub = 100;
    const int n = static_cast<int>(std::round((20.0 + length) / spacing));
    const double h = (20.0 + length) / n;
    pts.push_back(p);
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < sub; ++k) {
            const double s_mid = i * h + (k + 0.5) * h / sub;
            const double kappa = s_mid > 20.0 ? c * (s_mid - 20.0) : 0.0;
            const double th_mid = theta + 0.5 * kappa * h / sub;
            p += (h / sub) * Vec2{std::cos(th_mid), std::sin(th_mid)};
            theta += kappa * h / sub;
        }
        pts.push_back(p);
    }
    return pts;
}

}  // namespace frenetix::test
