#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/planner/goal_aim.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/planner/tracking.hpp>
#include <frenetix/scenario/ks_solution_state.hpp>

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

ProblemRun run_problem(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                       const PlannerSetup& setup, const checks::DrivableArea& road,
                       const WorldSource& world, const CycleObserver& observer,
                       const ExecutionHook& executed) {
    const auto started = Clock::now();
    const VehicleParameters& veh = setup.vehicle;
    const LoopConfig& loop = setup.planner.loop;
    sampling::SamplingConfig sampling = setup.planner.sampling;
    sampling.dt = s.dt();  // plan on the scenario's time grid
    const double dt = s.dt();
    const int horizon = sampling.horizon_steps();

    ProblemRun run;
    run.planning_problem_id = p.id;
    const int t0 = p.initial_state.time.start;
    KsState ego = centre_to_rear(
        veh, p.initial_state.position.x, p.initial_state.position.y,
        p.initial_state.steering_angle ? p.initial_state.steering_angle->value() : 0.0,
        p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0,
        p.initial_state.orientation.value());
    double accel = p.initial_state.acceleration ? p.initial_state.acceleration->value() : 0.0;
    run.states.push_back(scenario::solution_state_of(veh, ego, t0));
    // The first state is the initial state as given (the checker compares them).
    run.states[0].x = p.initial_state.position.x;
    run.states[0].y = p.initial_state.position.y;

    const auto report = curvilinear::analyze_route(s, p, setup.route.route,
                                                   setup.route.reference_path, setup.route.frame);
    if (!report.route.found || !report.frame) {
        run.status = RunStatus::no_route;
        run.message = report.reason;
        return run;
    }
    const curvilinear::CurvilinearFrame& frame = *report.frame;
    if (loop.initial_steering_from_reference && !p.initial_state.steering_angle) {
        // The problem gives no steering angle (the checker compares none): start with the wheels
        // turned as the reference curves under the ego, no more than the friction circle allows
        // at the initial speed.
        double cx = 0.0, cy = 0.0;
        rear_to_centre(veh, ego, cx, cy);
        const auto f = frame.to_frenet({cx, cy});
        if (f.status == curvilinear::FrameStatus::ok) {
            const double wanted = std::atan(veh.wheelbase() * frame.at(f.s).kappa);
            const double friction =
                ego.v > 1e-6 ? std::atan(0.99 * veh.a_max * veh.wheelbase() / (ego.v * ego.v))
                             : veh.delta_max;
            const double limit = std::min({friction, 0.99 * veh.delta_max, -0.99 * veh.delta_min});
            ego.delta = std::clamp(wanted, -limit, limit);
            run.states[0].steering_angle = ego.delta;
        }
    }
    const GoalAim aim = make_goal_aim(s, p, frame);
    int last_step = std::numeric_limits<int>::min();
    for (const auto& g : p.goal_states)
        last_step = std::max(last_step, g.time.end);
    if (p.goal_states.empty())
        last_step = t0 + loop.steps_without_goal_time;
    last_step += loop.max_extra_steps;
    SpeedLimits limits(s, report.route, std::max(loop.default_speed_mps, ego.v));
    PlanningCycle cycle(frame, veh, sampling, setup.planner.costs, setup.planner.evaluator, loop,
                        &road);
    const checks::EgoFootprint bare{veh.length, veh.width, veh.b_r};
    cycle.set_goal_test([&s, &p, &veh](int step, double x, double y, double theta, double v) {
        const Vec2 centre{x + veh.b_r * std::cos(theta), y + veh.b_r * std::sin(theta)};
        return checks::is_goal_reached({centre, theta, v, step}, p, s);
    });

    Plan plan;
    std::size_t plan_index = 0;  // index into plan of the executed state
    int since_replan = loop.replan_every_steps;
    for (int step = t0;; ++step) {
        double cx = 0.0, cy = 0.0;
        rear_to_centre(veh, ego, cx, cy);
        if (checks::is_goal_reached({{cx, cy}, ego.psi, ego.v, step}, p, s)) {
            run.status = RunStatus::goal_reached;
            break;
        }
        if (step >= last_step) {
            run.status = RunStatus::goal_not_reached;
            run.message = "goal not reached by time step " + std::to_string(last_step);
            break;
        }
        if (std::chrono::duration<double>(Clock::now() - started).count() >
            loop.wall_time_limit_s) {
            run.status = RunStatus::time_limit;
            run.message = "wall-time limit of " + std::to_string(loop.wall_time_limit_s) +
                          " s reached at time step " + std::to_string(step);
            break;
        }
        const double reach_len = ego.v * horizon * dt + 0.5 * veh.a_max * std::pow(horizon * dt, 2);
        const prediction::Occupancy occupancy =
            world(step, horizon + 1, {{cx, cy}, reach_len + veh.length + loop.reach_margin_m});
        if (since_replan >= loop.replan_every_steps || plan_index + 1 >= plan.size()) {
            const auto cycle_start = Clock::now();
            const auto f = frame.to_frenet({cx, cy});
            const double v_cap = limits.at({cx, cy});
            CycleRequest req{
                ego,
                accel,
                step,
                desired_speed(aim, f.s, ego.v, step, dt, v_cap, sampling.horizon, loop),
                goal_window(aim, step, dt, veh.b_r, loop),
                (last_step - step) * dt <= sampling.horizon};
            spdlog::debug("step {}: s {:.2f} d {:.2f} v {:.2f} desired {:.2f} (cap {:.2f})", step,
                          f.s, f.d, ego.v, req.desired_speed, v_cap);
            CycleResult result = cycle.plan(req, occupancy);
            ++run.cycles;
            if (result.rung != Rung::sampling)
                ++run.fallbacks;
            if (!result.plan.empty()) {
                plan = result.plan;  // a copy: the observer below is shown the chosen plan too
                plan_index = 0;
                if (result.rung == Rung::emergency)
                    ++run.emergencies;
            } else if (plan_index + 1 < plan.size()) {
                result.rung = Rung::previous_plan;
                ++run.previous_plans;
            } else {
                result.rung = Rung::brake;
                plan.x.clear();
                ++run.brakes;
            }
            since_replan = 0;
            run.cycle_ms.push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - cycle_start).count());
            if (result.rung != Rung::sampling) {
                std::string rungs;
                for (const auto& r : result.rungs) {
                    rungs += " [" + r.name + ": sampled " + std::to_string(r.sampled) +
                             ", feasible " + std::to_string(r.feasible) + ", colliding " +
                             std::to_string(r.colliding) + ", off road " +
                             std::to_string(r.off_road) + "]";
                }
                spdlog::info("{} problem {} step {}: fallback {}{}", s.meta().benchmark_id, p.id,
                             step, to_string(result.rung), rungs);
            }
            if (observer && !observer(step, cycle, result))
                break;
        }
        // Track the next plan point (or brake along the current curvature without a plan).
        TrackingTarget target{ego.x, ego.y, ego.psi, std::max(0.0, ego.v - veh.a_max * dt),
                              std::tan(ego.delta) / veh.wheelbase()};
        if (plan_index + 1 < plan.size()) {
            const std::size_t k = plan_index + 1;
            target = {plan.x[k], plan.y[k], plan.theta[k], plan.v[k], plan.kappa[k]};
        }
        const KsInput u = tracking_input(veh, ego, target, dt);
        ego = ks_integrate(veh, ego, u, dt);
        accel = u.a;
        ++plan_index;
        ++since_replan;
        run.states.push_back(scenario::solution_state_of(veh, ego, step + 1));
        if (executed && !executed(run.states.back())) {
            run.status = RunStatus::aborted;
            run.message = "stopped by the simulation at time step " + std::to_string(step + 1);
            break;
        }
        // The executed state against the world at its time step (the bare box).
        const double xs[1] = {ego.x}, ys[1] = {ego.y}, th[1] = {ego.psi};
        if (const auto hit = checks::first_collision(occupancy, step + 1, xs, ys, th, bare)) {
            run.status = RunStatus::collision;
            run.message = "collision with obstacle " + std::to_string(hit->obstacle_id) +
                          " at time step " + std::to_string(hit->step);
            break;
        }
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
        const checks::DrivableArea road =
            checks::DrivableArea::build(world_scenario, setup.planner.road);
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
            scenario::Obstacle o;
            o.id = next_id++;
            o.role = scenario::ObstacleRole::dynamic_obstacle;
            o.type = scenario::ObstacleType::car;
            o.shape = {scenario::Rectangle{setup.vehicle.length, setup.vehicle.width, {}, 0.0}};
            auto to_state = [](const scenario::SolutionState& st) {
                scenario::State x;
                x.position = {st.x, st.y};
                x.orientation = scenario::RealRange::of(st.orientation);
                x.time = scenario::StepRange::of(st.time);
                x.velocity = scenario::RealRange::of(st.velocity);
                return x;
            };
            o.initial_state = to_state(run.states.front());
            for (std::size_t i = 1; i < run.states.size(); ++i)
                o.trajectory.push_back(to_state(run.states[i]));
            data.obstacles.push_back(std::move(o));
            world_scenario = scenario::Scenario::create(std::move(data), scenario.origin());
        }
        out.problems.push_back(std::move(run));
    }
    return out;
}

}  // namespace frenetix::planner
