#include <stdexcept>

#include <yaml-cpp/yaml.h>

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
    SimulationConfig c;
    try {
        const YAML::Node n = YAML::LoadFile(yaml.string());
        auto need = [&](const char* key) {
            if (!n[key])
                throw std::invalid_argument(yaml.string() + ": missing key '" + key + "'");
            return n[key];
        };
        c.dt = need("dt").as<double>();
        c.presimulation_steps = need("presimulation_steps").as<int>();
        c.simulation_steps = need("simulation_steps").as<int>();
        c.random_seed = need("random_seed").as<int>();
        c.ego_length = need("ego_veh_length").as<double>();
        c.ego_width = need("ego_veh_width").as<double>();
    } catch (const YAML::Exception& e) {
        throw std::invalid_argument(yaml.string() + ": " + e.what());
    }
    if (!(c.dt > 0.0) || c.presimulation_steps < 0 || c.simulation_steps <= 0 ||
        !(c.ego_length > 0.0) || !(c.ego_width > 0.0)) {
        throw std::invalid_argument(yaml.string() +
                                    ": dt, simulation_steps and the ego size must be positive, "
                                    "presimulation_steps not negative");
    }
    return {folder, cfg, scenario::read_scenario(cr), c};
}

}  // namespace frenetix::sim
