#include <algorithm>
#include <cmath>
#include <numbers>

#include <frenetix/common/vec2.hpp>
#include <frenetix/planner/dash.hpp>
#include <frenetix/planner/selection.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {

namespace {

/// The simulated steps left to the search (DashGrid::max_steps).
class StepBudget {
  public:
    explicit StepBudget(std::uint64_t max) : max_(max) {}
    /// Counts one step; false once the budget is spent (the step is not simulated).
    bool take() {
        if (max_ != 0 && used_ >= max_)
            return false;
        ++used_;
        return true;
    }
    [[nodiscard]] bool spent() const { return max_ != 0 && used_ >= max_; }
    [[nodiscard]] std::uint64_t used() const { return used_; }

  private:
    std::uint64_t max_, used_ = 0;
};

/// The acceleration clamp_input leaves, scaled down by `fraction` (braking that the clamp forces,
/// to keep the next step inside the friction circle, is kept as it is).
KsInput scaled(const VehicleParameters& p, const KsState& s, double v_delta, double fraction,
               double dt) {
    KsInput u = clamp_input(p, s, {v_delta, p.a_max}, dt);
    if (u.a > 0.0)
        u.a *= fraction;
    return u;
}

/// Pure pursuit looks this far ahead: about a second, and never less than 10 m, so that a held
/// offset is approached without overshooting it at the steering rate bounds.
double lookahead(double v) {
    return std::max(10.0, v);
}

Vec2 centre_of(const VehicleParameters& p, const KsState& s) {
    return ahead_of({s.x, s.y}, s.psi, p.b_r);
}

bool in_goal(const VehicleParameters& p, const DashWorld& w, int step, const KsState& s) {
    return w.goal.reached({centre_of(p, s), s.psi, s.v, step});
}

/// The state at `step` is clear of every obstacle and on the road.
bool clear_at(const DashWorld& w, int step, const KsState& s) {
    const double x[1] = {s.x}, y[1] = {s.y}, th[1] = {s.psi};
    if (checks::first_collision(w.occupancy, step, x, y, th, w.box))
        return false;
    return stays_on_road(w.road, x, y, th, w.box);
}

/// Whether the goal may still be reached from s at `step` by `last` (goal positions within the
/// distance the ego can cover accelerating at a_max all the way).
bool goal_ahead(const VehicleParameters& p, const DashWorld& w, int step, int last,
                const KsState& s, double dt) {
    const double t = (last - step) * dt;
    const double reach = std::abs(s.v) * t + 0.5 * p.a_max * t * t;
    return w.goal.may_reach(step, last, centre_of(p, s), reach * (1.0 + 1e-6) + 1e-3);
}

/// The held offsets of the grid, nearest to d0 first (ties: the smaller offset first).
std::vector<double> offsets(const DashGrid& g, double d0) {
    std::vector<double> out;
    const double step = std::max(g.offset_step_m, 1e-3);
    const int n = static_cast<int>(std::floor(g.offset_span_m / step + 1e-9));
    for (int k = -n; k <= n; ++k)
        out.push_back(k * step);
    std::stable_sort(out.begin(), out.end(),
                     [d0](double a, double b) { return std::abs(a - d0) < std::abs(b - d0); });
    return out;
}

/// The hold phase: states[i] at first_step + i (states[0] = start) until the last step, or until
/// the first state that collides, leaves the road or leaves the frame (not kept).
std::vector<KsState> hold(const VehicleParameters& p, const KsState& start, int first_step,
                          int last_step, double dt, double d, double fraction, const DashWorld& w,
                          StepBudget& budget) {
    std::vector<KsState> states{start};
    KsState s = start;
    for (int step = first_step + 1; step <= last_step; ++step) {
        if (w.frame.to_frenet({s.x, s.y}).status != curvilinear::FrameStatus::ok || !budget.take())
            break;
        s = ks_integrate(p, s, hold_input(p, s, w.frame, d, fraction, dt), dt);
        if (!clear_at(w, step, s))
            break;
        states.push_back(s);
    }
    return states;
}

/// From the hold phase's state k on, the turn towards delta_target: the states after the hold's
/// k-th up to the first in the goal, if every one of them is clear; none otherwise.
std::optional<std::vector<KsState>> turn(const VehicleParameters& p,
                                         const std::vector<KsState>& held, std::size_t k,
                                         int first_step, int last_step, double dt,
                                         double delta_target, double fraction, const DashWorld& w,
                                         StepBudget& budget) {
    std::vector<KsState> states(held.begin() + 1, held.begin() + static_cast<long>(k) + 1);
    KsState s = held[k];
    for (int step = first_step + static_cast<int>(k) + 1; step <= last_step; ++step) {
        if (!budget.take())
            return std::nullopt;
        s = ks_integrate(p, s, turn_input(p, s, delta_target, fraction, dt), dt);
        states.push_back(s);
        if (in_goal(p, w, step, s)) {
            // Checked only now: most turns never get there.
            for (std::size_t i = k; i < states.size(); ++i) {
                if (!clear_at(w, first_step + static_cast<int>(i) + 1, states[i]))
                    return std::nullopt;
            }
            return states;
        }
        if (!goal_ahead(p, w, step, last_step, s, dt))
            return std::nullopt;
    }
    return std::nullopt;
}

/// The turn's steering targets from state s: curvatures k / turns of the largest the friction
/// circle allows at s's speed (within the steering limits), right (negative) before left.
std::vector<double> turn_targets(const VehicleParameters& p, const KsState& s, int turns) {
    const double v2 = std::max(s.v * s.v, 1e-6);
    const double kappa_friction =
        std::min(0.95 * p.a_max / v2, std::tan(0.99 * p.delta_max) / p.wheelbase());
    std::vector<double> out;
    for (int k = 1; k <= turns; ++k) {
        const double kappa = kappa_friction * k / turns;
        out.push_back(std::max(-std::atan(p.wheelbase() * kappa), 0.99 * p.delta_min));
        out.push_back(std::min(std::atan(p.wheelbase() * kappa), 0.99 * p.delta_max));
    }
    return out;
}

}  // namespace

namespace {

/// find_dash's search within `budget`.
std::optional<std::vector<KsState>> search(const VehicleParameters& p, const KsState& start,
                                           int first_step, int last_step, double dt,
                                           const DashGrid& grid, const DashWorld& w,
                                           StepBudget& budget) {
    if (grid.accel_fractions.empty() || last_step <= first_step)
        return std::nullopt;
    const auto f0 = w.frame.to_frenet({start.x, start.y});
    const double d0 = f0.status == curvilinear::FrameStatus::ok ? f0.d : 0.0;
    for (const double fraction : grid.accel_fractions) {
        for (const double d : offsets(grid, d0)) {
            const std::vector<KsState> held =
                hold(p, start, first_step, last_step, dt, d, fraction, w, budget);
            for (std::size_t k = 0; k < held.size(); ++k) {
                const int step = first_step + static_cast<int>(k);
                if (k > 0 && in_goal(p, w, step, held[k]))
                    return std::vector<KsState>(held.begin() + 1,
                                                held.begin() + static_cast<long>(k) + 1);
                if (!goal_ahead(p, w, step, last_step, held[k], dt))
                    break;
                for (const double target : turn_targets(p, held[k], grid.turns)) {
                    auto dash =
                        turn(p, held, k, first_step, last_step, dt, target, fraction, w, budget);
                    if (dash)
                        return dash;
                    if (budget.spent())
                        return std::nullopt;
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace

KsInput hold_input(const VehicleParameters& p, const KsState& s,
                   const curvilinear::CurvilinearFrame& frame, double d, double accel_fraction,
                   double dt) {
    const double look = lookahead(s.v);
    const auto f = frame.to_frenet({s.x, s.y});
    Vec2 target{};
    if (f.status != curvilinear::FrameStatus::ok ||
        frame.to_cartesian(f.s + look, d, target) != curvilinear::FrameStatus::ok)
        return scaled(p, s, -s.delta / dt, accel_fraction, dt);
    double alpha = std::atan2(target.y - s.y, target.x - s.x) - s.psi;
    alpha = std::remainder(alpha, 2.0 * std::numbers::pi);
    const double wanted = std::atan(2.0 * p.wheelbase() * std::sin(alpha) / look);
    return scaled(p, s, (wanted - s.delta) / dt, accel_fraction, dt);
}

KsInput turn_input(const VehicleParameters& p, const KsState& s, double delta_target,
                   double accel_fraction, double dt) {
    return scaled(p, s, (delta_target - s.delta) / dt, accel_fraction, dt);
}

std::optional<std::vector<KsState>> find_dash(const VehicleParameters& p, const KsState& start,
                                              int first_step, int last_step, double dt,
                                              const DashGrid& grid, const DashWorld& w,
                                              std::uint64_t* steps) {
    StepBudget budget(grid.max_steps);
    auto found = search(p, start, first_step, last_step, dt, grid, w, budget);
    if (steps != nullptr)
        *steps = budget.used();
    return found;
}

}  // namespace frenetix::planner
