#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>
#include <frenetix/curvilinear/route.hpp>

namespace frenetix::curvilinear {

using scenario::Lanelet;
using scenario::LaneletType;

RouteConfig RouteConfig::from_config(ConfigNode node) {
    RouteConfig c;
    c.lane_change_cost_m = node.real_in("lane_change_cost_m", 0.0, 1e6);
    c.max_continuation_m = node.real_in("max_continuation_m", 1.0, 1e6);
    c.reach_accel_mps2 = node.real_in("reach_accel_mps2", 0.0, 100.0);
    c.lead_in_out_m = node.real_in("lead_in_out_m", 0.0, 1e4);
    c.continuations.clear();
    for (const auto& name : node.texts("continuations")) {
        if (name == "straightest")
            c.continuations.push_back(Continuation::straightest);
        else if (name == "longest")
            c.continuations.push_back(Continuation::longest);
        else if (name == "rightmost")
            c.continuations.push_back(Continuation::rightmost);
        else if (name == "leftmost")
            c.continuations.push_back(Continuation::leftmost);
        else
            node.fail("continuations", "unknown continuation '" + name +
                                           "' (straightest, longest, rightmost or leftmost)");
    }
    if (c.continuations.empty())
        node.fail("continuations", "at least one continuation");
    c.continuation = c.continuations.front();
    c.excluded_types.clear();
    for (const auto& name : node.texts("excluded_types")) {
        auto t = scenario::from_xml<LaneletType>(name);
        if (!t)
            node.fail("excluded_types", "unknown lanelet type '" + name + "'");
        c.excluded_types.push_back(*t);
    }
    node.finish();
    return c;
}

std::string_view to_string(Continuation c) {
    switch (c) {
        case Continuation::straightest:
            return "straightest";
        case Continuation::longest:
            return "longest";
        case Continuation::rightmost:
            return "rightmost";
        case Continuation::leftmost:
            return "leftmost";
    }
    return "unknown";
}

int Route::lane_changes() const {
    return static_cast<int>(std::count_if(steps.begin(), steps.end(), [](Step s) {
        return s == Step::change_left || s == Step::change_right;
    }));
}

namespace {

std::string join(const std::vector<int>& ids) {
    std::ostringstream os;
    for (std::size_t i = 0; i < ids.size(); ++i)
        os << (i ? ", " : "") << ids[i];
    return os.str();
}

/// Whether every vertex of `a` lies within `tol` of the polyline `b`.
bool vertices_on(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tol) {
    for (const Vec2 p : a) {
        double best = 1e300;
        for (std::size_t i = 0; i + 1 < b.size(); ++i)
            best = std::min(best, distance_to_segment(p, b[i], b[i + 1]));
        if (best > tol)
            return false;
    }
    return true;
}

/// Whether two bounds trace the same line: the same end points (1 mm) and every vertex of each
/// within 1 cm of the other (the two sides of one marking may carry different vertices).
bool same_bound(const scenario::Bound& a, const scenario::Bound& b) {
    if (a.points.size() < 2 || b.points.size() < 2)
        return false;
    if (distance(a.points.front(), b.points.front()) > 1e-3 ||
        distance(a.points.back(), b.points.back()) > 1e-3)
        return false;
    return vertices_on(a.points, b.points, 1e-2) && vertices_on(b.points, a.points, 1e-2);
}

class Planner {
  public:
    Planner(const scenario::Scenario& s, const RouteConfig& c) : s_(s), c_(c) {
        // Lanelets side by side on one shared bound are neighbours a vehicle can change to, even
        // where the map declares no adjacency (2018b maps such as DEU_Muc-2 omit it). Found by
        // bound end points, then confirmed point by point.
        std::multimap<std::pair<long long, long long>, const Lanelet*> by_right_start;
        auto key = [](Vec2 p) {
            return std::pair<long long, long long>{std::llround(p.x * 100.0),
                                                   std::llround(p.y * 100.0)};
        };
        for (const auto& l : s.lanelets()) {
            if (!l.right.points.empty())
                by_right_start.emplace(key(l.right.points.front()), &l);
        }
        for (const auto& l : s.lanelets()) {
            if (l.adjacent_left || l.left.points.empty())
                continue;
            const auto [lo, hi] = by_right_start.equal_range(key(l.left.points.front()));
            for (auto it = lo; it != hi; ++it) {
                const Lanelet& m = *it->second;
                if (m.id != l.id && !m.adjacent_right && same_bound(l.left, m.right)) {
                    implicit_left_[l.id] = m.id;
                    implicit_right_[m.id] = l.id;
                    break;
                }
            }
        }
    }

    bool drivable(const Lanelet& l) const {
        return std::none_of(c_.excluded_types.begin(), c_.excluded_types.end(),
                            [&](LaneletType t) { return l.has_type(t); });
    }
    bool drivable(int id) const {
        const Lanelet* l = s_.find_lanelet(id);
        return l && drivable(*l);
    }
    double length(int id) const { return polyline_length(s_.find_lanelet(id)->center); }

    /// Neighbours of a lanelet with the step that reaches them and its cost.
    template <class F>
    void for_each_edge(int id, F&& f) const {
        const Lanelet& l = *s_.find_lanelet(id);
        std::vector<int> succ = l.successors;
        std::sort(succ.begin(), succ.end());
        for (int n : succ) {
            if (drivable(n))
                f(n, Step::successor, length(id));
        }
        using scenario::DrivingDirection;
        if (l.adjacent_left && l.adjacent_left->direction == DrivingDirection::same &&
            drivable(l.adjacent_left->ref)) {
            f(l.adjacent_left->ref, Step::change_left, c_.lane_change_cost_m);
        }
        if (l.adjacent_right && l.adjacent_right->direction == DrivingDirection::same &&
            drivable(l.adjacent_right->ref)) {
            f(l.adjacent_right->ref, Step::change_right, c_.lane_change_cost_m);
        }
        if (auto it = implicit_left_.find(id); it != implicit_left_.end() && drivable(it->second))
            f(it->second, Step::change_left, c_.lane_change_cost_m);
        if (auto it = implicit_right_.find(id); it != implicit_right_.end() && drivable(it->second))
            f(it->second, Step::change_right, c_.lane_change_cost_m);
    }

    Route to_goal(Route r) const {
        const std::set<int> goals(r.goal_lanelets.begin(), r.goal_lanelets.end());
        struct Node {
            double cost;
            int id;
            bool operator>(const Node& o) const {
                return cost != o.cost ? cost > o.cost : id > o.id;
            }
        };
        std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
        std::map<int, double> best;
        std::map<int, std::pair<int, Step>> parent;
        for (int id : r.start_lanelets) {
            best[id] = 0.0;
            parent[id] = {0, Step::start};
            open.push({0.0, id});
        }
        std::set<int> closed;
        while (!open.empty()) {
            const Node n = open.top();
            open.pop();
            if (!closed.insert(n.id).second)
                continue;
            if (goals.count(n.id)) {
                for (int cur = n.id;;) {
                    const auto [prev, step] = parent.at(cur);
                    r.lanelets.push_back(cur);
                    r.steps.push_back(step);
                    if (step == Step::start)
                        break;
                    cur = prev;
                }
                std::reverse(r.lanelets.begin(), r.lanelets.end());
                std::reverse(r.steps.begin(), r.steps.end());
                r.found = true;
                return r;
            }
            for_each_edge(n.id, [&](int next, Step step, double cost) {
                const double c = n.cost + cost;
                auto it = best.find(next);
                if (it == best.end() || c < it->second) {
                    best[next] = c;
                    parent[next] = {n.id, step};
                    open.push({c, next});
                }
            });
        }
        r.reason =
            "goal lanelet(s) " + join(r.goal_lanelets) +
            " cannot be reached from start lanelet(s) " + join(r.start_lanelets) +
            " along successors and same-direction lane changes (declared, or across a shared "
            "bound)";
        return r;
    }

    /// Longest successor chain from `id` (no lane changes). Memoised depth-first search: linear
    /// in the graph size; a successor already on the current chain is skipped (cuts cycles).
    /// Ties go to the lowest successor ID.
    double longest(int id, std::map<int, std::pair<double, int>>& memo,
                   std::set<int>& on_stack) const {
        if (auto it = memo.find(id); it != memo.end())
            return it->second.first;
        on_stack.insert(id);
        std::vector<int> succ = s_.find_lanelet(id)->successors;
        std::sort(succ.begin(), succ.end());
        double best = 0.0;
        int next = 0;
        for (int n : succ) {
            if (!drivable(n) || on_stack.count(n))
                continue;
            const double sub = longest(n, memo, on_stack);
            if (sub > best) {
                best = sub;
                next = n;
            }
        }
        on_stack.erase(id);
        const double total = best + length(id);
        memo[id] = {total, next};
        return total;
    }

    /// The chain behind longest(), cut once it covers limit_m.
    std::vector<int> longest_chain(int id, const std::map<int, std::pair<double, int>>& memo,
                                   double limit_m) const {
        std::vector<int> chain;
        double covered = 0.0;
        std::set<int> seen;
        while (id != 0 && seen.insert(id).second && covered < limit_m) {
            chain.push_back(id);
            covered += length(id);
            id = memo.at(id).second;
        }
        return chain;
    }

    /// Total turning of a lanelet's centre line (rad), absolute (0 straight, about pi a U-turn)
    /// or signed (positive to the left).
    double turning(int id, bool absolute = true) const {
        const std::vector<Vec2>& c = s_.find_lanelet(id)->center;
        double sum = 0.0;
        for (std::size_t i = 0; i + 2 < c.size(); ++i) {
            const Vec2 a = c[i + 1] - c[i];
            const Vec2 b = c[i + 2] - c[i + 1];
            if (norm(a) > 1e-9 && norm(b) > 1e-9) {
                const double turn = wrap_to_pi(std::atan2(b.y, b.x) - std::atan2(a.y, a.x));
                sum += absolute ? std::abs(turn) : turn;
            }
        }
        return sum;
    }

    /// What a continuation minimises at a fork: the absolute turning (straightest), the signed
    /// turning (rightmost: most clockwise) or its negative (leftmost).
    double fork_score(int id, Continuation c) const {
        if (c == Continuation::rightmost)
            return turning(id, false);
        if (c == Continuation::leftmost)
            return -turning(id, false);
        return turning(id);
    }

    /// A chain along successors from `id`, cut once it covers limit_m: at each fork the
    /// successor that turns least among those whose longest continuation still covers what is
    /// left (a driver with no destination keeps going straight, not into a U-turn: FRA_Miramas-9),
    /// else the one behind longest(). Ties go to the lowest ID. rightmost and leftmost choose by
    /// fork_score() instead.
    std::vector<int> turning_chain(int id, const std::map<int, std::pair<double, int>>& memo,
                                   double limit_m, Continuation how) const {
        std::vector<int> chain;
        double covered = 0.0;
        std::set<int> seen;
        while (id != 0 && seen.insert(id).second && covered < limit_m) {
            chain.push_back(id);
            covered += length(id);
            const double left = limit_m - covered;
            int next = memo.count(id) ? memo.at(id).second : 0;
            double best_turn = std::numeric_limits<double>::infinity();
            std::vector<int> succ = s_.find_lanelet(id)->successors;
            std::sort(succ.begin(), succ.end());
            for (int n : succ) {
                const auto it = memo.find(n);
                if (!drivable(n) || seen.count(n) || it == memo.end() || it->second.first < left)
                    continue;
                if (const double turn = fork_score(n, how); turn < best_turn) {
                    best_turn = turn;
                    next = n;
                }
            }
            id = next;
        }
        return chain;
    }

    /// Lanes along successors (forward) or predecessors from `id` up to `length` metres.
    std::vector<int> follow(int id, double length, bool forward,
                            const std::vector<int>& used) const {
        std::vector<int> out;
        std::set<int> seen(used.begin(), used.end());
        double covered = 0.0;
        while (covered < length) {
            const Lanelet& l = *s_.find_lanelet(id);
            std::vector<int> next = forward ? l.successors : l.predecessors;
            std::sort(next.begin(), next.end());
            auto it = std::find_if(next.begin(), next.end(),
                                   [&](int n) { return drivable(n) && !seen.count(n); });
            if (it == next.end())
                break;
            id = *it;
            seen.insert(id);
            out.push_back(id);
            covered += length_of(id);
        }
        if (!forward)
            std::reverse(out.begin(), out.end());
        return out;
    }

    void add_lead_in_out(Route& r) const {
        r.lead_in = follow(r.lanelets.front(), c_.lead_in_out_m, false, r.lanelets);
        r.run_out = follow(r.lanelets.back(), c_.lead_in_out_m, true, r.lanelets);
    }

  private:
    double length_of(int id) const { return length(id); }
    const scenario::Scenario& s_;
    const RouteConfig& c_;
    std::map<int, int> implicit_left_, implicit_right_;  // shared bound, no declared adjacency
};

/// The drivable lanelets under the start that the ego faces along (within 90 degrees); where
/// lanes of both directions overlap (e.g. a junction's turning lanes) and none faces, all of them.
/// Sets r.reason when there is none.
void find_start_lanelets(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                         const Planner& planner, Route& r) {
    const Vec2 start = p.initial_state.position;
    const auto under = lanelets_containing(s, start);
    for (int id : under) {
        if (planner.drivable(id))
            r.start_lanelets.push_back(id);
    }
    std::vector<int> facing;
    for (int id : r.start_lanelets) {
        const double heading = lanelet_heading_at(*s.find_lanelet(id), start);
        if (std::abs(wrap_to_pi(heading - p.initial_state.orientation.value())) < kPi / 2)
            facing.push_back(id);
    }
    if (!facing.empty())
        r.start_lanelets = std::move(facing);
    if (r.start_lanelets.empty()) {
        std::ostringstream os;
        os << "no drivable lanelet under the initial position (" << start.x << ", " << start.y
           << ")";
        if (!under.empty())
            os << "; it lies only on excluded lanelet(s) " << join(under);
        r.reason = os.str();
    }
}

/// The drivable lanelets a goal region names or touches (its shapes, its points); nullopt when
/// no goal has a position.
std::optional<std::set<int>> goal_lanelets(const scenario::Scenario& s,
                                           const scenario::PlanningProblem& p,
                                           const Planner& planner) {
    bool any_position = false;
    std::set<int> goal_ids;
    for (const auto& g : p.goal_states) {
        if (!g.position)
            continue;
        any_position = true;
        for (int id : g.position->lanelets) {
            if (planner.drivable(id))
                goal_ids.insert(id);
        }
        for (const auto& l : s.lanelets()) {
            if (!planner.drivable(l) || goal_ids.count(l.id))
                continue;
            const auto ring = lanelet_polygon(l);
            bool hit = false;
            for (const auto& shape : g.position->shapes)
                hit = hit || shape_intersects_lanelet(shape, ring);
            for (const Vec2 pt : g.position->points)
                hit = hit || point_in_polygon(pt, ring);
            if (hit)
                goal_ids.insert(l.id);
        }
    }
    if (!any_position)
        return std::nullopt;
    return goal_ids;
}

/// No goal position: a continuation ahead (config.continuation) from the first start lanelet
/// with the longest one, no longer than the ego can drive by the goal's last time step.
void longest_continuation(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                          const RouteConfig& config, const Planner& planner, Route& r) {
    double limit = config.max_continuation_m;
    if (!p.goal_states.empty()) {
        int last = 0;
        for (const auto& g : p.goal_states)
            last = std::max(last, g.time.end);
        const double t = std::max(0.0, last * s.dt());
        const double v0 =
            p.initial_state.velocity ? std::abs(p.initial_state.velocity->value()) : 0.0;
        limit = std::min(limit, v0 * t + 0.5 * config.reach_accel_mps2 * t * t);
    }
    double best_len = -1.0;
    std::map<int, std::pair<double, int>> memo;
    for (int id : r.start_lanelets) {
        std::set<int> on_stack;
        const double len = planner.longest(id, memo, on_stack);
        if (len > best_len) {
            best_len = len;
            r.lanelets = config.continuation == Continuation::longest
                             ? planner.longest_chain(id, memo, limit)
                             : planner.turning_chain(id, memo, limit, config.continuation);
        }
    }
    r.steps.assign(r.lanelets.size(), Step::successor);
    r.steps.front() = Step::start;
    r.found = true;
}

}  // namespace

Route plan_route(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                 const RouteConfig& config) {
    Planner planner(s, config);
    Route r;
    find_start_lanelets(s, p, planner, r);
    if (r.start_lanelets.empty())
        return r;
    if (const auto goals = goal_lanelets(s, p, planner)) {
        r.goal_lanelets.assign(goals->begin(), goals->end());
        if (r.goal_lanelets.empty()) {
            r.reason = "the goal region touches no drivable lanelet";
            return r;
        }
        r = planner.to_goal(std::move(r));
    } else {
        longest_continuation(s, p, config, planner, r);
    }
    if (r.found)
        planner.add_lead_in_out(r);
    return r;
}

}  // namespace frenetix::curvilinear
