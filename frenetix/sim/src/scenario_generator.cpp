// Generated interactive scenarios: the template's draft written as a CommonRoad interactive
// folder (netconvert builds the SUMO network from the plain XML), and the checks a generated
// folder passes before it is used.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/scenario_generator.hpp>

#include "generator_draw.hpp"

namespace frenetix::sim {

namespace fs = std::filesystem;

std::string_view to_string(ScenarioTemplate t) {
    switch (t) {
        case ScenarioTemplate::highway:
            return "highway";
        case ScenarioTemplate::overtake:
            return "overtake";
    }
    return "?";
}

std::optional<ScenarioTemplate> template_named(std::string_view name) {
    if (name == "highway")
        return ScenarioTemplate::highway;
    if (name == "overtake")
        return ScenarioTemplate::overtake;
    return std::nullopt;
}

std::string generated_id(ScenarioTemplate t, std::uint64_t seed) {
    std::string name(to_string(t));
    name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    return "ZAM_" + name + "-" + std::to_string(seed) + "_1_I-1";
}

ScenarioDraft draft_scenario(ScenarioTemplate t, std::uint64_t seed) {
    return draft_carriageway(t, seed);
}

namespace {

/// Runs a tool to its end with stdout and stderr into `log`; its exit status (-1: a signal).
int run_tool(const std::vector<std::string>& argv, const fs::path& log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw std::runtime_error(log.string() + ": cannot be written");
    SpawnRequest r;
    r.argv = argv;
    r.search_path = true;
    r.stdout_fd = r.stderr_fd = fd;
    pid_t pid = -1;
    try {
        pid = spawn_process(r);
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string sumo_config(const std::string& id) {
    return "<?xml version=\"1.0\" ?>\n<configuration>\n  <input>\n    <net-file value=\"" + id +
           ".net.xml\"/>\n    <route-files value=\"" + id +
           ".vehicle.rou.xml\"/>\n  </input>\n  <time>\n    <begin value=\"0\"/>\n    "
           "<step-length value=\"0.1\"/>\n  </time>\n  <report>\n    <verbose value=\"false\"/>\n"
           "    <no-step-log value=\"true\"/>\n    <no-warnings value=\"true\"/>\n  </report>\n"
           "  <processing>\n    <lateral-resolution value=\"1.0\"/>\n    <max-depart-delay "
           "value=\"5\"/>\n    <time-to-teleport value=\"-1\"/>\n    <collision.mingap-factor "
           "value=\"1\"/>\n    <collision.check-junctions value=\"false\"/>\n    "
           "<collision.action value=\"none\"/>\n  </processing>\n</configuration>\n";
}

std::string simulation_yaml(const ScenarioDraft& d) {
    return "# Written by frenetix make-interactive for " + d.id +
           " (the fields frenetix simulate reads, named as in CommonRoad's simulation_config.p).\n"
           "dt: " +
           std::to_string(d.dt) +
           "\npresimulation_steps: " + std::to_string(d.presimulation_steps) +
           "\nsimulation_steps: " + std::to_string(d.simulation_steps) +
           "\nrandom_seed: " + std::to_string(d.seed % 100000) +
           "\nego_veh_length: 4.508\nego_veh_width: 1.61\nscenario_name: " + d.id + "\n";
}

}  // namespace

namespace {

/// A vehicle of SUMO's floating-car output at one time.
struct FcdVehicle {
    std::string id, lane;
    double pos = 0.0, speed = 0.0;
};

/// The vehicles at the last time step of an --fcd-output file.
std::vector<FcdVehicle> last_fcd_step(const fs::path& fcd) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(fcd.c_str()) != tinyxml2::XML_SUCCESS)
        throw std::runtime_error(fcd.string() + ": SUMO wrote no readable floating-car output");
    const auto* root = doc.FirstChildElement("fcd-export");
    const tinyxml2::XMLElement* last = nullptr;
    for (const auto* t = root ? root->FirstChildElement("timestep") : nullptr; t;
         t = t->NextSiblingElement("timestep"))
        last = t;
    std::vector<FcdVehicle> out;
    for (const auto* v = last ? last->FirstChildElement("vehicle") : nullptr; v;
         v = v->NextSiblingElement("vehicle")) {
        out.push_back({v->Attribute("id") ? v->Attribute("id") : "",
                       v->Attribute("lane") ? v->Attribute("lane") : "", v->DoubleAttribute("pos"),
                       v->DoubleAttribute("speed")});
    }
    return out;
}

/// Vehicles too close to where the ego enters: behind it in its lane within 2 s at their speed
/// plus 8 m (they could not brake for it), or level with it (front within 8 m of its box) in
/// its lane or a neighbouring one. SUMO's pos is a vehicle's front.
std::vector<std::string> in_the_way(const ScenarioDraft& d, const std::vector<FcdVehicle>& vs) {
    constexpr double kEgoHalf = 2.5;
    std::vector<std::string> ids;
    for (const auto& v : vs) {
        const double s = d.ego_lane_pos_m;
        const bool own = v.lane == d.ego_lane;
        const bool beside = std::find(d.neighbour_lanes.begin(), d.neighbour_lanes.end(), v.lane) !=
                            d.neighbour_lanes.end();
        const double behind = own ? 2.0 * v.speed + 8.0 : 8.0;
        if ((own || beside) && v.pos > s - kEgoHalf - behind && v.pos < s + kEgoHalf + 8.0 + 12.0)
            ids.push_back(v.id);
    }
    return ids;
}

/// The routes without the given vehicles.
std::string without(std::string routes, const std::vector<std::string>& ids) {
    for (const auto& id : ids) {
        const std::string key = "<vehicle id=\"" + id + "\"";
        const auto at = routes.find(key);
        if (at == std::string::npos)
            continue;
        const auto line_start = routes.rfind('\n', at);
        const auto line_end = routes.find('\n', at);
        routes.erase(line_start + 1, line_end - line_start);
    }
    return routes;
}

}  // namespace

fs::path write_interactive(const ScenarioDraft& d, const fs::path& out,
                           const std::string& netconvert, const std::string& sumo) {
    const fs::path folder = out / d.id;
    fs::create_directories(folder);
    const fs::path plain = folder / ".plain";
    fs::create_directories(plain);
    write_file_atomically(plain / "road.nod.xml", d.nodes_xml);
    write_file_atomically(plain / "road.edg.xml", d.edges_xml);
    const fs::path net = folder / (d.id + ".net.xml");
    const int rc =
        run_tool({netconvert, "--node-files", (plain / "road.nod.xml").string(), "--edge-files",
                  (plain / "road.edg.xml").string(), "--output-file", net.string(),
                  "--offset.disable-normalization", "true", "--no-turnarounds", "true"},
                 plain / "netconvert.log");
    if (rc != 0 || !fs::exists(net)) {
        throw std::runtime_error(d.id + ": netconvert failed (exit " + std::to_string(rc) +
                                 "): " + read_text(plain / "netconvert.log"));
    }
    scenario::write_scenario(d.scenario.value(), folder / (d.id + ".cr.xml"));
    write_file_atomically(folder / (d.id + ".sumo.cfg"), sumo_config(d.id));
    // Clear the ego's entry: SUMO to the end of the presimulation, the vehicles in the way out.
    std::string routes = d.routes_xml;
    const fs::path rou = folder / (d.id + ".vehicle.rou.xml"), fcd = plain / "fcd.xml";
    for (int round = 0;; ++round) {
        write_file_atomically(rou, routes);
        const int src =
            run_tool({sumo, "-c", (folder / (d.id + ".sumo.cfg")).string(), "--end",
                      std::to_string(d.presimulation_steps * d.dt), "--fcd-output", fcd.string(),
                      "--no-step-log", "true", "--seed", std::to_string(d.seed % 100000)},
                     plain / "sumo.log");
        if (src != 0)
            throw std::runtime_error(d.id + ": sumo failed over the presimulation (exit " +
                                     std::to_string(src) + "): " + read_text(plain / "sumo.log"));
        const auto ids = in_the_way(d, last_fcd_step(fcd));
        if (ids.empty() || round == 6)
            break;
        routes = without(routes, ids);
    }
    fs::remove_all(plain);
    write_file_atomically(folder / "simulation_config.yaml", simulation_yaml(d));
    return folder;
}

namespace {

/// The shapes of SUMO's normal lanes (internal ones, ids starting with ':', skipped).
std::vector<std::pair<std::string, std::vector<Vec2>>> lane_shapes(const fs::path& net) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(net.c_str()) != tinyxml2::XML_SUCCESS)
        throw std::runtime_error(net.string() + ": not readable XML");
    std::vector<std::pair<std::string, std::vector<Vec2>>> lanes;
    const auto* root = doc.FirstChildElement("net");
    for (const auto* e = root ? root->FirstChildElement("edge") : nullptr; e;
         e = e->NextSiblingElement("edge")) {
        const char* id = e->Attribute("id");
        if (id == nullptr || id[0] == ':')
            continue;
        for (const auto* l = e->FirstChildElement("lane"); l; l = l->NextSiblingElement("lane")) {
            std::vector<Vec2> pts;
            std::istringstream shape(l->Attribute("shape") ? l->Attribute("shape") : "");
            std::string xy;
            while (shape >> xy) {
                const auto comma = xy.find(',');
                pts.push_back({std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1))});
            }
            lanes.emplace_back(l->Attribute("id") ? l->Attribute("id") : "?", std::move(pts));
        }
    }
    return lanes;
}

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& line) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], ab = line[i + 1] - a;
        const double len2 = dot(ab, ab);
        const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const Vec2 q = a + t * ab;
        best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
    }
    return best;
}

/// The whole number after `name="` in SUMO's statistics XML, or -1.
int statistic(const std::string& text, const std::string& name) {
    const std::string key = name + "=\"";
    const auto at = text.find(key);
    if (at == std::string::npos)
        return -1;
    std::size_t i = at + key.size();
    int value = 0;
    bool digits = false;
    for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
        value = value * 10 + (text[i] - '0');
        digits = true;
    }
    return digits && i < text.size() && text[i] == '"' ? value : -1;
}

}  // namespace

FolderCheck check_interactive(const fs::path& folder, double tolerance_m, const std::string& sumo) {
    FolderCheck c;
    auto problem = [&c](std::string what) { c.problems.push_back(std::move(what)); };
    std::optional<InteractiveScenario> loaded;
    try {
        loaded = load_interactive(folder);  // the reader and validator, simulation_config.yaml
    } catch (const std::exception& e) {
        problem(e.what());
        return c;
    }
    const InteractiveScenario& in = *loaded;
    const std::string id = in.scenario.meta().benchmark_id;
    // Every SUMO lane on the centre line of one lanelet.
    for (const auto& [lane, shape] : lane_shapes(folder / (id + ".net.xml"))) {
        double best = 1e300;
        for (const auto& l : in.scenario.lanelets()) {
            double worst = 0.0;
            for (const Vec2& p : shape)
                worst = std::max(worst, distance_to_polyline(p, l.center));
            best = std::min(best, worst);
        }
        c.max_centre_deviation_m = std::max(c.max_centre_deviation_m, best);
        if (best > tolerance_m)
            problem("SUMO lane " + lane + " is " + std::to_string(best) +
                    " m off every lanelet's centre line");
    }
    // SUMO over the whole scenario, with teleports on (after 60 s stuck) to reveal a deadlock.
    const double end = (in.config.presimulation_steps + in.config.simulation_steps) * in.config.dt;
    const fs::path stats = folder / ".sumo_statistics.xml", log = folder / ".sumo_check.log";
    const int rc =
        run_tool({sumo, "-c", in.sumo_config.string(), "--end", std::to_string(end),
                  "--time-to-teleport", "60", "--statistic-output", stats.string(), "--no-step-log",
                  "true", "--seed", std::to_string(in.config.random_seed)},
                 log);
    const std::string text = read_text(stats), messages = read_text(log);
    fs::remove(stats);
    fs::remove(log);
    if (rc != 0) {
        problem("sumo failed (exit " + std::to_string(rc) + "): " + messages.substr(0, 400));
    } else {
        c.inserted = statistic(text, "inserted");
        c.teleports = statistic(text, "<teleports total");
        if (c.inserted <= 0)
            problem("SUMO inserted no vehicle");
        if (c.teleports != 0)
            problem("SUMO teleported " + std::to_string(c.teleports) + " vehicles (a jam)");
    }
    c.ok = c.problems.empty();
    return c;
}

}  // namespace frenetix::sim
