#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <frenetix/planner/selection.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {

bool stays_on_road(const checks::DrivableArea& road, std::span<const double> x,
                   std::span<const double> y, std::span<const double> theta,
                   const checks::EgoFootprint& box) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 c = ahead_of({x[i], y[i]}, theta[i], box.center_offset);
        if (!road.contains(OrientedBox(c, theta[i], box.length, box.width)))
            return false;
    }
    return true;
}

namespace {

enum : std::uint8_t { pass = 0, collides = 1, leaves_road = 2 };

/// The states a candidate is judged by: its own, or the simulated tracking of it.
struct Path {
    std::span<const double> x, y, theta, v;
    std::array<double, kMaxSteps> sx, sy, st, sv;
};

void path_of(const Evaluator& e, std::size_t c, const SelectionChecks& checks, Path& p) {
    if (checks.tracking == nullptr || e.steps() > kMaxSteps) {
        p.x = e.x(c);
        p.y = e.y(c);
        p.theta = e.theta(c);
        p.v = e.v(c);
        return;
    }
    const std::size_t n = e.steps();
    simulate_tracking(*checks.tracking, checks.start, e.v(c), e.kappa(c), checks.dt,
                      {p.sx.data(), n}, {p.sy.data(), n}, {p.st.data(), n}, {p.sv.data(), n});
    p.x = {p.sx.data(), n};
    p.y = {p.sy.data(), n};
    p.theta = {p.st.data(), n};
    p.v = {p.sv.data(), n};
}

/// The index of the path's first goal state, if it has one.
std::optional<std::size_t> first_goal_state(const Path& p, int first_step,
                                            const SelectionChecks& checks) {
    if (!checks.reaches_goal)
        return std::nullopt;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        if (checks.reaches_goal(first_step + static_cast<int>(i), p.x[i], p.y[i], p.theta[i],
                                p.v[i]))
            return i;
    }
    return std::nullopt;
}

/// Checks `order` (ranking positions) in batches and records the first candidate passing.
void check_in_order(const Evaluator& e, const prediction::Occupancy& world, int first_step,
                    const SelectionChecks& checks, const std::vector<std::size_t>& order,
                    Selection& sel) {
    const auto& ranking = e.result().ranking;
    const std::size_t batch = std::max<std::size_t>(checks.batch, 1);
    std::vector<std::uint8_t> verdict(batch);
    for (std::size_t begin = 0; begin < order.size(); begin += batch) {
        const std::size_t end = std::min(order.size(), begin + batch);
        e.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<std::size_t>(begin, end, 4),
                [&](const tbb::blocked_range<std::size_t>& r) {
                    for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        const std::size_t c = ranking[order[k]];
                        Path path;  // 32 KB on the task's stack: nothing allocated per candidate
                        path_of(e, c, checks, path);
                        const auto g = first_goal_state(path, first_step, checks);
                        const std::size_t n = g ? *g + 1 : path.x.size();
                        const auto x = path.x.first(n), y = path.y.first(n),
                                   th = path.theta.first(n);
                        std::uint8_t v = pass;
                        if (checks::first_collision(world, first_step, x, y, th, checks.ego)) {
                            v = collides;
                        } else if (checks.road != nullptr &&
                                   !stays_on_road(*checks.road, x, y, th, checks.road_box)) {
                            v = leaves_road;
                        }
                        verdict[k - begin] = v;
                    }
                });
        });
        for (std::size_t k = begin; k < end; ++k) {
            ++sel.checked;
            const auto fate = verdict[k - begin] == collides      ? CandidateFate::colliding
                              : verdict[k - begin] == leaves_road ? CandidateFate::off_road
                                                                  : CandidateFate::valid;
            if (checks.fates != nullptr)
                (*checks.fates)[ranking[order[k]]] = fate;
            if (fate == CandidateFate::colliding) {
                ++sel.colliding;
                continue;
            }
            if (fate == CandidateFate::off_road) {
                ++sel.off_road;
                continue;
            }
            sel.candidate = ranking[order[k]];
            sel.rank = order[k];
            return;
        }
    }
}

}  // namespace

Selection select_collision_free(const Evaluator& e, const prediction::Occupancy& world,
                                int first_step, const SelectionChecks& checks) {
    Selection sel;
    const auto& ranking = e.result().ranking;
    const std::size_t feasible = e.result().feasible;
    if (checks.fates != nullptr) {
        checks.fates->assign(e.candidate_count(), CandidateFate::infeasible);
        for (std::size_t k = 0; k < feasible; ++k)
            (*checks.fates)[ranking[k]] = CandidateFate::unchecked;
    }
    std::vector<std::size_t> first_checked;  // ranking positions checked in the first pass
    // Candidates that reach the goal within the horizon come first (in cost order): the goal is
    // the point of the run, the costs only choose among ways of getting there.
    if (checks.reaches_goal) {
        std::vector<std::uint8_t> reaches(feasible, 0);
        e.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<std::size_t>(0, feasible, 64),
                [&](const tbb::blocked_range<std::size_t>& r) {
                    for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        Path path;  // 32 KB on the task's stack: nothing allocated per candidate
                        path_of(e, ranking[k], checks, path);
                        reaches[k] = first_goal_state(path, first_step, checks).has_value();
                    }
                });
        });
        std::vector<std::size_t> first;
        for (std::size_t k = 0; k < feasible; ++k) {
            if (reaches[k])
                first.push_back(k);
        }
        if (!first.empty()) {
            check_in_order(e, world, first_step, checks, first, sel);
            if (sel.candidate) {
                sel.reaches_goal = true;
                return sel;
            }
            first_checked = std::move(first);
        }
        if (checks.goal_only)
            return sel;
    }
    // The rest in cost order (those of the first pass were already checked).
    std::vector<std::size_t> rest;
    rest.reserve(feasible);
    std::size_t next_first = 0;
    for (std::size_t k = 0; k < feasible; ++k) {
        if (next_first < first_checked.size() && first_checked[next_first] == k) {
            ++next_first;
            continue;
        }
        rest.push_back(k);
    }
    check_in_order(e, world, first_step, checks, rest, sel);
    return sel;
}

}  // namespace frenetix::planner
