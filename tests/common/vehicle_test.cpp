#include <cmath>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace frenetix
