// Small member functions of the model types.
#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <frenetix/scenario/lanelet.hpp>
#include <frenetix/scenario/obstacle.hpp>
#include <frenetix/scenario/traffic.hpp>

namespace frenetix::scenario {

bool Lanelet::has_type(LaneletType t) const {
    return std::find(types.begin(), types.end(), t) != types.end();
}

TrafficLightColor TrafficLight::color_at(int time_step) const {
    if (cycle.empty()) {
        throw std::logic_error("traffic light " + std::to_string(id) + " has an empty cycle");
    }
    const int period = std::accumulate(cycle.begin(), cycle.end(), 0,
                                       [](int acc, const auto& e) { return acc + e.duration; });
    if (period <= 0) {
        return cycle.front().color;
    }
    // Before the offset the cycle has not started; CommonRoad treats that time as the start of the
    // cycle shifted back, i.e. plain modular arithmetic on (t - offset).
    int t = (time_step - time_offset) % period;
    if (t < 0) {
        t += period;
    }
    for (const auto& e : cycle) {
        if (t < e.duration) {
            return e.color;
        }
        t -= e.duration;
    }
    return cycle.back().color;
}

std::optional<StepRange> Obstacle::lifetime() const {
    if (!initial_state && occupancy_set.empty()) {
        return std::nullopt;
    }
    int first = initial_state ? initial_state->time.start : occupancy_set.front().time.start;
    int last = initial_state ? initial_state->time.end : occupancy_set.front().time.end;
    for (const auto& s : trajectory) {
        first = std::min(first, s.time.start);
        last = std::max(last, s.time.end);
    }
    for (const auto& o : occupancy_set) {
        first = std::min(first, o.time.start);
        last = std::max(last, o.time.end);
    }
    return StepRange::between(first, last);
}

}  // namespace frenetix::scenario
