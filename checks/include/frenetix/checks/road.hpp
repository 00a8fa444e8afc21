#pragma once

#include <memory>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::checks {

struct RoadConfig {
    /// Lanelet types that are not road. Empty matches the public CommonRoad checker, which counts
    /// every lanelet (sidewalks and bicycle lanes included); the competition rule excludes
    /// sidewalk and bicycleLane.
    std::vector<scenario::LaneletType> excluded_types;
    friend bool operator==(const RoadConfig&, const RoadConfig&) = default;
    [[nodiscard]] static RoadConfig from_config(ConfigNode node);
    [[nodiscard]] static RoadConfig competition();
};

/// The union of the drivable lanelets as its boundary pieces (in a grid for fast box queries) and
/// the lanelet outlines themselves (for point queries). Lanelet ends without a continuation are
/// closed, as in the public checker.
class DrivableArea {
  public:
    [[nodiscard]] static DrivableArea build(const scenario::Scenario& s, const RoadConfig& config);
    ~DrivableArea();
    DrivableArea(DrivableArea&&) noexcept;
    DrivableArea& operator=(DrivableArea&&) noexcept;

    /// Whether the box lies inside the area without touching its boundary (touching counts as
    /// leaving the road, as the checker treats contact with the off-road triangles).
    [[nodiscard]] bool contains(const OrientedBox& box) const;
    [[nodiscard]] bool contains(Vec2 p) const;
    /// The road's area (m²), by Green's theorem over the oriented boundary pieces.
    [[nodiscard]] double area() const;
    [[nodiscard]] std::size_t boundary_segments() const;

  private:
    struct Impl;
    explicit DrivableArea(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace frenetix::checks
