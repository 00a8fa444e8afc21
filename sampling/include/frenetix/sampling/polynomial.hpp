#pragma once

#include <array>
#include <cmath>

namespace frenetix::sampling {

/// Value and first three derivatives of a polynomial at one time.
struct PolyEval {
    double x = 0.0, dx = 0.0, ddx = 0.0, dddx = 0.0;
};

/// x(t) = sum c[k] t^k, fixed degree, evaluated with Horner's rule. eval2, the evaluator's inner
/// loop, uses plain multiply-adds: in the portable build (no -mfma) std::fma is a library call per
/// operation. eval's derivative terms use std::fma (one call per candidate and step of the few
/// places that need the jerk; rewriting them would move results in the last bits).
template <int Degree>
struct Polynomial {
    static_assert(Degree >= 3 && Degree <= 5, "quartic or quintic (cubic allowed for tests)");
    std::array<double, Degree + 1> c{};

    [[nodiscard]] PolyEval eval(double t) const {
        PolyEval e;
        e.x = c[Degree];
        e.dx = Degree * c[Degree];
        e.ddx = Degree * (Degree - 1) * c[Degree];
        e.dddx = Degree * (Degree - 1) * (Degree - 2) * c[Degree];
        for (int k = Degree - 1; k >= 0; --k) {
            e.x = e.x * t + c[k];
            if (k >= 1)
                e.dx = std::fma(e.dx, t, k * c[k]);
            if (k >= 2)
                e.ddx = std::fma(e.ddx, t, k * (k - 1) * c[k]);
            if (k >= 3)
                e.dddx = std::fma(e.dddx, t, k * (k - 1) * (k - 2) * c[k]);
        }
        return e;
    }

    /// Value, first and second derivative only (the evaluator's inner loop needs no jerk).
    void eval2(double t, double& x, double& dx, double& ddx) const {
        x = c[Degree];
        dx = Degree * c[Degree];
        ddx = Degree * (Degree - 1) * c[Degree];
        for (int k = Degree - 1; k >= 0; --k) {
            x = x * t + c[k];
            if (k >= 1)
                dx = dx * t + k * c[k];
            if (k >= 2)
                ddx = ddx * t + k * (k - 1) * c[k];
        }
    }

    /// Integral of the squared third derivative over [0, T], in closed form:
    /// jerk = a + b t + c t^2 with a = 6 c3, b = 24 c4, c = 60 c5, so the integral is
    /// a^2 T + a b T^2 + (b^2 + 2 a c) T^3 / 3 + b c T^4 / 2 + c^2 T^5 / 5.
    [[nodiscard]] double squared_jerk_integral(double T) const {
        const double a = 6.0 * c[3];
        const double b = Degree >= 4 ? 24.0 * c[4] : 0.0;
        const double q = Degree >= 5 ? 60.0 * c[5] : 0.0;
        const double T2 = T * T, T3 = T2 * T;
        return a * a * T + a * b * T2 + (b * b + 2.0 * a * q) * T3 / 3.0 + b * q * T2 * T2 / 2.0 +
               q * q * T3 * T2 / 5.0;
    }
};

using Quartic = Polynomial<4>;
using Quintic = Polynomial<5>;

/// Velocity keeping: x(0) = x0, x'(0) = v0, x''(0) = a0, x'(T) = v1, x''(T) = a1. With
/// A = v1 - v0 - a0 T and B = a1 - a0: c3 = (3A - B T) / (3 T^2), c4 = (B T - 2A) / (4 T^3).
[[nodiscard]] Quartic quartic_velocity_keeping(double x0, double v0, double a0, double v1,
                                               double a1, double T);

/// Position, velocity and acceleration at both ends. With h = x1 - x0 - v0 T - a0 T^2 / 2,
/// g = v1 - v0 - a0 T, k = a1 - a0: c3 = (10h - 4gT + kT^2/2) / T^3,
/// c4 = (-15h + 7gT - kT^2) / T^4, c5 = (6h - 3gT + kT^2/2) / T^5.
[[nodiscard]] Quintic quintic_boundary(double x0, double v0, double a0, double x1, double v1,
                                       double a1, double T);

}  // namespace frenetix::sampling
