// SVG drawing of a scenario at one time step: lanelets, goals, obstacles, ego, candidates.
#include "svg_render.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <variant>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/net_lanelets.hpp>

namespace frenetix::cli {
namespace {

/// World -> SVG coordinates (y up in the world, down in SVG), fitted to the drawing's bounds.
class Canvas {
  public:
    Canvas(Aabb world, double width_px) : w_(world) {
        const double margin = 5.0;
        w_.min_x -= margin;
        w_.min_y -= margin;
        w_.max_x += margin;
        w_.max_y += margin;
        scale_ = width_px / std::max(w_.max_x - w_.min_x, 1.0);
        height_ = (w_.max_y - w_.min_y) * scale_;
    }
    [[nodiscard]] std::string pt(Vec2 p) const {
        std::ostringstream os;
        os.precision(2);
        os << std::fixed << (p.x - w_.min_x) * scale_ << "," << (w_.max_y - p.y) * scale_;
        return os.str();
    }
    [[nodiscard]] std::string points(std::span<const Vec2> ring) const {
        std::string s;
        for (const Vec2 p : ring)
            s += pt(p) + " ";
        return s;
    }
    /// cx="..." cy="..." of a point.
    [[nodiscard]] std::string centre(Vec2 p) const {
        const std::string xy = pt(p);
        const auto comma = xy.find(',');
        return "cx=\"" + xy.substr(0, comma) + "\" cy=\"" + xy.substr(comma + 1) + "\"";
    }
    [[nodiscard]] double scale() const { return scale_; }
    [[nodiscard]] double height() const { return height_; }

  private:
    Aabb w_;
    double scale_ = 1.0, height_ = 0.0;
};

Aabb lanelet_bounds(const scenario::Scenario& s) {
    Aabb b{1e300, 1e300, -1e300, -1e300};
    for (const auto& l : s.lanelets()) {
        for (const auto* bound : {&l.left.points, &l.right.points}) {
            for (const Vec2 p : *bound) {
                b.min_x = std::min(b.min_x, p.x), b.max_x = std::max(b.max_x, p.x);
                b.min_y = std::min(b.min_y, p.y), b.max_y = std::max(b.max_y, p.y);
            }
        }
    }
    return b;
}

/// Lanelets the competition lets the ego drive on in grey, the others (sidewalks, bicycle lanes)
/// in sand.
void draw_lanelets(std::ostream& svg, const Canvas& c, const scenario::Scenario& s) {
    const auto strict = checks::RoadConfig::competition();
    for (const auto& l : s.lanelets()) {
        const bool drivable =
            std::none_of(strict.excluded_types.begin(), strict.excluded_types.end(),
                         [&](auto t) { return l.has_type(t); });
        svg << "<polygon class=\"" << (drivable ? "drivable" : "not-drivable") << "\" data-id=\""
            << l.id << "\" points=\"" << c.points(curvilinear::lanelet_polygon(l)) << "\" fill=\""
            << (drivable ? "#d9d9d9" : "#e8d6b0") << "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
    }
}

std::vector<Vec2> shape_ring(const scenario::Shape& shape) {
    if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
        const auto cs = rectangle_corners(r->center, r->length, r->width, r->orientation);
        return {cs.begin(), cs.end()};
    }
    if (const auto* ci = std::get_if<scenario::Circle>(&shape)) {
        std::vector<Vec2> ring;
        for (int k = 0; k < 24; ++k) {
            const double a = kTwoPi * k / 24;
            ring.push_back(ci->center + ci->radius * Vec2{std::cos(a), std::sin(a)});
        }
        return ring;
    }
    return std::get<scenario::Polygon>(shape).vertices;
}

/// Goal regions: their shapes and their lanelets.
void draw_goals(std::ostream& svg, const Canvas& c, const scenario::Scenario& s) {
    const auto goal = [&](const std::vector<Vec2>& ring) {
        svg << "<polygon class=\"goal\" points=\"" << c.points(ring)
            << "\" fill=\"#f2c94c\" fill-opacity=\"0.5\" stroke=\"#c9a227\"/>\n";
    };
    for (const auto& p : s.planning_problems()) {
        for (const auto& g : p.goal_states) {
            if (!g.position)
                continue;
            for (const auto& shape : g.position->shapes)
                goal(shape_ring(shape));
            for (int id : g.position->lanelets) {
                if (const auto* l = s.find_lanelet(id))
                    goal(curvilinear::lanelet_polygon(*l));
            }
        }
    }
}

/// Paths of the dynamic obstacles from `step` on, then every occupancy at `step`.
void draw_obstacles(std::ostream& svg, const Canvas& c, const scenario::Scenario& s, int step) {
    for (const auto& o : s.obstacles()) {
        std::vector<Vec2> path;
        for (const auto& st : o.trajectory) {
            if (st.time.start >= step)
                path.push_back(st.position);
        }
        if (path.size() >= 2) {
            svg << "<polyline class=\"obstacle-path\" points=\"" << c.points(path)
                << "\" fill=\"none\" stroke=\"#2f80ed\" stroke-width=\"1\" stroke-dasharray=\"4 "
                   "3\"/>\n";
        }
    }
    const auto world =
        prediction::Occupancy::build(s, step, 1, prediction::PredictionConfig::as_recorded());
    for (const auto& sh : world.at(step)) {
        std::vector<Vec2> ring;
        if (sh.kind == prediction::OccupancyShape::Kind::box) {
            ring.assign(sh.box.corners().begin(), sh.box.corners().end());
        } else if (sh.kind == prediction::OccupancyShape::Kind::polygon) {
            const auto poly = world.polygon(sh);
            ring.assign(poly.begin(), poly.end());
        } else {
            svg << "<circle class=\"obstacle\" data-id=\"" << sh.obstacle_id << "\" "
                << c.centre(sh.center) << " r=\"" << sh.radius * c.scale()
                << "\" fill=\"#2f80ed\"/>\n";
            continue;
        }
        svg << "<polygon class=\"obstacle\" data-id=\"" << sh.obstacle_id << "\" points=\""
            << c.points(ring) << "\" fill=\"#2f80ed\" stroke=\"#1b4f91\"/>\n";
    }
}

/// SUMO lanes over the lanelets: the lanelets' centre lines (thin, dark grey), then each lane's
/// outline (its centre line moved half its width to each side) and dashed centre line, normal
/// lanes blue, internal ones magenta, so that where netconvert moved a lane shows against the
/// grey lanelets, their white bounds and their centre lines.
void draw_net(std::ostream& svg, const Canvas& c, const scenario::Scenario& s,
              std::span<const NetOverlayLane> lanes) {
    for (const auto& l : s.lanelets()) {
        svg << "<polyline class=\"lanelet-centre\" points=\"" << c.points(l.center)
            << "\" fill=\"none\" stroke=\"#4f4f4f\" stroke-width=\"0.8\"/>\n";
    }
    for (const auto& lane : lanes) {
        if (lane.centre.size() < 2)
            continue;
        const char* colour = lane.internal ? "#bb3fbf" : "#2d6cdf";
        auto ring = sim::offset_polyline(lane.centre, lane.width / 2);
        const auto right = sim::offset_polyline(lane.centre, -lane.width / 2);
        ring.insert(ring.end(), right.rbegin(), right.rend());
        svg << "<polygon class=\"sumo-lane" << (lane.internal ? " internal" : "") << "\" points=\""
            << c.points(ring) << "\" fill=\"" << colour << "\" fill-opacity=\"0.12\" stroke=\""
            << colour << "\" stroke-width=\"0.8\" stroke-opacity=\"0.8\"/>\n"
            << "<polyline class=\"sumo-centre\" points=\"" << c.points(lane.centre)
            << "\" fill=\"none\" stroke=\"" << colour
            << "\" stroke-width=\"1\" stroke-dasharray=\"6 3\"/>\n";
    }
}

/// Candidates by fate: infeasible first, chosen last, so the interesting lines are on top.
void draw_bundle(std::ostream& svg, const Canvas& c, std::span<const BundleLine> bundle) {
    using K = BundleLine::Kind;
    for (const auto kind :
         {K::infeasible, K::unchecked, K::off_road, K::collision, K::valid, K::chosen}) {
        static constexpr const char* kClass[] = {"unchecked", "infeasible", "collision",
                                                 "off-road",  "valid",      "chosen"};
        static constexpr const char* kColour[] = {"#27ae60", "#bdbdbd", "#9b51e0",
                                                  "#f2994a", "#000000", "#000000"};
        const auto k = static_cast<std::size_t>(kind);
        for (const auto& line : bundle) {
            if (line.kind != kind || line.points.size() < 2)
                continue;
            svg << "<polyline class=\"candidate " << kClass[k] << "\" points=\""
                << c.points(line.points) << "\" fill=\"none\" stroke=\"" << kColour[k]
                << "\" stroke-width=\""
                << (kind == K::chosen  ? 2
                    : kind == K::valid ? 1.2
                                       : 0.6)
                << "\" stroke-opacity=\"0.8\"/>\n";
        }
    }
}

/// The initial states, and the solution's trajectories with the ego's box at `step`.
void draw_ego(std::ostream& svg, const Canvas& c, const scenario::Scenario& s,
              const scenario::Solution* sol, int step, const std::filesystem::path& vehicles) {
    for (const auto& p : s.planning_problems()) {
        svg << "<circle class=\"initial-state\" " << c.centre(p.initial_state.position)
            << " r=\"4\" fill=\"#eb5757\"/>\n";
    }
    if (!sol)
        return;
    for (const auto& pp : sol->problems) {
        std::vector<Vec2> path;
        const scenario::SolutionState* now = nullptr;
        for (const auto& st : pp.states) {
            path.push_back({st.x, st.y});
            if (st.time == step)
                now = &st;
        }
        svg << "<polyline class=\"ego-trajectory\" points=\"" << c.points(path)
            << "\" fill=\"none\" stroke=\"#eb5757\" stroke-width=\"2\"/>\n";
        if (now) {
            const auto v = load_vehicle(vehicles, pp.vehicle_type);
            const auto cs =
                rectangle_corners({now->x, now->y}, v.length, v.width, now->orientation);
            svg << "<polygon class=\"ego\" points=\""
                << c.points(std::vector<Vec2>(cs.begin(), cs.end()))
                << "\" fill=\"#eb5757\" stroke=\"#9b2c2c\"/>\n";
        }
    }
}

}  // namespace

std::string render_svg(const scenario::Scenario& s, const scenario::Solution* sol, int step,
                       const std::filesystem::path& vehicles, std::span<const BundleLine> bundle,
                       const RenderExtras& extras) {
    const Canvas c(extras.view.value_or(lanelet_bounds(s)), 1600.0);
    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1600\" height=\""
        << static_cast<int>(c.height()) << "\" viewBox=\"0 0 1600 " << static_cast<int>(c.height())
        << "\">\n"
        << "<title>" << s.meta().benchmark_id << " at time step " << step << "</title>\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"#f4f4f0\"/>\n";
    svg << "<g id=\"lanelets\">\n";
    draw_lanelets(svg, c, s);
    if (!extras.net.empty()) {
        svg << "</g>\n<g id=\"sumo-lanes\">\n";
        draw_net(svg, c, s, extras.net);
    }
    svg << "</g>\n<g id=\"goals\">\n";
    draw_goals(svg, c, s);
    svg << "</g>\n<g id=\"obstacles\">\n";
    draw_obstacles(svg, c, s, step);
    svg << "</g>\n<g id=\"candidates\">\n";
    draw_bundle(svg, c, bundle);
    svg << "</g>\n<g id=\"ego\">\n";
    draw_ego(svg, c, s, sol, step, vehicles);
    svg << "</g>\n</svg>\n";
    return svg.str();
}

}  // namespace frenetix::cli
