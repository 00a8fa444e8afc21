#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::cli {

/// One sampled trajectory of a planning cycle, drawn by its fate.
struct BundleLine {
    enum class Kind {
        unchecked,   ///< feasible; the selection stopped before it
        infeasible,  ///< kinematically
        collision,
        off_road,
        valid,   ///< passed every check (the candidate the selection chose)
        chosen,  ///< the plan the cycle executes (possibly from a fallback rung)
    };
    std::vector<Vec2> points;
    Kind kind = Kind::unchecked;
};

/// A lane of a SUMO network drawn over the lanelets (`frenetix render --net`).
struct NetOverlayLane {
    std::vector<Vec2> centre;
    double width = 3.2;
    bool internal = false;  ///< a junction's internal lane
};

/// What a drawing shows beyond the scenario.
struct RenderExtras {
    std::vector<NetOverlayLane> net;  ///< outlines and centre lines over the lanelets
    std::optional<Aabb> view;         ///< the world window drawn; empty: every lanelet
};

/// The scenario at time step `step` as SVG: lanelets (drivable grey, sidewalks and bicycle lanes
/// sand), goal regions, obstacles at `step` with the paths they still drive, initial states, the
/// solution's trajectories and ego boxes at `step`, and the candidate bundle (unchecked green,
/// infeasible grey, colliding purple, off road orange, valid and chosen black), and `extras`' SUMO
/// lanes (normal blue, internal magenta).
[[nodiscard]] std::string render_svg(const scenario::Scenario& s, const scenario::Solution* sol,
                                     int step, const std::filesystem::path& vehicles,
                                     std::span<const BundleLine> bundle = {},
                                     const RenderExtras& extras = {});

}  // namespace frenetix::cli
