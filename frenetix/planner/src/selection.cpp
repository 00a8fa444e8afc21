#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <frenetix/common/tsan_region.hpp>
#include <frenetix/planner/selection.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {

std::size_t TrackingCache::reset(std::size_t candidates, std::size_t steps) {
    steps_ = steps;
    done_.assign(candidates, 0);
    state_.resize(candidates);
    memo_.assign(candidates, Memo{});
    clear_box_ = {};
    if (x_.size() >= candidates * steps)
        return 0;
    const std::size_t grown = candidates * steps - x_.size();
    for (auto* ch : {&x_, &y_, &psi_, &v_})
        ch->resize(candidates * steps);
    return grown;
}

void TrackingCache::use_box(const checks::EgoFootprint& ego) {
    const bool inside = ego.length <= clear_box_.length && ego.width <= clear_box_.width &&
                        ego.center_offset == clear_box_.center_offset;
    if (!inside) {
        for (Memo& m : memo_)
            m.clear = 0;
    }
    clear_box_ = ego;
}

bool stays_on_road(const checks::DrivableArea& road, std::span<const double> x,
                   std::span<const double> y, std::span<const double> theta,
                   const checks::EgoFootprint& box) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        // One cos/sin for the centre and the box (ahead_of and the box constructor would each
        // compute them).
        const Vec2 u{std::cos(theta[i]), std::sin(theta[i])};
        const Vec2 c{x[i] + box.center_offset * u.x, y[i] + box.center_offset * u.y};
        if (!road.contains(OrientedBox::along(c, u, box.length, box.width)))
            return false;
    }
    return true;
}

namespace {

/// A candidate's verdict; misses_goal only in the goal pass.
enum : std::uint8_t { pass = 0, collides = 1, leaves_road = 2, misses_goal = 3 };

/// The work one candidate's judgement did (a task's own: summed after the batch).
struct JudgeWork {
    std::uint32_t tracked = 0, collision = 0, road = 0;
};

/// The states [0, n) checked by first_collision when it returns `hit` (it stops at a hit).
std::uint32_t collision_states(const std::optional<checks::CollisionHit>& hit, int first_step,
                               std::size_t n) {
    return static_cast<std::uint32_t>(hit ? hit->step - first_step + 1 : static_cast<int>(n));
}

/// stays_on_road over [0, n) that counts the states it checked.
bool on_road_counted(const checks::DrivableArea& road, std::span<const double> x,
                     std::span<const double> y, std::span<const double> theta,
                     const checks::EgoFootprint& box, JudgeWork& work) {
    for (std::size_t i = 0; i < x.size(); ++i) {
        ++work.road;
        if (!stays_on_road(road, x.subspan(i, 1), y.subspan(i, 1), theta.subspan(i, 1), box))
            return false;
    }
    return true;
}

/// The states a candidate is judged by: its own, or the simulated tracking of it.
struct Path {
    std::span<const double> x, y, theta, v;
    std::array<double, kMaxSteps> sx, sy, st, sv;
};

void path_of(const Evaluator& e, std::size_t c, const SelectionChecks& checks, Path& p,
             JudgeWork& work) {
    if (checks.tracking == nullptr || e.steps() > kMaxSteps) {
        p.x = e.x(c);
        p.y = e.y(c);
        p.theta = e.theta(c);
        p.v = e.v(c);
        return;
    }
    const std::size_t n = e.steps();
    work.tracked += static_cast<std::uint32_t>(n);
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

/// Whether candidate c can get near the goal at all (checks.goal_near, conservative): the
/// planned point stays within `reach` of where it starts. Tracked, the ego is never faster than
/// the fastest of its start and the candidate's speeds (tracking only steers the speed towards
/// the plan's, clamped), and an RK4 step moves it at most dt times its larger end speed.
bool may_reach_goal(const Evaluator& e, std::size_t c, int first_step,
                    const SelectionChecks& checks) {
    if (!checks.goal_near)
        return true;
    const auto v = e.v(c);
    const int last = first_step + static_cast<int>(v.size()) - 1;
    if (checks.tracking == nullptr || e.steps() > kMaxSteps) {
        const auto x = e.x(c), y = e.y(c);
        double reach = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            reach = std::max(reach, std::hypot(x[i] - x[0], y[i] - y[0]));
        return checks.goal_near(first_step, last, {x[0], y[0]}, reach * (1.0 + 1e-9) + 1e-6);
    }
    double v_top = checks.start.v;
    for (const double vi : v)
        v_top = std::max(v_top, vi);
    const double reach = static_cast<double>(v.size() - 1) * checks.dt * v_top;
    return checks.goal_near(first_step, last, {checks.start.x, checks.start.y},
                            reach * (1.0 + 1e-6) + 1e-3);
}

/// One candidate judged: with `goal_pass`, misses_goal unless its path reaches the goal (and
/// then checked up to its first goal state); otherwise checked over its whole path (or up to a
/// goal state, when one is reached). The verdict is the first state that fails, in time order
/// (a collision before leaving the road at the same state): the stepwise searches stop there.
std::uint8_t judge_candidate(const Evaluator& e, std::size_t c, const prediction::Occupancy& world,
                             int first_step, const SelectionChecks& checks, bool goal_pass,
                             JudgeWork& work) {
    if (goal_pass && !may_reach_goal(e, c, first_step, checks))
        return misses_goal;
    Path path;  // 32 KB on the task's stack: nothing allocated per candidate
    path_of(e, c, checks, path, work);
    const auto g = first_goal_state(path, first_step, checks);
    if (goal_pass && !g)
        return misses_goal;
    const std::size_t n = g ? *g + 1 : path.x.size();
    const auto hit = checks::first_collision(world, first_step, path.x.first(n), path.y.first(n),
                                             path.theta.first(n), checks.ego);
    work.collision += collision_states(hit, first_step, n);
    const std::size_t before = hit ? static_cast<std::size_t>(hit->step - first_step) : n;
    if (checks.road != nullptr &&
        !on_road_counted(*checks.road, path.x.first(before), path.y.first(before),
                         path.theta.first(before), checks.road_box, work))
        return leaves_road;
    return hit ? collides : pass;
}

/// One candidate's tracked path, simulated on demand up to the step asked for, and what is known
/// of it: in the cache (kept for later searches over the same evaluation) or in the task's
/// scratch.
class TrackedPath {
  public:
    TrackedPath(const Evaluator& e, std::size_t c, const SelectionChecks& checks, Path& scratch,
                JudgeWork& work)
        : v_(e.v(c)), kappa_(e.kappa(c)), checks_(checks), work_(work) {
        // A cache reset for another evaluation's shape is not used (it would mix candidates).
        if (checks.cache != nullptr && checks.cache->steps() == e.steps() &&
            c < checks.cache->candidates()) {
            TrackingCache& k = *checks.cache;
            x_ = k.x(c), y_ = k.y(c), psi_ = k.psi(c), sv_ = k.v(c);
            done_ = &k.done(c);
            state_ = &k.state(c);
            goal_ = &k.goal(c);
            clear_ = &k.clear(c);
            road_ok_ = &k.road_ok(c);
            road_off_ = &k.road_off(c);
        } else {
            x_ = scratch.sx.data(), y_ = scratch.sy.data(), psi_ = scratch.st.data();
            sv_ = scratch.sv.data();
            done_ = &local_done_;
            state_ = &local_state_;
            goal_ = &local_goal_;
            clear_ = &local_clear_;
            road_ok_ = &local_road_ok_;
            road_off_ = &local_road_off_;
        }
    }
    /// Simulates up to step i (inclusive) if not done yet.
    void ensure(std::size_t i) {
        for (std::size_t k = *done_; k <= i; ++k) {
            ++work_.tracked;
            *state_ = k == 0
                          ? checks_.start
                          : tracking_step(*checks_.tracking, *state_, v_[k], kappa_[k], checks_.dt);
            x_[k] = state_->x;
            y_[k] = state_->y;
            psi_[k] = state_->psi;
            sv_[k] = state_->v;
        }
        *done_ = std::max(*done_, i + 1);
    }
    [[nodiscard]] const double* x() const { return x_; }
    [[nodiscard]] const double* y() const { return y_; }
    [[nodiscard]] const double* psi() const { return psi_; }
    [[nodiscard]] const double* v() const { return sv_; }
    /// TrackingCache::goal's value for this candidate.
    [[nodiscard]] std::int32_t& goal() { return *goal_; }
    /// How many leading states are known collision-free.
    [[nodiscard]] std::size_t clear() const { return *clear_; }

    /// Whether one of the (simulated) states [0, n) hits an obstacle: only those after the ones
    /// known collision-free are checked (clear() then says which one hit).
    bool hits(const prediction::Occupancy& world, int first_step, std::size_t n) {
        const std::size_t k = *clear_;
        if (k >= n)
            return false;
        const auto hit =
            checks::first_collision(world, first_step + static_cast<int>(k), {x_ + k, n - k},
                                    {y_ + k, n - k}, {psi_ + k, n - k}, checks_.ego);
        work_.collision += collision_states(hit, first_step + static_cast<int>(k), n - k);
        *clear_ = static_cast<std::uint32_t>(hit ? hit->step - first_step : static_cast<int>(n));
        return hit.has_value();
    }
    /// Whether one of the (simulated) states [0, n) leaves the road.
    bool leaves_road(std::size_t n) {
        if (*road_off_ >= 0)
            return static_cast<std::size_t>(*road_off_) < n;
        for (std::size_t i = *road_ok_; i < n; ++i) {
            ++work_.road;
            if (!stays_on_road(*checks_.road, {x_ + i, 1}, {y_ + i, 1}, {psi_ + i, 1},
                               checks_.road_box)) {
                *road_off_ = static_cast<std::int32_t>(i);
                return true;
            }
        }
        *road_ok_ = std::max(*road_ok_, static_cast<std::uint32_t>(n));
        return false;
    }

  private:
    std::span<const double> v_, kappa_;
    const SelectionChecks& checks_;
    JudgeWork& work_;
    double *x_, *y_, *psi_, *sv_;
    std::size_t* done_;
    KsState* state_;
    std::int32_t* goal_;
    std::uint32_t *clear_, *road_ok_;
    std::int32_t* road_off_;
    std::size_t local_done_ = 0;
    KsState local_state_{};
    std::int32_t local_goal_ = TrackingCache::kGoalUnknown;
    std::uint32_t local_clear_ = 0, local_road_ok_ = 0;
    std::int32_t local_road_off_ = -1;
};

/// The index of the tracked path's first goal state (TrackingCache::kNoGoal: none), simulated
/// step by step only until it (what follows is not checked anyway) and given up as soon as the
/// goal is out of reach from where the ego is (goal_near with the remaining steps' bound).
std::int32_t first_goal_stepwise(const Evaluator& e, std::size_t c, int first_step,
                                 const SelectionChecks& checks, TrackedPath& p) {
    if (!may_reach_goal(e, c, first_step, checks))
        return TrackingCache::kNoGoal;
    const std::size_t n = e.steps();
    const auto v = e.v(c);
    double v_top = checks.start.v;
    for (const double vi : v)
        v_top = std::max(v_top, vi);
    const int last = first_step + static_cast<int>(n) - 1;
    for (std::size_t i = 0; i < n; ++i) {
        p.ensure(i);
        const int step = first_step + static_cast<int>(i);
        if (checks.reaches_goal(step, p.x()[i], p.y()[i], p.psi()[i], p.v()[i]))
            return static_cast<std::int32_t>(i);
        if (checks.goal_near && i + 1 < n) {
            const double reach = static_cast<double>(n - 1 - i) * checks.dt * v_top;
            if (!checks.goal_near(step + 1, last, {p.x()[i], p.y()[i]},
                                  reach * (1.0 + 1e-6) + 1e-3))
                return TrackingCache::kNoGoal;
        }
    }
    return TrackingCache::kNoGoal;
}

/// judge_candidate in the goal pass with a tracked path (the first goal state found once per
/// candidate and evaluation: it does not depend on the margin).
std::uint8_t judge_goal_stepwise(const Evaluator& e, std::size_t c,
                                 const prediction::Occupancy& world, int first_step,
                                 const SelectionChecks& checks, JudgeWork& work) {
    if (checks.tracking == nullptr || e.steps() > kMaxSteps)
        return judge_candidate(e, c, world, first_step, checks, true, work);
    Path scratch;  // 32 KB on the task's stack: nothing allocated per candidate
    TrackedPath p(e, c, checks, scratch, work);
    if (p.goal() == TrackingCache::kGoalUnknown)
        p.goal() = first_goal_stepwise(e, c, first_step, checks, p);
    if (p.goal() == TrackingCache::kNoGoal)
        return misses_goal;
    const std::size_t n = static_cast<std::size_t>(p.goal()) + 1;
    const bool hit = p.hits(world, first_step, n);
    if (checks.road != nullptr && p.leaves_road(hit ? p.clear() : n))
        return leaves_road;
    return hit ? collides : pass;
}

/// judge_candidate outside the goal pass, for a search whose goal pass has run (or that has no
/// goal test): no candidate left reaches the goal, so none is cut at a goal state, and the
/// tracked path is simulated step by step and checked as it goes. A candidate that collides or
/// leaves the road costs only the steps up to there (the simulation is most of the selection's
/// time).
std::uint8_t judge_tracked_stepwise(const Evaluator& e, std::size_t c,
                                    const prediction::Occupancy& world, int first_step,
                                    const SelectionChecks& checks, JudgeWork& work) {
    const std::size_t n = e.steps();
    if (checks.tracking == nullptr || n > kMaxSteps)
        return judge_candidate(e, c, world, first_step, checks, false, work);
    Path scratch;  // 32 KB on the task's stack: nothing allocated per candidate
    TrackedPath p(e, c, checks, scratch, work);
    for (std::size_t i = 0; i < n; ++i) {
        p.ensure(i);
        if (p.hits(world, first_step, i + 1))
            return collides;
        if (checks.road != nullptr && p.leaves_road(i + 1))
            return leaves_road;
    }
    return pass;
}

/// Whether candidate c's tracked end passes the end hold (SelectionChecks::hold_steps): braked
/// straight ahead from its last state to a stop, then standing, collision-free and on the road
/// over the hold's steps after the path. Run serially on the few candidates that pass the other
/// checks; its work is counted as that of the judges, so a budget cuts at the same place on any
/// machine.
bool end_holds(const Evaluator& e, std::size_t c, const prediction::Occupancy& world,
               int first_step, const SelectionChecks& checks, JudgeWork& work) {
    Path path;
    path_of(e, c, checks, path, work);
    const std::size_t n = path.x.size();
    const std::size_t h = std::min(checks.hold_steps, kMaxSteps);
    const double v = std::max(path.v[n - 1], 0.0);
    const double b = checks.hold_deceleration;
    const double stop_t = b > 0.0 ? v / b : 1e300;
    const Vec2 u{std::cos(path.theta[n - 1]), std::sin(path.theta[n - 1])};
    std::array<double, kMaxSteps> hx{}, hy{}, ht{};
    for (std::size_t k = 0; k < h; ++k) {
        const double t = std::min(static_cast<double>(k + 1) * checks.dt, stop_t);
        const double s = v * t - 0.5 * b * t * t;
        hx[k] = path.x[n - 1] + s * u.x;
        hy[k] = path.y[n - 1] + s * u.y;
        ht[k] = path.theta[n - 1];
    }
    const int after = first_step + static_cast<int>(n);
    const auto hit = checks::first_collision(world, after, {hx.data(), h}, {hy.data(), h},
                                             {ht.data(), h}, checks.ego);
    work.collision += collision_states(hit, after, h);
    if (hit)
        return false;
    // A stop off the road is no stop: braking straight on out of a corner would leave the lane
    // a follower takes, and so pass the hold without being a place to stop at.
    return checks.road == nullptr || on_road_counted(*checks.road, {hx.data(), h}, {hy.data(), h},
                                                     {ht.data(), h}, checks.road_box, work);
}

/// The end hold on the candidate at ranking position `pos`, which passed the other checks: true
/// (and sel.end_held) when its end holds; else it becomes the fallback unless an earlier one is,
/// its fate colliding and counted in sel.unheld.
bool passes_hold(const Evaluator& e, std::size_t pos, const prediction::Occupancy& world,
                 int first_step, const SelectionChecks& checks, Selection& sel,
                 std::optional<std::size_t>& fallback) {
    const std::size_t c = e.result().ranking[pos];
    JudgeWork w;
    const bool held = end_holds(e, c, world, first_step, checks, w);
    sel.work.tracked += w.tracked;
    sel.work.collision += w.collision;
    sel.work.road += w.road;
    if (held) {
        sel.end_held = true;
        return true;
    }
    if (checks.fates != nullptr)
        (*checks.fates)[c] = CandidateFate::colliding;
    fallback = fallback.value_or(pos);
    ++sel.unheld;
    return false;
}

/// Without a choice, the fallback of the end hold (if any) is it.
void take_fallback(const Evaluator& e, const SelectionChecks& checks,
                   const std::optional<std::size_t>& fallback, Selection& sel) {
    if (sel.candidate || !fallback)
        return;
    sel.candidate = e.result().ranking[*fallback];
    sel.rank = *fallback;
    if (checks.fates != nullptr)
        (*checks.fates)[*sel.candidate] = CandidateFate::valid;
}

/// Walks `order` (ranking positions) in cost order, judging candidates in parallel batches, and
/// records the first that passes. Batches start at checks.batch and double up to 64 times that:
/// the first few are small, so a cycle whose cheapest candidates pass does little work, and a
/// long search does not pay a parallel launch per small batch. The decision runs in order over
/// each batch, so the result (and every count) is the same for any batch size or thread count.
/// Every candidate of a batch is judged (none is skipped for the budget), and the work limit is
/// looked at only between batches: the work counted, and so where the budget cuts, is the same
/// for any thread count and any load.
/// In the goal pass, candidates that miss the goal are skipped (not counted as checked) and
/// those checked are marked in `checked_mask`. With `hold` (and SelectionChecks::hold_steps) a
/// passing candidate whose end fails the hold is kept only as the fallback (its fate colliding
/// unless it becomes the choice): the walk goes on for one that holds.
enum class Pass { goal, rest, reference };
void check_in_order(const Evaluator& e, const prediction::Occupancy& world, int first_step,
                    const SelectionChecks& checks, const std::vector<std::size_t>& order,
                    Pass pass_kind, bool hold, Selection& sel,
                    std::vector<std::uint8_t>* checked_mask) {
    const auto& ranking = e.result().ranking;
    hold = hold && checks.hold_steps > 0;
    std::optional<std::size_t> fallback;  // ranking position of the first that fails the hold
    auto finish = [&] { take_fallback(e, checks, fallback, sel); };
    const std::size_t first_batch = std::max<std::size_t>(checks.batch, 1);
    std::vector<std::uint8_t> verdict;
    std::vector<JudgeWork> work;
    auto judge = [&](std::size_t c, JudgeWork& w) {
        if (pass_kind == Pass::rest)
            return judge_tracked_stepwise(e, c, world, first_step, checks, w);
        if (pass_kind == Pass::goal)
            return judge_goal_stepwise(e, c, world, first_step, checks, w);
        return judge_candidate(e, c, world, first_step, checks, false, w);
    };
    std::size_t batch = first_batch;
    for (std::size_t begin = 0; begin < order.size();
         begin += batch, batch = std::min(2 * batch, 64 * first_batch)) {
        const std::size_t end = std::min(order.size(), begin + batch);
        if (checks.work_limit && work_units(sel.work) >= *checks.work_limit) {
            sel.cut_short = true;
            finish();
            return;
        }
        verdict.assign(end - begin, pass);
        work.assign(end - begin, JudgeWork{});
        TsanRegion region;
        e.execute([&] {
            const auto body = [&](const tbb::blocked_range<std::size_t>& r) {
                const auto task = region.task();
                for (std::size_t k = r.begin(); k != r.end(); ++k)
                    verdict[k - begin] = judge(ranking[order[k]], work[k - begin]);
            };
            region.fork(body);
            tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 4), body);
        });
        region.joined();
        for (const JudgeWork& w : work) {
            sel.work.tracked += w.tracked;
            sel.work.collision += w.collision;
            sel.work.road += w.road;
        }
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint8_t v = verdict[k - begin];
            if (v == misses_goal)
                continue;
            ++sel.checked;
            if (checked_mask != nullptr)
                (*checked_mask)[order[k]] = 1;
            const auto fate = v == collides      ? CandidateFate::colliding
                              : v == leaves_road ? CandidateFate::off_road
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
            if (hold && !passes_hold(e, order[k], world, first_step, checks, sel, fallback))
                continue;
            sel.candidate = ranking[order[k]];
            sel.rank = order[k];
            return;
        }
    }
    finish();
}

void init_fates(const Evaluator& e, const SelectionChecks& checks) {
    if (checks.fates == nullptr)
        return;
    const auto& ranking = e.result().ranking;
    checks.fates->assign(e.candidate_count(), CandidateFate::infeasible);
    for (std::size_t k = 0; k < e.result().feasible; ++k)
        (*checks.fates)[ranking[k]] = CandidateFate::unchecked;
}

/// The ranking positions 0..feasible-1 except those marked.
std::vector<std::size_t> unmarked(std::size_t feasible, const std::vector<std::uint8_t>& mask) {
    std::vector<std::size_t> rest;
    rest.reserve(feasible);
    for (std::size_t k = 0; k < feasible; ++k) {
        if (mask.empty() || mask[k] == 0)
            rest.push_back(k);
    }
    return rest;
}

/// The reference search (SelectionChecks::exhaustive): the goal test on every feasible
/// candidate, then the checks in cost order over those reaching the goal, then over the rest.
Selection select_exhaustive(const Evaluator& e, const prediction::Occupancy& world, int first_step,
                            const SelectionChecks& checks) {
    Selection sel;
    const auto& ranking = e.result().ranking;
    const std::size_t feasible = e.result().feasible;
    std::vector<std::uint8_t> first_mask;  // ranking positions checked in the first pass
    if (checks.reaches_goal) {
        std::vector<std::uint8_t> reaches(feasible, 0);
        TsanRegion region;
        e.execute([&] {
            const auto body = [&](const tbb::blocked_range<std::size_t>& r) {
                const auto task = region.task();
                for (std::size_t k = r.begin(); k != r.end(); ++k) {
                    Path path;  // 32 KB on the task's stack: nothing allocated per candidate
                    JudgeWork uncounted;  // the reference search has no budget
                    path_of(e, ranking[k], checks, path, uncounted);
                    reaches[k] = first_goal_state(path, first_step, checks).has_value();
                }
            };
            region.fork(body);
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, feasible, 64), body);
        });
        region.joined();
        std::vector<std::size_t> first;
        for (std::size_t k = 0; k < feasible; ++k) {
            if (reaches[k])
                first.push_back(k);
        }
        first_mask.assign(feasible, 0);
        check_in_order(e, world, first_step, checks, first, Pass::reference, false, sel,
                       &first_mask);
        if (sel.candidate) {
            sel.reaches_goal = true;
            return sel;
        }
        if (checks.goal_only)
            return sel;
    }
    check_in_order(e, world, first_step, checks, unmarked(feasible, first_mask), Pass::reference,
                   true, sel, nullptr);
    return sel;
}

}  // namespace

Selection select_collision_free(const Evaluator& e, const prediction::Occupancy& world,
                                int first_step, const SelectionChecks& checks) {
    init_fates(e, checks);
    if (checks.cache != nullptr)
        checks.cache->use_box(checks.ego);
    if (checks.exhaustive)
        return select_exhaustive(e, world, first_step, checks);
    Selection sel;
    const std::size_t feasible = e.result().feasible;
    std::vector<std::uint8_t> goal_checked;  // ranking positions checked in the goal pass
    // Candidates that reach the goal within the horizon come first (in cost order): the goal is
    // the point of the run, the costs only choose among ways of getting there. The goal test
    // (and the tracking simulation it needs) runs batch by batch, only until one passes, and not
    // at all on candidates that cannot get near the goal.
    if (checks.reaches_goal) {
        goal_checked.assign(feasible, 0);
        check_in_order(e, world, first_step, checks, unmarked(feasible, {}), Pass::goal, false, sel,
                       &goal_checked);
        if (sel.candidate) {
            sel.reaches_goal = true;
            return sel;
        }
        if (checks.goal_only || sel.cut_short)
            return sel;
    }
    // The rest in cost order (those of the goal pass were already checked).
    check_in_order(e, world, first_step, checks, unmarked(feasible, goal_checked), Pass::rest, true,
                   sel, nullptr);
    return sel;
}

}  // namespace frenetix::planner
