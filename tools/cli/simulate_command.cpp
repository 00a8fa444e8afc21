// `frenetix simulate`: an interactive scenario, co-simulated with SUMO (the traffic reacts).
#include <iostream>
#include <memory>
#include <string>

#include <frenetix/planner/plan_config.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "simulate_report.hpp"

namespace frenetix::cli {

void add_simulate_command(CLI::App& app, Action& action) {
    auto folder = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    auto port = std::make_shared<int>(0);
    auto gui = std::make_shared<bool>(false);
    auto threads = std::make_shared<int>(0);
    CLI::App* cmd = app.add_subcommand(
        "simulate",
        "Co-simulate an interactive scenario folder (<id>.cr.xml, <id>.sumo.cfg, .net.xml, "
        ".rou.xml, simulation_config.yaml) with SUMO: SUMO runs the presimulation, the ego is "
        "inserted at the planning problem's initial state, and every step the planner plans from "
        "SUMO's vehicles (predicted along their lanes and every fork, prediction.along_lanes; "
        "else at constant velocity / turn rate), the KS ego executes one "
        "step, is moved in SUMO (moveToXY) and SUMO advances; the traffic reacts to the ego. "
        "Writes DIR/solution_<benchmark_id>.xml, DIR/<id>_simulated.xml (the lanelets, the "
        "planning "
        "problem and every SUMO vehicle's trajectory: judge the solution against it with "
        "`frenetix check`), DIR/<id>.svg and DIR/sumo.log, and prints the JSON line of `plan` "
        "plus \"simulated\". Exit 0 valid, 1 not valid, 2 on input error or a SUMO failure "
        "(SUMO missing or dying, port taken, malformed network; the states so far are written).");
    cmd->add_option("FOLDER", *folder, "interactive scenario folder")->required();
    cmd->add_option("--out", *out, "output folder (created)")->required();
    cmd->add_option("--config", *config,
                    config_help("planner YAML (route.yaml etc. from its folder)", "planner.yaml"));
    cmd->add_option("--sumo-port", *port, "TraCI port (default: a free loopback port)");
    cmd->add_flag("--gui", *gui, "run sumo-gui instead of sumo");
    cmd->add_option("--threads", *threads, "evaluator threads (default: the config's)");
    cmd->callback([&action, folder, out, config, port, gui, threads] {
        action = [folder, out, config, port, gui, threads] {
            const planner::PlanConfig cfg =
                planner::load_plan_config(config_file(*config, "planner.yaml"), *threads);
            const SimulateOutcome r = simulate_folder(*folder, *out, cfg, *port, *gui);
            std::cout << r.json << std::endl;
            if (!r.error.empty()) {
                std::cerr << "error: " << r.error << "\n";
                return kExitInputError;
            }
            return r.valid ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
