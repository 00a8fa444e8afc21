// `frenetix simulate`: an interactive scenario, co-simulated with SUMO (the traffic reacts).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <frenetix/planner/plan_config.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/cosimulation.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/sumo_simulator.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "json.hpp"
#include "report.hpp"
#include "svg_render.hpp"

namespace frenetix::cli {

namespace {

sim::SumoOptions sumo_options(const sim::InteractiveScenario& is, int port, bool gui,
                              const std::filesystem::path& dir) {
    sim::SumoOptions o;
    o.config = is.sumo_config;
    o.port = port;
    o.seed = is.config.random_seed;
    o.dt = is.config.dt;
    o.presimulation_steps = is.config.presimulation_steps;
    o.gui = gui;
    o.log = dir / "sumo.log";
    if (const char* b = std::getenv("FRENETIX_SUMO_BINARY"))
        o.binary = b;  // tests point this at a missing or failing binary
    return o;
}

/// The co-simulation with SUMO; when SUMO never ran, the result of a run that failed at once
/// (the solution is the initial state alone) with SUMO's error.
sim::CosimResult run_with_sumo(const sim::InteractiveScenario& is, const sim::SumoOptions& o,
                               const planner::PlanConfig& cfg, std::string& error) {
    try {
        sim::SumoSimulator sumo(o);
        return sim::cosimulate(is.scenario, sumo, cfg.setup, is.config);
    } catch (const sim::SimulationError& e) {
        error = e.what();
    }
    struct Dead final : sim::TrafficSimulator {
        std::string why;
        void insert_ego(const sim::EgoPose&, double, double) override {
            throw sim::SimulationError(why);
        }
        void move_ego(const sim::EgoPose&) override {}
        void step() override {}
        std::vector<sim::VehicleState> vehicles() override { return {}; }
    } dead;
    dead.why = error;
    return sim::cosimulate(is.scenario, dead, cfg.setup, is.config);
}

/// plan's JSON line for the run, plus "simulated".
RunLine run_line(const sim::CosimResult& r, const Judgement& j, const std::string& error,
                 const std::filesystem::path& simulated_file) {
    RunLine line;
    line.benchmark_id = r.solution.benchmark_id();
    if (!error.empty())
        line.status = "simulation_error";
    else if (r.run.status != planner::RunStatus::goal_reached)
        line.status = planner::to_string(r.run.status);
    else
        line.status = verdict_status(j);
    line.message = error.empty() ? r.run.message : error;
    for (const auto& why : j.reasons)
        line.message += (line.message.empty() ? "" : "; ") + why;
    line.steps = r.run.states.size() - 1;
    line.add_counts(r.run);
    line.cycle_ms = r.step_ms;  // planning and the SUMO step
    line.time_limit_hit = r.run.status == planner::RunStatus::time_limit;
    line.extra = "\"simulated\": " + json_string(simulated_file.string());
    return line;
}

}  // namespace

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
            const sim::InteractiveScenario is = sim::load_interactive(*folder);
            const std::filesystem::path dir(*out);
            std::filesystem::create_directories(dir);
            std::string error;
            const sim::CosimResult r =
                run_with_sumo(is, sumo_options(is, *port, *gui, dir), cfg, error);
            if (error.empty())
                error = r.error;
            const std::string id = is.scenario.meta().benchmark_id;
            scenario::write_solution(r.solution, dir / r.solution.file_name());
            const auto simulated_file = dir / (id + "_simulated.xml");
            scenario::write_scenario(*r.simulated, simulated_file);
            const Judgement j =
                planner::judge(*r.simulated, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
            write_file_atomically(dir / (id + ".svg"),
                                  render_svg(*r.simulated, &r.solution, 0, cfg.vehicles));
            RunLine line = run_line(r, j, error, simulated_file);
            line.extra +=
                ", " + collision_json(*r.simulated, j, r.solution) + ", " + goal_miss_json(j);
            std::cout << run_json(line, j) << std::endl;
            if (!error.empty()) {
                std::cerr << "error: " << error << "\n";
                return kExitInputError;
            }
            return j.verdict.valid() ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
