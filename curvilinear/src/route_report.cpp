#include <stdexcept>
#include <variant>

#include <frenetix/curvilinear/route_report.hpp>

namespace frenetix::curvilinear {
namespace {

Vec2 centre_of(const scenario::Shape& shape) {
    if (const auto* r = std::get_if<scenario::Rectangle>(&shape))
        return r->center;
    if (const auto* c = std::get_if<scenario::Circle>(&shape))
        return c->center;
    Vec2 sum{};
    const auto& v = std::get<scenario::Polygon>(shape).vertices;
    for (const Vec2 p : v)
        sum += p;
    return (1.0 / static_cast<double>(v.size())) * sum;
}

bool inside(const CurvilinearFrame& f, Vec2 p) {
    return f.to_frenet(p).status == FrameStatus::ok;
}

}  // namespace

RouteReport analyze_route(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                          const RouteConfig& route_config, const ReferencePathConfig& path_config,
                          const FrameConfig& frame_config) {
    RouteReport r;
    r.planning_problem = p.id;
    r.route = plan_route(s, p, route_config);
    if (!r.route.found) {
        r.reason = r.route.reason;
        return r;
    }
    try {
        r.frame.emplace(build_reference_path(s, r.route, path_config, &r.line), frame_config);
    } catch (const std::invalid_argument& e) {
        r.reason = std::string("no reference path: ") + e.what();
        return r;
    }
    const CurvilinearFrame& f = *r.frame;
    r.reference_length_m = f.length();
    r.max_curvature = f.max_abs_kappa();
    r.max_curvature_rate = f.max_abs_dkappa();
    r.initial_in_domain = inside(f, p.initial_state.position);
    // Any one goal state suffices (as for the checker), so the goal is covered when one of the
    // goal states with a position is; goals without any position are trivially covered.
    bool any_position = false;
    r.goal_covered = false;
    const int last = r.route.lanelets.back();
    for (const auto& g : p.goal_states) {
        if (!g.position)
            continue;
        any_position = true;
        bool covered = true;
        for (const auto& shape : g.position->shapes)
            covered = covered && inside(f, centre_of(shape));
        for (const Vec2 pt : g.position->points)
            covered = covered && inside(f, pt);
        for (int id : g.position->lanelets) {
            if (id != last)
                continue;  // the route ends in one of them; that one must be covered
            for (const Vec2 c : s.find_lanelet(id)->center)
                covered = covered && inside(f, c);
        }
        r.goal_covered = r.goal_covered || covered;
    }
    r.goal_covered = r.goal_covered || !any_position;
    if (!r.initial_in_domain)
        r.reason = "the initial position is outside the frame's domain";
    else if (!r.goal_covered)
        r.reason = "the goal region is not inside the frame's domain";
    return r;
}

RouteReport analyze_route(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                          const RouteSettings& settings) {
    return analyze_route(s, p, settings.route, settings.reference_path, settings.frame);
}

}  // namespace frenetix::curvilinear
