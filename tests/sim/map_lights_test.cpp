// CommonRoad's traffic lights in the converted networks: which light each connection obeys,
// the program's phases worked out by hand, and SUMO stopping a car at a red light.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/sim/map_network.hpp>
#include <frenetix/sim/random_traffic.hpp>
#include <frenetix/sim/real_map.hpp>

#include "../support/test_support.hpp"
#include "map_fixtures.hpp"

namespace frenetix::sim {
namespace {

namespace fs = std::filesystem;
using scenario::TrafficLightColor;
using scenario::TrafficLightDirection;

scenario::TrafficLight light(int id, std::vector<scenario::TrafficLightCycleElement> cycle,
                             int offset, std::optional<TrafficLightDirection> direction) {
    scenario::TrafficLight l;
    l.id = id;
    l.cycle = std::move(cycle);
    l.time_offset = offset;
    l.direction = direction;
    return l;
}

/// The T junction (lanelet 1 straight on through 3, lanelet 2 straight on through 4 and left
/// through 5) with lights: 70 on lanelet 1 (green 30 steps, yellow 10, red 60), on lanelet 2's
/// stop line 71 for the left turn (green 50, red 50, offset 50) and 72 straight on (always
/// green), and 73 on lanelet 2, inactive.
scenario::Scenario signalled_t_junction() {
    auto d = test_maps::t_junction().data();
    using C = TrafficLightColor;
    d.traffic_lights = {light(70, {{C::green, 30}, {C::yellow, 10}, {C::red, 60}}, 0, std::nullopt),
                        light(71, {{C::green, 50}, {C::red, 50}}, 50, TrafficLightDirection::left),
                        light(72, {{C::green, 100}}, 0, TrafficLightDirection::straight),
                        light(73, {{C::red, 100}}, 0, TrafficLightDirection::all)};
    d.traffic_lights[3].active = false;
    d.lanelets[0].traffic_light_refs = {70};
    d.lanelets[1].traffic_light_refs = {73};
    d.lanelets[1].stop_line = scenario::StopLine{{{90, 1.75}, {90, 5.25}}, {}, {}, {71, 72}};
    return scenario::Scenario::create(std::move(d), "signalled_t_junction");
}

TEST(MapLights, EachConnectionObeysTheLightFacingItsTurn) {
    const MapNetwork n = plan_network(signalled_t_junction());
    ASSERT_EQ(n.connections.size(), 3U);
    EXPECT_EQ(n.connections[0].via, (std::vector<int>{3}));
    EXPECT_EQ(n.connections[0].turn, 's');
    EXPECT_EQ(n.connections[0].light, 70);  // no direction: every way
    EXPECT_EQ(n.connections[1].via, (std::vector<int>{4}));
    EXPECT_EQ(n.connections[1].light, 72);  // 73 is inactive, 71 faces left
    EXPECT_EQ(n.connections[2].via, (std::vector<int>{5}));
    EXPECT_EQ(n.connections[2].turn, 'l');
    EXPECT_EQ(n.connections[2].light, 71);
    const int junction = n.edges[0].to;
    EXPECT_TRUE(signalled(n, junction));
    EXPECT_FALSE(signalled(n, n.edges[0].from));
    EXPECT_NE(nodes_xml(n).find("id=\"" + n.nodes[static_cast<std::size_t>(junction)].id +
                                "\" x=\"100.0000\""),
              std::string::npos)
        << nodes_xml(n);
    EXPECT_NE(nodes_xml(n).find("type=\"traffic_light\""), std::string::npos);
    // Without lights: priority junctions and no program.
    const MapNetwork plain = plan_network(test_maps::t_junction());
    EXPECT_EQ(nodes_xml(plain).find("traffic_light"), std::string::npos);
    EXPECT_EQ(tll_xml(plain, test_maps::t_junction(), 0), "");
}

TEST(MapLights, TheProgramShowsWhatTheLightsShowStepByStep) {
    const auto s = signalled_t_junction();
    const MapNetwork n = plan_network(s);
    const std::string id = n.nodes[static_cast<std::size_t>(n.edges[0].to)].id;
    // Links 1 -> 6 (light 70), 1_1 -> 6_1 (72), 1_1 -> 8 (71, turning: 'g'), over the 100 steps
    // of all three cycles: 70 green for steps 0-29, yellow 30-39, red after; 71 red until 49.
    const std::string from_step0 = tll_xml(n, s, 0);
    EXPECT_NE(from_step0.find("<tlLogic id=\"" + id +
                              "\" type=\"static\" programID=\"0\" offset=\"0\">\n"
                              "    <phase duration=\"3.0000\" state=\"GGr\"/>\n"
                              "    <phase duration=\"1.0000\" state=\"yGr\"/>\n"
                              "    <phase duration=\"1.0000\" state=\"rGr\"/>\n"
                              "    <phase duration=\"5.0000\" state=\"rGg\"/>\n"
                              "  </tlLogic>\n"),
              std::string::npos)
        << from_step0;
    EXPECT_NE(from_step0.find("<connection from=\"1\" to=\"6\" fromLane=\"0\" toLane=\"0\" tl=\"" +
                              id + "\" linkIndex=\"0\"/>"),
              std::string::npos);
    EXPECT_NE(from_step0.find("<connection from=\"1\" to=\"8\" fromLane=\"1\" toLane=\"0\" tl=\"" +
                              id + "\" linkIndex=\"2\"/>"),
              std::string::npos);
    // SUMO's time 0 at step -50 (a presimulation of 50 steps): the same cycle, half of it later.
    const std::string presimulated = tll_xml(n, s, -50);
    EXPECT_NE(presimulated.find("    <phase duration=\"5.0000\" state=\"rGg\"/>\n"
                                "    <phase duration=\"3.0000\" state=\"GGr\"/>\n"
                                "    <phase duration=\"1.0000\" state=\"yGr\"/>\n"
                                "    <phase duration=\"1.0000\" state=\"rGr\"/>\n"
                                "  </tlLogic>"),
              std::string::npos)
        << presimulated;
}

class MapLightsFolderTest : public ::testing::Test {
  protected:
    test::TempDir dir;
};

/// How far east car 50 (recorded from x = 40 at 8 m/s on lanelet 1) gets in SUMO in 10 s.
double furthest_east(const RealMapFolder& f, const fs::path& fcd) {
    const auto r =
        test::run_command("sumo -c '" + (f.folder / (f.id + ".sumo.cfg")).string() +
                          "' --end 10 --fcd-output '" + fcd.string() + "' --no-step-log true");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    double x = -1e9;
    for (const auto& step : fcd_steps(fcd))
        for (const auto& v : step.vehicles)
            if (v.id == "50")
                x = std::max(x, v.front.x);
    return x;
}

// A light red for good on lanelet 1: SUMO stops car 50 at the junction, where without it (or
// with it green) the car drives through.
TEST_F(MapLightsFolderTest, SumoStopsACarAtARedLightAndLetsItThroughAtGreen) {
    for (const auto colour : {TrafficLightColor::red, TrafficLightColor::green}) {
        auto d = test_maps::t_junction().data();
        d.traffic_lights = {light(70, {{colour, 1000}}, 0, std::nullopt)};
        d.lanelets[0].traffic_light_refs = {70};
        const auto s = scenario::Scenario::create(std::move(d), "lit");
        const bool red = colour == TrafficLightColor::red;
        const RealMapFolder f = write_real_map(s, dir.path() / (red ? "red" : "green"));
        const std::string net = test::read_text(f.folder / (f.id + ".net.xml"));
        EXPECT_NE(net.find("<tlLogic"), std::string::npos);
        const double x = furthest_east(f, dir.path() / (red ? "red.xml" : "green.xml"));
        if (red) {
            EXPECT_LT(x, 90.5) << "its front stays before the junction at x = 90";
            EXPECT_GT(x, 80.0) << "it drives up to the light";
        } else {
            EXPECT_GT(x, 110.0) << "it drives through the junction";
        }
    }
}

}  // namespace
}  // namespace frenetix::sim
