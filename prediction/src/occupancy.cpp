#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>

#include <frenetix/prediction/occupancy.hpp>

namespace frenetix::prediction {

using scenario::Obstacle;
using scenario::ObstacleRole;

PredictionConfig PredictionConfig::from_config(ConfigNode n) {
    PredictionConfig c;
    c.inflation_per_s = n.real_in("inflation_per_s_m", 0.0, 100.0);
    c.lateral_margin = n.real_in("lateral_margin_m", 0.0, 10.0);
    c.use_turn_rate = n.boolean("use_turn_rate");
    c.along_lanes = n.boolean("along_lanes");
    n.finish();
    return c;
}

std::span<const OccupancyShape> Occupancy::at(int step) const {
    const int k = step - first_step_;
    if (k < 0 || k >= steps())
        return {};
    const auto i = static_cast<std::size_t>(k);
    return {shapes_.data() + offsets_[i], offsets_[i + 1] - offsets_[i]};
}

const scenario::State* state_at(const Obstacle& o, int step) {
    if (!o.initial_state)
        return nullptr;
    // The public checker's collision objects hold the initial state's shape at the initial time
    // step and then one shape per trajectory state, at consecutive steps whatever time the
    // states carry (commonroad-drivability-checker create_collision_object_dynamic_obstacle).
    // For a trajectory starting one step after the initial state, as the format intends, that
    // is the state carrying the step's time. ZAM_Zip-2_1_T-1's trajectory repeats the initial
    // step 0, so there the obstacle at step k is the state stamped k - 1, and it lasts a step
    // longer: the checker collides with that obstacle, so the planner avoids and TR1 measures it.
    const int k = step - o.initial_state->time.start;
    if (k == 0)
        return &*o.initial_state;
    if (k < 0 || k > static_cast<int>(o.trajectory.size()))
        return nullptr;
    return &o.trajectory[static_cast<std::size_t>(k - 1)];
}

namespace {

/// Metres added to a predicted box's length and width (uncertainty).
struct Grow {
    double length = 0.0, width = 0.0;
};

struct Pose {
    Vec2 position;
    double theta;
};

Vec2 transform(Vec2 local, const Pose& p) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    return p.position + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
}

bool uncertain(const scenario::State& st) {
    return st.position_region.has_value() || !st.orientation.exact;
}

/// Area centroid of a polygon (open ring); the vertex mean for a degenerate one.
Vec2 centroid(const std::vector<Vec2>& v) {
    double a = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec2 p = v[i], q = v[(i + 1) % v.size()];
        const double c = cross(p, q);
        a += c, cx += (p.x + q.x) * c, cy += (p.y + q.y) * c;
    }
    if (std::abs(a) < 1e-12) {
        Vec2 m{};
        for (const Vec2 p : v)
            m = m + p;
        return (1.0 / static_cast<double>(v.size())) * m;
    }
    return {cx / (3.0 * a), cy / (3.0 * a)};
}

/// The occupancy of a shape at a state whose position is a region or whose orientation is an
/// interval, as commonroad-io's occupancy_shape_from_state builds it (Althoff & Dolan 2014,
/// IV.C): one rectangle at the middle orientation psi_d, as long as the region's extent along
/// psi_d plus the shape's plus what turning by half the interval adds (and as wide). Two
/// differences, both making it larger: commonroad-io centres the box on the region's `center`
/// (a polygon's centroid) with the extents of its bounds, which can leave part of an asymmetric
/// polygon outside; here the box is widened so that it covers both the whole region and
/// commonroad-io's box. A region of several shapes (commonroad-io fails on it) is covered by
/// their joint bounds. `shift` moves the region (for predictions from the state).
OrientedBox enclosing_box(const scenario::Shape& shape, const scenario::State& st, Vec2 shift,
                          double psi_d, Grow grow) {
    const Aabb local = scenario::bounds_in_frame(shape, 0.0);
    // The shape is placed relative to the state position: extents measured from it.
    const double l_v = 2.0 * std::max(std::abs(local.min_x), std::abs(local.max_x));
    const double w_v = 2.0 * std::max(std::abs(local.min_y), std::abs(local.max_y));
    const double delta =
        st.orientation.exact ? 0.0 : 0.5 * (st.orientation.end - st.orientation.start);
    double l_s = 0.0, w_s = 0.0;
    Vec2 center = st.position + shift;
    if (st.position_region) {
        const auto& region = *st.position_region;
        const Aabb b = scenario::bounds_in_frame(region, psi_d);
        const double c = std::cos(psi_d), s = std::sin(psi_d);
        const Vec2 mid_f{0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)};
        l_s = b.max_x - b.min_x;
        w_s = b.max_y - b.min_y;
        if (region.size() == 1) {
            // commonroad-io's centre: the rectangle's or circle's centre, a polygon's centroid.
            Vec2 ref{};
            if (const auto* r = std::get_if<scenario::Rectangle>(&region[0]))
                ref = r->center;
            else if (const auto* ci = std::get_if<scenario::Circle>(&region[0]))
                ref = ci->center;
            else
                ref = centroid(std::get<scenario::Polygon>(region[0]).vertices);
            const Vec2 ref_f{c * ref.x + s * ref.y, -s * ref.x + c * ref.y};
            l_s += 2.0 * std::abs(ref_f.x - mid_f.x);
            w_s += 2.0 * std::abs(ref_f.y - mid_f.y);
        }
        center = Vec2{c * mid_f.x - s * mid_f.y, s * mid_f.x + c * mid_f.y} + shift;
    }
    const double d_l = l_v > 0.0 ? std::min(delta, std::atan(w_v / l_v)) : delta;
    const double d_w = w_v > 0.0 ? std::min(delta, std::atan(l_v / w_v)) : delta;
    const double l_psi = std::abs((1.0 - std::cos(d_l)) * l_v - std::sin(d_l) * w_v);
    const double w_psi = std::abs((1.0 - std::cos(d_w)) * w_v - std::sin(d_w) * l_v);
    return OrientedBox(center, psi_d, l_s + l_v + l_psi + grow.length,
                       w_s + w_v + w_psi + grow.width);
}

class Builder {
  public:
    Builder(int first, int steps) : first_(first), per_step_(static_cast<std::size_t>(steps)) {}

    /// Every shape of an obstacle at a state moved to `pose`: the shapes placed exactly for a
    /// certain state, the enclosing box of each for an uncertain one.
    void add_state(int step, const Obstacle& o, const scenario::State& st, const Pose& pose,
                   Grow grow) {
        for (const auto& shape : o.shape) {
            if (!uncertain(st)) {
                add_shape(step, o.id, shape, pose, grow);
                continue;
            }
            const int k = step - first_;
            if (k < 0 || k >= static_cast<int>(per_step_.size()))
                continue;
            OccupancyShape occ;
            occ.obstacle_id = o.id;
            occ.kind = OccupancyShape::Kind::box;
            occ.box = enclosing_box(shape, st, pose.position - st.position, pose.theta, grow);
            occ.aabb = occ.box.aabb();
            per_step_[static_cast<std::size_t>(k)].push_back(occ);
        }
    }

    void add_shape(int step, int id, const scenario::Shape& shape, const Pose& pose, Grow grow) {
        const int k = step - first_;
        if (k < 0 || k >= static_cast<int>(per_step_.size()))
            return;
        OccupancyShape o;
        o.obstacle_id = id;
        if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
            o.kind = OccupancyShape::Kind::box;
            o.box = OrientedBox(transform(r->center, pose), pose.theta + r->orientation,
                                r->length + grow.length, r->width + grow.width);
            o.aabb = o.box.aabb();
        } else if (const auto* c = std::get_if<scenario::Circle>(&shape)) {
            o.kind = OccupancyShape::Kind::circle;
            o.center = transform(c->center, pose);
            o.radius = c->radius + 0.5 * std::max(grow.length, grow.width);
            o.aabb = {o.center.x - o.radius, o.center.y - o.radius, o.center.x + o.radius,
                      o.center.y + o.radius};
        } else {
            o.kind = OccupancyShape::Kind::polygon;
            o.polygon_begin = static_cast<std::uint32_t>(vertices_.size());
            for (const Vec2 v : std::get<scenario::Polygon>(shape).vertices) {
                vertices_.push_back(transform(v, pose));
            }
            o.polygon_end = static_cast<std::uint32_t>(vertices_.size());
            o.aabb = aabb_of(std::span<const Vec2>(vertices_.data() + o.polygon_begin,
                                                   o.polygon_end - o.polygon_begin));
        }
        per_step_[static_cast<std::size_t>(k)].push_back(o);
    }

    /// Adds a shape already in world coordinates at step index k (relative to the window).
    void add_existing(int k, const OccupancyShape& shape) {
        per_step_[static_cast<std::size_t>(k)].push_back(shape);
    }

    std::vector<std::vector<OccupancyShape>> per_step_shapes() && { return std::move(per_step_); }
    std::vector<Vec2>& vertices() { return vertices_; }

  private:
    int first_;
    std::vector<std::vector<OccupancyShape>> per_step_;
    std::vector<Vec2> vertices_;
};

/// Constant velocity and turn rate from a state: pose after t seconds.
Pose ctrv(const scenario::State& s, double t, bool use_turn_rate) {
    const double v = s.velocity ? s.velocity->value() : 0.0;
    const double w = use_turn_rate && s.yaw_rate ? s.yaw_rate->value() : 0.0;
    const double th0 = s.orientation.value();
    if (std::abs(w) < 1e-9) {
        return {s.position + (v * t) * Vec2{std::cos(th0), std::sin(th0)}, th0};
    }
    const double th = th0 + w * t;
    return {s.position + (v / w) * Vec2{std::sin(th) - std::sin(th0), std::cos(th0) - std::cos(th)},
            th};
}

/// Whether every number of the shape is finite. A NaN passes the overlap tests' comparisons as
/// "no contact" in places, so a shape that is not finite cannot be checked at all.
bool finite_shape(const OccupancyShape& s, std::span<const Vec2> vertices) {
    auto ok = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
    const Aabb& b = s.aabb;
    if (!std::isfinite(b.min_x) || !std::isfinite(b.min_y) || !std::isfinite(b.max_x) ||
        !std::isfinite(b.max_y))
        return false;
    switch (s.kind) {
        case OccupancyShape::Kind::box:
            return std::all_of(s.box.corners().begin(), s.box.corners().end(), ok);
        case OccupancyShape::Kind::circle:
            return ok(s.center) && std::isfinite(s.radius);
        case OccupancyShape::Kind::polygon:
            return std::all_of(vertices.begin() + s.polygon_begin, vertices.begin() + s.polygon_end,
                               ok);
    }
    return false;
}

/// Throws std::invalid_argument naming the obstacle and step of the first shape that is not
/// finite.
void require_finite(const std::vector<std::vector<OccupancyShape>>& per_step,
                    std::span<const Vec2> vertices, int first_step) {
    for (std::size_t k = 0; k < per_step.size(); ++k) {
        for (const OccupancyShape& sh : per_step[k]) {
            if (!finite_shape(sh, vertices)) {
                throw std::invalid_argument(
                    "obstacle " + std::to_string(sh.obstacle_id) + " at time step " +
                    std::to_string(first_step + static_cast<int>(k)) +
                    ": a NaN or infinite position, orientation or size (it cannot be checked)");
            }
        }
    }
}

bool reachable(const Aabb& b, const ReachFilter& f) {
    const double dx = std::max({b.min_x - f.center.x, 0.0, f.center.x - b.max_x});
    const double dy = std::max({b.min_y - f.center.y, 0.0, f.center.y - b.max_y});
    return dx * dx + dy * dy <= f.radius * f.radius;
}

}  // namespace

Occupancy Occupancy::build(const scenario::Scenario& s, int first_step, int steps,
                           const PredictionConfig& config, std::optional<ReachFilter> filter) {
    return build(s.obstacles(), s.dt(), first_step, steps, config, filter);
}

Occupancy Occupancy::build(std::span<const scenario::Obstacle> obstacles, double dt, int first_step,
                           int steps, const PredictionConfig& config,
                           std::optional<ReachFilter> filter) {
    Occupancy out;
    out.first_step_ = first_step;
    Builder b(first_step, steps);
    for (const Obstacle& o : obstacles) {
        if (o.role != ObstacleRole::static_obstacle && o.role != ObstacleRole::dynamic_obstacle) {
            continue;
        }
        // Build this obstacle into a scratch builder first so that the reach filter can drop it.
        Builder one(first_step, steps);
        if (o.role == ObstacleRole::static_obstacle) {
            const Pose pose{o.initial_state->position, o.initial_state->orientation.value()};
            for (int k = first_step; k < first_step + steps; ++k)
                one.add_state(k, o, *o.initial_state, pose, {});
        } else if (!o.occupancy_set.empty()) {
            // Set-based prediction: the given regions, in world coordinates, over their times.
            const Pose identity{{0.0, 0.0}, 0.0};
            for (const auto& occ : o.occupancy_set) {
                for (int k = std::max(first_step, occ.time.start);
                     k <= std::min(first_step + steps - 1, occ.time.end); ++k) {
                    for (const auto& shape : occ.shape)
                        one.add_shape(k, o.id, shape, identity, {});
                }
            }
        } else if (!o.trajectory.empty()) {
            for (int k = first_step; k < first_step + steps; ++k) {
                if (const scenario::State* st = state_at(o, k)) {
                    const Pose pose{st->position, st->orientation.value()};
                    one.add_state(k, o, *st, pose, {});
                }
            }
        } else {
            // Known only by its current state: predict from it, inflating with time.
            const auto& st = *o.initial_state;
            const int last = config.predict_from_state
                                 ? first_step + steps - 1
                                 : std::min(first_step + steps - 1, st.time.start);
            for (int k = std::max(first_step, st.time.start); k <= last; ++k) {
                const double t = (k - st.time.start) * dt;
                const Pose pose = ctrv(st, t, config.use_turn_rate);
                const double grow = config.inflation_per_s * t;
                one.add_state(k, o, st, pose, {grow, grow + config.lateral_margin});
            }
        }
        auto parts = std::move(one).per_step_shapes();
        bool keep = !filter;
        for (const auto& step_shapes : parts) {
            for (const auto& sh : step_shapes)
                keep = keep || reachable(sh.aabb, *filter);
        }
        if (!keep) {
            ++out.filtered_;
            continue;
        }
        ++out.obstacles_;
        // Move the obstacle's shapes (re-basing polygon vertex ranges) into the result.
        for (std::size_t k = 0; k < parts.size(); ++k) {
            for (auto sh : parts[k]) {
                if (sh.kind == OccupancyShape::Kind::polygon) {
                    const auto base = static_cast<std::uint32_t>(b.vertices().size());
                    const auto& src = one.vertices();
                    b.vertices().insert(b.vertices().end(), src.begin() + sh.polygon_begin,
                                        src.begin() + sh.polygon_end);
                    sh.polygon_end = base + (sh.polygon_end - sh.polygon_begin);
                    sh.polygon_begin = base;
                }
                b.add_existing(static_cast<int>(k), sh);
            }
        }
    }
    auto per_step = std::move(b).per_step_shapes();
    out.offsets_.assign(per_step.size() + 1, 0);
    require_finite(per_step, b.vertices(), first_step);
    for (std::size_t k = 0; k < per_step.size(); ++k) {
        out.offsets_[k + 1] = out.offsets_[k] + static_cast<std::uint32_t>(per_step[k].size());
        out.shapes_.insert(out.shapes_.end(), per_step[k].begin(), per_step[k].end());
    }
    out.vertices_ = std::move(b.vertices());
    return out;
}

}  // namespace frenetix::prediction
