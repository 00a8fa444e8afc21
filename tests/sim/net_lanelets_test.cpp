// A SUMO network read back (lanes, the links through a junction's internal lanes) and its
// CommonRoad twin (shared bounds, adjacency, successors), against a network written by hand.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include <frenetix/sim/net_lanelets.hpp>

#include "../support/test_support.hpp"

namespace frenetix::sim {
namespace {

// Two lanes into a junction J, the right one continuing through the internal lane :J_0_0 onto
// b's single lane; a walking area that is not for vehicles.
constexpr const char* kNet = R"(<?xml version="1.0"?>
<net version="1.9">
  <edge id=":J_0" function="internal">
    <lane id=":J_0_0" index="0" speed="10.00" length="4.00" width="3.50" shape="10,-5.25 14,-5.25"/>
  </edge>
  <edge id=":J_w0" function="walkingarea">
    <lane id=":J_w0_0" index="0" speed="1.00" length="1.00" width="2.00" shape="10,0 11,0"/>
  </edge>
  <edge id="a" from="W" to="J" priority="1">
    <lane id="a_0" index="0" speed="20.00" length="10.00" width="3.50" shape="0,-5.25 10,-5.25"/>
    <lane id="a_1" index="1" speed="20.00" length="10.00" width="3.50" shape="0,-1.75 10,-1.75"/>
  </edge>
  <edge id="b" from="J" to="E" priority="1">
    <lane id="b_0" index="0" speed="20.00" length="10.00" width="3.50" shape="14,-5.25 24,-5.25"/>
  </edge>
  <connection from="a" to="b" fromLane="0" toLane="0" via=":J_0_0" dir="s" state="M"/>
  <connection from=":J_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
)";

TEST(NetLanelets, ReadsLanesAndTheLinksThroughTheJunction) {
    test::TempDir dir;
    const NetGraph g = read_net(dir.write("n.net.xml", kNet));
    ASSERT_EQ(g.lanes.size(), 4u);  // the walking area skipped
    EXPECT_EQ(g.lanes[0].id, ":J_0_0");
    EXPECT_TRUE(g.lanes[0].internal);
    EXPECT_EQ(g.find("a_1"), 2);
    EXPECT_EQ(g.find("c_0"), -1);
    EXPECT_EQ(g.lanes[2].index, 1);
    EXPECT_DOUBLE_EQ(g.lanes[2].speed, 20.0);
    const std::vector<std::pair<int, int>> links = {{1, 0}, {0, 3}};
    EXPECT_EQ(g.links, links);
}

TEST(NetLanelets, TheTwinSharesBoundsBetweenNeighboursAndLinksLikeTheNetwork) {
    test::TempDir dir;
    const NetGraph g = read_net(dir.write("n.net.xml", kNet));
    const auto ls = lanelets_of(g, scenario::LaneletType::highway, {7, 8, 8, 8});
    ASSERT_EQ(ls.size(), 4u);
    const auto &inner = ls[0], &right = ls[1], &left = ls[2], &out = ls[3];
    EXPECT_EQ(right.id, 2);
    // a_0 and a_1 meet at y = -3.5; a_0's right bound 1.75 m below its centre.
    for (const auto& p : right.left.points)
        EXPECT_DOUBLE_EQ(p.y, -3.5);
    EXPECT_EQ(right.left.points, left.right.points);
    for (const auto& p : right.right.points)
        EXPECT_DOUBLE_EQ(p.y, -7.0);
    ASSERT_TRUE(right.adjacent_left.has_value());
    EXPECT_EQ(right.adjacent_left->ref, 3);
    ASSERT_TRUE(left.adjacent_right.has_value());
    EXPECT_EQ(left.adjacent_right->ref, 2);
    EXPECT_FALSE(inner.adjacent_left.has_value());
    EXPECT_EQ(right.right.line_marking, scenario::LineMarking::solid);
    EXPECT_EQ(right.left.line_marking, scenario::LineMarking::dashed);
    EXPECT_EQ(left.left.line_marking, scenario::LineMarking::solid);
    EXPECT_EQ(right.successors, std::vector<int>{1});
    EXPECT_EQ(inner.predecessors, std::vector<int>{2});
    EXPECT_EQ(inner.successors, std::vector<int>{4});
    EXPECT_EQ(out.predecessors, std::vector<int>{1});
    EXPECT_TRUE(left.successors.empty());
    EXPECT_EQ(inner.types, std::vector<scenario::LaneletType>{scenario::LaneletType::intersection});
    EXPECT_EQ(out.types, std::vector<scenario::LaneletType>{scenario::LaneletType::highway});
    EXPECT_EQ(inner.traffic_sign_refs, std::vector<int>{7});
    EXPECT_EQ(out.traffic_sign_refs, std::vector<int>{8});
}

TEST(NetLanelets, ALaneWithoutAShapeIsAnErrorNamingIt) {
    test::TempDir dir;
    const auto net = dir.write(
        "bad.net.xml",
        R"(<net><edge id="a"><lane id="a_0" index="0" speed="1" shape="3,4"/></edge></net>)");
    try {
        (void)read_net(net);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("a_0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("bad.net.xml"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)read_net(dir.write("x.net.xml", "<net><edge")), std::runtime_error);
}

// By hand: the corner (10, 0) of a left turn moves to (9, 1), one metre from both segments.
TEST(NetLanelets, OffsetKeepsEachSegmentAtTheDistance) {
    const auto o = offset_polyline({{0, 0}, {10, 0}, {10, 10}}, 1.0);
    ASSERT_EQ(o.size(), 3u);
    EXPECT_NEAR(o[0].x, 0.0, 1e-12);
    EXPECT_NEAR(o[0].y, 1.0, 1e-12);
    EXPECT_NEAR(o[1].x, 9.0, 1e-12);
    EXPECT_NEAR(o[1].y, 1.0, 1e-12);
    EXPECT_NEAR(o[2].x, 9.0, 1e-12);
    EXPECT_NEAR(o[2].y, 10.0, 1e-12);
    // To the right and back again: the round trip is the identity on a gentle polyline.
    const std::vector<Vec2> line = {{0, 0}, {5, 0.5}, {10, 2}, {14, 5}};
    const auto back = offset_polyline(offset_polyline(line, -1.75), 1.75);
    for (std::size_t i = 0; i < line.size(); ++i) {
        EXPECT_NEAR(back[i].x, line[i].x, 0.02) << i;
        EXPECT_NEAR(back[i].y, line[i].y, 0.02) << i;
    }
}

TEST(NetLanelets, PointAlongAPolyline) {
    const std::vector<Vec2> line = {{0, 0}, {3, 4}, {3, 10}};
    EXPECT_DOUBLE_EQ(length_of(line), 11.0);
    const auto [a, ha] = point_along(line, 2.5);
    EXPECT_NEAR(a.x, 1.5, 1e-12);
    EXPECT_NEAR(a.y, 2.0, 1e-12);
    EXPECT_NEAR(ha, std::atan2(4.0, 3.0), 1e-12);
    const auto [b, hb] = point_along(line, 8.0);
    EXPECT_NEAR(b.x, 3.0, 1e-12);
    EXPECT_NEAR(b.y, 7.0, 1e-12);
    EXPECT_NEAR(hb, std::numbers::pi / 2, 1e-12);
    const auto [c, hc] = point_along(line, 100.0);  // clamped to the end
    EXPECT_NEAR(c.y, 10.0, 1e-12);
    EXPECT_NEAR(hc, std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace frenetix::sim
