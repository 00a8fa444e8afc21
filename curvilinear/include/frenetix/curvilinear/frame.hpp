#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <frenetix/common/cell_index.hpp>
#include <frenetix/common/vec2.hpp>

namespace frenetix::curvilinear {

struct FrameConfig {
    /// Largest |d| inside the projection domain, metres (CommonRoad's CLCS uses 20).
    double lateral_limit = 20.0;
    /// Smallest q = 1 - kappa_ref * d inside the domain: q -> 0 is the centre of curvature, where
    /// the Frenet frame degenerates. 0.1 keeps points at least a tenth of the radius away from it.
    double min_q = 0.1;
    friend bool operator==(const FrameConfig&, const FrameConfig&) = default;
};

/// Why a point has (or has not) a Frenet coordinate.
enum class FrameStatus : std::uint8_t {
    ok,
    before_start,      ///< projects before s = 0
    beyond_end,        ///< projects past the end of the path
    too_far_lateral,   ///< |d| > lateral_limit (or no projection at all)
    inside_curvature,  ///< on the inner side past the local radius of curvature (q < min_q)
    ambiguous,         ///< nearer to another part of the path than the domain allows
    not_finite,        ///< NaN or infinite input
};
[[nodiscard]] std::string_view to_string(FrameStatus s);

struct FrenetPoint {
    double s = 0.0;
    double d = 0.0;
    FrameStatus status = FrameStatus::ok;
};

/// Reference values at one arc length (linear interpolation between vertices).
struct ReferenceSample {
    Vec2 position{};
    double theta = 0.0;   ///< unwrapped heading
    double kappa = 0.0;   ///< curvature, positive turning left
    double dkappa = 0.0;  ///< d kappa / d s
};

/// What the frame knows at one arc length whatever the offset: the segment, the reference values
/// and the normal there, the domain's extent on both sides. A station computed once places any
/// number of offsets (CurvilinearFrame::place): the evaluator converts many lateral profiles
/// along each longitudinal one.
struct Station {
    FrameStatus status = FrameStatus::ok;  ///< not_finite, before_start or beyond_end, else ok
    double s = 0.0;
    std::size_t segment = 0;
    ReferenceSample ref;
    double nx = 0.0, ny = 0.0;  ///< the blended (unnormalised) normal
    double n_norm = 1.0;        ///< its length
    double extent_left = 0.0, extent_right = 0.0;
};

/// A curvilinear (Frenet) frame along a polyline. Between vertices the reference is the chord and
/// the normal is the linear blend of the vertex normals (as in CommonRoad's CLCS), so the map
/// (s, d) -> (x, y) is continuous and its inverse on a segment is the root of a quadratic: the
/// Cartesian -> Frenet -> Cartesian round trip is exact up to rounding. Immutable and thread-safe.
///
/// Projection domain: at every vertex and on each side, the largest |d| up to which the point
/// P + d n still has that vertex's neighbourhood as its nearest preimage, capped by the lateral
/// limit and by q = 1 - kappa d >= min_q. Where the path comes back near itself this is the
/// medial axis between the two parts. Both conversions accept only points inside it.
class CurvilinearFrame {
  public:
    /// Throws std::invalid_argument for fewer than 3 points, repeated or non-finite points, or a
    /// turn of more than 90 degrees between consecutive segments.
    explicit CurvilinearFrame(std::vector<Vec2> vertices, FrameConfig config = {});

    [[nodiscard]] std::size_t size() const { return x_.size(); }
    [[nodiscard]] double length() const { return s_.back(); }
    [[nodiscard]] const FrameConfig& config() const { return config_; }

    // Per-vertex channels (structure of arrays).
    [[nodiscard]] std::span<const double> s() const { return s_; }
    [[nodiscard]] std::span<const double> x() const { return x_; }
    [[nodiscard]] std::span<const double> y() const { return y_; }
    [[nodiscard]] std::span<const double> theta() const { return theta_; }
    [[nodiscard]] std::span<const double> kappa() const { return kappa_; }
    [[nodiscard]] std::span<const double> dkappa() const { return dkappa_; }
    [[nodiscard]] double max_abs_kappa() const;
    [[nodiscard]] double max_abs_dkappa() const;

    /// Reference values at arc length s, clamped to [0, length()].
    [[nodiscard]] ReferenceSample at(double s) const;

    /// to_cartesian and at() in one segment lookup (the state conversion's hot path).
    [[nodiscard]] FrameStatus evaluate(double s, double d, Vec2& out, ReferenceSample& ref) const;

    /// The station at arc length s (status not ok outside [0, length()] or for a non-finite s).
    [[nodiscard]] Station station(double s) const;

    /// evaluate() for an offset at a station computed before (its status ok): the same values,
    /// bit for bit; `out` is written only when ok.
    [[nodiscard]] FrameStatus place(const Station& station, double d, Vec2& out) const;

    /// (s, d) -> (x, y). Status before_start / beyond_end outside [0, length()], too_far_lateral
    /// beyond the lateral limit, inside_curvature for q < min_q; `out` is written only when ok.
    [[nodiscard]] FrameStatus to_cartesian(double s, double d, Vec2& out) const;

    /// (x, y) -> (s, d) by projection, with the domain check described by FrameStatus.
    [[nodiscard]] FrenetPoint to_frenet(Vec2 p) const;

    /// Batch forms over structure-of-arrays spans of equal size; no allocation.
    void to_cartesian(std::span<const double> s, std::span<const double> d, std::span<double> x,
                      std::span<double> y, std::span<FrameStatus> status) const;
    void to_frenet(std::span<const double> x, std::span<const double> y, std::span<double> s,
                   std::span<double> d, std::span<FrameStatus> status) const;

    /// Index i of the segment [i, i+1] containing arc length s (s clamped into the path).
    [[nodiscard]] std::size_t segment_of(double s) const;

    /// Domain extent at arc length s to the left (d > 0) or to the right, metres.
    [[nodiscard]] double lateral_extent(double s, bool left) const;

  private:
    void build_grid();
    // build_domain()'s steps: the extent probed from sampled vertices, then each vertex's
    // clearance to other parts of the path.
    void probe_extents();
    void limit_by_clearance();
    /// How far from vertex i, on `side` (+1 left, -1 right), points still project back to it.
    [[nodiscard]] double probed_extent(std::size_t i, double side) const;
    void build_domain();
    /// Nearest preimage within the lateral limit (status ok), or why there is none.
    [[nodiscard]] FrenetPoint nearest_preimage(Vec2 p) const;
    /// Domain membership of (s, d) for s inside the path.
    [[nodiscard]] FrameStatus classify(double s, double d) const;

    FrameConfig config_;
    std::vector<double> s_, x_, y_, theta_, kappa_, dkappa_, nx_, ny_;
    std::vector<double> extent_left_, extent_right_;  // per-vertex domain extent, metres
    double mean_spacing_ = 1.0;
    // Uniform grid over the plane; each cell lists the segments whose bounding box, grown by the
    // lateral limit, touches it: every segment a point can project onto within the limit.
    double cell_ = 10.0;
    double grid_x0_ = 0.0, grid_y0_ = 0.0;
    std::int64_t grid_nx_ = 0, grid_ny_ = 0;
    CellIndex cells_;  ///< the segments per grid cell
};

}  // namespace frenetix::curvilinear
