#include <algorithm>
#include <cmath>
#include <limits>

#include <frenetix/checks/goal.hpp>
#include <frenetix/planner/goal_aim.hpp>

namespace frenetix::planner {

namespace {

// The goal region alone: a state at the goal's first time step anywhere inside it.
bool in_region(const scenario::Scenario& s, const scenario::GoalState& g, Vec2 p) {
    scenario::GoalState only = g;
    only.orientation.reset();
    only.velocity.reset();
    return checks::is_goal_reached({p, 0.0, 0.0, g.time.start}, only, s);
}

void extend(double& lo, double& hi, double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
}

}  // namespace

GoalAim make_goal_aim(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                      const curvilinear::CurvilinearFrame& frame) {
    GoalAim aim;
    if (p.goal_states.empty())
        return aim;
    const scenario::GoalState* g = &p.goal_states.front();
    for (const auto& candidate : p.goal_states) {
        if (candidate.position && !candidate.position->empty()) {
            g = &candidate;
            break;
        }
    }
    aim.t_lo = g->time.start;
    aim.t_hi = g->time.end;
    aim.velocity = g->velocity;
    if (!g->position || g->position->empty())
        return aim;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const auto sv = frame.s();
    for (std::size_t i = 0; i < frame.size(); ++i) {
        if (in_region(s, *g, {frame.x()[i], frame.y()[i]}))
            extend(lo, hi, sv[i]);
    }
    if (lo > hi) {
        // The reference never runs through the region: use the projections of its points.
        std::vector<Vec2> pts = g->position->points;
        for (const auto& shape : g->position->shapes) {
            if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
                pts.push_back(r->center);
            } else if (const auto* c = std::get_if<scenario::Circle>(&shape)) {
                pts.push_back(c->center);
            } else if (const auto* poly = std::get_if<scenario::Polygon>(&shape)) {
                pts.insert(pts.end(), poly->vertices.begin(), poly->vertices.end());
            }
        }
        for (int id : g->position->lanelets) {
            if (const auto* l = s.find_lanelet(id))
                pts.insert(pts.end(), l->center.begin(), l->center.end());
        }
        for (Vec2 q : pts) {
            const auto f = frame.to_frenet(q);
            if (f.status == curvilinear::FrameStatus::ok)
                extend(lo, hi, f.s);
        }
    }
    if (lo <= hi) {
        aim.has_position = true;
        aim.s_lo = lo;
        aim.s_hi = hi;
    }
    return aim;
}

namespace {
double time_margin(const GoalAim& aim, double dt, const LoopConfig& c) {
    return std::min(c.goal_time_margin_s, 0.25 * (aim.t_hi - aim.t_lo) * dt);
}
double position_margin(const GoalAim& aim, const LoopConfig& c) {
    return std::min(c.goal_position_margin_m, 0.25 * (aim.s_hi - aim.s_lo));
}
}  // namespace

costs::GoalWindow goal_window(const GoalAim& aim, int step, double dt, double b_r,
                              const LoopConfig& c) {
    costs::GoalWindow w;
    if (!aim.has_position)
        return w;
    const double tm = time_margin(aim, dt, c);
    const double sm = position_margin(aim, c);
    w.s_lo = aim.s_lo + sm - b_r;
    w.s_hi = aim.s_hi - sm - b_r;
    w.t_early = (aim.t_lo - step) * dt + tm;
    w.t_late = (aim.t_hi - step) * dt - tm;
    return w;
}

double desired_speed(const GoalAim& aim, double s, double v, int step, double dt, double v_cap,
                     double horizon_s, const LoopConfig& c) {
    constexpr double kUnbounded = 1e3;
    double lo = 0.0, hi = kUnbounded;
    bool near_goal = true;
    if (aim.has_position) {
        // Margins shrink with short intervals and small regions (a quarter of each at most).
        const double tm = time_margin(aim, dt, c);
        const double sm = position_margin(aim, c);
        const double enter = aim.s_lo + sm - s;  // to be covered by t_hi - tm
        const double leave = aim.s_hi - sm - s;  // not to be exceeded before t_lo + tm
        const double t_late = (aim.t_hi - step) * dt - tm;
        const double t_early = (aim.t_lo - step) * dt + tm;
        if (enter > 0.0)
            lo = t_late > 0.0 ? enter / t_late : kUnbounded;
        if (t_early > 0.0)
            hi = std::max(0.0, leave) / t_early;
        // Near enough to start matching the goal's velocity interval: within a horizon's
        // driving plus the distance a comfortable 1.5 m/s^2 needs for the speed change.
        double change = 0.0;
        if (aim.velocity) {
            const double dv = std::max({0.0, aim.velocity->start - v, v - aim.velocity->end});
            change = dv * (v + 0.5 * dv) / 1.5;
        }
        near_goal = enter < std::max(v, 1.0) * horizon_s + 10.0 + change;
    }
    // The speed closest to approach_speed_factor x the current one that meets both deadlines
    // (the planner cannot change speed instantly; replanning every cycle corrects the lag), the
    // speed limit unless the deadline needs more. A factor below 1 slows the ego as far as the
    // deadline allows (for a goal without position: as long as the run lasts): TR1's distance
    // term integrates exp(-0.2 gap) over the run, and a slower ego keeps larger gaps.
    const double wish = c.approach_speed_factor * v;
    double target = lo <= hi ? std::clamp(wish, lo, hi) : 0.5 * (lo + hi);
    target = std::min(target, std::max(v_cap, lo));
    if (aim.velocity && near_goal) {
        const double w = aim.velocity->end - aim.velocity->start;
        target = std::clamp(target, aim.velocity->start + 0.1 * w, aim.velocity->end - 0.1 * w);
    }
    return std::clamp(target, 0.0, kUnbounded);
}

}  // namespace frenetix::planner
