#include <gtest/gtest.h>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/sampling/grid.hpp>

namespace frenetix::sampling {
namespace {

TEST(Grid, LevelCountsMatchFrenetix) {
    const SamplingConfig c;  // dt 0.1, horizon 3, t_min 1.1, d in [-3, 3], base 3
    const auto v = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2);
    const std::size_t expected[] = {48, 180, 800, 3564, 12716, 87120};
    for (int level = 0; level <= 5; ++level) {
        // v0 = 10.123 and d0 = 0.33 lie on no grid (nor within a tenth of a step of one), as the
        // reference counts assume.
        EXPECT_EQ(level_grid(c, level, 10.123, 0.33, v).size(), expected[level]) << level;
    }
    const SamplingGrid g2 = level_grid(c, 2, 10.123, 0.37, v);
    const std::vector<double> times{1.1, 1.4, 1.7, 2.0, 2.3, 2.6, 2.9, 3.0};
    ASSERT_EQ(g2.end_times.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i)
        EXPECT_NEAR(g2.end_times[i], times[i], 1e-12);
    // The current speed and offset are always present.
    EXPECT_NE(std::find(g2.end_speeds.begin(), g2.end_speeds.end(), 10.123), g2.end_speeds.end());
    EXPECT_NE(std::find(g2.end_offsets.begin(), g2.end_offsets.end(), 0.37), g2.end_offsets.end());
    // d0 on the grid (0 is a level-2 offset) is not counted twice: 8 x 10 x 9.
    EXPECT_EQ(level_grid(c, 2, 10.123, 0.0, v).size(), 720u);
    // Nor is a d0 within a tenth of a step of one (0.075 m at level 2): the grid value moves
    // onto it, so the current offset stays exactly available.
    const SamplingGrid near = level_grid(c, 2, 10.123, 0.07, v);
    EXPECT_EQ(near.size(), 720u);
    EXPECT_NE(std::find(near.end_offsets.begin(), near.end_offsets.end(), 0.07),
              near.end_offsets.end());
    EXPECT_TRUE(std::is_sorted(near.end_offsets.begin(), near.end_offsets.end()));
    EXPECT_EQ(level_grid(c, 2, 10.123, 0.08, v).size(), 800u);  // beyond the tenth: added
}

TEST(Grid, SpeedsBoundedByWhatTheVehicleCanReach) {
    const SamplingConfig c;
    const auto v = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    const SamplingGrid g = level_grid(c, 2, 10.0, 0.0, v);
    EXPECT_DOUBLE_EQ(g.end_speeds.front(), c.velocity_floor);  // 10 - 11.5 * 3 < 0
    EXPECT_NEAR(g.end_speeds.back(), 10.0 + 11.5 * 3.0 * c.accel_up_fraction,
                1e-12);  // + a_max H / 6
    const SamplingGrid fast = level_grid(c, 2, 35.0, 0.0, v);
    EXPECT_DOUBLE_EQ(fast.end_speeds.back(), 36.0);  // the cap
}

TEST(Grid, LinspaceAndConfigErrors) {
    const auto l = linspace(-3.0, 3.0, 5);
    EXPECT_EQ(l, (std::vector<double>{-3.0, -1.5, 0.0, 1.5, 3.0}));
    ConfigNode bad = ConfigNode::load_text(
        "horizon_s: 3\nt_min_s: 4\nd_min_m: -3\nd_max_m: 3\nlevel_min: 2\nlevel_max: 5\n"
        "base_count: 3\nlow_velocity_threshold_mps: 2\nvelocity_floor_mps: 0.001\n"
        "velocity_cap_mps: 36\naccel_up_fraction: 0.1667\n",
        "s.yaml");
    EXPECT_THROW((void)SamplingConfig::from_config(std::move(bad)), ConfigError);
}

}  // namespace
}  // namespace frenetix::sampling
