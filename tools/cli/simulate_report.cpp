// `frenetix simulate`'s work, shared by the command and the Python module.
#include "simulate_report.hpp"

#include <cstdlib>

#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/cosimulation.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/sumo_simulator.hpp>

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

SimulateOutcome simulate_folder(const std::filesystem::path& folder,
                                const std::filesystem::path& out, const planner::PlanConfig& cfg,
                                int port, bool gui) {
    const sim::InteractiveScenario is = sim::load_interactive(folder);
    std::filesystem::create_directories(out);
    SimulateOutcome o;
    const sim::CosimResult r = run_with_sumo(is, sumo_options(is, port, gui, out), cfg, o.error);
    if (o.error.empty())
        o.error = r.error;
    const std::string id = is.scenario.meta().benchmark_id;
    scenario::write_solution(r.solution, out / r.solution.file_name());
    o.simulated = out / (id + "_simulated.xml");
    scenario::write_scenario(*r.simulated, o.simulated);
    const Judgement j =
        planner::judge(*r.simulated, r.solution, cfg.vehicles, cfg.checker_road, cfg.tr1);
    write_file_atomically(out / (id + ".svg"),
                          render_svg(*r.simulated, &r.solution, 0, cfg.vehicles));
    RunLine line = run_line(r, j, o.error, o.simulated);
    line.extra += ", " + collision_json(*r.simulated, j, r.solution) + ", " + goal_miss_json(j);
    o.json = run_json(line, j);
    o.valid = j.verdict.valid();
    o.solution = r.solution;
    return o;
}

}  // namespace frenetix::cli
