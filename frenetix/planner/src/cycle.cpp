#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include <frenetix/curvilinear/frenet_state.hpp>
#include <frenetix/planner/cycle.hpp>
#include <frenetix/planner/rollout.hpp>
#include <frenetix/planner/tracking.hpp>

namespace frenetix::planner {

std::string_view to_string(Rung r) {
    switch (r) {
        case Rung::sampling:
            return "sampling";
        case Rung::densified:
            return "densified";
        case Rung::reduced_margin:
            return "reduced_margin";
        case Rung::relaxed:
            return "relaxed";
        case Rung::emergency:
            return "emergency";
        case Rung::manoeuvre:
            return "manoeuvre";
        case Rung::previous_plan:
            return "previous_plan";
        case Rung::brake:
            return "brake";
    }
    return "?";
}

namespace {
VehicleParameters scaled_steering_rate(VehicleParameters v, double factor) {
    v.v_delta_min *= factor;
    v.v_delta_max *= factor;
    return v;
}
}  // namespace

PlanningCycle::PlanningCycle(const curvilinear::CurvilinearFrame& frame,
                             const VehicleParameters& vehicle,
                             const sampling::SamplingConfig& sampling,
                             const costs::CostWeights& weights, const EvaluatorConfig& evaluator,
                             const LoopConfig& loop, const checks::DrivableArea* road)
    : frame_(frame),
      vehicle_(vehicle),
      sampling_(sampling),
      loop_(loop),
      weights_(weights),
      evaluator_config_(evaluator),
      checked_(scaled_steering_rate(vehicle, loop.steering_rate_factor)),
      relaxed_(scaled_steering_rate(vehicle, loop.relaxed_steering_rate_factor)),
      has_relaxed_(loop.relaxed_steering_rate_factor > 0.0),
      projections_(frame) {
    last_ = slot("level " + std::to_string(sampling.level_min), false).evaluator.get();
    // Planning uses the rear axle (the KS reference point); the boxes sit b_r ahead of it. The
    // collision box carries a safety margin for the tracking error between plan and execution;
    // the road box does not (lanes are narrow and the checker uses the bare box).
    set_margin(loop.safety_margin_m);
    checks_.road = road;
    checks_.road_box = {vehicle.length, vehicle.width, vehicle.b_r};
    // Not scaled by the thread count: the budget is looked at between batches, so their sizes
    // decide where it cuts, and that must not depend on the threads.
    checks_.batch = static_cast<std::size_t>(loop.selection_batch);
    checks_.fates = &fates_;
    if (loop.end_hold) {
        checks_.hold_steps =
            static_cast<std::size_t>(std::lround(loop.end_hold->seconds / sampling.dt));
        checks_.hold_deceleration = loop.end_hold->brake_fraction * vehicle.a_max;
    }
    obstacle_cost_ = weights.distance_to_obstacles > 0.0;
    manoeuvres_ = manoeuvre_grid(loop.manoeuvre_accelerations, loop.manoeuvre_steering_angles);
}

void PlanningCycle::set_margin(double margin) {
    checks_.ego = {vehicle_.length + margin, vehicle_.width + margin, vehicle_.b_r};
}

PlanningCycle::Slot& PlanningCycle::slot(const std::string& key, bool relaxed) {
    Slot& s = slots_[key];
    if (!s.evaluator) {
        s.evaluator = std::make_unique<Evaluator>(frame_, relaxed ? relaxed_ : checked_, sampling_,
                                                  weights_, evaluator_config_);
    }
    return s;
}

bool PlanningCycle::try_levels(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                               const sampling::SamplingConfig& grid_config, const std::string& kind,
                               int level_min, int level_max, const prediction::Occupancy& world,
                               int step, const std::string& suffix, CycleResult& out,
                               bool goal_only) {
    for (int l = level_min; l <= level_max; ++l) {
        if (budget_spent(out))
            return false;
        req.grid = sampling::level_grid(grid_config, l, arc.s_dot, arc.d, vehicle_);
        if (try_rung(slot(kind + " " + std::to_string(l), false), req, world, step,
                     "level " + std::to_string(l) + suffix, out, {goal_only, true}))
            return true;
    }
    return false;
}

void PlanningCycle::locate_obstacles(const prediction::Occupancy& world, int step) {
    obstacles_.clear();
    // Only obstacles a candidate could have ahead in its lane band count: not behind the start,
    // not beyond the widest sampled offset plus the band.
    const double s_min = start_.frenet.s;
    const double d_reach =
        std::max(std::abs(sampling_.d_min), std::abs(sampling_.d_max)) + loop_.obstacle_band_m;
    const int n = sampling_.horizon_steps() + 1;
    projections_.drop_before(step);
    for (int i = 0; i < n; ++i) {
        row_.clear();
        for (const prediction::OccupancyShape& shape : world.at(step + i)) {
            // As TR1 does: shapes with a centre only (its window query skips polygons).
            Vec2 c{};
            if (shape.kind == prediction::OccupancyShape::Kind::box) {
                c = shape.box.center();
            } else if (shape.kind == prediction::OccupancyShape::Kind::circle) {
                c = shape.center;
            } else {
                continue;
            }
            const curvilinear::FrenetPoint f = projections_.at(step + i, c);
            if (f.status == curvilinear::FrameStatus::ok && f.s > s_min && std::abs(f.d) < d_reach)
                row_.push_back({f.s, f.d});
        }
        obstacles_.add_step(row_);
    }
}

bool PlanningCycle::try_rung(Slot& slot, const EvaluationRequest& req,
                             const prediction::Occupancy& world, int step, std::string name,
                             CycleResult& out, RungOptions options) {
    Evaluator& ev = *slot.evaluator;
    last_ = &ev;
    if (slot.cycle != cycle_) {  // a slot's request is the same within a cycle
        ev.evaluate(req);
        work_.grown += ev.grown() + slot.tracked.reset(ev.candidate_count(), ev.steps());
        work_.evaluated += ev.result().converted_states;
        work_.candidates += ev.candidate_count();
        slot.cycle = cycle_;
    }
    const EvaluationResult& r = ev.result();
    checks_.goal_only = options.goal_only;
    checks_.cache = &slot.tracked;
    if (options.budgeted && loop_.cycle_budget_work > 0) {
        const std::uint64_t used = work_units(work_);
        checks_.work_limit = used >= loop_.cycle_budget_work ? 0 : loop_.cycle_budget_work - used;
    }
    const Selection sel = select_collision_free(ev, world, step, checks_);
    work_ += sel.work;
    checks_.work_limit.reset();
    checks_.cache = nullptr;
    checks_.goal_only = false;
    out.reaches_goal = sel.reaches_goal;
    out.over_budget = out.over_budget || sel.cut_short;
    RungLog log{
        std::move(name),          r.sampled, r.feasible, sel.colliding, sel.off_road, r.rejections,
        sel.candidate.has_value()};
    if (logger().should_log(spdlog::level::debug)) {
        std::string why;
        for (std::size_t k = 1; k < log.rejections.size(); ++k) {
            if (log.rejections[k] > 0) {
                why += " " + std::string(checks::to_string(static_cast<checks::Infeasibility>(k))) +
                       "=" + std::to_string(log.rejections[k]);
            }
        }
        std::string held;
        if (checks_.hold_steps > 0 && log.chosen) {
            held = sel.end_held ? " (end held; " : " (end not held; ";
            held += std::to_string(sel.unheld) + " passing not held)";
        }
        logger().debug("step {}: {}: sampled {}, feasible {}, colliding {}, off road {};{}{}{}",
                       step, log.name, log.sampled, log.feasible, log.colliding, log.off_road, why,
                       log.chosen ? " -> chosen" : "", held);
    }
    out.rungs.push_back(std::move(log));
    if (!sel.candidate)
        return false;
    const std::size_t c = *sel.candidate;
    auto copy = [](std::span<const double> from, std::vector<double>& to) {
        to.assign(from.begin(), from.end());
    };
    copy(ev.x(c), out.plan.x);
    copy(ev.y(c), out.plan.y);
    copy(ev.theta(c), out.plan.theta);
    copy(ev.v(c), out.plan.v);
    copy(ev.a(c), out.plan.a);
    copy(ev.kappa(c), out.plan.kappa);
    return true;
}

spdlog::logger& PlanningCycle::logger() const {
    return logger_ != nullptr ? *logger_ : *spdlog::default_logger_raw();
}

bool PlanningCycle::budget_spent(CycleResult& out) const {
    if (loop_.cycle_budget_work == 0)
        return false;
    out.over_budget = out.over_budget || work_units(work_) >= loop_.cycle_budget_work;
    return out.over_budget;
}

CycleResult PlanningCycle::plan(const CycleRequest& q, const prediction::Occupancy& world) {
    CycleResult out = plan_budgeted(q, world);
    out.work = work_;
    return out;
}

CycleResult PlanningCycle::plan_budgeted(const CycleRequest& q,
                                         const prediction::Occupancy& world) {
    work_ = {};
    ++cycle_;  // every evaluation of the last cycle is stale
    CycleResult out;
    curvilinear::FrenetStateArc arc{};
    if (!start_from(q, arc)) {
        out.start_in_frame = false;
        return out;
    }
    EvaluationRequest req;
    req.start = start_;
    if (obstacle_cost_) {
        locate_obstacles(world, q.step);
        req.obstacles = &obstacles_;
        req.centre_offset = vehicle_.b_r;
        req.gap_offset = vehicle_.width / 2.5;  // TR1's
    }
    req.desired_speed = q.desired_speed;
    req.goal = q.goal;
    out.margin_m = loop_.safety_margin_m;
    set_margin(loop_.safety_margin_m);
    // The ladder, each rung tried only when the ones before found nothing valid.
    for (int level = sampling_.level_min; level <= sampling_.level_max; ++level) {
        if (level > sampling_.level_min && budget_spent(out))
            break;
        req.grid = sampling::level_grid(sampling_, level, arc.s_dot, arc.d, vehicle_);
        if (try_rung(slot("level " + std::to_string(level), false), req, world, q.step,
                     "level " + std::to_string(level), out, {false, level > sampling_.level_min})) {
            out.rung = level == sampling_.level_min ? Rung::sampling : Rung::densified;
            if (q.goal_due && !out.reaches_goal && checks_.reaches_goal && goal_within_reach(q))
                search_goal(req, arc, level, q, world, out);
            return out;
        }
    }
    if (has_relaxed_ && !budget_spent(out)) {
        req.grid =
            sampling::level_grid(sampling_, sampling_.level_min + 1, arc.s_dot, arc.d, vehicle_);
        if (try_rung(slot("relaxed", true), req, world, q.step, "relaxed", out, {false, true})) {
            out.rung = Rung::relaxed;
            return out;
        }
    }
    if (try_reduced_margins(req, arc, q, world, out) || try_emergency(req, arc, q, world, out))
        return out;
    if (try_manoeuvres(q, world, out)) {
        out.rung = Rung::manoeuvre;
        return out;
    }
    out.rung = Rung::previous_plan;  // the loop decides whether a previous plan exists
    return out;
}

bool PlanningCycle::start_from(const CycleRequest& q, curvilinear::FrenetStateArc& arc) {
    const curvilinear::CartesianState cs{
        q.ego.x, q.ego.y,        q.ego.psi,
        q.ego.v, q.acceleration, std::tan(q.ego.delta) / vehicle_.wheelbase()};
    const auto status = curvilinear::cartesian_to_frenet(frame_, cs, arc);
    if (status != curvilinear::StateStatus::ok && status != curvilinear::StateStatus::low_speed)
        return false;
    checks_.tracking = &vehicle_;
    checks_.start = q.ego;
    checks_.dt = sampling_.dt;
    start_.frenet = curvilinear::to_time_form(arc);
    start_.d_prime = arc.d_prime;
    start_.d_pprime = arc.d_pprime;
    return true;
}

bool PlanningCycle::goal_within_reach(const CycleRequest& q) const {
    if (!checks_.goal_near)
        return true;
    // Every path the selection judges is the KS-driven ego's, whose acceleration tracking clamps
    // to [-a_max, a_max]: its rear axle moves at most |v0| T + a_max T^2 / 2 within the horizon
    // (RK4 keeps that bound: each step's move is at most the step's mean speed times the step),
    // and goal_near allows for the box centre ahead of it. Slack for rounding.
    const int steps = sampling_.horizon_steps();
    const double T = static_cast<double>(steps) * sampling_.dt;
    const double reach = std::abs(q.ego.v) * T + 0.5 * vehicle_.a_max * T * T;
    return checks_.goal_near(q.step, q.step + steps, {q.ego.x, q.ego.y},
                             reach * (1.0 + 1e-6) + 1e-3);
}

void PlanningCycle::search_goal(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                                int level, const CycleRequest& q,
                                const prediction::Occupancy& world, CycleResult& out) {
    // The deadline is within the horizon and this choice misses the goal: a denser grid may hold
    // a way into it (e.g. a quick lane change into a goal lanelet). The search may also speed up
    // harder than the regular grid offers (end speeds up to v0 + a_max * horizon / 2): a
    // deadline is worth the acceleration. Last, the same search with the smaller margins: a
    // valid solution with little clearance beats a missed goal.
    CycleResult denser;
    sampling::SamplingConfig reach = sampling_;
    reach.accel_up_fraction = std::max(reach.accel_up_fraction, 0.5);
    std::vector<double> margins{loop_.safety_margin_m};
    margins.insert(margins.end(), loop_.last_resort_margins_m.begin(),
                   loop_.last_resort_margins_m.end());
    for (std::size_t m = 0; m < margins.size(); ++m) {
        set_margin(margins[m]);
        const int first = m == 0 ? level + 1 : sampling_.level_min;
        const std::string suffix =
            m == 0 ? " (goal)" : " (goal, margin " + std::to_string(margins[m]) + ")";
        if (try_levels(req, arc, reach, "reach", first, loop_.goal_search_level_max, world, q.step,
                       suffix, denser, true)) {
            denser.rung = m == 0 ? Rung::densified : Rung::reduced_margin;
            denser.reaches_goal = true;
            denser.margin_m = margins[m];
            denser.rungs.insert(denser.rungs.begin(), out.rungs.begin(), out.rungs.end());
            set_margin(loop_.safety_margin_m);
            out = std::move(denser);
            return;
        }
    }
    set_margin(loop_.safety_margin_m);
    out.rungs.insert(out.rungs.end(), denser.rungs.begin(), denser.rungs.end());
    out.over_budget = out.over_budget || denser.over_budget;  // the valid plan so far stays
}

bool PlanningCycle::try_reduced_margins(EvaluationRequest& req,
                                        const curvilinear::FrenetStateArc& arc,
                                        const CycleRequest& q, const prediction::Occupancy& world,
                                        CycleResult& out) {
    // Nothing clears the obstacles with the normal margin, not even with relaxed steering: the
    // sampling levels again with the smaller margins, before stopping.
    for (double margin : loop_.last_resort_margins_m) {
        set_margin(margin);
        if (try_levels(req, arc, sampling_, "level", sampling_.level_min, sampling_.level_max,
                       world, q.step, " (margin " + std::to_string(margin) + ")", out, false)) {
            out.rung = Rung::reduced_margin;
            out.margin_m = margin;
            set_margin(loop_.safety_margin_m);
            return true;
        }
    }
    set_margin(loop_.safety_margin_m);
    return false;
}

bool PlanningCycle::try_emergency(EvaluationRequest& req, const curvilinear::FrenetStateArc& arc,
                                  const CycleRequest& q, const prediction::Occupancy& world,
                                  CycleResult& out) {
    // Stopping profiles at the configured decelerations across the lateral bundle.
    req.grid = sampling::level_grid(sampling_, sampling_.level_min, arc.s_dot, arc.d, vehicle_);
    req.mode = LongitudinalMode::stopping;
    req.desired_speed = 0.0;
    req.goal = costs::GoalWindow{};
    for (double f : loop_.emergency_decelerations) {
        req.stop_deceleration = f * vehicle_.a_max;
        if (try_rung(slot("emergency " + std::to_string(f), has_relaxed_), req, world, q.step,
                     "emergency " + std::to_string(f), out, {false, false})) {
            out.rung = Rung::emergency;
            return true;
        }
    }
    return false;
}

bool PlanningCycle::try_manoeuvres(const CycleRequest& q, const prediction::Occupancy& world,
                                   CycleResult& out) {
    if (manoeuvres_.empty())
        return false;
    const std::size_t n = static_cast<std::size_t>(sampling_.horizon_steps()) + 1;
    std::vector<double> margins{loop_.safety_margin_m};
    margins.insert(margins.end(), loop_.last_resort_margins_m.begin(),
                   loop_.last_resort_margins_m.end());
    std::vector<double> sx(n), sy(n), st(n), sv(n);
    for (double margin : margins) {
        set_margin(margin);
        RungLog log{"manoeuvre (margin " + std::to_string(margin) + ")"};
        // Reaching the goal first (earliest), then progress along the reference.
        std::optional<std::size_t> best;
        double best_score = -1e300;
        for (std::size_t k = 0; k < manoeuvres_.size(); ++k) {
            drive_manoeuvre(vehicle_, q.ego, manoeuvres_[k], sampling_.dt, n, manoeuvre_plan_);
            ++log.sampled;
            ++log.feasible;
            simulate_tracking(vehicle_, q.ego, manoeuvre_plan_.v, manoeuvre_plan_.kappa,
                              sampling_.dt, sx, sy, st, sv);
            std::size_t len = n;
            bool goal = false;
            if (checks_.reaches_goal) {
                for (std::size_t i = 0; i < n; ++i) {
                    if (checks_.reaches_goal(q.step + static_cast<int>(i), sx[i], sy[i], st[i],
                                             sv[i])) {
                        len = i + 1;
                        goal = true;
                        break;
                    }
                }
            }
            const std::span<const double> x{sx.data(), len}, y{sy.data(), len}, th{st.data(), len};
            work_.tracked += n;
            work_.collision += len;  // at most: the check stops at a hit
            if (checks::first_collision(world, q.step, x, y, th, checks_.ego)) {
                ++log.colliding;
                continue;
            }
            work_.road += len;
            if (checks_.road != nullptr &&
                !stays_on_road(*checks_.road, x, y, th, checks_.road_box)) {
                ++log.off_road;
                continue;
            }
            double score = 0.0;
            if (goal) {
                score = 1e12 - static_cast<double>(len);
            } else {
                const auto f = frame_.to_frenet({sx[n - 1], sy[n - 1]});
                score = f.status == curvilinear::FrameStatus::ok ? f.s - start_.frenet.s : -1e6;
            }
            if (score > best_score) {
                best_score = score;
                best = k;
                out.reaches_goal = goal;
            }
        }
        log.chosen = best.has_value();
        logger().debug("step {}: {}: sampled {}, colliding {}, off road {}{}", q.step, log.name,
                       log.sampled, log.colliding, log.off_road, log.chosen ? " -> chosen" : "");
        out.rungs.push_back(std::move(log));
        if (best) {
            drive_manoeuvre(vehicle_, q.ego, manoeuvres_[*best], sampling_.dt, n, out.plan);
            out.margin_m = margin;
            set_margin(loop_.safety_margin_m);
            return true;
        }
    }
    set_margin(loop_.safety_margin_m);
    return false;
}

}  // namespace frenetix::planner
