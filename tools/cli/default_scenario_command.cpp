#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "commands.hpp"

namespace frenetix::cli {

void add_default_scenario_command(CLI::App& app, Action& action) {
    auto out = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "default-scenario",
        "Write the embedded default scenario (" + std::string(scenario::kDefaultScenarioId) +
            ": a curved two-lane road, three cars, a parked car and a goal region) as "
            "CommonRoad 2020a XML. OUTPUT may be a file or an existing directory (then the file "
            "is named <benchmark ID>.xml). Prints the path written.");
    cmd->add_option("OUTPUT", *out, "output file or directory")->required();
    cmd->callback([&action, out] {
        action = [out] {
            std::filesystem::path path = *out;
            if (std::filesystem::is_directory(path)) {
                path /= std::string(scenario::kDefaultScenarioId) + ".xml";
            }
            scenario::write_scenario(scenario::make_default_scenario(), path);
            std::cout << path.string() << "\n";
            return kExitOk;
        };
    });
}

}  // namespace frenetix::cli
