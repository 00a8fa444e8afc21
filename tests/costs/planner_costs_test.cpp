#include <vector>

#include <gtest/gtest.h>

#include <frenetix/costs/planner_costs.hpp>

namespace frenetix::costs {
namespace {

TEST(PlannerCosts, HandValuesAndWeightedSum) {
    const std::vector<double> v{10.0, 12.0, 14.0}, a{1.0, 0.0, -1.0}, d{0.5, 0.0, -0.5},
        h{0.1, 0.0, 0.2};
    CostInputs in{2.0, 3.0, v, a, d, h, 12.0, 0.1};
    CostWeights w{1.0, 10.0, 100.0, 1000.0, 10000.0, 100000.0};
    const CostBreakdown c = evaluate_costs(w, in);
    EXPECT_DOUBLE_EQ(c.lateral_jerk, 2.0);
    EXPECT_DOUBLE_EQ(c.longitudinal_jerk, 3.0);
    EXPECT_NEAR(c.velocity_offset, 0.1 * (4.0 + 0.0 + 4.0), 1e-15);
    EXPECT_NEAR(c.distance_to_reference_path, 0.1 * 0.5, 1e-15);
    EXPECT_NEAR(c.orientation_offset, 0.1 * 0.05, 1e-15);
    EXPECT_NEAR(c.acceleration, 0.1 * 2.0, 1e-15);
    EXPECT_NEAR(c.total, 2.0 + 30.0 + 80.0 + 50.0 + 50.0 + 20000.0, 1e-9);
}

TEST(PlannerCosts, ConfigRequiresEveryWeight) {
    ConfigNode n = ConfigNode::load_text("lateral_jerk: 1\n", "c.yaml");
    EXPECT_THROW((void)CostWeights::from_config(std::move(n)), ConfigError);
    ConfigNode neg = ConfigNode::load_text(
        "lateral_jerk: -1\nlongitudinal_jerk: 0\nvelocity_offset: 0\ndistance_to_reference_path: "
        "0\n"
        "orientation_offset: 0\nacceleration: 0\ndistance_to_obstacles: 0\n",
        "c.yaml");
    EXPECT_THROW((void)CostWeights::from_config(std::move(neg)), ConfigError);
}

}  // namespace
}  // namespace frenetix::costs
