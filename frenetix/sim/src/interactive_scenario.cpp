#include <cmath>
#include <stdexcept>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/interactive_scenario.hpp>

namespace frenetix::sim {

namespace fs = std::filesystem;

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
fs::path find_one(const fs::path& folder, const std::string& suffix) {
    fs::path found;
    for (const auto& e : fs::directory_iterator(folder)) {
        if (e.is_regular_file() && ends_with(e.path().filename().string(), suffix)) {
            if (!found.empty())
                throw std::invalid_argument(folder.string() + ": more than one *" + suffix);
            found = e.path();
        }
    }
    return found;
}
}  // namespace

bool is_interactive_folder(const fs::path& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        return false;
    bool cfg = false, cr = false;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const std::string n = e.path().filename().string();
        cfg = cfg || ends_with(n, ".sumo.cfg");
        cr = cr || ends_with(n, ".cr.xml");
    }
    return cfg && cr;
}

InteractiveScenario load_interactive(const fs::path& folder) {
    if (!fs::is_directory(folder))
        throw std::invalid_argument(folder.string() + ": not a folder");
    const fs::path cr = find_one(folder, ".cr.xml");
    const fs::path cfg = find_one(folder, ".sumo.cfg");
    const fs::path yaml = folder / "simulation_config.yaml";
    if (cr.empty())
        throw std::invalid_argument(folder.string() + ": no <id>.cr.xml");
    if (cfg.empty())
        throw std::invalid_argument(folder.string() + ": no <id>.sumo.cfg");
    if (!fs::exists(yaml))
        throw std::invalid_argument(folder.string() + ": no simulation_config.yaml");
    return {folder, cfg, scenario::read_scenario(cr),
            simulation_config_from(ConfigNode::load_file(yaml), yaml.string())};
}

SimulationConfig simulation_config_from(ConfigNode n, const std::string& origin) {
    // The strict reader, for errors naming the file and key; finish() is not called because the
    // file holds many more of the converter's fields than the co-simulation uses.
    SimulationConfig c;
    c.dt = n.real_in("dt", 1e-6, 10.0);
    c.presimulation_steps = n.integer("presimulation_steps");
    c.simulation_steps = n.integer("simulation_steps");
    c.random_seed = n.integer("random_seed");
    c.ego_length = n.real_in("ego_veh_length", 0.1, 100.0);
    c.ego_width = n.real_in("ego_veh_width", 0.1, 100.0);
    c.replay_obstacles = n.has("replay_cr_obstacles") && n.boolean("replay_cr_obstacles");
    if (n.has("handed_over")) {
        for (const double id : n.reals("handed_over")) {
            if (id != std::floor(id) || std::abs(id) > 2e9)
                throw ConfigError(origin + ": handed_over must list obstacle IDs (whole numbers)");
            c.handed_over.push_back(static_cast<int>(id));
        }
    }
    if (c.presimulation_steps < 0 || c.simulation_steps <= 0) {
        throw ConfigError(origin +
                          ": simulation_steps must be positive and presimulation_steps not "
                          "negative");
    }
    return c;
}

}  // namespace frenetix::sim
