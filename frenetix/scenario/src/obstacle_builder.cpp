#include <iterator>
#include <stdexcept>

#include <frenetix/scenario/obstacle_builder.hpp>

namespace frenetix::scenario {

State exact_state(Vec2 centre, double orientation, double velocity, int step) {
    State st;
    st.position = centre;
    st.orientation = RealRange::of(orientation);
    st.time = StepRange::of(step);
    st.velocity = RealRange::of(velocity);
    return st;
}

Obstacle rectangle_obstacle(int id, ObstacleRole role, ObstacleType type, double length,
                            double width, std::vector<State> states) {
    if (states.empty())
        throw std::invalid_argument("obstacle " + std::to_string(id) + ": no state");
    Obstacle o;
    o.id = id;
    o.role = role;
    o.type = type;
    o.shape = {Rectangle{length, width, {}, 0.0}};
    o.initial_state = std::move(states.front());
    o.trajectory.assign(std::make_move_iterator(states.begin() + 1),
                        std::make_move_iterator(states.end()));
    return o;
}

}  // namespace frenetix::scenario
