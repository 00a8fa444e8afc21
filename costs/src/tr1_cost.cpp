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
    // 1. Route matching, as the checker's matcher does it.
    const double r = width / 2.5;
    const std::vector<int> sequence = match_lanelet_route(s, states, r, dt);
    if (sequence.empty()) {
        out.reason = "no state touches a lanelet: the route cannot be matched";
        return out;
    }
    // 2. Runs of successors merged, one frame per run; each run's length is the s its last
    // centre vertex projects to (the checker's cosy_length, computed for every run up front: a
    // run it cannot build or measure leaves TR1 uncomputed).
    std::vector<ClcsFrame> frames;
    std::vector<double> run_length;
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
    if (!failed.empty()) {
        out.reason = failed;
        return out;
    }
    // 3. Project every state as compute_curvilinear_coordinates does: switch to the next frame
    // once it is laterally closer and not more than 0.1 rad worse in heading (or the current one
    // cannot project), keep s continuous across the switch, and mirror s while the vehicle
    // points against the frame ("ghost driving": heading more than 90 degrees off the tangent).
    std::vector<double> sv(n), dv(n), s_raw(n);
    std::vector<std::size_t> frame_of(n);
    std::size_t cur = 0;
    double ds = 0.0;
    // While ghost driving, s is mirrored about s_return (returning says one is set; a ghost
    // state always has one).
    double s_return = 0.0;
    bool returning = false;
    bool ghost = false;
    auto delta_of = [&](std::size_t f, double s_local, double psi) {
        return subtract_orientations(psi, frames[f].tangent_angle(s_local));
    };
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 p{states[k].x, states[k].y};
        const double psi = states[k].orientation;
        curvilinear::FrenetPoint fp = frames[cur].to_frenet(p);
        bool have = fp.status == FrameStatus::ok;
        std::optional<double> delta;
        if (cur + 1 < frames.size()) {
            const auto np = frames[cur + 1].to_frenet(p);
            const bool have_next = np.status == FrameStatus::ok;
            if (!have && !have_next) {
                out.reason = "the state at time step " + std::to_string(states[k].time) +
                             " cannot be projected onto the matched route (" +
                             std::string(curvilinear::to_string(fp.status)) + ")";
                return out;
            }
            std::optional<double> delta_next;
            double ori_diff = 0.0;
            if (have && have_next) {
                delta = delta_of(cur, fp.s, psi);
                delta_next = delta_of(cur + 1, np.s, psi);
                ori_diff = subtract_orientations(std::abs(*delta_next), std::abs(*delta));
            }
            if (!have || (have_next && std::abs(np.d) < std::abs(fp.d) && ori_diff < 0.1)) {
                if (delta_next && *delta_next != 0.0)
                    delta = delta_next;
                if (!have) {
                    if (!ghost) {
                        ds += run_length[cur];
                    } else {
                        ds += s_return - np.s;
                    }
                } else if (!ghost) {
                    ds += fp.s - np.s;
                } else {
                    ds += s_return - fp.s;
                    s_return = run_length[cur + 1];
                }
                fp = np;
                have = true;
                ++cur;
            }
        }
        if (!have) {
            out.reason = "the state at time step " + std::to_string(states[k].time) +
                         " cannot be projected onto the matched route (" +
                         std::string(curvilinear::to_string(fp.status)) + ")";
            return out;
        }
        if (!delta || *delta == 0.0)
            delta = delta_of(cur, fp.s, psi);
        ghost = subtract_orientations(*delta, kPi / 2.0) > 0.0 ||
                subtract_orientations(-kPi / 2.0, *delta) > 0.0;
        if (!returning && ghost) {
            s_return = fp.s;
            returning = true;
            ds += fp.s;
        } else if (returning && !ghost) {
            returning = false;
        }
        sv[k] = returning ? ds + s_return - fp.s : fp.s + ds;
        dv[k] = fp.d;
        s_raw[k] = fp.s;
        frame_of[k] = cur;
    }
    // 4. Partial costs.
    out.jerk_lon = longitudinal_jerk_cost(sv, states[0].velocity, dt);
    std::vector<double> steering(n);
    for (std::size_t k = 0; k < n; ++k)
        steering[k] = states[k].steering_angle;
    out.steering_rate = steering_rate_cost(steering, dt);
    out.lane_center = lane_center_cost(dv, dt);
    const auto world = prediction::Occupancy::build(s, states.front().time, static_cast<int>(n),
                                                    prediction::PredictionConfig{0.0, true});
    std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < n; ++k) {
        const auto& f = frames[frame_of[k]];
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
            // Both in the state's frame, without the run offsets (as the checker measures it).
            const double ahead = op.s - s_raw[k];
            if (std::abs(dv[k] - op.d) < 2.8 && ahead > 0.0)
                nearest[k] = std::min(nearest[k], ahead - r);
        }
    }
    out.distance_obstacles = distance_to_obstacles_cost(nearest, dt, w.w_dist);
    out.total = w.jerk_lon * out.jerk_lon + w.steering_rate * out.steering_rate +
                w.distance_obstacles * out.distance_obstacles + w.lane_center * out.lane_center;
    out.computed = true;
    return out;
}

}  // namespace frenetix::costs
