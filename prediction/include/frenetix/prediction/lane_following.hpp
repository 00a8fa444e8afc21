#pragma once

// A vehicle known only by its state, predicted along the lanelets it drives: its lane and every
// successor it may take at a fork (a set-based occupancy, as CommonRoad's set-based predictions
// are), from what a planner sees (its state and the map), never from the simulator's routes.
#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::prediction {

/// The lanelet network as the prediction walks it: centre lines, successors, outlines.
class LaneGraph {
  public:
    explicit LaneGraph(const scenario::Scenario& s);

    /// The occupancy of `o` (a dynamic obstacle with an initial state and a rectangle or circle
    /// shape) over steps [first_step, first_step + steps) at time step `dt`: at every step one
    /// box per path it may drive, at its speed along the path's centre line keeping its lateral
    /// offset there, grown as config's constant-velocity prediction grows (inflation per second
    /// in length and width, the lateral margin in width). A path follows the lanelet under its
    /// centre (heading within 60 degrees of the lanelet's, the smallest offset first) and every
    /// successor at a fork (at most 8 paths, by lanelet ID), as far as it drives in the window,
    /// but not a path with a bend it cannot brake for (3 m/s^2 lateral, 4 m/s^2 braking; the
    /// first path when it can drive none); over its first second also a box straight on along
    /// its heading (a lane change under way).
    /// Empty when it is on no lanelet in its direction (the caller predicts it otherwise).
    [[nodiscard]] std::vector<scenario::Occupancy> predict(const scenario::Obstacle& o, double dt,
                                                           int first_step, int steps,
                                                           const PredictionConfig& config) const;

  private:
    struct Lane {
        int id = 0;
        std::vector<Vec2> centre, ring;
        Vec2 lo{}, hi{};
        std::vector<std::size_t> next;  ///< successors, by ID
    };
    /// The paths from lane `i` at arc length `s`, each the lanes' centre lines joined, reaching
    /// `reach` metres ahead where the lanes do.
    [[nodiscard]] std::vector<std::vector<Vec2>> paths(std::size_t i, double s, double reach) const;
    std::vector<Lane> lanes_;
};

}  // namespace frenetix::prediction
