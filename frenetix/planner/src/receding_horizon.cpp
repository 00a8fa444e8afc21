#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/planner/dash.hpp>
#include <frenetix/planner/goal_aim.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/tracking.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

namespace frenetix::planner {

std::string_view to_string(RunStatus s) {
    switch (s) {
        case RunStatus::goal_reached:
            return "goal_reached";
        case RunStatus::collision:
            return "collision";
        case RunStatus::goal_not_reached:
            return "goal_not_reached";
        case RunStatus::no_route:
            return "no_route";
        case RunStatus::time_limit:
            return "time_limit";
        case RunStatus::aborted:
            return "aborted";
    }
    return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

/// Speed limits of the route's lanelets, looked up by the lanelet under the vehicle centre.
class SpeedLimits {
  public:
    SpeedLimits(const scenario::Scenario& s, const curvilinear::Route& route, double fallback)
        : fallback_(fallback) {
        for (int id : route.lanelets) {
            const auto* l = s.find_lanelet(id);
            if (l == nullptr)
                continue;
            Entry e;
            e.limit = s.speed_limit(id);
            e.ring = l->left.points;
            e.ring.insert(e.ring.end(), l->right.points.rbegin(), l->right.points.rend());
            entries_.push_back(std::move(e));
        }
    }
    double at(Vec2 p) {
        for (const auto& e : entries_) {
            if (point_in_polygon(p, e.ring, 1e-6)) {
                last_ = e.limit ? *e.limit : fallback_;
                return last_;
            }
        }
        return last_ > 0.0 ? last_ : fallback_;
    }

  private:
    struct Entry {
        std::optional<double> limit;
        std::vector<Vec2> ring;
    };
    std::vector<Entry> entries_;
    double fallback_ = 0.0;
    double last_ = 0.0;
};

}  // namespace

WorldSource ground_truth_world(const scenario::Scenario& scenario,
                               const prediction::PredictionConfig& config) {
    return [scenario, config](int step, int steps, const prediction::ReachFilter& reach) {
        return prediction::Occupancy::build(scenario, step, steps, config, reach);
    };
}

namespace {

/// The initial state in the KS model's convention (rear axle), and as the solution's first
/// state: the initial state as given (the checker compares them).
KsState initial_ego(const VehicleParameters& veh, const scenario::PlanningProblem& p,
                    ProblemRun& run) {
    const auto& init = p.initial_state;
    const KsState ego =
        centre_to_rear(veh, init.position.x, init.position.y,
                       init.steering_angle ? init.steering_angle->value() : 0.0,
                       init.velocity ? init.velocity->value() : 0.0, init.orientation.value());
    run.states.push_back(scenario::solution_state_of(veh, ego, init.time.start));
    run.states[0].x = init.position.x;
    run.states[0].y = init.position.y;
    return ego;
}

/// The problem gives no steering angle (the checker compares none): start with the wheels turned
/// as the reference curves under the ego, no more than the friction circle allows at the initial
/// speed.
void steer_as_reference(const VehicleParameters& veh, const curvilinear::CurvilinearFrame& frame,
                        KsState& ego, ProblemRun& run) {
    double cx = 0.0, cy = 0.0;
    rear_to_centre(veh, ego, cx, cy);
    const auto f = frame.to_frenet({cx, cy});
    if (f.status != curvilinear::FrameStatus::ok)
        return;
    const double wanted = std::atan(veh.wheelbase() * frame.at(f.s).kappa);
    const double friction = ego.v > 1e-6
                                ? std::atan(0.99 * veh.a_max * veh.wheelbase() / (ego.v * ego.v))
                                : veh.delta_max;
    const double limit = std::min({friction, 0.99 * veh.delta_max, -0.99 * veh.delta_min});
    ego.delta = std::clamp(wanted, -limit, limit);
    run.states[0].steering_angle = ego.delta;
}

/// The last time step the loop plans for: the latest goal time (or a fixed run without one),
/// plus the allowed extra steps.
int last_time_step(const scenario::PlanningProblem& p, const LoopConfig& loop) {
    int last = std::numeric_limits<int>::min();
    for (const auto& g : p.goal_states)
        last = std::max(last, g.time.end);
    if (p.goal_states.empty())
        last = p.initial_state.time.start + loop.steps_without_goal_time;
    return last + loop.max_extra_steps;
}

/// "<id> problem P step K: fallback <rung> [rung: sampled N, feasible N, colliding N, off road
/// N]..." for every rung the cycle tried.
void log_fallback(spdlog::logger& log, const std::string& benchmark_id, int problem, int step,
                  const CycleResult& result) {
    std::string rungs;
    for (const auto& r : result.rungs) {
        rungs += " [" + r.name + ": sampled " + std::to_string(r.sampled) + ", feasible " +
                 std::to_string(r.feasible) + ", colliding " + std::to_string(r.colliding) +
                 ", off road " + std::to_string(r.off_road) + "]";
    }
    log.info("{} problem {} step {}: fallback {}{}", benchmark_id, problem, step,
             to_string(result.rung), rungs);
}

/// The plan the ego follows from here: the cycle's, else the rest of the previous one, else none
/// (brake); counted in `run`.
void adopt(CycleResult& result, Plan& plan, std::size_t& plan_index, ProblemRun& run) {
    ++run.cycles;
    run.cycle_work.push_back(work_units(result.work));
    if (result.rung != Rung::sampling)
        ++run.fallbacks;
    if (result.over_budget)
        ++run.over_budget;
    if (!result.plan.empty()) {
        plan = result.plan;  // a copy: the cycle observer is shown the chosen plan too
        plan_index = 0;
    } else if (plan_index + 1 < plan.size()) {
        result.rung = Rung::previous_plan;
    } else {
        result.rung = Rung::brake;
        plan.x.clear();
    }
    ++run.decided[static_cast<std::size_t>(result.rung)];
}

/// One step of the KS-driven ego tracking the plan's next point (or braking along the current
/// curvature without a plan).
KsInput track(const VehicleParameters& veh, const KsState& ego, const Plan& plan,
              std::size_t plan_index, double dt) {
    TrackingTarget target{ego.x, ego.y, ego.psi, std::max(0.0, ego.v - veh.a_max * dt),
                          std::tan(ego.delta) / veh.wheelbase()};
    if (plan_index + 1 < plan.size()) {
        const std::size_t k = plan_index + 1;
        target = {plan.x[k], plan.y[k], plan.theta[k], plan.v[k], plan.kappa[k]};
    }
    return tracking_input(veh, ego, target, dt);
}

/// Whether the run ends before planning at this state: goal reached, the last time step passed,
/// or the wall-time limit used up (status and message set in `run`).
bool run_ends(const scenario::Scenario& s, const scenario::PlanningProblem& p,
              const checks::GoalQuery& now, int last_step, double elapsed_s, double limit_s,
              ProblemRun& run) {
    if (checks::is_goal_reached(now, p, s)) {
        run.status = RunStatus::goal_reached;
        return true;
    }
    if (now.time_step >= last_step) {
        run.status = RunStatus::goal_not_reached;
        run.message = "goal not reached by time step " + std::to_string(last_step);
        return true;
    }
    if (elapsed_s > limit_s) {
        run.status = RunStatus::time_limit;
        run.message = "wall-time limit of " + std::to_string(limit_s) + " s reached at time step " +
                      std::to_string(now.time_step);
        return true;
    }
    return false;
}

/// The execution hook (an interactive simulation) refused the state just executed.
bool stopped_by_simulation(const ExecutionHook& executed, ProblemRun& run) {
    if (!executed || executed(run.states.back()))
        return false;
    run.status = RunStatus::aborted;
    run.message =
        "stopped by the simulation at time step " + std::to_string(run.states.back().time);
    return true;
}

/// The executed state against the world at its time step (the bare box). The loop asks the
/// world of that step, not the last step's prediction of it: in a co-simulation that is where
/// the traffic went (SUMO's state after the step); a car that braked or changed lanes made runs
/// stop on a predicted collision that never happened. With ground truth the two are the same.
bool collides(const prediction::Occupancy& world, int step, const KsState& ego,
              const checks::EgoFootprint& bare, ProblemRun& run) {
    const double xs[1] = {ego.x}, ys[1] = {ego.y}, th[1] = {ego.psi};
    const auto hit = checks::first_collision(world, step, xs, ys, th, bare);
    if (!hit)
        return false;
    run.status = RunStatus::collision;
    run.message = hit->describe();
    return true;
}

/// The selection's goal test on a planned point (rear axle): its box centre against the goal.
std::function<bool(int, double, double, double, double)> goal_test(const checks::PreparedGoal& goal,
                                                                   const VehicleParameters& veh) {
    return [&goal, &veh](int step, double x, double y, double theta, double v) {
        return goal.reached({ahead_of({x, y}, theta, veh.b_r), theta, v, step});
    };
}

/// The selection's quick bound: a planned point within `reach` of `from` has its box centre
/// within reach + b_r of it.
std::function<bool(int, int, Vec2, double)> goal_near(const checks::PreparedGoal& goal,
                                                      const VehicleParameters& veh) {
    return [&goal, &veh](int first, int last, Vec2 from, double reach) {
        return goal.may_reach(first, last, from, reach + veh.b_r);
    };
}

/// Where the ego can be within the horizon: obstacles farther away are not needed this cycle.
prediction::ReachFilter reach_of(Vec2 centre, double v, int horizon, double dt,
                                 const VehicleParameters& veh, const LoopConfig& loop) {
    const double reach = v * horizon * dt + 0.5 * veh.a_max * std::pow(horizon * dt, 2);
    return {centre, reach + veh.length + loop.reach_margin_m};
}

/// The steps after the current one each cycle's world covers: the horizon, and the end hold's
/// look past it (the world must hold what can get there by then).
int world_steps(const LoopConfig& loop, const sampling::SamplingConfig& sampling) {
    const int held =
        loop.end_hold ? static_cast<int>(std::lround(loop.end_hold->seconds / sampling.dt)) : 0;
    return sampling.horizon_steps() + held;
}

/// Problem p's route, reference path and frame: the runs' shared ones, else its own.
std::shared_ptr<const curvilinear::RouteReport> route_of(const scenario::Scenario& s,
                                                         const scenario::PlanningProblem& p,
                                                         const PlannerSetup& setup) {
    if (setup.cache)
        return setup.cache->route(s, p, setup.route);
    return std::make_shared<const curvilinear::RouteReport>(
        curvilinear::analyze_route(s, p, setup.route));
}

/// The route was not found (status and message set in `run`).
bool no_route(const curvilinear::RouteReport& report, ProblemRun& run) {
    if (report.route.found && report.frame)
        return false;
    run.status = RunStatus::no_route;
    run.message = report.reason;
    return true;
}

/// A goal-dash run (LoopConfig::goal_dash): the first dash of the grid from the initial state
/// into the goal, against the world over every step up to the goal's last, becomes the run's
/// states; without one the run ends where it starts.
ProblemRun dash_run(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                    const PlannerSetup& setup, const checks::DrivableArea& road,
                    const WorldSource& world, const curvilinear::CurvilinearFrame& frame,
                    const checks::PreparedGoal& goal, const KsState& ego, int last_step,
                    ProblemRun run) {
    const VehicleParameters& veh = setup.vehicle;
    const int first = p.initial_state.time.start, steps = std::max(last_step - first, 0);
    double cx = 0.0, cy = 0.0;
    rear_to_centre(veh, ego, cx, cy);
    const prediction::Occupancy occupancy =
        world(first, steps + 1, reach_of({cx, cy}, ego.v, steps, s.dt(), veh, setup.planner.loop));
    const DashWorld w{occupancy, road, goal, frame, {veh.length, veh.width, veh.b_r}};
    std::uint64_t simulated = 0;
    const auto dash =
        find_dash(veh, ego, first, last_step, s.dt(), setup.planner.loop.goal_dash, w, &simulated);
    spdlog::logger& log = setup.logger ? *setup.logger : *spdlog::default_logger_raw();
    log.debug("goal dash: {} after {} KS steps", dash ? "found" : "none", simulated);
    if (!dash) {
        run.status = RunStatus::goal_not_reached;
        run.message = "no goal dash reaches the goal by time step " + std::to_string(last_step) +
                      " (" + std::to_string(simulated) + " KS steps simulated)";
        return run;
    }
    for (std::size_t i = 0; i < dash->size(); ++i)
        run.states.push_back(
            scenario::solution_state_of(veh, (*dash)[i], first + static_cast<int>(i) + 1));
    run.status = RunStatus::goal_reached;
    return run;
}

}  // namespace

ProblemRun run_problem(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                       const PlannerSetup& setup, const checks::DrivableArea& road,
                       const WorldSource& world, const CycleObserver& observer,
                       const ExecutionHook& executed) {
    const SecondsClock clock = or_steady(setup.clock);
    const double started = clock(), dt = s.dt();
    const VehicleParameters& veh = setup.vehicle;
    const LoopConfig& loop = setup.planner.loop;
    sampling::SamplingConfig sampling = setup.planner.sampling;
    sampling.dt = dt;  // plan on the scenario's time grid
    const int seen = world_steps(loop, sampling);
    ProblemRun run;
    run.planning_problem_id = p.id;
    KsState ego = initial_ego(veh, p, run);
    double accel = p.initial_state.acceleration ? p.initial_state.acceleration->value() : 0.0;
    const auto report = route_of(s, p, setup);
    if (no_route(*report, run))
        return run;
    const curvilinear::CurvilinearFrame& frame = *report->frame;
    if (loop.initial_steering_from_reference && !p.initial_state.steering_angle)
        steer_as_reference(veh, frame, ego, run);
    const GoalAim aim = make_goal_aim(s, p, frame);
    const int last_step = last_time_step(p, loop);
    SpeedLimits limits(s, report->route, std::max(loop.default_speed_mps, ego.v));
    const checks::PreparedGoal goal(p, s);  // before the cycle: its goal test refers to it
    if (!loop.goal_dash.accel_fractions.empty())
        return dash_run(s, p, setup, road, world, frame, goal, ego, last_step, std::move(run));
    PlanningCycle cycle(frame, veh, sampling, setup.planner.costs, setup.planner.evaluator, loop,
                        &road);
    const checks::EgoFootprint bare{veh.length, veh.width, veh.b_r};
    cycle.set_goal_test(goal_test(goal, veh), goal_near(goal, veh));
    spdlog::logger& log = setup.logger ? *setup.logger : *spdlog::default_logger_raw();
    cycle.set_logger(&log);

    Plan plan;
    std::size_t plan_index = 0;  // index into plan of the executed state
    int since_replan = loop.replan_every_steps;
    for (int step = p.initial_state.time.start;; ++step) {
        double cx = 0.0, cy = 0.0;
        rear_to_centre(veh, ego, cx, cy);
        const prediction::Occupancy occupancy =
            world(step, seen + 1, reach_of({cx, cy}, ego.v, seen, dt, veh, loop));
        if ((step > p.initial_state.time.start && collides(occupancy, step, ego, bare, run)) ||
            run_ends(s, p, {{cx, cy}, ego.psi, ego.v, step}, last_step, clock() - started,
                     loop.wall_time_limit_s, run))
            break;
        if (since_replan >= loop.replan_every_steps || plan_index + 1 >= plan.size()) {
            const auto cycle_start = Clock::now();
            const auto f = frame.to_frenet({cx, cy});
            const double v_cap = limits.at({cx, cy});
            const CycleRequest req{
                ego,
                accel,
                step,
                desired_speed(aim, f.s, ego.v, step, dt, v_cap, sampling.horizon, loop),
                goal_window(aim, step, dt, veh.b_r, loop),
                (last_step - step) * dt <= sampling.horizon};  // goal due within the horizon
            log.debug("step {}: s {:.2f} d {:.2f} v {:.2f} desired {:.2f} (cap {:.2f})", step, f.s,
                      f.d, ego.v, req.desired_speed, v_cap);
            if (setup.probe)
                setup.probe(cycle, req, occupancy);
            CycleResult result = cycle.plan(req, occupancy);
            adopt(result, plan, plan_index, run);
            since_replan = 0;
            run.cycle_ms.push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - cycle_start).count());
            if (result.rung != Rung::sampling)
                log_fallback(log, s.meta().benchmark_id, p.id, step, result);
            if (observer && !observer(step, cycle, result))
                break;
        }
        const KsInput u = track(veh, ego, plan, plan_index, dt);
        ego = ks_integrate(veh, ego, u, dt);
        accel = u.a;
        ++plan_index;
        ++since_replan;
        run.states.push_back(scenario::solution_state_of(veh, ego, step + 1));
        if (stopped_by_simulation(executed, run))
            break;
    }
    return run;
}

ScenarioRun plan_scenario(const scenario::Scenario& scenario, const PlannerSetup& setup,
                          const CycleObserver& observer) {
    ScenarioRun out;
    out.solution.scenario_id = scenario.meta().benchmark_id;
    scenario::Scenario world_scenario = scenario;
    int next_id = scenario.max_id() + 1;
    for (const auto& p : scenario.planning_problems()) {
        std::optional<checks::DrivableArea> own;
        const checks::DrivableArea& road =
            setup.cache
                ? setup.cache->road(world_scenario, setup.planner.road)
                : own.emplace(checks::DrivableArea::build(world_scenario, setup.planner.road));
        ProblemRun run =
            run_problem(world_scenario, p, setup, road,
                        ground_truth_world(world_scenario, setup.planner.prediction), observer);
        scenario::PlanningProblemSolution sol;
        sol.planning_problem_id = p.id;
        sol.vehicle_model = scenario::VehicleModel::KS;
        sol.vehicle_type = setup.vehicle.type;
        sol.cost_function = scenario::CostFunction::TR1;
        sol.states = run.states;
        out.solution.problems.push_back(std::move(sol));
        // Later egos see this one as a dynamic obstacle.
        if (run.states.size() > 1 && &p != &scenario.planning_problems().back()) {
            scenario::ScenarioData data = world_scenario.data();
            std::vector<scenario::State> states;
            for (const auto& st : run.states)
                states.push_back(
                    scenario::exact_state({st.x, st.y}, st.orientation, st.velocity, st.time));
            data.obstacles.push_back(scenario::rectangle_obstacle(
                next_id++, scenario::ObstacleRole::dynamic_obstacle, scenario::ObstacleType::car,
                setup.vehicle.length, setup.vehicle.width, std::move(states)));
            world_scenario = scenario::Scenario::create(std::move(data), scenario.origin());
        }
        out.problems.push_back(std::move(run));
    }
    return out;
}

}  // namespace frenetix::planner
