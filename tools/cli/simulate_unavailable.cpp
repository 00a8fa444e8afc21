// `frenetix simulate` in a build without SUMO (FRENETIX_WITH_SUMO=OFF): the command exists and
// says so, rather than being an unknown subcommand.
#include <stdexcept>
#include <string>

#include "commands.hpp"

namespace frenetix::cli {

void add_simulate_command(CLI::App& app, Action& action) {
    CLI::App* cmd = app.add_subcommand(
        "simulate",
        "Co-simulate an interactive scenario with SUMO (not in this build: frenetix "
        "was built without SUMO, FRENETIX_WITH_SUMO=OFF).");
    cmd->allow_extras();
    cmd->callback([&action] {
        action = []() -> int {
            throw std::runtime_error(
                "frenetix was built without SUMO (FRENETIX_WITH_SUMO=OFF): simulate is not "
                "available; rebuild with the sumo package installed");
        };
    });
}

}  // namespace frenetix::cli
