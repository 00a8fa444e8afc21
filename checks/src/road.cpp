#include <algorithm>
#include <cmath>
#include <stdexcept>

// GCC 12 reports boost::geometry's rescale policy (get_rescale_policy.hpp: `factor`) as maybe
// uninitialized when inlined into union_; the variable is assigned on every path. Silenced for
// this translation unit only, which holds nothing but the Boost.Geometry glue.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <checks/road.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix::checks {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;  // clockwise, closed
using BgMulti = bg::model::multi_polygon<BgPolygon>;

RoadConfig RoadConfig::from_config(ConfigNode n) {
    RoadConfig c;
    for (const auto& name : n.texts("excluded_types")) {
        auto t = scenario::from_xml<scenario::LaneletType>(name);
        if (!t)
            throw ConfigError("road.excluded_types: unknown lanelet type '" + name + "'");
        c.excluded_types.push_back(*t);
    }
    n.finish();
    return c;
}

RoadConfig RoadConfig::competition() {
    return {{scenario::LaneletType::sidewalk, scenario::LaneletType::bicycle_lane}};
}

struct DrivableArea::Impl {
    BgMulti area;
    struct Segment {
        Vec2 a, b;
    };
    std::vector<Segment> segments;
    // Uniform grid over the segments' bounding box (CSR layout).
    double cell = 5.0, x0 = 0.0, y0 = 0.0;
    std::int64_t nx = 0, ny = 0;
    std::vector<std::uint32_t> start, items;

    template <class F>
    void for_cells(const Aabb& b, F&& f) const {
        if (nx == 0)
            return;
        const auto cx0 =
            std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((b.min_x - x0) / cell)));
        const auto cy0 =
            std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((b.min_y - y0) / cell)));
        const auto cx1 = std::min<std::int64_t>(
            nx - 1, static_cast<std::int64_t>(std::floor((b.max_x - x0) / cell)));
        const auto cy1 = std::min<std::int64_t>(
            ny - 1, static_cast<std::int64_t>(std::floor((b.max_y - y0) / cell)));
        for (auto cy = cy0; cy <= cy1; ++cy) {
            for (auto cx = cx0; cx <= cx1; ++cx)
                f(static_cast<std::size_t>(cy * nx + cx));
        }
    }
};

DrivableArea::DrivableArea(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DrivableArea::~DrivableArea() = default;
DrivableArea::DrivableArea(DrivableArea&&) noexcept = default;
DrivableArea& DrivableArea::operator=(DrivableArea&&) noexcept = default;

namespace {
constexpr double kSide = 1e-4;  // m: how far beside a boundary segment its sides are probed
}  // namespace

DrivableArea DrivableArea::build(const scenario::Scenario& s, const RoadConfig& config) {
    std::vector<BgMulti> parts;
    std::vector<BgPolygon> lanelet_polys;
    std::vector<Aabb> lanelet_boxes;
    for (const auto& l : s.lanelets()) {
        if (std::any_of(config.excluded_types.begin(), config.excluded_types.end(),
                        [&](scenario::LaneletType t) { return l.has_type(t); })) {
            continue;
        }
        BgPolygon poly;
        for (const Vec2 p : l.right.points)
            bg::append(poly.outer(), BgPoint(p.x, p.y));
        for (auto it = l.left.points.rbegin(); it != l.left.points.rend(); ++it) {
            bg::append(poly.outer(), BgPoint(it->x, it->y));
        }
        bg::correct(poly);  // orientation and closure as the library expects
        if (bg::area(poly) > 1e-9) {
            Aabb b{1e300, 1e300, -1e300, -1e300};
            for (const auto& q : poly.outer()) {
                b.min_x = std::min(b.min_x, q.x()), b.max_x = std::max(b.max_x, q.x());
                b.min_y = std::min(b.min_y, q.y()), b.max_y = std::max(b.max_y, q.y());
            }
            lanelet_polys.push_back(poly);
            lanelet_boxes.push_back(b);
        }
        if (bg::area(poly) <= 1e-9)
            continue;
        BgMulti m;
        if (bg::is_valid(poly)) {
            m.push_back(std::move(poly));
        } else {
            // A self-intersecting lanelet outline (bounds crossing): a zero-width buffer would
            // drop parts; the union with itself resolves the crossings into valid pieces.
            BgMulti single{poly};
            bg::union_(single, BgMulti{}, m);
            if (m.empty())
                continue;
        }
        parts.push_back(std::move(m));
    }
    // Cascaded union: merge neighbours pairwise, so each step unions pieces of similar size.
    while (parts.size() > 1) {
        std::vector<BgMulti> next;
        for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
            BgMulti u;
            bg::union_(parts[i], parts[i + 1], u);
            next.push_back(std::move(u));
        }
        if (parts.size() % 2)
            next.push_back(std::move(parts.back()));
        parts = std::move(next);
    }
    auto impl = std::make_unique<Impl>();
    if (!parts.empty())
        impl->area = std::move(parts.front());
    auto add_ring = [&](const auto& ring) {
        for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
            impl->segments.push_back(
                {{ring[i].x(), ring[i].y()}, {ring[i + 1].x(), ring[i + 1].y()}});
        }
    };
    for (const auto& poly : impl->area) {
        add_ring(poly.outer());
        for (const auto& hole : poly.inners())
            add_ring(hole);
    }
    // Boost.Geometry's union does not always dissolve an edge two lanelets share exactly (seen
    // where a curved lanelet meets a straight successor): such an edge stays a boundary inside
    // the road, and every box across it would count as off road. A real boundary has road on one
    // side only, so segments with a lanelet on both sides (probed kSide away) are dropped.
    std::vector<std::vector<Vec2>> rings;
    for (const auto& poly : lanelet_polys) {
        std::vector<Vec2> ring;
        for (const auto& q : poly.outer())
            ring.push_back({q.x(), q.y()});
        rings.push_back(std::move(ring));
    }
    auto on_road = [&](Vec2 p) {
        for (std::size_t i = 0; i < rings.size(); ++i) {
            const Aabb& b = lanelet_boxes[i];
            if (p.x < b.min_x || p.x > b.max_x || p.y < b.min_y || p.y > b.max_y)
                continue;
            if (point_in_polygon(p, rings[i], 0.0))
                return true;
        }
        return false;
    };
    std::erase_if(impl->segments, [&](const Impl::Segment& sg) {
        const Vec2 d = sg.b - sg.a;
        const double n = std::hypot(d.x, d.y);
        if (n <= 0.0)
            return true;
        const Vec2 mid = 0.5 * (sg.a + sg.b);
        const Vec2 side{-d.y * kSide / n, d.x * kSide / n};
        return on_road(mid + side) && on_road(mid - side);
    });
    if (!impl->segments.empty()) {
        Aabb all{1e300, 1e300, -1e300, -1e300};
        for (const auto& sg : impl->segments) {
            all.min_x = std::min({all.min_x, sg.a.x, sg.b.x});
            all.min_y = std::min({all.min_y, sg.a.y, sg.b.y});
            all.max_x = std::max({all.max_x, sg.a.x, sg.b.x});
            all.max_y = std::max({all.max_y, sg.a.y, sg.b.y});
        }
        impl->x0 = all.min_x;
        impl->y0 = all.min_y;
        impl->nx = static_cast<std::int64_t>((all.max_x - all.min_x) / impl->cell) + 1;
        impl->ny = static_cast<std::int64_t>((all.max_y - all.min_y) / impl->cell) + 1;
        std::vector<std::uint32_t> count(static_cast<std::size_t>(impl->nx * impl->ny) + 1, 0);
        auto seg_box = [](const Impl::Segment& sg) {
            return Aabb{std::min(sg.a.x, sg.b.x), std::min(sg.a.y, sg.b.y),
                        std::max(sg.a.x, sg.b.x), std::max(sg.a.y, sg.b.y)};
        };
        for (const auto& sg : impl->segments)
            impl->for_cells(seg_box(sg), [&](std::size_t c) { ++count[c + 1]; });
        for (std::size_t c = 1; c < count.size(); ++c)
            count[c] += count[c - 1];
        impl->start = count;
        impl->items.resize(count.back());
        std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
        for (std::size_t k = 0; k < impl->segments.size(); ++k) {
            impl->for_cells(seg_box(impl->segments[k]), [&](std::size_t c) {
                impl->items[fill[c]++] = static_cast<std::uint32_t>(k);
            });
        }
    }
    return DrivableArea(std::move(impl));
}

bool DrivableArea::contains(Vec2 p) const {
    return bg::covered_by(BgPoint(p.x, p.y), impl_->area);
}

bool DrivableArea::contains(const OrientedBox& box) const {
    // Inside iff the centre is in the area and no boundary segment meets the box (a hole or a
    // notch inside the box always has a boundary segment crossing or inside it).
    const auto& c = box.corners();
    bool crossed = false;
    impl_->for_cells(box.aabb(), [&](std::size_t cell) {
        for (std::uint32_t k = impl_->start[cell]; k < impl_->start[cell + 1] && !crossed; ++k) {
            const auto& sg = impl_->segments[impl_->items[k]];
            if (box.contains(sg.a) || box.contains(sg.b)) {
                crossed = true;
                break;
            }
            for (int e = 0; e < 4 && !crossed; ++e) {
                crossed = segments_intersect(sg.a, sg.b, c[static_cast<std::size_t>(e)],
                                             c[static_cast<std::size_t>((e + 1) % 4)]);
            }
        }
    });
    return !crossed && contains(box.center());
}

double DrivableArea::area() const {
    return bg::area(impl_->area);
}
std::size_t DrivableArea::polygon_count() const {
    return impl_->area.size();
}
std::size_t DrivableArea::boundary_segments() const {
    return impl_->segments.size();
}

}  // namespace frenetix::checks
