#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <variant>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>
#include <frenetix/costs/lanelet_route_match.hpp>
#include <frenetix/costs/tr1.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>

#include "tr1_frames.hpp"

namespace frenetix::costs {

Tr1Weights Tr1Weights::from_config(ConfigNode n) {
    Tr1Weights w;
    w.jerk_lon = n.real_in("jerk_lon", 0.0, 1e6);
    w.steering_rate = n.real_in("steering_rate", 0.0, 1e6);
    w.distance_obstacles = n.real_in("distance_obstacles", 0.0, 1e6);
    w.lane_center = n.real_in("lane_center", 0.0, 1e6);
    w.w_dist = n.real_in("w_dist", 0.0, 100.0);
    n.finish();
    return w;
}

namespace {

using curvilinear::FrameStatus;

/// One frame per run of successors in the matched sequence; each run's length is the s its last
/// centre vertex projects to (the checker's cosy_length, computed for every run up front: a run
/// it cannot build or measure leaves TR1 uncomputed). Returns the reason when one fails.
std::string build_run_frames(const scenario::Scenario& s, const std::vector<int>& sequence,
                             std::vector<ClcsFrame>& frames, std::vector<double>& run_length) {
    std::vector<int> run{sequence.front()};
    std::string failed;
    auto flush = [&] {
        auto f = lanelet_run_frame(s, run);
        if (!f) {
            failed = "no curvilinear frame can be built for lanelet " + std::to_string(run.back());
        } else if (const auto end = f->to_frenet(s.find_lanelet(run.back())->center.back());
                   end.status != FrameStatus::ok) {
            failed = "the end of lanelet " + std::to_string(run.back()) +
                     " lies outside its own frame's projection domain";
        } else {
            run_length.push_back(end.s);
            frames.push_back(std::move(*f));
        }
        run.clear();
    };
    for (std::size_t i = 1; i < sequence.size(); ++i) {
        const auto& succ = s.find_lanelet(run.back())->successors;
        if (std::find(succ.begin(), succ.end(), sequence[i]) == succ.end())
            flush();
        run.push_back(sequence[i]);
    }
    flush();
    return failed;
}

/// Every state in the route's frames, as compute_curvilinear_coordinates gives them.
struct RouteCoordinates {
    std::vector<double> s;      ///< continuous along the route (run offsets, ghost mirroring)
    std::vector<double> d;      ///< lateral offset in the state's frame
    std::vector<double> s_raw;  ///< s in the state's own frame
    std::vector<std::size_t> frame_of;
};

/// Projects states one after another: switches to the next frame once it is laterally closer
/// and not more than 0.1 rad worse in heading (or the current one cannot project), keeps s
/// continuous across the switch, and mirrors s while the vehicle points against the frame
/// ("ghost driving": heading more than 90 degrees off the tangent).
class RouteProjector {
  public:
    RouteProjector(const std::vector<ClcsFrame>& frames, const std::vector<double>& run_length)
        : frames_(frames), run_length_(run_length) {}

    /// Appends state k's coordinates; returns the reason when it cannot be projected.
    std::string project(const scenario::SolutionState& st, RouteCoordinates& out) {
        const Vec2 p{st.x, st.y};
        const double psi = st.orientation;
        curvilinear::FrenetPoint fp = frames_[cur_].to_frenet(p);
        bool have = fp.status == FrameStatus::ok;
        std::optional<double> delta;
        if (cur_ + 1 < frames_.size()) {
            const auto np = frames_[cur_ + 1].to_frenet(p);
            const bool have_next = np.status == FrameStatus::ok;
            if (!have && !have_next)
                return unprojectable(st, fp.status);
            std::optional<double> delta_next;
            double ori_diff = 0.0;
            if (have && have_next) {
                delta = delta_of(cur_, fp.s, psi);
                delta_next = delta_of(cur_ + 1, np.s, psi);
                ori_diff = subtract_orientations(std::abs(*delta_next), std::abs(*delta));
            }
            if (!have || (have_next && std::abs(np.d) < std::abs(fp.d) && ori_diff < 0.1)) {
                if (delta_next && *delta_next != 0.0)
                    delta = delta_next;
                switch_frame(have, fp.s, np.s);
                fp = np;
                have = true;
            }
        }
        if (!have)
            return unprojectable(st, fp.status);
        if (!delta || *delta == 0.0)
            delta = delta_of(cur_, fp.s, psi);
        ghost_ = subtract_orientations(*delta, kPi / 2.0) > 0.0 ||
                 subtract_orientations(-kPi / 2.0, *delta) > 0.0;
        if (!returning_ && ghost_) {
            s_return_ = fp.s;
            returning_ = true;
            ds_ += fp.s;
        } else if (returning_ && !ghost_) {
            returning_ = false;
        }
        out.s.push_back(returning_ ? ds_ + s_return_ - fp.s : fp.s + ds_);
        out.d.push_back(fp.d);
        out.s_raw.push_back(fp.s);
        out.frame_of.push_back(cur_);
        return {};
    }

  private:
    double delta_of(std::size_t f, double s_local, double psi) const {
        return subtract_orientations(psi, frames_[f].tangent_angle(s_local));
    }
    /// The offset that keeps s continuous when the next frame takes over.
    void switch_frame(bool current_projects, double s_here, double s_next) {
        if (!current_projects) {
            ds_ += ghost_ ? s_return_ - s_next : run_length_[cur_];
        } else if (!ghost_) {
            ds_ += s_here - s_next;
        } else {
            ds_ += s_return_ - s_here;
            s_return_ = run_length_[cur_ + 1];
        }
        ++cur_;
    }
    static std::string unprojectable(const scenario::SolutionState& st, FrameStatus status) {
        return "the state at time step " + std::to_string(st.time) +
               " cannot be projected onto the matched route (" +
               std::string(curvilinear::to_string(status)) + ")";
    }

    const std::vector<ClcsFrame>& frames_;
    const std::vector<double>& run_length_;
    std::size_t cur_ = 0;
    double ds_ = 0.0;
    // While ghost driving, s is mirrored about s_return_ (returning_ says one is set; a ghost
    // state always has one).
    double s_return_ = 0.0;
    bool returning_ = false;
    bool ghost_ = false;
};

/// Per state, the gap to the nearest obstacle centre ahead in the lane band (|d| < 2.8 m), less
/// r; infinity where there is none. Both in the state's frame, without the run offsets, and only
/// the centres the checker's window query returns.
std::vector<double> nearest_ahead(const scenario::Scenario& s,
                                  std::span<const scenario::SolutionState> states,
                                  const std::vector<ClcsFrame>& frames, const RouteCoordinates& rc,
                                  double r) {
    const std::size_t n = states.size();
    const auto world = prediction::Occupancy::build(s, states.front().time, static_cast<int>(n),
                                                    prediction::PredictionConfig::as_recorded());
    std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < n; ++k) {
        const auto& f = frames[rc.frame_of[k]];
        for (const auto& sh : world.at(states[k].time)) {
            Vec2 c;
            if (sh.kind == prediction::OccupancyShape::Kind::box) {
                // Axis-aligned boxes (orientation exactly 0) carry no centre in the checker's
                // window query and are skipped, as there.
                if (sh.box.axis_u().x == 1.0 && sh.box.axis_u().y == 0.0)
                    continue;
                c = sh.box.center();
            } else if (sh.kind == prediction::OccupancyShape::Kind::circle) {
                c = sh.center;
            } else {
                continue;  // polygons are skipped by the checker's window query
            }
            if (std::abs(c.x - states[k].x) > 100.0 || std::abs(c.y - states[k].y) > 100.0)
                continue;
            const auto op = f.to_frenet(c);
            if (op.status != FrameStatus::ok)
                continue;
            const double ahead = op.s - rc.s_raw[k];
            if (std::abs(rc.d[k] - op.d) < 2.8 && ahead > 0.0)
                nearest[k] = std::min(nearest[k], ahead - r);
        }
    }
    return nearest;
}

}  // namespace

Tr1Cost compute_tr1(const scenario::Scenario& s, std::span<const scenario::SolutionState> states,
                    double width, const Tr1Weights& w) {
    Tr1Cost out;
    const double dt = s.dt();
    const std::size_t n = states.size();
    if (n < 2) {
        out.reason = "a trajectory needs at least two states";
        return out;
    }
    for (const auto& st : states) {
        if (const char* field = scenario::non_finite_field(st)) {
            out.reason = "the state at time step " + std::to_string(st.time) +
                         " has a NaN or infinite " + field;
            return out;
        }
    }
    // 1. Route matching, as the checker's matcher does it.
    const double r = width / 2.5;
    const std::vector<int> sequence = match_lanelet_route(s, states, r, dt);
    if (sequence.empty()) {
        out.reason = "no state touches a lanelet: the route cannot be matched";
        return out;
    }
    // 2. Runs of successors merged, one frame per run.
    std::vector<ClcsFrame> frames;
    std::vector<double> run_length;
    if (const std::string failed = build_run_frames(s, sequence, frames, run_length);
        !failed.empty()) {
        out.reason = failed;
        return out;
    }
    // 3. Every state projected.
    RouteCoordinates rc;
    RouteProjector projector(frames, run_length);
    for (const auto& st : states) {
        if (std::string failed = projector.project(st, rc); !failed.empty()) {
            out.reason = std::move(failed);
            return out;
        }
    }
    // 4. Partial costs.
    out.jerk_lon = longitudinal_jerk_cost(rc.s, states[0].velocity, dt);
    std::vector<double> steering(n);
    for (std::size_t k = 0; k < n; ++k)
        steering[k] = states[k].steering_angle;
    out.steering_rate = steering_rate_cost(steering, dt);
    out.lane_center = lane_center_cost(rc.d, dt);
    out.distance_obstacles =
        distance_to_obstacles_cost(nearest_ahead(s, states, frames, rc, r), dt, w.w_dist);
    out.total = w.jerk_lon * out.jerk_lon + w.steering_rate * out.steering_rate +
                w.distance_obstacles * out.distance_obstacles + w.lane_center * out.lane_center;
    out.computed = true;
    return out;
}

}  // namespace frenetix::costs
