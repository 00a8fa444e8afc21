// `frenetix render`: an SVG of a scenario at one time step, optionally with a solution.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "commands.hpp"
#include "svg_render.hpp"

namespace frenetix::cli {

void add_render_command(CLI::App& app, Action& action) {
    auto scenario_file = std::make_shared<std::string>();
    auto solution_file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto step = std::make_shared<int>(0);
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Draw a scenario as SVG at time step K: lanelets (drivable grey, sidewalks and bicycle "
        "lanes sand), the goal regions, every obstacle at K with the path it still drives, the "
        "initial state, and, with a solution, the ego trajectory and the ego box at K.");
    cmd->add_option("SCENARIO", *scenario_file, "CommonRoad scenario XML")->required();
    cmd->add_option("SOLUTION", *solution_file, "CommonRoad solution XML (optional)");
    cmd->add_option("--out", *out, "output SVG file")->required();
    cmd->add_option("--step", *step, "time step to draw")->capture_default_str();
    cmd->callback([&action, scenario_file, solution_file, out, step] {
        action = [scenario_file, solution_file, out, step] {
            if (*step < 0)
                throw std::invalid_argument("--step must not be negative");
            const auto s = scenario::read_scenario(*scenario_file);
            for (const auto& w : s.warnings())
                std::cerr << "warning: " << w << "\n";
            std::optional<scenario::Solution> sol;
            if (!solution_file->empty())
                sol = scenario::read_solution(*solution_file);
            write_file_atomically(
                *out, render_svg(s, sol ? &*sol : nullptr, *step, FRENETIX_CONFIG_DIR "/vehicles"));
            std::cout << *out << "\n";
            return kExitOk;
        };
    });
}

}  // namespace frenetix::cli
