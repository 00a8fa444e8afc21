// Hand-built trajectories that violate exactly one limit each, for every vehicle type.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/checks/kinematic.hpp>

namespace frenetix::checks {
namespace {

struct Traj {
    std::vector<double> theta, v, a, kappa;
    KinematicView view() const { return {theta, v, a, kappa}; }
};

/// A gentle feasible motion: 10 m/s, mild curvature held constant, heading consistent with it.
Traj gentle(double dt, int n = 31) {
    Traj t;
    for (int i = 0; i < n; ++i) {
        t.v.push_back(10.0);
        t.a.push_back(0.0);
        t.kappa.push_back(0.01);
        t.theta.push_back(0.01 * 10.0 * dt * i);
    }
    return t;
}

class KinematicPerVehicle : public ::testing::TestWithParam<int> {
  protected:
    VehicleParameters p = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", GetParam());
    double dt = 0.1;
};

TEST_P(KinematicPerVehicle, GentleMotionIsFeasible) {
    EXPECT_EQ(check_kinematics(p, dt, gentle(dt).view()), Infeasibility::none);
}

TEST_P(KinematicPerVehicle, EachLimitAlone) {
    {  // velocity above v_max at one point, nothing else off (a and kappa stay 0 there)
        Traj t = gentle(dt);
        for (auto& k : t.kappa)
            k = 0.0;
        for (auto& th : t.theta)
            th = 0.0;
        t.v[15] = p.v_max + 0.5;
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::velocity);
    }
    {  // braking harder than a_max
        Traj t = gentle(dt);
        t.a[10] = -p.a_max - 0.1;
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::acceleration);
    }
    {  // accelerating within a_max but beyond the v_switch limit at 10 m/s (if it applies)
        Traj t = gentle(dt);
        const double limit = p.max_acceleration(10.0);
        t.a[10] = limit + 0.05;
        // The point stays inside the friction circle (lateral 1 m/s^2), so only this limit fails.
        ASSERT_LT((limit + 0.05) * (limit + 0.05) + 1.0, p.a_max * p.a_max);
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::acceleration);
        t.a[10] = limit;  // exactly on the limit: feasible
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::none);
    }
    {  // curvature above kappa_max at low speed (so friction is not hit first), rate within bounds
        Traj t = gentle(dt);
        const double k = p.kappa_max() * 1.01;
        for (int i = 0; i < 31; ++i) {
            t.v[i] = 1.0;
            t.kappa[i] = k;
            t.theta[i] = k * 1.0 * dt * i;
        }
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::curvature);
    }
    {  // a curvature step faster than the steering can turn
        Traj t = gentle(dt);
        const double jump = 1.5 * p.kappa_rate_max(0.01) * dt;
        for (int i = 16; i < 31; ++i)
            t.kappa[i] = 0.01 + jump;
        for (int i = 1; i < 31; ++i)
            t.theta[i] = t.theta[i - 1] + t.kappa[i] * 10.0 * dt;
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::curvature_rate);
    }
    {  // heading turning faster than kappa_max * v allows, with small curvature values
        Traj t = gentle(dt);
        t.theta[20] = t.theta[19] + 1.2 * p.kappa_max() * 10.0 * dt;
        for (int i = 21; i < 31; ++i)
            t.theta[i] = t.theta[i - 1] + 0.01 * 10.0 * dt;
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::yaw_rate);
    }
    {  // within every single limit, but a^2 + (v^2 kappa)^2 > a_max^2
        Traj t = gentle(dt);
        const double v = 20.0, k = 0.02;  // lateral 8 m/s^2
        for (int i = 0; i < 31; ++i) {
            t.v[i] = v;
            t.kappa[i] = k;
            t.theta[i] = k * v * dt * i;
            t.a[i] = -9.0;  // braking 9 m/s^2: sqrt(81 + 64) = 12.04 > 11.5
        }
        EXPECT_EQ(check_kinematics(p, dt, t.view()), Infeasibility::friction);
    }
}

TEST_P(KinematicPerVehicle, NonFiniteValuesAreNeverFeasible) {
    // NaN and both infinities in each channel, at the first, a middle and the last point: the
    // point is rejected as not_finite (every comparison with NaN is false, so a check written
    // as "beyond the limit" would pass it).
    const double bad[] = {std::nan(""), INFINITY, -INFINITY};
    for (int channel = 0; channel < 4; ++channel) {
        for (const double b : bad) {
            for (const std::size_t at : {std::size_t{0}, std::size_t{15}, std::size_t{30}}) {
                Traj t = gentle(dt);
                std::vector<double>* ch[] = {&t.theta, &t.v, &t.a, &t.kappa};
                (*ch[channel])[at] = b;
                EXPECT_EQ(check_step(p, dt, t.view(), at), Infeasibility::not_finite)
                    << channel << " " << b << " " << at;
                EXPECT_NE(check_kinematics(p, dt, t.view()), Infeasibility::none);
                // The point after a bad theta, v or kappa fails too (its rates use the bad
                // value; no rate uses a).
                if (channel != 2 && at + 1 < t.v.size()) {
                    EXPECT_EQ(check_step(p, dt, t.view(), at + 1), Infeasibility::not_finite)
                        << channel << " " << b << " " << at;
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Types, KinematicPerVehicle, ::testing::Values(1, 2, 3));

/// check_step written from the vehicle's own limit functions, as it read before the limits were
/// computed once (KinematicLimits): the reference the fast form must equal.
Infeasibility reference_step(const VehicleParameters& p, double dt, const KinematicView& t,
                             std::size_t i) {
    const double tol = 1.0 + 1e-9;
    const double v = t.v[i], a = t.a[i], kappa = t.kappa[i];
    if (v < p.v_min || v > p.v_max)
        return Infeasibility::velocity;
    if (a < -p.a_max * tol || a > p.max_acceleration(v) * tol)
        return Infeasibility::acceleration;
    if (std::abs(kappa) > p.kappa_max() * tol)
        return Infeasibility::curvature;
    if (i > 0) {
        const double rate = (kappa - t.kappa[i - 1]) * (1.0 / dt);
        const double mid = 0.5 * (kappa + t.kappa[i - 1]);
        if (rate > p.kappa_rate_max(mid) * tol || rate < p.kappa_rate_min(mid) * tol)
            return Infeasibility::curvature_rate;
        const double yaw_rate = (t.theta[i] - t.theta[i - 1]) * (1.0 / dt);
        if (std::abs(yaw_rate) >
            p.kappa_max() * tol * 0.5 * (std::abs(v) + std::abs(t.v[i - 1])) + 1e-9)
            return Infeasibility::yaw_rate;
    }
    const double lateral = v * v * kappa;
    if (a * a + lateral * lateral > p.a_max * tol * (p.a_max * tol))
        return Infeasibility::friction;
    return Infeasibility::none;
}

TEST_P(KinematicPerVehicle, PrecomputedLimitsDecideAsTheVehicleFunctions) {
    // Random points near every limit (and past it), each reason and none reached.
    std::mt19937 rng(11 + GetParam());
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const KinematicLimits limits(p, dt);
    std::array<int, kInfeasibilityCount> seen{};
    for (int n = 0; n < 20000; ++n) {
        Traj t;
        const double k0 = 1.1 * p.kappa_max() * u(rng);
        const double v0 = 0.5 * p.v_max * (1.0 + u(rng)) * 1.05;
        t.v = {v0, v0 + 0.5 * u(rng)};
        t.kappa = {k0, k0 + 1.2 * p.kappa_rate_max(k0) * dt * u(rng)};
        t.theta = {0.0, (t.kappa[1] * t.v[1]) * dt * (1.0 + 0.3 * u(rng))};
        t.a = {0.0, 1.1 * p.a_max * u(rng)};
        for (std::size_t i = 0; i < 2; ++i) {
            const Infeasibility want = reference_step(p, dt, t.view(), i);
            ASSERT_EQ(check_step(limits, t.view(), i), want) << n;
            ASSERT_EQ(check_step(p, dt, t.view(), i), want) << n;
            ++seen[static_cast<std::size_t>(want)];
        }
    }
    for (const auto r :
         {Infeasibility::none, Infeasibility::velocity, Infeasibility::acceleration,
          Infeasibility::curvature, Infeasibility::curvature_rate, Infeasibility::friction}) {
        EXPECT_GT(seen[static_cast<std::size_t>(r)], 10) << to_string(r);
    }
}

}  // namespace
}  // namespace frenetix::checks
