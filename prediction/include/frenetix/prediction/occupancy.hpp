#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::prediction {

/// One part of an obstacle's occupied region at one time step, in world coordinates.
struct OccupancyShape {
    enum class Kind : std::uint8_t { box, circle, polygon };
    int obstacle_id = 0;
    Kind kind = Kind::box;
    OrientedBox box;                                   ///< kind == box
    Vec2 center{};                                     ///< kind == circle
    double radius = 0.0;                               ///< kind == circle
    std::uint32_t polygon_begin = 0, polygon_end = 0;  ///< kind == polygon: vertex range
    Aabb aabb;
};

struct PredictionConfig {
    /// For obstacles known only by their current state: growth of the box's length and width
    /// per second of prediction, metres per second (uncertainty inflation).
    double inflation_per_s = 0.3;
    /// For the same obstacles: added to the box's width at every predicted step, from the first:
    /// a vehicle known by its state may move sideways within its lane (SUMO's sublane model
    /// does), which a constant-turn-rate prediction does not foresee.
    double lateral_margin = 0.0;
    /// Use the obstacle's yaw rate (constant turn rate) when the state has one.
    bool use_turn_rate = true;
    /// False: a dynamic obstacle known only by its initial state occupies its place at that step
    /// and no other, as CommonRoad's checker has it (an obstacle without a prediction has no
    /// occupancy after its initial step). Not a planner setting: the solution checker's.
    bool predict_from_state = true;
    /// Co-simulated vehicles (known by their state) predicted along the lanelets they drive,
    /// every successor at a fork (LaneGraph), instead of at constant velocity and turn rate.
    bool along_lanes = true;
    friend bool operator==(const PredictionConfig&, const PredictionConfig&) = default;
    /// The obstacles exactly as the scenario has them, as CommonRoad's checker and cost
    /// functions take them: no inflation or margin, one known only by its initial state there at
    /// that step only.
    [[nodiscard]] static PredictionConfig as_recorded() {
        return {.inflation_per_s = 0.0,
                .lateral_margin = 0.0,
                .use_turn_rate = true,
                .predict_from_state = false,
                .along_lanes = false};
    }
    [[nodiscard]] static PredictionConfig from_config(ConfigNode node);
};

/// Where the ego could possibly be: obstacles that never come within `radius` of `center` during
/// the window are dropped once per cycle (the ego cannot reach them).
struct ReachFilter {
    Vec2 center{};
    double radius = 0.0;
};

/// The world for one planning cycle: every relevant obstacle's occupancy for the time steps
/// [first_step, first_step + steps), built once; lookups by absolute time step.
class Occupancy {
  public:
    [[nodiscard]] int first_step() const { return first_step_; }
    [[nodiscard]] int steps() const { return static_cast<int>(offsets_.size()) - 1; }
    /// Shapes at an absolute time step (empty outside the window).
    [[nodiscard]] std::span<const OccupancyShape> at(int step) const;
    [[nodiscard]] std::span<const Vec2> polygon(const OccupancyShape& s) const {
        return {vertices_.data() + s.polygon_begin, s.polygon_end - s.polygon_begin};
    }
    [[nodiscard]] std::size_t obstacle_count() const { return obstacles_; }
    [[nodiscard]] std::size_t filtered_out() const { return filtered_; }
    [[nodiscard]] std::size_t shape_count() const { return shapes_.size(); }

    /// Ground truth (trajectories, occupancy sets, static obstacles) where the scenario has it;
    /// constant velocity / turn rate with inflation for obstacles with an initial state only.
    /// Environment and phantom obstacles are left out, as in the CommonRoad checker. Throws
    /// std::invalid_argument naming the obstacle and step when a shape has a NaN or infinite
    /// number (it could not be checked for contact).
    [[nodiscard]] static Occupancy build(const scenario::Scenario& s, int first_step, int steps,
                                         const PredictionConfig& config,
                                         std::optional<ReachFilter> filter = std::nullopt);
    /// The same from obstacles alone (time step dt), for a world that is not a whole scenario
    /// (the co-simulation's traffic, re-read every step). The caller vouches for the obstacles:
    /// they are not validated as a scenario's are.
    [[nodiscard]] static Occupancy build(std::span<const scenario::Obstacle> obstacles, double dt,
                                         int first_step, int steps, const PredictionConfig& config,
                                         std::optional<ReachFilter> filter = std::nullopt);

  private:
    int first_step_ = 0;
    std::vector<std::uint32_t> offsets_;  // CSR: shapes of step k at offsets_[k]..offsets_[k+1]
    std::vector<OccupancyShape> shapes_;
    std::vector<Vec2> vertices_;
    std::size_t obstacles_ = 0, filtered_ = 0;
};

/// The state of a dynamic obstacle at an absolute time step from its ground truth, indexed as the
/// public checker indexes it (the initial state, then the trajectory's states at consecutive
/// steps); nullptr before its first and after its last state (it does not exist then).
[[nodiscard]] const scenario::State* state_at(const scenario::Obstacle& o, int step);

}  // namespace frenetix::prediction
