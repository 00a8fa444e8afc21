#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/common/ks_model.hpp>
#include <frenetix/common/vehicle.hpp>

namespace frenetix {
namespace {

TEST(Vehicle, LoadsAllThreeTypesWithDerivedLimits) {
    const auto v1 = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    EXPECT_EQ(v1.name, "Ford Escort");
    EXPECT_NEAR(v1.wheelbase(), 2.39268, 1e-12);
    // Reference table: kappa_max = tan(delta_max) / l_wb = 0.5376 / 0.7018 / 0.6631.
    EXPECT_NEAR(v1.kappa_max(), 0.5376, 1e-4);
    EXPECT_NEAR(load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2).kappa_max(), 0.7018, 1e-4);
    EXPECT_NEAR(load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 3).kappa_max(), 0.6631, 1e-4);
    // kappa_dot bound at delta = 0: v_delta_max / l_wb = 0.167 / 0.155 / 0.162.
    EXPECT_NEAR(v1.kappa_rate_max(0.0), 0.167, 1e-3);
    EXPECT_NEAR(load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2).kappa_rate_max(0.0), 0.155,
                1e-3);
    EXPECT_NEAR(load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 3).kappa_rate_max(0.0), 0.162,
                1e-3);
    EXPECT_NEAR(v1.kappa_rate_min(0.0), -0.167, 1e-3);
}

TEST(Vehicle, CurvatureRateBoundFollowsTheModel) {
    const auto v = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    // kappa = tan(delta) / l: finite difference of kappa(delta) at delta = 0.5 times delta_dot.
    const double l = v.wheelbase(), delta = 0.5, h = 1e-6;
    const double dkappa_ddelta = (std::tan(delta + h) - std::tan(delta - h)) / (2 * h * l);
    EXPECT_NEAR(v.kappa_rate_max(std::tan(delta) / l), dkappa_ddelta * v.v_delta_max, 1e-6);
}

TEST(Vehicle, AccelerationSwitchRule) {
    const auto v = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    EXPECT_DOUBLE_EQ(v.max_acceleration(2.0), 11.5);
    EXPECT_DOUBLE_EQ(v.max_acceleration(4.755), 11.5);
    EXPECT_DOUBLE_EQ(v.max_acceleration(9.51), 11.5 * 0.5);  // v = 2 v_switch
}

TEST(Vehicle, BadFilesFailNamingTheKey) {
    EXPECT_THROW((void)load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 4), ConfigError);
    try {
        ConfigNode n = ConfigNode::load_text("vehicle:\n  type: 1\n", "v.yaml");
        (void)VehicleParameters::from_config(n.child("vehicle"));
        FAIL();
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("vehicle.name: missing required key"),
                  std::string::npos)
            << e.what();
    }
}

// ks_integrate remembers tan(delta) between stages: it must equal the textbook RK4 over
// ks_derivative bit for bit, at the bounds (clipped rates, rate 0) and inside them.
TEST(KsModel, IntegrateIsRk4OverTheDerivativeBitForBit) {
    const auto p = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    auto axpy = [](const KsState& s, double h, const KsState& d) {
        return KsState{s.x + h * d.x, s.y + h * d.y, s.delta + h * d.delta, s.v + h * d.v,
                       s.psi + h * d.psi};
    };
    auto reference = [&](KsState s, const KsInput& u, double dt, int substeps) {
        const double h = dt / substeps;
        for (int i = 0; i < substeps; ++i) {
            const KsState k1 = ks_derivative(p, s, u);
            const KsState k2 = ks_derivative(p, axpy(s, 0.5 * h, k1), u);
            const KsState k3 = ks_derivative(p, axpy(s, 0.5 * h, k2), u);
            const KsState k4 = ks_derivative(p, axpy(s, h, k3), u);
            s = {s.x + h / 6.0 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
                 s.y + h / 6.0 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
                 s.delta + h / 6.0 * (k1.delta + 2 * k2.delta + 2 * k3.delta + k4.delta),
                 s.v + h / 6.0 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v),
                 s.psi + h / 6.0 * (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi)};
        }
        return s;
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int trial = 0; trial < 20000; ++trial) {
        KsState s{1e3 * u01(rng), -1e3 * u01(rng), (2.2 * u01(rng) - 1.1) * p.delta_max,
                  40.0 * u01(rng), 6.3 * u01(rng) - 3.15};
        KsInput in{(2.4 * u01(rng) - 1.2) * p.v_delta_max, (2.4 * u01(rng) - 1.2) * p.a_max};
        if (trial % 5 == 0)
            in.v_delta = 0.0;
        const int substeps = 1 + trial % 3;
        const KsState a = ks_integrate(p, s, in, 0.1, substeps);
        const KsState b = reference(s, in, 0.1, substeps);
        ASSERT_EQ(a.x, b.x) << trial;
        ASSERT_EQ(a.y, b.y) << trial;
        ASSERT_EQ(a.delta, b.delta) << trial;
        ASSERT_EQ(a.v, b.v) << trial;
        ASSERT_EQ(a.psi, b.psi) << trial;
    }
}

}  // namespace
}  // namespace frenetix
