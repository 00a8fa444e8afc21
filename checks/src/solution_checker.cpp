#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/goal.hpp>
#include <frenetix/checks/ks_feasibility.hpp>
#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario_error.hpp>

namespace frenetix::checks {

namespace {
/// numpy.allclose for one pair: |a - b| <= atol + rtol |b| (b: the planning problem's value).
bool allclose(double a, double b, double atol) {
    return std::abs(a - b) <= atol + 1e-5 * std::abs(b);
}

void fail(SolutionVerdict& v, bool& flag, std::string why) {
    flag = false;
    v.reasons.push_back(std::move(why));
}

/// The solution is for this scenario and holds KS state trajectories only.
void require_supported(const scenario::Scenario& s, const scenario::Solution& sol) {
    if (sol.scenario_id != s.meta().benchmark_id) {
        throw ScenarioError(s.origin(), 0, "CommonRoadSolution",
                            "the solution is for scenario '" + sol.scenario_id + "', not '" +
                                s.meta().benchmark_id + "'");
    }
    for (const auto& pp : sol.problems) {
        if (pp.vehicle_model != scenario::VehicleModel::KS || pp.is_input_vector) {
            throw std::invalid_argument(
                "vehicle model " + std::string(scenario::to_string(pp.vehicle_model)) +
                (pp.is_input_vector ? " (input vector)" : "") +
                " is not supported by frenetix check (KS trajectories only)");
        }
    }
}

/// 1. Every planning problem solved, nothing else.
void check_problem_set(const scenario::Scenario& s, const scenario::Solution& sol,
                       SolutionVerdict& v) {
    std::set<int> wanted, given;
    for (const auto& p : s.planning_problems())
        wanted.insert(p.id);
    for (const auto& pp : sol.problems)
        given.insert(pp.planning_problem_id);
    v.all_problems_solved = wanted == given;
    for (int id : wanted) {
        if (!given.count(id))
            v.reasons.push_back("planning problem " + std::to_string(id) + " is not solved");
    }
    for (int id : given) {
        if (!wanted.count(id))
            v.reasons.push_back("the scenario has no planning problem " + std::to_string(id));
    }
}

/// 2. How the first state differs from the initial state (empty: it matches).
std::string initial_state_mismatch(const scenario::SolutionState& first,
                                   const scenario::State& init) {
    std::ostringstream off;
    if (!allclose(first.x, init.position.x, 0.1) || !allclose(first.y, init.position.y, 0.1)) {
        off << " position (" << first.x << ", " << first.y << ") vs (" << init.position.x << ", "
            << init.position.y << ")";
    }
    if (!allclose(first.orientation, init.orientation.value(), 0.1)) {
        off << " orientation " << first.orientation << " vs " << init.orientation.value();
    }
    if (init.velocity && !allclose(first.velocity, init.velocity->value(), 2.0)) {
        off << " velocity " << first.velocity << " vs " << init.velocity->value();
    }
    if (first.time != init.time.start)
        off << " time step " << first.time << " vs " << init.time.start;
    return off.str();
}

/// What the world and the road need of the solution.
struct CheckContext {
    const scenario::Scenario& scenario;
    const prediction::Occupancy& world;
    const DrivableArea& area;
    const std::filesystem::path& vehicles_dir;
};

/// 2-5 and 7 for one planning problem's trajectory.
void check_trajectory(const CheckContext& ctx, const scenario::PlanningProblemSolution& pp,
                      const scenario::PlanningProblem& prob, SolutionVerdict& v) {
    const std::string who = "planning problem " + std::to_string(pp.planning_problem_id) + ": ";
    const VehicleParameters veh = load_vehicle(ctx.vehicles_dir, pp.vehicle_type);
    const auto& first = pp.states.front();
    if (const std::string off = initial_state_mismatch(first, prob.initial_state); !off.empty())
        fail(v, v.initial_state, who + "the first state differs from the initial state:" + off);
    // 3. Goal.
    const bool reached = std::any_of(pp.states.begin(), pp.states.end(), [&](const auto& st) {
        return is_goal_reached({{st.x, st.y}, st.orientation, st.velocity, st.time}, prob,
                               ctx.scenario);
    });
    if (!reached) {
        fail(v, v.goal_reached,
             who + "no state (time steps " + std::to_string(first.time) + ".." +
                 std::to_string(pp.states.back().time) + ") reaches the goal");
        if (!v.goal_miss) {
            std::vector<GoalQuery> qs;
            for (const auto& st : pp.states)
                qs.push_back({{st.x, st.y}, st.orientation, st.velocity, st.time});
            v.goal_miss = nearest_goal_miss(qs, prob, ctx.scenario);
        }
    }
    // 4. Collisions with obstacles.
    std::vector<double> x, y, th;
    for (const auto& st : pp.states) {
        x.push_back(st.x);
        y.push_back(st.y);
        th.push_back(st.orientation);
    }
    const EgoFootprint box{veh.length, veh.width};
    if (const auto hit = first_collision(ctx.world, first.time, x, y, th, box)) {
        fail(v, v.collision_free, who + hit->describe());
        if (!v.first_collision)
            v.first_collision = hit;
    }
    if (const auto gap = min_clearance(ctx.world, first.time, x, y, th, box))
        v.min_clearance_m = v.min_clearance_m ? std::min(*v.min_clearance_m, *gap) : *gap;
    // 5. Road.
    for (const auto& st : pp.states) {
        if (!ctx.area.contains(OrientedBox({st.x, st.y}, st.orientation, veh.length, veh.width))) {
            fail(v, v.on_road, who + "leaves the road at time step " + std::to_string(st.time));
            break;
        }
    }
    // 7. Kinematic feasibility.
    const TrajectoryVerdict kv = check_ks_trajectory(veh, pp.states, ctx.scenario.dt());
    if (!kv.feasible) {
        fail(v, v.feasible,
             who + "not feasible for KS" + std::to_string(pp.vehicle_type) + ": " + kv.reason);
    }
}

/// 6. Ego vehicles against each other (several planning problems).
void check_egos_apart(const scenario::Solution& sol, const std::filesystem::path& vehicles_dir,
                      SolutionVerdict& v) {
    for (std::size_t a = 0; a < sol.problems.size(); ++a) {
        for (std::size_t b = a + 1; b < sol.problems.size(); ++b) {
            const auto& A = sol.problems[a];
            const auto& B = sol.problems[b];
            const VehicleParameters va = load_vehicle(vehicles_dir, A.vehicle_type);
            const VehicleParameters vb = load_vehicle(vehicles_dir, B.vehicle_type);
            for (const auto& sa : A.states) {
                const auto it = std::find_if(B.states.begin(), B.states.end(),
                                             [&](const auto& sb) { return sb.time == sa.time; });
                if (it == B.states.end())
                    continue;
                const OrientedBox ba({sa.x, sa.y}, sa.orientation, va.length, va.width);
                const OrientedBox bb({it->x, it->y}, it->orientation, vb.length, vb.width);
                if (ba.overlaps(bb)) {
                    fail(v, v.collision_free,
                         "the ego vehicles of planning problems " +
                             std::to_string(A.planning_problem_id) + " and " +
                             std::to_string(B.planning_problem_id) + " collide at time step " +
                             std::to_string(sa.time));
                    break;
                }
            }
        }
    }
}

}  // namespace

SolutionVerdict check_solution(const scenario::Scenario& s, const scenario::Solution& sol,
                               const std::filesystem::path& vehicles_dir, const RoadConfig& road) {
    require_supported(s, sol);
    SolutionVerdict v;
    v.initial_state = v.goal_reached = v.collision_free = v.on_road = v.feasible = true;
    check_problem_set(s, sol, v);
    int last_step = 0;
    for (const auto& pp : sol.problems) {
        if (!pp.states.empty())
            last_step = std::max(last_step, pp.states.back().time);
    }
    // An obstacle known only by its initial state (an interactive snapshot, a vehicle SUMO had
    // for one step) is there at that step only, as the public checker has it.
    const auto world = prediction::Occupancy::build(s, 0, last_step + 1,
                                                    prediction::PredictionConfig::as_recorded());
    const DrivableArea area = DrivableArea::build(s, road);
    const CheckContext ctx{s, world, area, vehicles_dir};
    for (const auto& pp : sol.problems) {
        const scenario::PlanningProblem* prob = s.find_planning_problem(pp.planning_problem_id);
        if (pp.states.empty()) {
            fail(v, v.feasible,
                 "planning problem " + std::to_string(pp.planning_problem_id) +
                     ": the trajectory has no states");
        } else if (prob != nullptr) {
            check_trajectory(ctx, pp, *prob, v);
        }
    }
    check_egos_apart(sol, vehicles_dir, v);
    return v;
}

}  // namespace frenetix::checks
