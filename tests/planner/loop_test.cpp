// The receding-horizon loop: tracking, goal aim, the fallback ladder, whole runs.
#include <cmath>

#include <gtest/gtest.h>

#include <checks/road.hpp>
#include <curvilinear/route_report.hpp>
#include <curvilinear/settings.hpp>
#include <frenetix/scenario/default_scenario.hpp>

namespace frenetix::planner {
namespace {

const std::string kConfigs = FRENETIX_TEST_CONFIG_DIR;

TEST(DefaultScenario, ReferenceLineBoxesLieOnTheRoad) {
    const auto s = scenario::make_default_scenario();
    const auto rs = curvilinear::load_route_settings(kConfigs + "/route.yaml");
    const auto& p = s.planning_problems()[0];
    const auto r = curvilinear::analyze_route(s, p, rs.route, rs.reference_path, rs.frame);
    ASSERT_TRUE(r.frame);
    const auto road = checks::DrivableArea::build(s, checks::RoadConfig::competition());
    int off = 0;
    for (double sv = 70.0; sv < 300.0; sv += 1.0) {
        const auto ref = r.frame->at(sv);
        if (!road.contains(OrientedBox(ref.position, ref.theta, 4.3, 1.7))) {
            ++off;
            ADD_FAILURE() << "off road at s = " << sv << " (" << ref.position.x << ", "
                          << ref.position.y << ")";
        }
    }
    EXPECT_EQ(off, 0);
}

}  // namespace
}  // namespace frenetix::planner
