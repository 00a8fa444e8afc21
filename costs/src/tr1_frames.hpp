#pragma once

#include <optional>
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>

#include "clcs_frame.hpp"

namespace frenetix::costs {

/// The curvilinear frames TR1's route matcher builds (commonroad_dc costs/route_matcher.py).

/// Chaikin corner cutting as CommonRoad implements it: ends kept, new points at 1/4 and 3/4.
[[nodiscard]] std::vector<Vec2> chaikin(const std::vector<Vec2>& p);

/// n points at equal arc length along p, both ends included.
[[nodiscard]] std::vector<Vec2> resample(const std::vector<Vec2>& p, int n);

/// The frame of a run of lanelets (their centre lines joined): extended 10 m at both ends, three
/// Chaikin passes, resampled at <= 2.5 m. nullopt when it cannot be built.
[[nodiscard]] std::optional<ClcsFrame> lanelet_run_frame(const scenario::Scenario& s,
                                                         const std::vector<int>& lanes);

/// The frame the matcher judges a candidate lanelet path's alignment with: the centre-line
/// vertices as given (joints repeated), extended 2 m at both ends, three Chaikin passes,
/// resampled at <= 2 m and lengthened by three points at each end. nullopt when it cannot be
/// built.
[[nodiscard]] std::optional<ClcsFrame> alignment_frame(std::vector<Vec2> vertices);

}  // namespace frenetix::costs
