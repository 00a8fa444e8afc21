// Real maps made interactive: the lanelet network planned as SUMO edges, nodes and connections
// (checked by hand on a constructed T junction), built by netconvert and read back, the
// recorded vehicles placed as recorded, the checks failing when SUMO's network is off, the same
// input giving the same files, and corpus maps of different kinds converted with every check.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/map_network.hpp>
#include <frenetix/sim/net_lanelets.hpp>
#include <frenetix/sim/real_map.hpp>

#include "../support/test_support.hpp"
#include "map_fixtures.hpp"
#include "map_geometry.hpp"

namespace frenetix::sim {
namespace {

namespace fs = std::filesystem;
using test_maps::t_junction;

bool has_vertex(const std::vector<Vec2>& shape, Vec2 p) {
    return std::any_of(shape.begin(), shape.end(), [p](Vec2 q) { return distance(p, q) < 1e-6; });
}

TEST(RealMap, InteractiveIdsWriteTheirPredictionPartAsI) {
    EXPECT_EQ(interactive_id("DEU_Muc-2_1_T-1"), "DEU_Muc-2_1_I-1");
    EXPECT_EQ(interactive_id("C-DEU_B471-1_3_T-1"), "C-DEU_B471-1_3_I-1");
    EXPECT_EQ(interactive_id("USA_US101-1_1_S-1"), "USA_US101-1_1_I-1");
    EXPECT_EQ(interactive_id("DEU_AAH1-2_76900_T-7049"), "DEU_AAH1-2_76900_I-7049");
    EXPECT_EQ(interactive_id("ZAM_Test-1_2"), "ZAM_Test-1_2_I-1");
    EXPECT_THROW((void)interactive_id("not an id"), std::invalid_argument);
}

TEST(RealMap, NetconvertsHeaderIsReplacedByAFixedOne) {
    const std::string net =
        "<?xml version=\"1.0\"?>\n\n<!-- generated on 2026-12-22 08:21:02 by "
        "netconvert\n <input value=\"/tmp/x\"/> -->\n<net/>\n";
    const std::string fixed = fixed_net_header(net, "a b");
    EXPECT_EQ(fixed,
              "<?xml version=\"1.0\"?>\n\n<!-- built from a CommonRoad map by frenetix "
              "make-interactive with netconvert, options: a b -->\n<net/>\n");
    EXPECT_EQ(fixed_net_header("<net/>", "--a"), "<net/>");
}

TEST(RealMap, NeighboursBecomeOneEdgeAndAnIntersectionOneJunctionWithItsPathsAsConnections) {
    const auto s = t_junction();
    const MapNetwork n = plan_network(s);
    ASSERT_EQ(n.edges.size(), 3U);
    EXPECT_EQ(n.edges[0].id, "1");
    EXPECT_EQ(n.edges[0].lanelets, (std::vector<int>{1, 2}));
    EXPECT_EQ(n.edges[1].lanelets, (std::vector<int>{6, 7}));
    EXPECT_EQ(n.edges[2].lanelets, (std::vector<int>{8}));
    EXPECT_EQ(n.interior, (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(n.lane_id(7), "6_1");
    EXPECT_EQ(n.lane_id(5), "");
    EXPECT_NEAR(n.edges[0].widths[1], 3.5, 1e-9);
    EXPECT_NEAR(n.edges[0].speeds[0], 50.0 / 3.6, 1e-9);  // urban, no sign
    // Dead ends at the three outer ends and one junction, every edge between two of them.
    ASSERT_EQ(n.nodes.size(), 4U);
    const MapNode& j = n.nodes[static_cast<std::size_t>(n.edges[0].to)];
    EXPECT_EQ(j.intersection, 20);
    EXPECT_EQ(n.edges[1].from, n.edges[0].to);
    EXPECT_EQ(n.edges[2].from, n.edges[0].to);
    // The junction's outline runs through every lane end at it.
    for (const Vec2 p : {Vec2{90, -1.75}, Vec2{90, 1.75}, Vec2{90, 5.25}, Vec2{110, -1.75},
                         Vec2{110, 5.25}, Vec2{101.75, 13.5}, Vec2{98.25, 13.5}})
        EXPECT_TRUE(has_vertex(j.shape, p)) << p.x << "," << p.y;
    // A dead end's outline is its cross-section through its lanes' ends, in order, and back.
    const MapNode& start = n.nodes[static_cast<std::size_t>(n.edges[0].from)];
    ASSERT_EQ(start.shape.size(), 4U);
    EXPECT_NEAR(distance(start.shape[1], {0, 1.75}), 0.0, 1e-9);
    EXPECT_NEAR(distance(start.shape[0], start.shape[2]), 7.0, 1e-9);
    EXPECT_EQ(start.shape[3], start.shape[1]);
    // Exactly the three paths through the junction, each with its interior lanelet's shape.
    ASSERT_EQ(n.connections.size(), 3U);
    const MapConnection left = n.connections[2];
    EXPECT_EQ(left.from_edge, 0);
    EXPECT_EQ(left.from_lane, 1);
    EXPECT_EQ(left.to_edge, 2);
    EXPECT_EQ(left.via, (std::vector<int>{5}));
    EXPECT_EQ(left.shape, s.find_lanelet(5)->center);
    EXPECT_TRUE(n.notes.empty());
    EXPECT_NE(connections_xml(n).find("<connection from=\"8\"/>"), std::string::npos)
        << "an edge without successors is said to have none";
}

TEST(RealMap, NeighboursThatDoNotShareTheirEndsStayApartAndAreNamed) {
    auto d = t_junction().data();
    d.lanelets[1].left.points.front().x += 2.0;  // lane 2 starts 2 m after lane 1
    d.lanelets[1].right.points.front().x += 2.0;
    const auto s = scenario::Scenario::create(std::move(d));
    const MapNetwork n = plan_network(s);
    EXPECT_EQ(n.edges.size(), 4U);
    ASSERT_EQ(n.notes.size(), 1U);
    EXPECT_NE(n.notes[0].find("lanelets 1 and 2"), std::string::npos) << n.notes[0];
}

// A lane ending with its cross-section pointing at the junction's centre (it turns left into
// a junction beside it, its neighbour ending 12 m earlier): the outline takes each end as
// given, the junction on its left, so no chord cuts back across the lane (ordered by the ends'
// angles around the centre it ran (10,-12) -> (13.5,0) -> (10,0), through the lane's last
// 12 m, where netconvert then cut it: ESP_Berga-10 lost 2.3 m so).
// A divided road's crossing (USA_Lanker-1_3): the left turn leaves the junction onto a lane
// that leads back into it (5 -> 9 -> 10 -> 11 -> 8). Within 60 m those lanes are inside the
// junction (its outline covers them; netconvert cut them to 0.1 m) and become interior; further
// out they stay edges.
scenario::Scenario divided_crossing(double way_back_m) {
    auto d = test_maps::t_junction().data();
    using test_maps::line, test_maps::strip;
    const double y = 20.0 + way_back_m;
    d.lanelets[7] = strip(8, line({100, y + 10}, {100, y + 60}));
    d.lanelets.push_back(strip(9, line({100, 13.5}, {100, 20})));
    d.lanelets.push_back(strip(10, line({100, 20}, {100, y})));
    d.lanelets.push_back(strip(11, line({100, y}, {100, y + 10})));
    auto link = [&](int a, int b) {
        auto at = [&](int id) -> scenario::Lanelet& {
            return *std::find_if(d.lanelets.begin(), d.lanelets.end(),
                                 [id](const auto& l) { return l.id == id; });
        };
        at(a).successors.push_back(b);
        at(b).predecessors.push_back(a);
    };
    d.lanelets[4].successors.clear();
    d.lanelets[7].predecessors.clear();
    link(5, 9), link(9, 10), link(10, 11), link(11, 8);
    d.intersections[0].incomings.push_back({22, {10}, {}, {11}, {}, std::nullopt});
    return scenario::Scenario::create(std::move(d), "divided_crossing");
}

TEST(RealMap, LanesLeadingOutOfAJunctionBackIntoItAreInsideIt) {
    const MapNetwork near = plan_network(divided_crossing(10.0));  // 6.5 m + 10 m out and back
    EXPECT_EQ(near.interior, (std::vector<int>{3, 4, 5, 9, 10, 11}));
    ASSERT_EQ(near.edges.size(), 3U);
    const auto left =
        std::find_if(near.connections.begin(), near.connections.end(),
                     [](const MapConnection& c) { return !c.via.empty() && c.via[0] == 5; });
    ASSERT_NE(left, near.connections.end());
    EXPECT_EQ(left->via, (std::vector<int>{5, 9, 10, 11}));
    EXPECT_EQ(near.edges[static_cast<std::size_t>(left->to_edge)].lanelets, (std::vector<int>{8}));
    const MapNetwork far = plan_network(divided_crossing(60.0));  // 6.5 m + 60 m
    EXPECT_EQ(far.interior, (std::vector<int>{3, 4, 5, 11}));
    EXPECT_EQ(far.edges.size(), 5U);
    EXPECT_NE(far.lane_id(9), "");
    EXPECT_NE(far.lane_id(10), "");
}

TEST(RealMap, AJunctionOutlineNeverCutsALaneEndingThere) {
    const std::vector<Segment> ends{
        {{10, 0}, {13.5, 0}},         // A, northbound, ends at y = 0: its left end, then its right
        {{6.5, -12}, {10, -12}},      // B, A's left neighbour, ends 12 m earlier
        {{-10, 1.75}, {-10, -1.75}},  // C starts westbound: its right start, then its left
        {{0, 10}, {-3.5, 10}}};       // D starts northbound
    const std::vector<Vec2> outline = node_shape(ends, true);
    for (const auto& e : ends) {
        EXPECT_TRUE(has_vertex(outline, e.a));
        EXPECT_TRUE(has_vertex(outline, e.b));
    }
    for (const Vec2 p : {Vec2{11.75, -0.5}, Vec2{11.75, -6}, Vec2{13.4, -11.9}, Vec2{8.25, -13}})
        EXPECT_FALSE(point_in_polygon(p, outline, 0.0)) << p.x << "," << p.y << " is on a lane";
    EXPECT_TRUE(point_in_polygon({5, 0}, outline, 0.0)) << "the junction's middle";
}

// A westbound lane A ending at x = 0 beside the opposite lane B starting 10 m behind its end
// (x = 10), an edge of two lanes (C out, D in) 20 m to the west and a lane E leaving north from
// x = 5..8.5: by their angles around the centre the outline runs A, B, E, and its chords from
// A's end to B's start and from B's start north to E both cross A's last 10 m. Reordered (B
// before A) no chord crosses a lane.
TEST(RealMap, AJunctionOutlineGoesAroundALaneEndingPastTheOppositeLanesStart) {
    auto body = [](double x0, double x1, double y0, double y1) {
        return std::vector<Vec2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    };
    const std::vector<Segment> ends{
        {{0, 0}, {0, 3.5}, body(0, 30, 0, 3.5)},           // A, westbound, ends at x = 0
        {{10, -3.5}, {10, 0}, body(10, 40, -3.5, 0)},      // B, eastbound, starts at x = 10
        {{-20, 3.5}, {-20, 0}, body(-50, -20, 0, 3.5)},    // C, westbound, starts at x = -20
        {{-20, 0}, {-20, -3.5}, body(-50, -20, -3.5, 0)},  // D, eastbound, ends at x = -20
        {{8.5, 20}, {5, 20}, body(5, 8.5, 20, 50)}};       // E, northbound, starts at y = 20
    const std::vector<Vec2> outline = node_shape(ends, true);
    for (const auto& e : ends) {
        EXPECT_TRUE(has_vertex(outline, e.a));
        EXPECT_TRUE(has_vertex(outline, e.b));
    }
    for (const Vec2 p : {Vec2{5, 1.75}, Vec2{9.9, 1.75}, Vec2{9.9, 0.2}, Vec2{25, -1.75}})
        EXPECT_FALSE(point_in_polygon(p, outline, 0.0)) << p.x << "," << p.y << " is on a lane";
    for (const Vec2 p : {Vec2{-10, 0}, Vec2{5, -1.75}, Vec2{0, 10}})
        EXPECT_TRUE(point_in_polygon(p, outline, 0.0)) << p.x << "," << p.y << " is junction";
}

class RealMapFolderTest : public ::testing::Test {
  protected:
    test::TempDir dir;
};

TEST_F(RealMapFolderTest, TheTJunctionConvertsWithEveryCheckPassingAndTheSameFilesTwice) {
    const auto s = t_junction();
    const RealMapFolder f = write_real_map(s, dir.path() / "a");
    EXPECT_EQ(f.id, "ZAM_RealMapTest-1_1_I-1");
    const RealMapCheck c = check_real_map(f);
    std::string problems;
    for (const auto& p : c.problems)
        problems += p + "\n";
    EXPECT_TRUE(c.ok) << problems;
    EXPECT_EQ(c.lanes, 5);
    EXPECT_GE(c.internal_lanes, 3);
    EXPECT_LE(c.max_centre_deviation_m, 0.01);
    EXPECT_LE(c.max_end_deviation_m, 0.01);
    EXPECT_LE(c.max_internal_deviation_m, 0.01);
    EXPECT_EQ(c.connections_expected, 3);
    EXPECT_EQ(c.vehicles, 3);
    EXPECT_EQ(c.placed_as_recorded, 3);
    EXPECT_EQ(c.teleports, 0);
    EXPECT_EQ(c.collisions, 0);
    // Car 50 departs with its front on lane 1_0 where the recording has it, at 8 m/s.
    ASSERT_EQ(f.traffic.departures.size(), 3U);
    const auto& d = f.traffic.departures[0];
    EXPECT_EQ(d.obstacle, 50);
    EXPECT_EQ(d.lane, "1_0");
    EXPECT_NEAR(d.pos, 42.25, 0.01);
    EXPECT_EQ(d.route, (std::vector<std::string>{"1", "6"}));
    EXPECT_EQ(f.traffic.departures[1].step, 20);
    // The pedestrian stays in the scenario, replayed; the cars are SUMO's.
    const auto in = load_interactive(f.folder);
    EXPECT_TRUE(in.config.replay_obstacles);
    EXPECT_EQ(in.config.presimulation_steps, 1);
    ASSERT_EQ(in.scenario.obstacles().size(), 1U);
    EXPECT_EQ(in.scenario.obstacles()[0].id, 60);
    EXPECT_EQ(in.scenario.meta().benchmark_id, f.id);
    // The same input, the same files.
    const RealMapFolder again = write_real_map(s, dir.path() / "b");
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(f.folder)) {
        names.insert(e.path().filename().string());
        EXPECT_EQ(test::read_text(e.path()), test::read_text(again.folder / e.path().filename()))
            << e.path().filename();
    }
    EXPECT_EQ(names,
              (std::set<std::string>{f.id + ".cr.xml", f.id + ".net.xml", f.id + ".vehicle.rou.xml",
                                     f.id + ".sumo.cfg", "simulation_config.yaml"}));
}

TEST_F(RealMapFolderTest, AVehicleSumoCannotInsertAsRecordedDepartsWhereItCanReplayedUntilThen) {
    auto d = t_junction().data();
    // Car 54 changes from lane 1 to lane 2 over its first 30 steps (7.1 degrees to its lane,
    // which SUMO cannot insert), then drives on along lane 2.
    const double angle = std::atan2(1.0, 8.0);
    std::vector<scenario::State> states;
    for (int k = 0; k <= 100; ++k) {
        const bool changing = k < 30;
        const Vec2 at = changing ? Vec2{20.0 + 0.8 * k, 0.5 + 0.1 * k} : Vec2{20.0 + 0.8 * k, 3.5};
        states.push_back(scenario::exact_state(at, changing ? angle : 0.0,
                                               changing ? std::hypot(8.0, 1.0) : 8.0, k));
    }
    d.obstacles.push_back(scenario::rectangle_obstacle(54, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, 4.5, 1.8,
                                                       std::move(states)));
    // Car 55 starts inside the junction (lanelet 3, from x = 90 to 110); its centre reaches
    // lanelet 6 at step 19 (x = 110.2). Car 56 drifts across lane 1 for all its 11 steps.
    d.obstacles.push_back(test_maps::car(55, {95, 0}, {8, 0}, 0, 100));
    d.obstacles.push_back(test_maps::car(56, {60, -0.5}, {8, 1}, 0, 10));
    const auto s = scenario::Scenario::create(std::move(d));
    const RealMapFolder f = write_real_map(s, dir.path());
    const RealMapCheck c = check_real_map(f);
    std::string problems;
    for (const auto& p : c.problems)
        problems += p + "\n";
    EXPECT_TRUE(c.ok) << problems;
    EXPECT_EQ(c.vehicles, 5);
    EXPECT_EQ(c.placed_as_recorded, 5);
    auto departure = [&](int id) {
        const auto it = std::find_if(f.traffic.departures.begin(), f.traffic.departures.end(),
                                     [id](const RecordedDeparture& x) { return x.obstacle == id; });
        if (it == f.traffic.departures.end())
            throw std::logic_error("no departure of " + std::to_string(id));
        return *it;
    };
    EXPECT_EQ(departure(54).step, 30);
    EXPECT_EQ(departure(54).lane, "1_1");
    EXPECT_NEAR(departure(54).lateral, 0.0, 1e-6);
    EXPECT_EQ(departure(55).step, 19);
    EXPECT_EQ(departure(55).lane, "6_0");
    EXPECT_EQ(departure(55).route, (std::vector<std::string>{"6"}));
    // The .cr.xml replays 54 and 55 up to the step before SUMO departs them, 56 all its life.
    std::map<int, std::string> why;
    for (const auto& [id, reason] : f.traffic.replayed)
        why[id] = reason;
    EXPECT_NE(why[54].find("replayed until step 29, then driven by SUMO"), std::string::npos)
        << why[54];
    EXPECT_NE(why[55].find("starts inside a junction (lanelet 3)"), std::string::npos) << why[55];
    EXPECT_NE(why[56].find("at its first step and every later one"), std::string::npos) << why[56];
    const auto in = load_interactive(f.folder);
    std::map<int, int> last;
    for (const auto& o : in.scenario.obstacles())
        last[o.id] =
            o.trajectory.empty() ? o.initial_state->time.start : o.trajectory.back().time.start;
    EXPECT_EQ(last, (std::map<int, int>{{54, 29}, {55, 18}, {56, 10}, {60, 100}}));
    EXPECT_EQ(in.config.handed_over, (std::vector<int>{55, 54})) << "by departure";
}

/// The whole line of `text` holding `key` (the test fails when none does).
std::string line_with(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos)
        throw std::logic_error("no line with '" + key + "'");
    const auto start = text.rfind('\n', at) + 1;
    return text.substr(start, text.find('\n', at) - start);
}

/// The text between `open` and the next `close` after it.
std::string between(const std::string& text, const std::string& open, const std::string& close) {
    const auto a = text.find(open);
    if (a == std::string::npos)
        throw std::logic_error("no '" + open + "' in '" + text + "'");
    const auto b = a + open.size();
    return text.substr(b, text.find(close, b) - b);
}

/// The net.xml with `from` replaced once by `to` (the test fails when it does not occur).
void edit_net(const RealMapFolder& f, const std::string& from, const std::string& to) {
    const fs::path net = f.folder / (f.id + ".net.xml");
    const std::string edited = test::replace_once(test::read_text(net), from, to);
    std::ofstream(net, std::ios::binary) << edited;  // opened after reading: it truncates
}

TEST_F(RealMapFolderTest, VerticesCloserThanNetconvertKeepsAreMergedSoTheLaneStaysOnItsLanelet) {
    // Lanelet 8 (north from the junction) with a kink of two vertices 9.4 cm apart: netconvert
    // drops a vertex within 0.1 m of the one before, which would move the lane 8 cm there.
    auto d = t_junction().data();
    std::vector<Vec2> centre = test_maps::line({100, 13.5}, {100, 100});
    centre.insert(centre.begin() + 6, Vec2{100.08, centre[5].y + 0.05});
    d.lanelets[7] = test_maps::strip(8, centre);
    d.lanelets[7].predecessors = {5};
    const auto s = scenario::Scenario::create(std::move(d));
    // The pair becomes its midpoint, each of the two within 4.7 cm of the shape written.
    const std::string edges = edges_xml(plan_network(s));
    EXPECT_NE(
        line_with(edges,
                  "<lane index=\"0\" width=\"3.5000\" speed=\"13.8889\" shape=\"100.0000,13.5000")
            .find(" 100.0400,56.7750 "),
        std::string::npos)
        << edges;
    const RealMapFolder f = write_real_map(s, dir.path());
    const RealMapCheck c = check_real_map(f);
    std::string problems;
    for (const auto& p : c.problems)
        problems += p + "\n";
    EXPECT_TRUE(c.ok) << problems;
    EXPECT_LE(c.max_centre_deviation_m, 0.05);
}

TEST_F(RealMapFolderTest, TheChecksFailForAShiftedLaneAndAMissingConnection) {
    const RealMapFolder f = write_real_map(t_junction(), dir.path());
    const std::string net = test::read_text(f.folder / (f.id + ".net.xml"));
    // Lane 8_0 moved 20 cm east. (Found by hand, not std::regex: GCC 12 warns inside <regex> at
    // -O1 with the sanitizers, which fails the ASan build.)
    const std::string original = line_with(net, "<lane id=\"8_0\"");
    const std::string shape = between(original, "shape=\"", "\"");
    std::string moved;
    std::istringstream pts(shape);
    for (std::string xy; pts >> xy;) {
        const auto comma = xy.find(',');
        moved += (moved.empty() ? "" : " ") + std::to_string(std::stod(xy.substr(0, comma)) + 0.2) +
                 "," + xy.substr(comma + 1);
    }
    const std::string shifted = test::replace_once(original, shape, moved);
    edit_net(f, original, shifted);
    RealMapCheck c = check_real_map(f);
    EXPECT_FALSE(c.ok);
    EXPECT_NEAR(c.max_centre_deviation_m, 0.2, 0.01);
    EXPECT_TRUE(std::any_of(c.problems.begin(), c.problems.end(), [](const std::string& p) {
        return p.find("lanelet 8: SUMO lane 8_0 is 0.200 m off") != std::string::npos;
    }));
    // The straight connection of lane 1_0 removed.
    edit_net(f, shifted, original);
    edit_net(f, line_with(net, "<connection from=\"1\" to=\"6\" fromLane=\"0\"") + "\n", "");
    c = check_real_map(f);
    EXPECT_FALSE(c.ok);
    EXPECT_EQ(c.connections_missing, 1);
    EXPECT_NE(std::find(c.problems.begin(), c.problems.end(), "no SUMO connection 1_0 -> 6_0"),
              c.problems.end());
}

// Three corpus maps of different kinds (a multi-lane highway, an urban T junction, a merge)
// convert with every check passing, and the junction co-simulates to a valid solution.
TEST_F(RealMapFolderTest, CorpusMapsOfThreeKindsConvertWithEveryCheckAndOneSimulatesValid) {
    const auto corpus = test::corpus_dir();
    if (!corpus)
        GTEST_SKIP() << "no scenario corpus (../shared/scenarios or FRENETIX_SCENARIOS)";
    for (const std::string id :
         {"DEU_A9-1_2_T-1", "ZAM_Tjunction-1_129_T-1", "ZAM_Merge-1_1_T-1"}) {
        const auto s = scenario::read_scenario(*corpus / "noninteractive" / (id + ".xml"));
        const RealMapFolder f = write_real_map(s, dir.path());
        const RealMapCheck c = check_real_map(f);
        std::string problems;
        for (const auto& p : c.problems)
            problems += p + "\n";
        EXPECT_TRUE(c.ok) << id << ":\n" << problems;
        EXPECT_GT(c.lanes, 2) << id;
        EXPECT_GT(c.vehicles, 1) << id;
        EXPECT_EQ(c.placed_as_recorded, c.vehicles) << id;
        EXPECT_EQ(c.connections_missing + c.connections_extra, 0) << id;
    }
    const fs::path folder = dir.path() / "ZAM_Tjunction-1_129_I-1";
    const auto r =
        test::run_command(std::string(FRENETIX_CLI_PATH) + " simulate '" + folder.string() +
                          "' --out '" + (dir.path() / "out").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace frenetix::sim
