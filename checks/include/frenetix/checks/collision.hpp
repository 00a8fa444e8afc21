#pragma once

#include <optional>
#include <span>
#include <string>

#include <frenetix/prediction/occupancy.hpp>

namespace frenetix::checks {

/// The first contact of a trajectory with an obstacle.
struct CollisionHit {
    int step = 0;  ///< absolute time step
    int obstacle_id = 0;
    /// The ego pose at this step is NaN or infinite: contact cannot be ruled out (obstacle_id
    /// is then -1). A check fails closed.
    bool not_finite = false;
    /// "collision with obstacle N at time step K", or what was not finite.
    [[nodiscard]] std::string describe() const;
};

/// The ego's footprint: a length x width box centred on the state position and turned by the
/// state orientation (the CommonRoad checker's convention; the rear-axle reference of the KS
/// model is shifted to the centre before a state is written or checked).
struct EgoFootprint {
    double length = 0.0;
    double width = 0.0;
    /// Distance from the state position to the box centre along the heading: 0 for centre
    /// states (solutions), b_r for rear-axle states (the planner's KS reference point).
    double center_offset = 0.0;
};

/// Checks a trajectory (x, y, theta per step, the first at absolute step `first_step`) against
/// the occupancy, step by step (discrete, as the checker does): AABB reject, then the exact
/// box/box, box/circle or box/polygon test. Touching counts as a collision. Returns the first hit
/// in time (lowest obstacle ID among simultaneous hits), nullopt when collision-free. A step
/// whose x, y or theta is NaN or infinite is a hit (not_finite), with or without obstacles.
[[nodiscard]] std::optional<CollisionHit> first_collision(const prediction::Occupancy& world,
                                                          int first_step, std::span<const double> x,
                                                          std::span<const double> y,
                                                          std::span<const double> theta,
                                                          const EgoFootprint& ego);

/// The smallest distance between the ego box and any obstacle shape over the trajectory's steps
/// (same stepping and shapes as first_collision): 0 on contact, nullopt when no obstacle exists
/// at any of its steps.
[[nodiscard]] std::optional<double> min_clearance(const prediction::Occupancy& world,
                                                  int first_step, std::span<const double> x,
                                                  std::span<const double> y,
                                                  std::span<const double> theta,
                                                  const EgoFootprint& ego);

}  // namespace frenetix::checks
