#include <frenetix/scenario/ks_solution_state.hpp>

namespace frenetix::scenario {

SolutionState solution_state_of(const VehicleParameters& p, const KsState& s, int time) {
    SolutionState out;
    out.time = time;
    rear_to_centre(p, s, out.x, out.y);
    out.orientation = s.psi;
    out.velocity = s.v;
    out.steering_angle = s.delta;
    return out;
}

KsState ks_state_of(const VehicleParameters& p, const SolutionState& st) {
    return centre_to_rear(p, st.x, st.y, st.steering_angle, st.velocity, st.orientation);
}

}  // namespace frenetix::scenario
