#pragma once

// Where SUMO inserted the recorded vehicles, against where the recording has them then: shared
// by the check of a converted map and by the conversion, which defers a vehicle SUMO inserted
// off its recorded state to a later step.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <frenetix/scenario/scenario.hpp>
#include <frenetix/sim/recorded_traffic.hpp>

namespace frenetix::sim {

/// The check's tolerances for a vehicle at its departure.
inline constexpr double kInsertTolM = 0.3, kInsertTolDeg = 5.0;

/// Where SUMO's floating-car output first has a vehicle: time, front, angle (degrees,
/// clockwise from north).
struct FirstSeen {
    double time = 0.0, x = 0.0, y = 0.0, angle = 0.0;
};

/// Per vehicle ID its first entry in an FCD file (empty when the file cannot be read).
[[nodiscard]] std::map<std::string, FirstSeen> first_seen(const std::filesystem::path& fcd);

/// Per step of `steps` every vehicle in an FCD file of time step `dt` then, by ID.
[[nodiscard]] std::map<int, std::vector<std::pair<std::string, FirstSeen>>> fcd_at(
    const std::filesystem::path& fcd, const std::set<int>& steps, double dt);

/// Whether SUMO's vehicle of obstacle `v` at `pose` (its front) overlaps obstacle `o`'s box at
/// its recorded state at `step` grown by `margin` on every side.
[[nodiscard]] bool overlaps_recorded(const FirstSeen& pose, const scenario::Obstacle& v,
                                     const scenario::Obstacle& o, int step, double margin);

/// How far SUMO inserted a recorded vehicle from its recorded state at its departure step.
struct InsertionError {
    bool present = false;  ///< SUMO has it at its departure step
    double position_m = 0.0, heading_deg = 0.0;
    [[nodiscard]] bool ok() const {
        return present && position_m <= kInsertTolM && heading_deg <= kInsertTolDeg;
    }
};

/// The error of departure `d` of obstacle `o` (its centre half its length behind SUMO's front,
/// along SUMO's angle) given `seen` of a replay with time step `dt`.
[[nodiscard]] InsertionError insertion_error(const scenario::Obstacle& o,
                                             const RecordedDeparture& d,
                                             const std::map<std::string, FirstSeen>& seen,
                                             double dt);

}  // namespace frenetix::sim
