// `frenetix reach`: whether the vehicle's box can get from the initial state into the goal
// region on the road at all, ignoring time and traffic (checks::reach_by_arcs). Tells a goal no
// forward path reaches (CHN_Sha-12's corner for vehicle 1) from one the planner missed.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <frenetix/checks/box_reach.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>
#include <frenetix/scenario/shape.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "check_report.hpp"
#include "commands.hpp"
#include "config_lookup.hpp"
#include "json.hpp"

namespace frenetix::cli {

namespace {

/// A query at a pose that meets goal state `g` in time and speed: its first time step, the
/// middle of its speed interval (a path has neither).
checks::GoalQuery at_goal(const scenario::GoalState& g, Vec2 centre, double heading) {
    checks::GoalQuery q{centre, heading, 0.0, g.time.start};
    if (g.velocity)
        q.velocity = 0.5 * (g.velocity->start + g.velocity->end);
    return q;
}

/// The bounding box of every goal position of the problem (none: some goal state is anywhere).
std::optional<Aabb> goal_bounds(const scenario::Scenario& s, const scenario::PlanningProblem& pp) {
    std::optional<Aabb> box;
    auto grow = [&](const Aabb& b) {
        box = box ? Aabb{std::min(box->min_x, b.min_x), std::min(box->min_y, b.min_y),
                         std::max(box->max_x, b.max_x), std::max(box->max_y, b.max_y)}
                  : b;
    };
    for (const auto& g : pp.goal_states) {
        if (!g.position)
            return std::nullopt;
        for (const auto& shape : g.position->shapes)
            grow(scenario::bounds_in_frame(shape, 0.0));
        for (const Vec2 p : g.position->points)
            grow({p.x, p.y, p.x, p.y});
        for (const int id : g.position->lanelets) {
            if (const auto* l = s.find_lanelet(id)) {
                for (const Vec2 p : curvilinear::lanelet_polygon(*l))
                    grow({p.x, p.y, p.x, p.y});
            }
        }
    }
    return box;
}

struct ReachOptions {
    bool reverse = false;
    int vehicle_type = 1;
    std::size_t max_poses = 5'000'000;
};

std::string reach_json(int problem, const checks::ReachResult& r, bool reverse) {
    double length = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i)
        length += std::hypot(r.path[i].rear.x - r.path[i - 1].rear.x,
                             r.path[i].rear.y - r.path[i - 1].rear.y);
    std::ostringstream os;
    os << "{\"planning_problem\": " << problem << ", \"reverse\": " << (reverse ? "true" : "false")
       << ", \"reached\": " << (r.path.empty() ? "false" : "true")
       << ", \"complete\": " << (r.complete ? "true" : "false") << ", \"poses\": " << r.poses
       << ", \"path_m\": " << json_number(length) << "}";
    return os.str();
}

int run_reach(const std::string& file, const std::string& config, const ReachOptions& o) {
    const CheckerConfig cfg = load_checker_config(config_file(config, "checker.yaml"));
    const VehicleParameters p = load_vehicle(cfg.vehicles, o.vehicle_type);
    const auto s = scenario::read_scenario(file);
    for (const auto& w : s.warnings())
        std::cerr << "warning: " << w << "\n";
    const checks::DrivableArea road = checks::DrivableArea::build(s, cfg.road);
    checks::ReachSearch search;
    search.reverse = o.reverse;
    search.max_poses = o.max_poses;
    bool all = true;
    for (const auto& pp : s.planning_problems()) {
        const checks::PreparedGoal goal(pp, s);
        const double h = pp.initial_state.orientation.start;
        const Vec2 rear = pp.initial_state.position - p.b_r * Vec2{std::cos(h), std::sin(h)};
        const checks::ReachPose start{rear, h};
        const auto r = checks::reach_by_arcs(
            road, p, {&start, 1},
            [&](Vec2 c, double heading) {
                return std::any_of(
                    pp.goal_states.begin(), pp.goal_states.end(),
                    [&](const auto& g) { return goal.reached(at_goal(g, c, heading)); });
            },
            [](const checks::ReachPose&) { return true; }, search,
            [box = goal_bounds(s, pp)](Vec2 c) {
                if (!box)
                    return 0.0;
                return std::hypot(std::max({box->min_x - c.x, 0.0, c.x - box->max_x}),
                                  std::max({box->min_y - c.y, 0.0, c.y - box->max_y}));
            });
        all = all && !r.path.empty();
        std::cout << reach_json(pp.id, r, o.reverse) << "\n";
    }
    return all ? kExitOk : kExitFailure;
}

}  // namespace

void add_reach_command(CLI::App& app, Action& action) {
    auto file = std::make_shared<std::string>();
    auto config = std::make_shared<std::string>();
    auto o = std::make_shared<ReachOptions>();
    CLI::App* cmd = app.add_subcommand(
        "reach",
        "Whether the vehicle's box can drive from each planning problem's initial state into its "
        "goal region with the goal's heading on the road at all, ignoring time, speed and "
        "traffic: a best-first search (nearest the goal first) over "
        "0.1 m arcs at 11 curvatures up to the steering limit, stopping allowed between them (so "
        "the steering rate never binds), every arc's end box inside the road as the checker "
        "judges it. One JSON object per planning problem (one per line):\n"
        "  {\"planning_problem\", \"reverse\", \"reached\", \"complete\", \"poses\", \"path_m\"}\n"
        "reached false with complete true: no path at this resolution (0.1 m, 0.02 rad cells); "
        "complete false: --max-poses ran out first. path_m: the rear axle's path.\n"
        "Exit 0 when every goal is reached, 1 otherwise, 2 on input error.");
    cmd->add_option("SCENARIO", *file, "CommonRoad scenario XML file")->required();
    cmd->add_option("--config", *config,
                    config_help("YAML with the road section; vehicles/ beside it", "checker.yaml"));
    cmd->add_flag("--reverse", o->reverse, "arcs backwards too");
    cmd->add_option("--vehicle", o->vehicle_type, "vehicle type (1, 2, 3)")
        ->check(CLI::Range(1, 3));
    cmd->add_option("--max-poses", o->max_poses, "poses the search may keep (work, not time)")
        ->check(CLI::PositiveNumber);
    cmd->callback([&action, file, config, o] {
        action = [file, config, o] { return run_reach(*file, *config, *o); };
    });
}

}  // namespace frenetix::cli
