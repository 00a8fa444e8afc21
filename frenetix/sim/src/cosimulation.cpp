#include <chrono>
#include <cmath>
#include <map>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/sim/cosimulation.hpp>

namespace frenetix::sim {

namespace {

using Clock = std::chrono::steady_clock;

scenario::ObstacleType type_of(const std::string& vclass) {
    using scenario::ObstacleType;
    if (vclass == "truck" || vclass == "trailer" || vclass == "delivery")
        return ObstacleType::truck;
    if (vclass == "bus" || vclass == "coach")
        return ObstacleType::bus;
    if (vclass == "bicycle")
        return ObstacleType::bicycle;
    if (vclass == "pedestrian")
        return ObstacleType::pedestrian;
    if (vclass == "motorcycle" || vclass == "moped")
        return ObstacleType::motorcycle;
    return ObstacleType::car;
}

scenario::State state_of(const VehicleState& v, int step);

/// A vehicle as a dynamic obstacle with its state at `step`.
scenario::Obstacle obstacle_of(const VehicleState& v, int id, int step) {
    scenario::Obstacle o;
    o.id = id;
    o.role = scenario::ObstacleRole::dynamic_obstacle;
    o.type = type_of(v.vehicle_class);
    o.shape = {scenario::Rectangle{v.length, v.width, {}, 0.0}};
    o.initial_state = state_of(v, step);
    return o;
}

scenario::State state_of(const VehicleState& v, int step) {
    scenario::State st;
    st.position = v.center;
    st.orientation = scenario::RealRange::of(v.theta);
    st.time = scenario::StepRange::of(step);
    st.velocity = scenario::RealRange::of(v.v);
    return st;
}

/// Every vehicle's states as CommonRoad dynamic obstacles; a vehicle that leaves and comes back
/// gets a new obstacle (trajectories have no gaps).
class Recorder {
  public:
    explicit Recorder(int first_id) : next_id_(first_id) {}
    void record(int step, const std::vector<VehicleState>& vehicles) {
        for (const auto& v : vehicles) {
            auto it = open_.find(v.id);
            if (it != open_.end() && last_step_[it->second] == step - 1) {
                obstacles_[it->second].trajectory.push_back(state_of(v, step));
                last_step_[it->second] = step;
                continue;
            }
            scenario::Obstacle o = obstacle_of(v, next_id_++, step);
            open_[v.id] = obstacles_.size();
            last_step_.push_back(step);
            obstacles_.push_back(std::move(o));
        }
    }
    [[nodiscard]] const std::vector<scenario::Obstacle>& obstacles() const { return obstacles_; }

  private:
    int next_id_;
    std::map<std::string, std::size_t> open_;
    std::vector<int> last_step_;
    std::vector<scenario::Obstacle> obstacles_;
};

}  // namespace

CosimResult cosimulate(const scenario::Scenario& s, TrafficSimulator& sim,
                       const planner::PlannerSetup& setup, const SimulationConfig& config) {
    if (s.planning_problems().size() != 1)
        throw std::invalid_argument(s.origin() +
                                    ": an interactive scenario has one planning problem");
    const scenario::PlanningProblem& p = s.planning_problems()[0];
    CosimResult out;
    scenario::ScenarioData base = s.data();
    base.obstacles.clear();  // SUMO owns the traffic; the .cr.xml's states are its snapshot
    const int t0 = p.initial_state.time.start;
    Recorder recorder(s.max_id() + 1);
    std::vector<VehicleState> current;
    std::map<std::string, double> previous_heading;  // of `current`'s vehicles one step earlier
    Clock::time_point step_start = Clock::now();

    const EgoPose start{p.initial_state.position, p.initial_state.orientation.value(),
                        p.initial_state.velocity ? p.initial_state.velocity->value() : 0.0};
    try {
        sim.insert_ego(start, config.ego_length, config.ego_width);
        current = sim.vehicles();  // the traffic at the end of the presimulation = step t0
        recorder.record(t0, current);
    } catch (const SimulationError& e) {
        out.error = e.what();
    }
    const planner::WorldSource world = [&](int step, int steps,
                                           const prediction::ReachFilter& reach) {
        step_start = Clock::now();
        scenario::ScenarioData d = base;
        int id = s.max_id() + 1;
        for (const auto& v : current) {
            scenario::Obstacle o = obstacle_of(v, id++, step);
            // The turn rate from the last two headings: a vehicle turning at a junction is
            // predicted along its arc (CTRV), not straight across the neighbouring lanes.
            if (const auto it = previous_heading.find(v.id); it != previous_heading.end()) {
                const double w = std::remainder(v.theta - it->second, kTwoPi) / config.dt;
                o.initial_state->yaw_rate = scenario::RealRange::of(w);
            }
            d.obstacles.push_back(std::move(o));
        }
        const auto now = scenario::Scenario::create(std::move(d), s.origin());
        return prediction::Occupancy::build(now, step, steps, setup.planner.prediction, reach);
    };
    const planner::ExecutionHook executed = [&](const scenario::SolutionState& st) {
        if (!out.error.empty())
            return false;
        try {
            sim.move_ego({{st.x, st.y}, st.orientation, st.velocity});
            sim.step();
            previous_heading.clear();
            for (const auto& v : current)
                previous_heading[v.id] = v.theta;
            current = sim.vehicles();
            recorder.record(st.time, current);
        } catch (const SimulationError& e) {
            out.error = e.what();
            return false;
        }
        out.step_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - step_start).count());
        return true;
    };
    const auto road = checks::DrivableArea::build(s, setup.planner.road);
    if (out.error.empty()) {
        out.run = planner::run_problem(s, p, setup, road, world, {}, executed);
    } else {
        out.run.planning_problem_id = p.id;
        out.run.status = planner::RunStatus::aborted;
        out.run.message = out.error;
    }
    if (!out.error.empty() && out.run.states.empty()) {
        scenario::SolutionState first;
        first.time = t0;
        first.x = p.initial_state.position.x;
        first.y = p.initial_state.position.y;
        first.orientation = p.initial_state.orientation.value();
        first.velocity = start.v;
        out.run.states.push_back(first);
    }
    out.solution.scenario_id = s.meta().benchmark_id;
    scenario::PlanningProblemSolution sol;
    sol.planning_problem_id = p.id;
    sol.vehicle_model = scenario::VehicleModel::KS;
    sol.vehicle_type = setup.vehicle.type;
    sol.cost_function = scenario::CostFunction::TR1;
    sol.states = out.run.states;
    out.solution.problems.push_back(std::move(sol));
    scenario::ScenarioData sim_data = base;
    sim_data.obstacles = recorder.obstacles();
    out.simulated = scenario::Scenario::create(std::move(sim_data), s.origin() + " (simulated)");
    return out;
}

}  // namespace frenetix::sim
