#pragma once
// What the evaluator and selection tests share: a 500 m arc frame, a request over a small grid,
// and an evaluator for vehicle 2 with a given thread count.
#include <memory>

#include <frenetix/costs/planner_costs.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/receding_horizon.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::planner::test {

/// 300 m along a circle of radius 500 m, one point every 0.5 m (built once).
const curvilinear::CurvilinearFrame& arc();
/// Starts at s = 10 m, d = 0.5 m with speed v0; nt end times over [1.1, 3] s, nv end speeds over
/// [0.1, 20] m/s, nd end offsets over [-3, 3] m; desired speed 15 m/s.
EvaluationRequest request(int nt, int nv, int nd, double v0 = 10.0);
/// A road `half_width_m` either side of arc() with a car parked on the start's line 25 m ahead
/// (s = 35, d = 0.5) and a planning problem at the arc's 20th point at 10 m/s.
scenario::Scenario parked_car_on_arc(double half_width_m);
/// Blocks of 16 candidates, default sampling settings, vehicle 2.
std::unique_ptr<Evaluator> evaluator(int threads, costs::CostWeights w = {});
/// The shipped configuration (configs/planner.yaml and route.yaml) with vehicle 1, as `plan`
/// loads it.
PlannerSetup shipped_setup();

}  // namespace frenetix::planner::test
