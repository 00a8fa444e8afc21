#include <random>

#include <gtest/gtest.h>

#include <frenetix/sampling/polynomial.hpp>

namespace frenetix::sampling {
namespace {

TEST(Polynomial, HornerMatchesNaiveEvaluation) {
    Quintic p;
    p.c = {1.0, -2.0, 0.5, 0.25, -0.125, 0.0625};
    const double t = 1.7;
    double x = 0, dx = 0, ddx = 0, dddx = 0;
    for (int k = 0; k <= 5; ++k) {
        x += p.c[k] * std::pow(t, k);
        if (k >= 1)
            dx += k * p.c[k] * std::pow(t, k - 1);
        if (k >= 2)
            ddx += k * (k - 1) * p.c[k] * std::pow(t, k - 2);
        if (k >= 3)
            dddx += k * (k - 1) * (k - 2) * p.c[k] * std::pow(t, k - 3);
    }
    const PolyEval e = p.eval(t);
    EXPECT_NEAR(e.x, x, 1e-12);
    EXPECT_NEAR(e.dx, dx, 1e-12);
    EXPECT_NEAR(e.ddx, ddx, 1e-12);
    EXPECT_NEAR(e.dddx, dddx, 1e-12);
}

TEST(Polynomial, BoundaryConditionsHoldOnRandomInputs) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-10.0, 10.0), ut(0.3, 8.0);
    for (int i = 0; i < 10000; ++i) {
        const double x0 = u(rng), v0 = u(rng), a0 = u(rng), x1 = u(rng), v1 = u(rng), a1 = u(rng);
        const double T = ut(rng);
        const Quartic q = quartic_velocity_keeping(x0, v0, a0, v1, a1, T);
        const PolyEval q0 = q.eval(0.0), qT = q.eval(T);
        ASSERT_NEAR(q0.x, x0, 1e-9);
        ASSERT_NEAR(q0.dx, v0, 1e-9);
        ASSERT_NEAR(q0.ddx, a0, 1e-9);
        ASSERT_NEAR(qT.dx, v1, 1e-9);
        ASSERT_NEAR(qT.ddx, a1, 1e-9);
        const Quintic p = quintic_boundary(x0, v0, a0, x1, v1, a1, T);
        const PolyEval p0 = p.eval(0.0), pT = p.eval(T);
        ASSERT_NEAR(p0.x, x0, 1e-9);
        ASSERT_NEAR(p0.dx, v0, 1e-9);
        ASSERT_NEAR(p0.ddx, a0, 1e-9);
        ASSERT_NEAR(pT.x, x1, 1e-9 * std::max(1.0, std::abs(x1)));
        ASSERT_NEAR(pT.dx, v1, 1e-9 * std::max(1.0, std::abs(v1)));
        ASSERT_NEAR(pT.ddx, a1, 1e-9 * std::max(1.0, std::abs(a1)));
    }
}

TEST(Polynomial, SquaredJerkIntegralMatchesNumericIntegration) {
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> u(-3.0, 3.0), ut(0.5, 5.0);
    for (int i = 0; i < 200; ++i) {
        const double T = ut(rng);
        const Quintic p = quintic_boundary(u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), T);
        const Quartic q = quartic_velocity_keeping(u(rng), u(rng), u(rng), u(rng), u(rng), T);
        // Composite Simpson with 2000 intervals: exact for the degree-4 integrand of a quintic.
        auto simpson = [&](auto&& poly) {
            const int n = 2000;
            const double h = T / n;
            double sum = 0.0;
            for (int k = 0; k <= n; ++k) {
                const double j = poly.eval(k * h).dddx;
                sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * j * j;
            }
            return sum * h / 3.0;
        };
        const double exact_p = p.squared_jerk_integral(T);
        ASSERT_NEAR(exact_p, simpson(p), 1e-9 * std::max(1.0, exact_p));
        const double exact_q = q.squared_jerk_integral(T);
        ASSERT_NEAR(exact_q, simpson(q), 1e-9 * std::max(1.0, exact_q));
    }
    // Hand value: x = t^3 has jerk 6, so the integral over [0, 2] is 72.
    Polynomial<3> cubic;
    cubic.c = {0, 0, 0, 1};
    EXPECT_DOUBLE_EQ(cubic.squared_jerk_integral(2.0), 72.0);
}

}  // namespace
}  // namespace frenetix::sampling
