#pragma once

// What went wrong in a SUMO replay, read from its outputs.
#include <set>
#include <string>

namespace frenetix::sim {

/// The vehicles that drove into another (the `collider` of each entry of SUMO's
/// --collision-output) or were teleported (SUMO's "Teleporting vehicle 'ID'" warnings in its
/// messages, which need --no-warnings false). Malformed or empty text gives none.
[[nodiscard]] std::set<std::string> crashing_vehicles(const std::string& collision_xml,
                                                      const std::string& sumo_messages);

}  // namespace frenetix::sim
