// The reader against the hand-written fixture: every element type, value forms and defaults.
#include <variant>

#include <gtest/gtest.h>

#include <frenetix/scenario/scenario_error.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix::scenario {
namespace {

const Scenario& fixture() {
    static const Scenario s = read_scenario_from_string(test::small_scenario_xml(), "fixture");
    return s;
}

TEST(ReaderMetadata, ReadsRootAttributesLocationAndTags) {
    const auto& m = fixture().meta();
    EXPECT_EQ(m.benchmark_id, "ZAM_Test-1_1_T-1");
    EXPECT_EQ(m.format_version, FormatVersion::v2020a);
    EXPECT_DOUBLE_EQ(m.dt, 0.1);
    EXPECT_EQ(m.date, "2026-12-14");
    EXPECT_EQ(m.author, "tests");
    EXPECT_EQ(m.affiliation, "frenetix");
    EXPECT_EQ(m.source, "hand-written");
    EXPECT_EQ(m.tags, (std::vector<std::string>{"urban", "critical"}));
    ASSERT_TRUE(m.location.has_value());
    EXPECT_EQ(m.location->geo_name_id, 123);
    EXPECT_DOUBLE_EQ(m.location->gps_latitude, 48.1);
    EXPECT_DOUBLE_EQ(m.location->gps_longitude, 11.5);
    EXPECT_FALSE(m.location->geo_transformation.has_value());
    EXPECT_TRUE(fixture().warnings().empty());
}

TEST(ReaderLanelet, BoundsMarkingsAndCentreLine) {
    const Lanelet* l = fixture().find_lanelet(1);
    ASSERT_NE(l, nullptr);
    ASSERT_EQ(l->left.points.size(), 2u);
    EXPECT_EQ(l->left.points[1], (Vec2{50.0, 1.75}));
    EXPECT_EQ(l->left.line_marking, LineMarking::dashed);
    EXPECT_EQ(l->right.line_marking, LineMarking::solid);
    // Centre line = point-wise mean of the bounds.
    ASSERT_EQ(l->center.size(), 2u);
    EXPECT_EQ(l->center[0], (Vec2{0.0, 0.0}));
    EXPECT_EQ(l->center[1], (Vec2{50.0, 0.0}));
    EXPECT_FALSE(fixture().find_lanelet(2)->left.line_marking.has_value());
}

TEST(ReaderLanelet, TopologyAdjacencyAndTypes) {
    const auto& s = fixture();
    EXPECT_EQ(s.find_lanelet(1)->successors, std::vector<int>{2});
    EXPECT_TRUE(s.find_lanelet(1)->predecessors.empty());
    EXPECT_EQ(s.find_lanelet(2)->predecessors, std::vector<int>{1});
    ASSERT_TRUE(s.find_lanelet(1)->adjacent_left.has_value());
    EXPECT_EQ(s.find_lanelet(1)->adjacent_left->ref, 3);
    EXPECT_EQ(s.find_lanelet(1)->adjacent_left->direction, DrivingDirection::same);
    EXPECT_EQ(s.find_lanelet(3)->adjacent_right->ref, 1);
    EXPECT_FALSE(s.find_lanelet(1)->adjacent_right.has_value());
    EXPECT_EQ(s.find_lanelet(2)->types,
              (std::vector<LaneletType>{LaneletType::urban, LaneletType::bus_lane}));
    EXPECT_TRUE(s.find_lanelet(3)->has_type(LaneletType::sidewalk));
    EXPECT_EQ(s.find_lanelet(1)->user_one_way, std::vector<RoadUser>{RoadUser::vehicle});
    EXPECT_EQ(s.find_lanelet(3)->user_bidirectional, std::vector<RoadUser>{RoadUser::pedestrian});
    EXPECT_EQ(s.find_lanelet(99), nullptr);
}

TEST(ReaderLanelet, StopLineAndRegulatoryReferences) {
    const Lanelet* l = fixture().find_lanelet(2);
    ASSERT_TRUE(l->stop_line.has_value());
    EXPECT_EQ(l->stop_line->points.size(), 2u);
    EXPECT_EQ(l->stop_line->line_marking, LineMarking::solid);
    EXPECT_EQ(l->stop_line->traffic_light_refs, std::vector<int>{11});
    EXPECT_EQ(l->traffic_light_refs, std::vector<int>{11});
    EXPECT_EQ(fixture().find_lanelet(1)->traffic_sign_refs, std::vector<int>{10});
}

TEST(ReaderTraffic, SpeedLimitFromSign274) {
    EXPECT_DOUBLE_EQ(*fixture().speed_limit(1), 13.89);
    EXPECT_FALSE(fixture().speed_limit(2).has_value());
    const TrafficSign* sign = fixture().find_traffic_sign(10);
    ASSERT_NE(sign, nullptr);
    ASSERT_EQ(sign->elements.size(), 1u);
    EXPECT_EQ(sign->elements[0].sign_id, "274");
    EXPECT_EQ(sign->elements[0].additional_values, std::vector<std::string>{"13.89"});
    EXPECT_EQ(*sign->position, (Vec2{1.0, -3.0}));
    EXPECT_EQ(sign->is_virtual, false);
}

TEST(ReaderTraffic, TrafficLightCycle) {
    const TrafficLight* t = fixture().find_traffic_light(11);
    ASSERT_NE(t, nullptr);
    ASSERT_EQ(t->cycle.size(), 4u);
    EXPECT_EQ(t->time_offset, 10);
    EXPECT_EQ(t->direction, TrafficLightDirection::all);
    EXPECT_EQ(t->active, true);
    // Cycle of 80 steps starting at step 10: red 10..39, redYellow 40..44, green 45..84, yellow.
    EXPECT_EQ(t->color_at(10), TrafficLightColor::red);
    EXPECT_EQ(t->color_at(39), TrafficLightColor::red);
    EXPECT_EQ(t->color_at(40), TrafficLightColor::red_yellow);
    EXPECT_EQ(t->color_at(45), TrafficLightColor::green);
    EXPECT_EQ(t->color_at(85), TrafficLightColor::yellow);
    EXPECT_EQ(t->color_at(90), TrafficLightColor::red);    // next period
    EXPECT_EQ(t->color_at(9), TrafficLightColor::yellow);  // before the offset: previous period
}

TEST(ReaderTraffic, Intersection) {
    const auto& xs = fixture().data().intersections;
    ASSERT_EQ(xs.size(), 1u);
    ASSERT_EQ(xs[0].incomings.size(), 2u);
    EXPECT_EQ(xs[0].incomings[0].incoming_lanelets, std::vector<int>{2});
    EXPECT_EQ(xs[0].incomings[0].successors_straight, std::vector<int>{1});
    EXPECT_EQ(xs[0].incomings[0].is_left_of, 22);
    EXPECT_EQ(xs[0].incomings[1].successors_left, std::vector<int>{1});
    EXPECT_EQ(xs[0].incomings[1].successors_right, std::vector<int>{2});
}

TEST(ReaderObstacle, StaticObstacleWithShapeGroup) {
    const Obstacle* o = fixture().find_obstacle(30);
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->role, ObstacleRole::static_obstacle);
    EXPECT_EQ(o->type, ObstacleType::parked_vehicle);
    ASSERT_EQ(o->shape.size(), 2u);
    const auto& r = std::get<Rectangle>(o->shape[0]);
    EXPECT_DOUBLE_EQ(r.length, 4.5);
    EXPECT_DOUBLE_EQ(r.width, 2.0);
    EXPECT_DOUBLE_EQ(r.orientation, 0.1);
    EXPECT_EQ(r.center, (Vec2{1.0, 0.5}));
    const auto& c = std::get<Circle>(o->shape[1]);
    EXPECT_DOUBLE_EQ(c.radius, 0.5);
    EXPECT_EQ(c.center, (Vec2{0.0, 0.0}));
    EXPECT_FALSE(o->initial_state->velocity.has_value());
    EXPECT_EQ(o->lifetime(), StepRange::between(0, 0));
}

TEST(ReaderObstacle, DynamicObstacleTrajectoryAnyFieldOrderAndIntervals) {
    const Obstacle* o = fixture().find_obstacle(31);
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->type, ObstacleType::car);
    const auto& r = std::get<Rectangle>(o->shape[0]);
    EXPECT_DOUBLE_EQ(r.orientation, 0.0);  // defaults when absent
    EXPECT_EQ(r.center, (Vec2{0.0, 0.0}));
    ASSERT_TRUE(o->initial_state.has_value());
    EXPECT_DOUBLE_EQ(o->initial_state->acceleration->value(), 0.5);
    ASSERT_EQ(o->trajectory.size(), 2u);
    // The first state lists time before position (xs:all: any order).
    EXPECT_EQ(o->trajectory[0].time, StepRange::of(1));
    EXPECT_EQ(o->trajectory[0].position, (Vec2{11.0, 0.0}));
    EXPECT_FALSE(o->trajectory[0].orientation.exact);
    EXPECT_DOUBLE_EQ(o->trajectory[0].orientation.start, -0.1);
    EXPECT_DOUBLE_EQ(o->trajectory[0].orientation.end, 0.1);
    EXPECT_DOUBLE_EQ(o->trajectory[0].orientation.value(), 0.0);
    EXPECT_DOUBLE_EQ(o->trajectory[1].yaw_rate->value(), 0.01);
    EXPECT_EQ(o->lifetime(), StepRange::between(0, 2));
    ASSERT_TRUE(o->initial_signal_state.has_value());
    EXPECT_EQ(o->initial_signal_state->indicator_left, true);
    EXPECT_EQ(o->initial_signal_state->indicator_right, false);
    EXPECT_FALSE(o->initial_signal_state->horn.has_value());
    ASSERT_EQ(o->signal_series.size(), 1u);
    EXPECT_EQ(o->signal_series[0].braking_lights, true);
    EXPECT_EQ(fixture().count(ObstacleRole::dynamic_obstacle), 1u);
    EXPECT_EQ(fixture().count(ObstacleRole::static_obstacle), 1u);
}

TEST(ReaderPlanningProblem, InitialStateAndGoals) {
    const PlanningProblem* p = fixture().find_planning_problem(40);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->initial_state.position, (Vec2{2.0, 0.0}));
    EXPECT_DOUBLE_EQ(p->initial_state.velocity->value(), 8.0);
    EXPECT_DOUBLE_EQ(p->initial_state.yaw_rate->value(), 0.0);
    ASSERT_EQ(p->goal_states.size(), 3u);

    const auto& lanelet_goal = p->goal_states[0];
    EXPECT_EQ(lanelet_goal.time, StepRange::between(20, 50));
    ASSERT_TRUE(lanelet_goal.position.has_value());
    EXPECT_EQ(lanelet_goal.position->lanelets, std::vector<int>{2});
    EXPECT_TRUE(lanelet_goal.position->shapes.empty());
    EXPECT_EQ(*lanelet_goal.velocity, RealRange::between(0.0, 15.0));
    EXPECT_FALSE(lanelet_goal.orientation.has_value());

    const auto& shape_goal = p->goal_states[1];
    ASSERT_EQ(shape_goal.position->shapes.size(), 2u);
    EXPECT_TRUE(std::holds_alternative<Rectangle>(shape_goal.position->shapes[0]));
    EXPECT_EQ(std::get<Polygon>(shape_goal.position->shapes[1]).vertices.size(), 3u);
    EXPECT_EQ(*shape_goal.orientation, RealRange::between(-0.5, 0.5));

    const auto& time_only = p->goal_states[2];
    EXPECT_FALSE(time_only.position.has_value());  // a goal without position is valid
    EXPECT_EQ(time_only.time, StepRange::between(70, 80));
}

TEST(ReaderPlanningProblem, MissingYawRateAndSlipAngleAreZeroWithAWarning) {
    // commonroad-io fills both with 0; the XSD requires them, so we say that we did.
    std::string xml = test::replace_once(test::small_scenario_xml(),
                                         "      <yawRate><exact>0.0</exact></yawRate>\n"
                                         "      <slipAngle><exact>0.0</exact></slipAngle>\n",
                                         "");
    const Scenario s = read_scenario_from_string(xml, "no_yaw.xml");
    const State& init = s.planning_problems()[0].initial_state;
    ASSERT_TRUE(init.yaw_rate && init.slip_angle);
    EXPECT_EQ(*init.yaw_rate, RealRange::of(0.0));
    EXPECT_EQ(*init.slip_angle, RealRange::of(0.0));
    ASSERT_EQ(s.warnings().size(), 2u);
    EXPECT_NE(s.warnings()[0].find("no <yawRate>; taken as 0"), std::string::npos)
        << s.warnings()[0];
    EXPECT_NE(s.warnings()[1].find("no <slipAngle>; taken as 0"), std::string::npos);
    EXPECT_NE(s.warnings()[0].find("planningProblem[id=40]"), std::string::npos);
}

/// The fixture with car 31's first trajectory state positioned by `region` instead of a point.
std::string with_region_position(const std::string& region) {
    return test::replace_once(test::small_scenario_xml(),
                              "<position><point><x>11.0</x><y>0.0</y></point></position>",
                              "<position>" + region + "</position>");
}

TEST(ReaderObstacle, PositionAsARegionOfEachShapeKind) {
    const std::string rect =
        "<rectangle><length>2.0</length><width>1.0</width><orientation>0.0</orientation>"
        "<center><x>11.0</x><y>0.5</y></center></rectangle>";
    const std::string circle =
        "<circle><radius>0.5</radius><center><x>12.0</x><y>0.0</y></center>"
        "</circle>";
    const std::string poly =
        "<polygon><point><x>10</x><y>0</y></point><point><x>12</x><y>0</y>"
        "</point><point><x>12</x><y>2</y></point></polygon>";
    struct Case {
        std::string xml;
        std::size_t shapes;
        Vec2 centre;  // the bounding box's centre
    };
    for (const Case& c : {Case{rect, 1, {11.0, 0.5}}, Case{circle, 1, {12.0, 0.0}},
                          Case{poly, 1, {11.0, 1.0}}, Case{rect + circle, 2, {11.25, 0.25}}}) {
        SCOPED_TRACE(c.xml);
        const Scenario s = read_scenario_from_string(with_region_position(c.xml), "region.xml");
        const State& st = s.find_obstacle(31)->trajectory[0];
        ASSERT_TRUE(st.position_region.has_value());
        EXPECT_EQ(st.position_region->size(), c.shapes);
        EXPECT_NEAR(st.position.x, c.centre.x, 1e-12);
        EXPECT_NEAR(st.position.y, c.centre.y, 1e-12);
        // The 2020a writer keeps the region.
        const Scenario again = read_scenario_from_string(to_xml_string(s), "rewritten.xml");
        EXPECT_EQ(again.find_obstacle(31)->trajectory[0], st);
    }
    // In a planning problem's initial state: the ego starts at the centre, with a warning.
    const Scenario p = read_scenario_from_string(
        test::replace_once(test::small_scenario_xml(),
                           "<position><point><x>2.0</x><y>0.0</y></point></position>",
                           "<position>" + rect + "</position>"),
        "ego_region.xml");
    EXPECT_EQ(p.planning_problems()[0].initial_state.position, (Vec2{11.0, 0.5}));
    ASSERT_EQ(p.warnings().size(), 1u);
    EXPECT_NE(p.warnings()[0].find("the position is a region"), std::string::npos);
    // A point beside shapes, or something else, is an error naming the element.
    EXPECT_THROW((void)read_scenario_from_string(
                     with_region_position("<point><x>1</x><y>2</y></point>" + circle), "bad.xml"),
                 ScenarioError);
    EXPECT_THROW(
        (void)read_scenario_from_string(with_region_position("<lanelet ref=\"1\"/>"), "bad.xml"),
        ScenarioError);
}

TEST(ReaderVersion2018b, ObstacleRoleTagsAttributeAndSpeedLimit) {
    const std::string xml = test::small_2018b_xml();
    const Scenario s = read_scenario_from_string(xml, "2018b.xml");
    EXPECT_EQ(s.meta().format_version, FormatVersion::v2018b);
    EXPECT_EQ(s.meta().tags, (std::vector<std::string>{"highway", "multi_lane"}));
    EXPECT_FALSE(s.meta().location.has_value());
    EXPECT_TRUE(s.find_lanelet(1)->types.empty());
    EXPECT_DOUBLE_EQ(*s.speed_limit(1), 13.4112);
    EXPECT_EQ(s.find_obstacle(5)->role, ObstacleRole::static_obstacle);
    EXPECT_EQ(s.find_obstacle(6)->role, ObstacleRole::dynamic_obstacle);
    ASSERT_EQ(s.find_obstacle(6)->occupancy_set.size(), 1u);
    // A closed polygon (first vertex repeated) is stored open.
    EXPECT_EQ(std::get<Polygon>(s.find_obstacle(6)->occupancy_set[0].shape[0]).vertices.size(), 3u);
    EXPECT_EQ(s.find_obstacle(6)->lifetime(), StepRange::between(0, 1));
}

TEST(ReaderInteractive, DynamicObstacleWithInitialStateOnly) {
    std::string xml = test::small_scenario_xml();
    const auto begin = xml.find("    <trajectory>");
    const auto end = xml.find("</signalSeries>") + std::string("</signalSeries>").size();
    xml.erase(begin, end - begin);
    const Scenario s = read_scenario_from_string(xml, "interactive.cr.xml");
    const Obstacle* o = s.find_obstacle(31);
    ASSERT_NE(o, nullptr);
    EXPECT_TRUE(o->trajectory.empty());
    EXPECT_TRUE(o->occupancy_set.empty());
    EXPECT_EQ(o->lifetime(), StepRange::between(0, 0));
}

TEST(ReaderSpeedLimit, MinimumOverSignsAndCountryCodes) {
    std::string xml = test::small_scenario_xml();
    xml = test::replace_once(xml, "ZAM_Test-1_1_T-1", "USA_Test-1_1_T-1");
    xml = test::replace_once(xml, R"(    <trafficSignRef ref="10"/>)",
                             "    <trafficSignRef ref=\"10\"/>\n    <trafficSignRef ref=\"12\"/>");
    xml = test::replace_once(xml, "  <trafficLight id=\"11\">", R"(  <trafficSign id="12">
    <trafficSignElement><trafficSignID>R2-1</trafficSignID><additionalValue>11.176</additionalValue></trafficSignElement>
  </trafficSign>
  <trafficLight id="11">)");
    const Scenario s = read_scenario_from_string(xml);
    EXPECT_DOUBLE_EQ(*s.speed_limit(1), 11.176);  // the minimum of 13.89 (274) and 11.176 (R2-1)
}

TEST(BenchmarkId, ParsesAllParts) {
    auto id = parse_benchmark_id("C-DEU_MONAWest-2_1_T-299");
    ASSERT_TRUE(id.has_value());
    EXPECT_TRUE(id->cooperative);
    EXPECT_EQ(id->country, "DEU");
    EXPECT_EQ(id->map_name, "MONAWest");
    EXPECT_EQ(id->map_id, "2");
    EXPECT_EQ(id->configuration_id, "1");
    EXPECT_EQ(id->prediction_type, 'T');
    EXPECT_EQ(id->prediction_id, "299");
    auto interactive = parse_benchmark_id("DEU_Frankfurt-34_11_I-1");
    ASSERT_TRUE(interactive.has_value());
    EXPECT_FALSE(interactive->cooperative);
    EXPECT_EQ(interactive->prediction_type, 'I');
    auto map_only = parse_benchmark_id("ZAM_Tutorial-1");
    ASSERT_TRUE(map_only.has_value());
    EXPECT_FALSE(map_only->configuration_id.has_value());
    EXPECT_FALSE(parse_benchmark_id("not an id").has_value());
    EXPECT_FALSE(parse_benchmark_id("de_Map-1_1_T-1").has_value());
}

}  // namespace
}  // namespace frenetix::scenario
