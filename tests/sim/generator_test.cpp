// Generated interactive scenarios: deterministic drafts, consistent geometry, folders that pass
// their checks (SUMO's lanes on the lanelets, traffic inserted, no teleport) and that the planner
// simulates to valid solutions; a folder whose network is off is caught.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/net_lanelets.hpp>
#include <frenetix/sim/scenario_generator.hpp>

#include "../support/test_support.hpp"

namespace frenetix::sim {
namespace {

const std::string kExe = FRENETIX_CLI_PATH;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Generator, TheSameSeedGivesTheSameScenarioAndAnotherSeedAnother) {
    EXPECT_EQ(template_named("highway"), ScenarioTemplate::highway);
    EXPECT_FALSE(template_named("motorway").has_value());
    EXPECT_EQ(generated_id(ScenarioTemplate::highway, 17), "ZAM_Highway-17_1_I-1");
    const auto a = draft_scenario(ScenarioTemplate::highway, 5);
    const auto b = draft_scenario(ScenarioTemplate::highway, 5);
    const auto c = draft_scenario(ScenarioTemplate::highway, 6);
    EXPECT_EQ(scenario::to_xml_string(*a.scenario), scenario::to_xml_string(*b.scenario));
    EXPECT_EQ(a.edges_xml, b.edges_xml);
    EXPECT_EQ(a.routes_xml, b.routes_xml);
    EXPECT_NE(a.routes_xml, c.routes_xml);
    EXPECT_NE(scenario::to_xml_string(*a.scenario), scenario::to_xml_string(*c.scenario));
}

// Over many seeds: the drawn ranges hold, neighbouring lanelets share their bound point for
// point, the goal lies on the far lane only and its window inside the simulated steps.
TEST(Generator, CarriagewayDraftsAreConsistentOverManySeeds) {
    std::set<int> lane_counts;
    for (std::uint64_t seed = 1; seed <= 80; ++seed) {
        const bool overtake = seed % 2 == 0;
        const auto d =
            draft_scenario(overtake ? ScenarioTemplate::overtake : ScenarioTemplate::highway, seed);
        const auto& s = *d.scenario;
        const int n = d.drawn.lanes;
        lane_counts.insert(n);
        ASSERT_GE(n, 2);
        ASSERT_LE(n, 4);
        ASSERT_EQ(s.lanelets().size(), static_cast<std::size_t>(n));
        for (int k = 0; k + 1 < n; ++k) {
            const auto& right = s.lanelets()[static_cast<std::size_t>(k)];
            const auto& left = s.lanelets()[static_cast<std::size_t>(k + 1)];
            ASSERT_EQ(right.left.points.size(), left.right.points.size());
            for (std::size_t i = 0; i < right.left.points.size(); ++i) {
                EXPECT_EQ(right.left.points[i].x, left.right.points[i].x) << seed;
                EXPECT_EQ(right.left.points[i].y, left.right.points[i].y) << seed;
            }
            EXPECT_EQ(right.adjacent_left->ref, left.id);
        }
        const auto& p = s.planning_problems().front();
        const auto& goal = p.goal_states.front();
        EXPECT_LT(d.drawn.goal_first_step, d.drawn.goal_last_step) << seed;
        EXPECT_LT(goal.time.end, d.simulation_steps) << seed;
        EXPECT_GT(d.drawn.vehicles, 0) << seed;
        // The goal's centre on its lane's centre line (the far lane; the ego's for overtake, with
        // the slow leader ahead of the ego there), its box narrower than that lane.
        const auto& far = overtake ? s.lanelets().front() : s.lanelets().back();
        EXPECT_EQ(d.routes_xml.find("id=\"leader\"") != std::string::npos, overtake) << seed;
        const auto& rect = std::get<scenario::Rectangle>(goal.position->shapes.front());
        double nearest = 1e300;
        for (const Vec2& c : far.center)
            nearest = std::min(nearest, std::hypot(c.x - rect.center.x, c.y - rect.center.y));
        EXPECT_LT(nearest, 1.5) << seed;  // centre-line vertices every 2 m
        EXPECT_LT(rect.width, 3.5);
    }
    EXPECT_EQ(lane_counts.size(), 3u);  // 2, 3 and 4 lanes all drawn
    EXPECT_EQ(generated_id(ScenarioTemplate::overtake, 4), "ZAM_Overtake-4_1_I-1");
}

const std::vector<ScenarioTemplate> kJunctionTemplates = {
    ScenarioTemplate::merge, ScenarioTemplate::lane_drop, ScenarioTemplate::t_junction,
    ScenarioTemplate::crossroads};

// The templates on SUMO's lanes: the same seed the same plain network, routes and problem;
// the scenario left to the network netconvert builds; names as the benchmark ID needs them.
TEST(Generator, JunctionDraftsAreDeterministicAndPlaceTheEgoOnSumoLanes) {
    EXPECT_EQ(template_named("lane_drop"), ScenarioTemplate::lane_drop);
    EXPECT_EQ(generated_id(ScenarioTemplate::lane_drop, 3), "ZAM_LaneDrop-3_1_I-1");
    EXPECT_EQ(generated_id(ScenarioTemplate::t_junction, 9), "ZAM_TJunction-9_1_I-1");
    EXPECT_EQ(all_templates().size(), 6u);
    for (const auto t : kJunctionTemplates) {
        EXPECT_EQ(template_named(to_string(t)), t);
        std::set<std::string> routes;
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            const auto a = draft_scenario(t, seed), b = draft_scenario(t, seed);
            ASSERT_TRUE(a.on_net.has_value()) << a.id;
            EXPECT_FALSE(a.scenario.has_value()) << a.id;
            EXPECT_EQ(a.nodes_xml, b.nodes_xml);
            EXPECT_EQ(a.edges_xml, b.edges_xml);
            EXPECT_EQ(a.connections_xml, b.connections_xml);
            EXPECT_EQ(a.routes_xml, b.routes_xml);
            routes.insert(a.routes_xml);
            EXPECT_LT(a.on_net->goal_first_step, a.on_net->goal_last_step) << a.id;
            EXPECT_LT(a.on_net->goal_last_step, a.simulation_steps) << a.id;
            EXPECT_FALSE(a.on_net->goal_lanes.empty()) << a.id;
            EXPECT_GT(a.on_net->ego_speed_mps, 0.0) << a.id;
            EXPECT_GT(a.drawn.vehicles, 0) << a.id;
            // The ego's lane is one of the edges the draft writes.
            const std::string edge = a.ego_lane.substr(0, a.ego_lane.rfind('_'));
            EXPECT_NE(a.edges_xml.find("<edge id=\"" + edge + "\""), std::string::npos) << a.id;
        }
        EXPECT_EQ(routes.size(), 20u) << to_string(t);  // every seed its own traffic
    }
}

class GeneratedFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        if (std::system("command -v netconvert > /dev/null && command -v sumo > /dev/null") != 0)
            GTEST_SKIP() << "netconvert or sumo not on PATH (Debian package sumo)";
    }
    test::TempDir dir;
};

// Written folders pass their checks, and frenetix simulate and batch take them unchanged: the
// planner's solutions are valid against the simulated traffic.
TEST_F(GeneratedFolder, PassesItsChecksAndSimulatesToAValidSolution) {
    for (const std::uint64_t seed : {1u, 2u}) {
        const auto draft = draft_scenario(ScenarioTemplate::highway, seed);
        const auto folder = write_interactive(draft, dir.path() / "gen");
        for (const char* ext : {".cr.xml", ".net.xml", ".vehicle.rou.xml", ".sumo.cfg"})
            EXPECT_TRUE(std::filesystem::exists(folder / (draft.id + ext))) << ext;
        EXPECT_TRUE(std::filesystem::exists(folder / "simulation_config.yaml"));
        EXPECT_FALSE(std::filesystem::exists(folder / ".plain"));
        const FolderCheck c = check_interactive(folder);
        EXPECT_TRUE(c.ok) << (c.problems.empty() ? "" : c.problems.front());
        EXPECT_LT(c.max_centre_deviation_m, 0.05);
        // Every vehicle of the routes inserted (those in the ego's way at its start were taken
        // out of them).
        const std::string routes = slurp(folder / (draft.id + ".vehicle.rou.xml"));
        int vehicles = 0;
        for (auto at = routes.find("<vehicle "); at != std::string::npos;
             at = routes.find("<vehicle ", at + 1))
            ++vehicles;
        EXPECT_EQ(c.inserted, vehicles);
        EXPECT_LE(vehicles, draft.drawn.vehicles);
        EXPECT_GT(vehicles, 0);
        EXPECT_EQ(c.teleports, 0);
        const auto r = test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                                         (dir.path() / "sim" / draft.id).string() + "'");
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
    }
    // An overtake folder: the ego must pass the slow truck to reach the goal in time (seed 6
    // draws one the planner passes; the shipped budget counts work, so a slow build plans the
    // same).
    const auto overtake =
        write_interactive(draft_scenario(ScenarioTemplate::overtake, 6), dir.path() / "overtake");
    const FolderCheck oc = check_interactive(overtake);
    EXPECT_TRUE(oc.ok) << (oc.problems.empty() ? "" : oc.problems.front());
    EXPECT_LT(oc.max_centre_deviation_m, 0.05);
    const auto o = test::run_command(kExe + " simulate '" + overtake.string() + "' --out '" +
                                     (dir.path() / "sim" / "overtake").string() + "'");
    EXPECT_EQ(o.exit_code, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("\"valid\": true"), std::string::npos) << o.out;
    const auto b = test::run_command(kExe + " batch '" + (dir.path() / "gen").string() +
                                     "' --out '" + (dir.path() / "batch").string() + "' --jobs 2");
    EXPECT_EQ(b.exit_code, 0) << b.err;
    const std::string csv = slurp(dir.path() / "batch" / "summary.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
    EXPECT_EQ(csv.find(",false,"), std::string::npos) << csv;
}

// One folder of each junction template: it passes its checks; its lanelets are SUMO's lanes
// (predecessors mirror successors, the ego starts on its lane's centre line); the planner
// simulates it to a valid solution (seed 1 of each, the shipped configuration).
TEST_F(GeneratedFolder, EachJunctionTemplateSimulatesToAValidSolution) {
    for (const auto t : kJunctionTemplates) {
        const auto draft = draft_scenario(t, 1);
        const auto folder = write_interactive(draft, dir.path() / "gen");
        const FolderCheck c = check_interactive(folder);
        EXPECT_TRUE(c.ok) << draft.id << ": " << (c.problems.empty() ? "" : c.problems.front());
        EXPECT_LT(c.max_centre_deviation_m, 0.05) << draft.id;
        EXPECT_EQ(c.teleports, 0) << draft.id;
        const auto net = read_net(folder / (draft.id + ".net.xml"));
        const auto s = scenario::read_scenario(folder / (draft.id + ".cr.xml"));
        ASSERT_EQ(s.lanelets().size(), net.lanes.size()) << draft.id;
        for (const auto& l : s.lanelets()) {
            for (const int succ : l.successors) {
                const auto& p = s.find_lanelet(succ)->predecessors;
                EXPECT_NE(std::find(p.begin(), p.end(), l.id), p.end()) << draft.id << " " << l.id;
            }
        }
        const auto& lane = net.lanes[static_cast<std::size_t>(net.find(draft.ego_lane))];
        const auto [start, heading] = point_along(lane.shape, draft.ego_lane_pos_m);
        const auto& initial = s.planning_problems().front().initial_state;
        EXPECT_NEAR(initial.position.x, start.x, 1e-9) << draft.id;
        EXPECT_NEAR(initial.position.y, start.y, 1e-9) << draft.id;
        EXPECT_NEAR(initial.orientation.value(), heading, 1e-9) << draft.id;
        EXPECT_EQ(s.planning_problems().front().goal_states.front().position->shapes.size(),
                  draft.on_net->goal_lanes.size());
        const auto r = test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                                         (dir.path() / "sim" / draft.id).string() + "'");
        EXPECT_EQ(r.exit_code, 0) << draft.id << r.out << r.err;
        EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << draft.id << r.out;
        EXPECT_NE(r.out.find("\"collision\": null"), std::string::npos) << r.out;
    }
}

// A network whose lanes are shifted 0.5 m off the lanelets fails the check, naming the lane.
TEST_F(GeneratedFolder, ALaneOffItsLaneletFailsTheCheck) {
    const auto draft = draft_scenario(ScenarioTemplate::highway, 3);
    const auto folder = write_interactive(draft, dir.path());
    const auto net = folder / (draft.id + ".net.xml");
    std::string text = slurp(net);
    // Shift every lane shape's y coordinates by 0.5 m.
    const std::string marker = "<lane ";
    std::string shifted;
    std::size_t last = 0;
    for (auto lane = text.find(marker); lane != std::string::npos;
         lane = text.find(marker, lane + 1)) {
        const auto open = text.find("shape=\"", lane);
        if (open == std::string::npos || open > text.find('>', lane))
            continue;
        const auto begin = open + 7, end = text.find('"', begin);
        shifted += text.substr(last, begin - last);
        std::istringstream pts(text.substr(begin, end - begin));
        std::string xy, out;
        while (pts >> xy) {
            const auto comma = xy.find(',');
            out += (out.empty() ? "" : " ") + xy.substr(0, comma) + "," +
                   std::to_string(std::stod(xy.substr(comma + 1)) + 0.5);
        }
        shifted += out;
        last = end;
    }
    shifted += text.substr(last);
    ASSERT_NE(shifted, text);
    std::ofstream(net, std::ios::trunc) << shifted;
    const FolderCheck c = check_interactive(folder);
    EXPECT_FALSE(c.ok);
    ASSERT_FALSE(c.problems.empty());
    EXPECT_NE(c.problems.front().find("off every lanelet's centre line"), std::string::npos)
        << c.problems.front();
    EXPECT_GT(c.max_centre_deviation_m, 0.4);
}

}  // namespace
}  // namespace frenetix::sim
