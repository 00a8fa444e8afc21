#pragma once
// The optional fields of a state and of a signal state with their XML element names, in the
// order the format lists them: the reader and the writer walk these tables, so a field is added
// in one place.
#include <array>
#include <optional>

#include <frenetix/scenario/obstacle.hpp>
#include <frenetix/scenario/state.hpp>

namespace frenetix::scenario::detail {

struct OptionalStateField {
    const char* xml;
    std::optional<RealRange> State::*member;
};

inline constexpr std::array<OptionalStateField, 5> kOptionalStateFields{{
    {"velocity", &State::velocity},
    {"acceleration", &State::acceleration},
    {"yawRate", &State::yaw_rate},
    {"slipAngle", &State::slip_angle},
    {"steeringAngle", &State::steering_angle},
}};

struct SignalField {
    const char* xml;
    std::optional<bool> SignalState::*member;
};

inline constexpr std::array<SignalField, 6> kSignalFields{{
    {"horn", &SignalState::horn},
    {"indicatorLeft", &SignalState::indicator_left},
    {"indicatorRight", &SignalState::indicator_right},
    {"brakingLights", &SignalState::braking_lights},
    {"hazardWarningLights", &SignalState::hazard_warning_lights},
    {"flashingBlueLights", &SignalState::flashing_blue_lights},
}};

}  // namespace frenetix::scenario::detail
