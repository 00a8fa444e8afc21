#include <frenetix/costs/planner_costs.hpp>

namespace frenetix::costs {

CostWeights CostWeights::from_config(ConfigNode n) {
    CostWeights w;
    w.lateral_jerk = n.real_in("lateral_jerk", 0.0, 1e6);
    w.longitudinal_jerk = n.real_in("longitudinal_jerk", 0.0, 1e6);
    w.velocity_offset = n.real_in("velocity_offset", 0.0, 1e6);
    w.distance_to_reference_path = n.real_in("distance_to_reference_path", 0.0, 1e6);
    w.orientation_offset = n.real_in("orientation_offset", 0.0, 1e6);
    w.acceleration = n.real_in("acceleration", 0.0, 1e6);
    w.distance_to_obstacles = n.real_in("distance_to_obstacles", 0.0, 1e6);
    n.finish();
    return w;
}

CostBreakdown evaluate_costs(const CostWeights& w, const CostInputs& in) {
    CostBreakdown c;
    c.lateral_jerk = in.lateral_jerk_integral;
    c.longitudinal_jerk = in.longitudinal_jerk_integral;
    double dv = 0.0, dd = 0.0, dth = 0.0, aa = 0.0;
    for (std::size_t i = 0; i < in.v.size(); ++i) {
        const double e = in.v[i] - in.desired_speed;
        dv += e * e;
        dd += in.d[i] * in.d[i];
        dth += in.heading_offset[i] * in.heading_offset[i];
        aa += in.a[i] * in.a[i];
    }
    c.velocity_offset = in.dt * dv;
    c.distance_to_reference_path = in.dt * dd;
    c.orientation_offset = in.dt * dth;
    c.acceleration = in.dt * aa;
    // Fixed summation order: the total is bit-identical wherever it is computed.
    c.total = w.lateral_jerk * c.lateral_jerk + w.longitudinal_jerk * c.longitudinal_jerk +
              w.velocity_offset * c.velocity_offset +
              w.distance_to_reference_path * c.distance_to_reference_path +
              w.orientation_offset * c.orientation_offset + w.acceleration * c.acceleration;
    return c;
}

}  // namespace frenetix::costs
