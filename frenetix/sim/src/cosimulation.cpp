#include <chrono>
#include <cmath>
#include <map>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/prediction/lane_following.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/sim/cosimulation.hpp>
#include <frenetix/sim/traffic_record.hpp>

namespace frenetix::sim {

namespace {

using Clock = std::chrono::steady_clock;

int final_step(const scenario::Obstacle& o) {
    return o.trajectory.empty() ? o.initial_state->time.start : o.trajectory.back().time.start;
}

/// `o` driven on from its last recorded state at constant velocity for 10 s: a replayed
/// vehicle SUMO departs where its replay ends, predicted past that end.
scenario::Obstacle extended(scenario::Obstacle o, double dt) {
    if (!o.initial_state)
        return o;
    const scenario::State last = o.trajectory.empty() ? *o.initial_state : o.trajectory.back();
    const double heading = last.orientation.value();
    const double v = last.velocity ? last.velocity->value() : 0.0;
    const Vec2 u{std::cos(heading), std::sin(heading)};
    for (int k = 1; k <= static_cast<int>(std::lround(10.0 / dt)); ++k) {
        o.trajectory.push_back(scenario::exact_state(last.position + (k * dt * v) * u, heading, v,
                                                     last.time.start + k));
    }
    return o;
}

/// One co-simulation run: the traffic as the simulator reports it, the world the planner sees,
/// and what the ego's executed states do to the simulation.
class Cosimulation {
  public:
    Cosimulation(const scenario::Scenario& s, TrafficSimulator& sim,
                 const planner::PlannerSetup& setup, const SimulationConfig& config)
        : s_(s), sim_(sim), setup_(setup), config_(config), recorder_(s.max_id() + 1), lanes_(s) {
        for (const int id : config.handed_over)
            if (const auto* o = s.find_obstacle(id))
                extended_.emplace(id, extended(*o, config.dt));
    }

    /// Inserts the ego and reads the traffic at the end of the presimulation (= step t0).
    void start(const EgoPose& ego, int t0, CosimResult& out) {
        try {
            sim_.insert_ego(ego, config_.ego_length, config_.ego_width);
            adopt(t0);
        } catch (const SimulationError& e) {
            out.error = e.what();
        }
    }

    /// The vehicles as SUMO has them now, predicted from their states.
    prediction::Occupancy world(int step, int steps, const prediction::ReachFilter& reach) {
        step_start_ = Clock::now();
        obstacles_.clear();
        for (const auto& v : current_) {
            // The recording's ID (one per vehicle for the whole run), not a per-step count.
            scenario::Obstacle o = traffic_obstacle(v, recorder_.id_of(v.id), step);
            // The turn rate from the last two headings: a vehicle turning at a junction is
            // predicted along its arc (CTRV), not straight across the neighbouring lanes.
            if (const auto it = previous_heading_.find(v.id); it != previous_heading_.end()) {
                const double w = std::remainder(v.theta - it->second, kTwoPi) / config_.dt;
                o.initial_state->yaw_rate = scenario::RealRange::of(w);
            }
            // Along its lanes, at every fork each way: a turn foreseen before it begins.
            if (setup_.planner.prediction.along_lanes)
                o.occupancy_set =
                    lanes_.predict(o, s_.dt(), step, steps, setup_.planner.prediction);
            obstacles_.push_back(std::move(o));
        }
        if (config_.replay_obstacles) {
            for (const auto& o : s_.obstacles()) {
                const auto it = extended_.find(o.id);
                const bool replayed_now = it != extended_.end() && final_step(o) >= step;
                obstacles_.push_back(replayed_now ? it->second : o);
            }
        }
        return prediction::Occupancy::build(obstacles_, s_.dt(), step, steps,
                                            setup_.planner.prediction, reach);
    }

    /// Moves the ego in the simulator and advances it one step; false ends the run.
    bool executed(const scenario::SolutionState& st, CosimResult& out) {
        if (!out.error.empty())
            return false;
        try {
            sim_.move_ego({{st.x, st.y}, st.orientation, st.velocity});
            sim_.step();
            previous_heading_.clear();
            for (const auto& v : current_)
                previous_heading_[v.id] = v.theta;
            adopt(st.time);
        } catch (const SimulationError& e) {
            out.error = e.what();
            return false;
        }
        out.step_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - step_start_).count());
        return true;
    }

    /// The simulator's vehicles become the current ones once plausible and recorded (so that
    /// every current vehicle has its recorded ID).
    void adopt(int step) {
        std::vector<VehicleState> now = sim_.vehicles();
        require_plausible(now);
        recorder_.record(step, now);
        current_ = std::move(now);
    }

    [[nodiscard]] const std::vector<scenario::Obstacle>& recorded() const {
        return recorder_.obstacles();
    }

  private:
    const scenario::Scenario& s_;
    TrafficSimulator& sim_;
    const planner::PlannerSetup& setup_;
    const SimulationConfig& config_;
    TrafficRecorder recorder_;
    prediction::LaneGraph lanes_;
    std::vector<VehicleState> current_;
    std::map<std::string, double> previous_heading_;  ///< of current_'s vehicles a step earlier
    std::vector<scenario::Obstacle> obstacles_;       ///< world()'s, reused every step
    /// The handed-over obstacles predicted on past their replay (while it lasts).
    std::map<int, scenario::Obstacle> extended_;
    Clock::time_point step_start_ = Clock::now();
};

/// The KS/TR1 solution of the run; a run that failed before its first step keeps the initial
/// state as given.
scenario::Solution solution_of(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                               const planner::PlannerSetup& setup, CosimResult& out) {
    if (!out.error.empty() && out.run.states.empty()) {
        scenario::SolutionState first;
        first.time = p.initial_state.time.start;
        first.x = p.initial_state.position.x;
        first.y = p.initial_state.position.y;
        first.orientation = p.initial_state.orientation.value();
        first.velocity = p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0;
        out.run.states.push_back(first);
    }
    scenario::Solution solution;
    solution.scenario_id = s.meta().benchmark_id;
    scenario::PlanningProblemSolution sol;
    sol.planning_problem_id = p.id;
    sol.vehicle_model = scenario::VehicleModel::KS;
    sol.vehicle_type = setup.vehicle.type;
    sol.cost_function = scenario::CostFunction::TR1;
    sol.states = out.run.states;
    solution.problems.push_back(std::move(sol));
    return solution;
}

}  // namespace

CosimResult cosimulate(const scenario::Scenario& s, TrafficSimulator& sim,
                       const planner::PlannerSetup& setup, const SimulationConfig& config) {
    if (s.planning_problems().size() != 1)
        throw std::invalid_argument(s.origin() +
                                    ": an interactive scenario has one planning problem");
    const scenario::PlanningProblem& p = s.planning_problems()[0];
    CosimResult out;
    Cosimulation co(s, sim, setup, config);
    co.start({p.initial_state.position, p.initial_state.orientation.value(),
              p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0},
             p.initial_state.time.start, out);
    const planner::WorldSource world = [&co](int step, int steps,
                                             const prediction::ReachFilter& reach) {
        return co.world(step, steps, reach);
    };
    const planner::ExecutionHook executed = [&co, &out](const scenario::SolutionState& st) {
        return co.executed(st, out);
    };
    const auto road = checks::DrivableArea::build(s, setup.planner.road);
    if (out.error.empty()) {
        out.run = planner::run_problem(s, p, setup, road, world, {}, executed);
    } else {
        out.run.planning_problem_id = p.id;
        out.run.status = planner::RunStatus::aborted;
        out.run.message = out.error;
    }
    out.solution = solution_of(s, p, setup, out);
    // SUMO owns the traffic: the .cr.xml's obstacles are its snapshot, replaced by the
    // recording, unless they are the ones replayed beside it.
    scenario::ScenarioData sim_data = s.data();
    if (!config.replay_obstacles)
        sim_data.obstacles.clear();
    sim_data.obstacles.insert(sim_data.obstacles.end(), co.recorded().begin(), co.recorded().end());
    out.simulated = scenario::Scenario::create(std::move(sim_data), s.origin() + " (simulated)");
    return out;
}

}  // namespace frenetix::sim
