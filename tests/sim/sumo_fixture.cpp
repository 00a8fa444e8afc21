#include "sumo_fixture.hpp"

#include <fstream>
#include <stdexcept>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/settings.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix::test {

namespace fs = std::filesystem;

namespace {

void write(const fs::path& f, const std::string& text) {
    std::ofstream(f) << text;
}

scenario::Lanelet lane(int id, double y_right) {
    scenario::Lanelet l;
    l.id = id;
    for (int i = 0; i <= 100; ++i) {
        l.right.points.push_back({5.0 * i, y_right});
        l.left.points.push_back({5.0 * i, y_right + 3.2});
    }
    l.types = {scenario::LaneletType::highway};
    return l;
}

}  // namespace

fs::path write_sumo_fixture(const fs::path& dir, const SumoFixtureOptions& o) {
    const std::string id = "ZAM_SumoFixture-1_1_I-1";
    const fs::path folder = dir / id;
    fs::create_directories(folder);
    write(folder / "road.nod.xml",
          "<nodes>\n  <node id=\"a\" x=\"0\" y=\"0\"/>\n  <node id=\"b\" x=\"500\" y=\"0\"/>\n"
          "</nodes>\n");
    write(folder / "road.edg.xml", "<edges>\n  <edge id=\"e\" from=\"a\" to=\"b\" numLanes=\"" +
                                       std::to_string(o.lanes) +
                                       "\" speed=\"20\" "
                                       "spreadType=\"center\"/>\n</edges>\n");
    const fs::path net = folder / (id + ".net.xml");
    if (o.corrupt_network) {
        write(net, "<net version=\"1.9\"><edge id=\"e\"><lane id=\"e_0\" shape=\"broken\n");
    } else {
        const auto r =
            run_command("SUMO_HOME=/usr/share/sumo netconvert --node-files '" +
                        (folder / "road.nod.xml").string() + "' --edge-files '" +
                        (folder / "road.edg.xml").string() +
                        "' --offset.disable-normalization true -o '" + net.string() + "'");
        if (r.exit_code != 0)
            throw std::runtime_error("netconvert failed: " + r.err);
    }
    std::string routes =
        "<routes>\n  <vType id=\"car\" length=\"4.5\" width=\"1.8\" accel=\"2.6\" decel=\"4.5\" "
        "sigma=\"0\" maxSpeed=\"20\"/>\n  <route id=\"r\" edges=\"e\"/>\n";
    if (o.ego_in_routes) {  // first: SUMO wants departures sorted
        routes +=
            "  <vehicle id=\"ego\" type=\"car\" route=\"r\" depart=\"0\" departSpeed=\"5\"/>\n";
    }
    if (o.traffic) {
        routes +=
            "  <flow id=\"right\" type=\"car\" route=\"r\" begin=\"0\" end=\"60\" period=\"4\" "
            "departLane=\"0\" departSpeed=\"max\"/>\n"
            "  <flow id=\"left\" type=\"car\" route=\"r\" begin=\"1\" end=\"60\" period=\"5\" "
            "departLane=\"1\" departSpeed=\"max\"/>\n";
    } else {
        routes +=
            "  <vehicle id=\"follower\" type=\"car\" route=\"r\" depart=\"0\" departLane=\"0\" "
            "departPos=\"" +
            std::to_string(o.ego_x - 40.0) + "\" departSpeed=\"15\"/>\n";
    }
    routes += "</routes>\n";
    write(folder / (id + ".vehicle.rou.xml"), routes);
    write(folder / (id + ".sumo.cfg"),
          "<configuration>\n  <input>\n    <net-file value=\"" + id +
              ".net.xml\"/>\n"
              "    <route-files value=\"" +
              id +
              ".vehicle.rou.xml\"/>\n  </input>\n"
              "  <time>\n    <begin value=\"0\"/>\n    <step-length value=\"0.1\"/>\n  </time>\n"
              "  <processing>\n    <time-to-teleport value=\"-1\"/>\n"
              "    <collision.action value=\"warn\"/>\n  </processing>\n</configuration>\n");
    write(folder / "simulation_config.yaml",
          "dt: 0.1\npresimulation_steps: " + std::to_string(o.presimulation_steps) +
              "\nsimulation_steps: " + std::to_string(o.simulation_steps) +
              "\nrandom_seed: 7\nego_veh_length: 4.5\nego_veh_width: 1.8\n"
              "scenario_name: " +
              id + "\n");
    // The CommonRoad twin.
    scenario::ScenarioData d;
    d.meta.benchmark_id = id;
    d.meta.format_version = scenario::FormatVersion::v2020a;
    d.meta.dt = 0.1;
    d.meta.author = "frenetix tests";
    d.meta.affiliation = "frenetix project";
    d.meta.source = "written by tests/sim/sumo_fixture.cpp";
    d.meta.date = "2026-12-14";
    if (o.lanes == 1) {
        d.lanelets = {lane(1, -1.6)};
    } else {
        d.lanelets = {lane(1, -3.2), lane(2, 0.0)};
        d.lanelets[0].adjacent_left = scenario::Adjacent{2, scenario::DrivingDirection::same};
        d.lanelets[1].adjacent_right = scenario::Adjacent{1, scenario::DrivingDirection::same};
    }
    scenario::PlanningProblem p;
    p.id = 100;
    p.initial_state.position = {o.ego_x, o.ego_y};
    p.initial_state.orientation = scenario::RealRange::of(0.0);
    p.initial_state.velocity = scenario::RealRange::of(15.0);
    p.initial_state.time = scenario::StepRange::of(0);
    p.initial_state.yaw_rate = scenario::RealRange::of(0.0);
    p.initial_state.slip_angle = scenario::RealRange::of(0.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, o.simulation_steps);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{40.0, 6.4, {400.0, 0.0}, 0.0}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    scenario::write_scenario(scenario::Scenario::create(std::move(d)), folder / (id + ".cr.xml"));
    return folder;
}

planner::PlannerSetup shipped_setup() {
    const std::string configs = FRENETIX_TEST_CONFIG_DIR;
    planner::PlannerSetup s;
    s.planner = planner::load_planner_settings(configs + "/planner.yaml");
    s.route = curvilinear::load_route_settings(configs + "/route.yaml");
    s.vehicle = load_vehicle(configs + "/vehicles", 1);
    return s;
}

}  // namespace frenetix::test
