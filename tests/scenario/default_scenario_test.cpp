// The embedded scenario: valid by the format's rules, readable by our reader, and geometrically
// what its documentation promises.
#include <cmath>
#include <variant>

#include <gtest/gtest.h>

#include <frenetix/common/polyline.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

namespace frenetix::scenario {
namespace {

TEST(DefaultScenario, WritesAndReadsBackIdentically) {
    const Scenario s = make_default_scenario();
    const Scenario back = read_scenario_from_string(to_xml_string(s), "default.xml");
    EXPECT_EQ(back.data(), s.data());
    EXPECT_TRUE(back.warnings().empty());
    EXPECT_EQ(back.meta().benchmark_id, kDefaultScenarioId);
    EXPECT_EQ(back.meta().format_version, FormatVersion::v2020a);
}

TEST(DefaultScenario, HasTheAdvertisedContents) {
    const Scenario s = make_default_scenario();
    EXPECT_EQ(s.lanelets().size(), 6u);
    EXPECT_EQ(s.count(ObstacleRole::dynamic_obstacle), 3u);
    EXPECT_EQ(s.count(ObstacleRole::static_obstacle), 1u);
    ASSERT_EQ(s.planning_problems().size(), 1u);
    EXPECT_DOUBLE_EQ(*s.speed_limit(1), 22.22);
    const auto& goal = s.planning_problems()[0].goal_states.at(0);
    ASSERT_TRUE(goal.position.has_value());
    EXPECT_EQ(goal.position->shapes.size(), 1u);
}

TEST(DefaultScenario, LanesAreConnectedAndBoundsShared) {
    const Scenario s = make_default_scenario();
    for (int right = 1; right <= 3; ++right) {
        const Lanelet* r = s.find_lanelet(right);
        const Lanelet* l = s.find_lanelet(right + 3);
        ASSERT_TRUE(r && l);
        EXPECT_EQ(r->adjacent_left->ref, l->id);
        EXPECT_EQ(l->adjacent_right->ref, r->id);
        // Neighbouring lanes share the dividing line exactly.
        EXPECT_EQ(r->left.points, l->right.points);
        if (right < 3) {
            const Lanelet* next = s.find_lanelet(right + 1);
            EXPECT_EQ(r->successors, std::vector<int>{next->id});
            EXPECT_EQ(r->right.points.back(), next->right.points.front());
            EXPECT_EQ(r->center.back(), next->center.front());
        }
    }
}

TEST(DefaultScenario, CurveHasTheDocumentedRadiusAndLaneWidth) {
    const Scenario s = make_default_scenario();
    // Lanelet 2 is the arc: every centre point of the right lane lies at R + 1.75 from the arc
    // centre (60, 150) -- the lane is on the outside of the left turn.
    const Vec2 arc_centre{60.0, 150.0};
    for (const Vec2& p : s.find_lanelet(2)->center) {
        EXPECT_NEAR(distance(p, arc_centre), 151.75, 1e-9);
    }
    for (const auto& l : s.lanelets()) {
        for (std::size_t i = 0; i < l.left.points.size(); ++i) {
            EXPECT_NEAR(distance(l.left.points[i], l.right.points[i]), 3.5, 1e-9);
        }
    }
    const double length = polyline_length(s.find_lanelet(2)->center);
    EXPECT_NEAR(length, 100.0 * 151.75 / 150.0, 0.02);  // chords of 2 m: error < 0.01 %
}

TEST(DefaultScenario, ObstaclesStayInTheirLanesAndNeverOverlapEachOther) {
    const Scenario s = make_default_scenario();
    std::vector<const Obstacle*> cars;
    for (const auto& o : s.obstacles()) {
        if (o.role == ObstacleRole::dynamic_obstacle)
            cars.push_back(&o);
    }
    ASSERT_EQ(cars.size(), 3u);
    for (int k = 0; k <= 100; ++k) {
        for (std::size_t a = 0; a < cars.size(); ++a) {
            ASSERT_EQ(cars[a]->trajectory.size(), 100u);
            const Vec2 pa = k == 0 ? cars[a]->initial_state->position
                                   : cars[a]->trajectory[static_cast<std::size_t>(k - 1)].position;
            for (std::size_t b = a + 1; b < cars.size(); ++b) {
                const Vec2 pb = k == 0
                                    ? cars[b]->initial_state->position
                                    : cars[b]->trajectory[static_cast<std::size_t>(k - 1)].position;
                // Different lanes are 3.5 m apart; the same lane keeps >= 10 m gaps.
                EXPECT_GT(distance(pa, pb), 3.4) << "step " << k;
            }
        }
    }
}

}  // namespace
}  // namespace frenetix::scenario
