// `frenetix render`: an SVG of a scenario at one time step, optionally with a solution.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <frenetix/planner/plan_config.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/net_lanelets.hpp>

#include "commands.hpp"
#include "config_lookup.hpp"
#include "svg_render.hpp"

namespace frenetix::cli {

namespace {

BundleLine::Kind bundle_kind(planner::CandidateFate fate) {
    switch (fate) {
        case planner::CandidateFate::infeasible:
            return BundleLine::Kind::infeasible;
        case planner::CandidateFate::unchecked:
            return BundleLine::Kind::unchecked;
        case planner::CandidateFate::colliding:
            return BundleLine::Kind::collision;
        case planner::CandidateFate::off_road:
            return BundleLine::Kind::off_road;
        case planner::CandidateFate::valid:
            return BundleLine::Kind::valid;
    }
    return BundleLine::Kind::infeasible;
}

/// Replans the scenario (deterministic for a given configuration) up to the cycle at `step` of
/// the first planning problem and returns that cycle's candidates by the fate the planner gave
/// them (its selection's verdicts, tracking and road check included).
std::vector<BundleLine> candidate_bundle(const scenario::Scenario& s,
                                         const planner::PlanConfig& cfg, int step) {
    std::vector<BundleLine> bundle;
    bool found = false;
    const planner::CycleObserver observer = [&](int k, const planner::PlanningCycle& cycle,
                                                const planner::CycleResult& result) {
        if (k < step)
            return true;
        found = true;
        const planner::Evaluator& e = cycle.evaluator();
        const auto& ranking = e.result().ranking;
        const auto& fates = cycle.fates();
        // At most ~600 lines, evenly over the ranking, the cheapest always included.
        const std::size_t stride = std::max<std::size_t>(1, ranking.size() / 600);
        for (std::size_t r = 0; r < ranking.size(); r += stride) {
            const std::size_t c = ranking[r];
            BundleLine line;
            line.kind = c < fates.size() ? bundle_kind(fates[c]) : BundleLine::Kind::infeasible;
            for (std::size_t i = 0; i < e.steps(); ++i) {
                if (line.kind != BundleLine::Kind::infeasible) {
                    line.points.push_back({e.x(c)[i], e.y(c)[i]});
                    continue;
                }
                // Infeasible candidates were not converted past their failing point: convert
                // their Frenet states here.
                const auto f = e.frenet_at(c, i);
                Vec2 q{};
                if (cycle.frame().to_cartesian(f.s, f.d, q) != curvilinear::FrameStatus::ok)
                    break;
                line.points.push_back(q);
            }
            bundle.push_back(std::move(line));
        }
        if (!result.plan.empty()) {
            BundleLine chosen;
            chosen.kind = BundleLine::Kind::chosen;
            for (std::size_t i = 0; i < result.plan.size(); ++i)
                chosen.points.push_back({result.plan.x[i], result.plan.y[i]});
            bundle.push_back(std::move(chosen));
        }
        return false;
    };
    if (s.planning_problems().empty())
        throw std::invalid_argument(s.origin() + ": no planning problem to draw candidates for");
    const auto& p = s.planning_problems().front();
    const auto road = checks::DrivableArea::build(s, cfg.setup.planner.road);
    (void)planner::run_problem(s, p, cfg.setup, road,
                               planner::ground_truth_world(s, cfg.setup.planner.prediction),
                               observer);
    if (!found) {
        throw std::invalid_argument("no planning cycle at time step " + std::to_string(step) +
                                    " (the run ended before it, or the problem starts later)");
    }
    return bundle;
}

/// The SUMO lanes of `net` (when given) and the window `view` (when given; four finite numbers,
/// each minimum below its maximum).
RenderExtras render_extras(const std::string& net, const std::vector<double>& view) {
    RenderExtras extras;
    if (!view.empty()) {
        if (view.size() != 4 ||
            !std::all_of(view.begin(), view.end(), [](double v) { return std::isfinite(v); }) ||
            view[0] >= view[2] || view[1] >= view[3]) {
            throw std::invalid_argument(
                "--view needs MIN_X MIN_Y MAX_X MAX_Y, finite, each minimum below its maximum");
        }
        extras.view = Aabb{view[0], view[1], view[2], view[3]};
    }
    if (!net.empty()) {
        for (const auto& lane : sim::read_net(net).lanes)
            extras.net.push_back({lane.shape, lane.width, lane.internal});
    }
    return extras;
}

}  // namespace

void add_render_command(CLI::App& app, Action& action) {
    auto scenario_file = std::make_shared<std::string>();
    auto solution_file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto step = std::make_shared<int>(0);
    auto candidates = std::make_shared<bool>(false);
    auto config = std::make_shared<std::string>();
    auto net = std::make_shared<std::string>();
    auto view = std::make_shared<std::vector<double>>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Draw a scenario as SVG at time step K: lanelets (drivable grey, sidewalks and bicycle "
        "lanes sand), the goal regions, every obstacle at K with the path it still drives, the "
        "initial state, and, with a solution, the ego trajectory and the ego box at K. With "
        "--candidates, the planner is run (deterministically, with --config) up to its cycle at "
        "K and that cycle's sampled trajectories are drawn by what the planner made of them: "
        "kinematically infeasible grey, feasible but not checked green, colliding purple, "
        "off the road orange, chosen black. With --net, a SUMO network's lanes are drawn over the "
        "lanelets (outline and centre line; normal lanes blue, internal lanes magenta).");
    cmd->add_option("SCENARIO", *scenario_file, "CommonRoad scenario XML")->required();
    cmd->add_option("SOLUTION", *solution_file, "CommonRoad solution XML (optional)");
    cmd->add_option("--out", *out, "output SVG file")->required();
    cmd->add_option("--step", *step, "time step to draw")->capture_default_str();
    cmd->add_flag("--candidates", *candidates, "draw the candidate bundle of the cycle at K");
    cmd->add_option(
        "--config", *config,
        config_help("planner YAML (--candidates; vehicles/ beside it)", "planner.yaml"));
    cmd->add_option("--net", *net, "SUMO .net.xml whose lanes are drawn over the lanelets");
    cmd->add_option("--view", *view, "the world window drawn: MIN_X MIN_Y MAX_X MAX_Y")
        ->expected(4);
    cmd->callback(
        [&action, scenario_file, solution_file, out, step, candidates, config, net, view] {
            action = [scenario_file, solution_file, out, step, candidates, config, net, view] {
                if (*step < 0)
                    throw std::invalid_argument("--step must not be negative");
                const RenderExtras extras = render_extras(*net, *view);
                const auto s = scenario::read_scenario(*scenario_file);
                for (const auto& w : s.warnings())
                    std::cerr << "warning: " << w << "\n";
                std::optional<scenario::Solution> sol;
                if (!solution_file->empty())
                    sol = scenario::read_solution(*solution_file);
                const std::filesystem::path config_path = config_file(*config, "planner.yaml");
                std::vector<BundleLine> bundle;
                if (*candidates)
                    bundle = candidate_bundle(s, planner::load_plan_config(config_path, 0), *step);
                write_file_atomically(
                    *out, render_svg(s, sol ? &*sol : nullptr, *step,
                                     config_path.parent_path() / "vehicles", bundle, extras));
                std::cout << *out << "\n";
                return kExitOk;
            };
        });
}

}  // namespace frenetix::cli
