#include <algorithm>
#include <cmath>
#include <cstdint>

#include <frenetix/checks/road.hpp>
#include <frenetix/common/cell_index.hpp>
#include <frenetix/common/polygon.hpp>

namespace frenetix::checks {

RoadConfig RoadConfig::from_config(ConfigNode n) {
    RoadConfig c;
    for (const auto& name : n.texts("excluded_types")) {
        auto t = scenario::from_xml<scenario::LaneletType>(name);
        if (!t)
            n.fail("excluded_types", "unknown lanelet type '" + name + "'");
        c.excluded_types.push_back(*t);
    }
    n.finish();
    return c;
}

RoadConfig RoadConfig::competition() {
    return {{scenario::LaneletType::sidewalk, scenario::LaneletType::bicycle_lane}};
}

namespace {

constexpr double kSide = 1e-4;    // m: how far beside a boundary piece its sides are probed
constexpr double kOnEdge = 1e-7;  // m: an endpoint this close to an edge splits it
constexpr double kCell = 5.0;     // m: grid cell of both spatial indexes

Aabb box_of(Vec2 a, Vec2 b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

/// A uniform grid over a bounding box in CSR layout: items are registered by their AABB.
class Grid {
  public:
    void build(const std::vector<Aabb>& boxes) {
        if (boxes.empty())
            return;
        Aabb all = boxes.front();
        for (const auto& b : boxes) {
            all.min_x = std::min(all.min_x, b.min_x), all.max_x = std::max(all.max_x, b.max_x);
            all.min_y = std::min(all.min_y, b.min_y), all.max_y = std::max(all.max_y, b.max_y);
        }
        x0_ = all.min_x, y0_ = all.min_y;
        nx_ = static_cast<std::int64_t>((all.max_x - all.min_x) / kCell) + 1;
        ny_ = static_cast<std::int64_t>((all.max_y - all.min_y) / kCell) + 1;
        index_.build(static_cast<std::size_t>(nx_ * ny_), boxes.size(),
                     [&](std::size_t k, auto&& f) { for_cells(boxes[k], f); });
    }

    /// Calls f(item) for every item registered in a cell the box touches (an item may repeat).
    template <class F>
    void query(const Aabb& b, F&& f) const {
        for_cells(b, [&](std::size_t c) {
            for (const std::uint32_t k : index_.items(c))
                f(k);
        });
    }

  private:
    template <class F>
    void for_cells(const Aabb& b, F&& f) const {
        if (nx_ == 0)
            return;
        // Clamped as doubles before the cast: a far-off coordinate (1e300) must not overflow
        // the integer (undefined behaviour). Callers pass finite boxes.
        const auto cell = [](double v, double o, std::int64_t n) {
            const double c = std::floor((v - o) / kCell);
            return static_cast<std::int64_t>(std::clamp(c, -1.0, static_cast<double>(n)));
        };
        const auto cx0 = std::max<std::int64_t>(0, cell(b.min_x, x0_, nx_));
        const auto cy0 = std::max<std::int64_t>(0, cell(b.min_y, y0_, ny_));
        const auto cx1 = std::min<std::int64_t>(nx_ - 1, cell(b.max_x, x0_, nx_));
        const auto cy1 = std::min<std::int64_t>(ny_ - 1, cell(b.max_y, y0_, ny_));
        for (auto cy = cy0; cy <= cy1; ++cy) {
            for (auto cx = cx0; cx <= cx1; ++cx)
                f(static_cast<std::size_t>(cy * nx_ + cx));
        }
    }

    double x0_ = 0.0, y0_ = 0.0;
    std::int64_t nx_ = 0, ny_ = 0;
    CellIndex index_;
};

}  // namespace

struct DrivableArea::Impl {
    std::vector<std::vector<Vec2>> rings;  // one outline per drivable lanelet
    std::vector<Aabb> ring_boxes;
    Grid ring_grid;
    struct Segment {
        Vec2 a, b;  // oriented with the road on the left where one side is road
    };
    std::vector<Segment> segments;
    Grid segment_grid;
    double area = 0.0;

    /// Adds a closed outline (repeated closing points dropped; degenerate rings skipped).
    void add_ring(std::vector<Vec2> ring);

    [[nodiscard]] bool on_road(Vec2 p) const {
        bool inside = false;
        ring_grid.query(Aabb{p.x, p.y, p.x, p.y}, [&](std::uint32_t i) {
            if (inside)
                return;
            const Aabb& b = ring_boxes[i];
            if (p.x < b.min_x || p.x > b.max_x || p.y < b.min_y || p.y > b.max_y)
                return;
            inside = point_in_polygon(p, rings[i], 0.0);
        });
        return inside;
    }
};

DrivableArea::DrivableArea(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DrivableArea::~DrivableArea() = default;
DrivableArea::DrivableArea(DrivableArea&&) noexcept = default;
DrivableArea& DrivableArea::operator=(DrivableArea&&) noexcept = default;

// The road is the union of the lanelet outlines, but no polygon union is computed: a union of
// hundreds of real lanelets (bounds that cross themselves, near-duplicate vertices) is where
// polygon clipping breaks (Boost.Geometry returned an empty union for ITA_Foggia-1). Instead,
// every lanelet edge is cut where another outline crosses or touches it, and each piece is kept
// as road boundary when road lies on one side of it only (probed kSide away). Inside/outside of
// a point is the point-in-polygon test against the lanelets themselves. Both steps are local, so
// one bad lanelet cannot spoil the rest of the map. Lane ends without a continuation stay closed,
// as in the public checker.
namespace {

/// Appends p unless it repeats the ring's last point.
void push_distinct(std::vector<Vec2>& ring, Vec2 p) {
    if (ring.empty() || distance(ring.back(), p) > 0.0)
        ring.push_back(p);
}

/// One lanelet's bounds seen in a lane section's direction (reversed for an opposite neighbour).
struct OrientedBounds {
    std::vector<Vec2> left, right;
};

OrientedBounds oriented(const scenario::Lanelet& l, bool same_direction) {
    if (same_direction)
        return {l.left.points, l.right.points};
    return {{l.right.points.rbegin(), l.right.points.rend()},
            {l.left.points.rbegin(), l.left.points.rend()}};
}

/// The outline of l's lane section (its laterally adjacent drivable lanelets, either driving
/// direction): rightmost right bound, end edge, leftmost left bound, start edge. Empty for a lone
/// lanelet (its own outline is the section). The section's lanelets join `in_section`.
template <class Drivable>
std::vector<Vec2> section_outline(const scenario::Scenario& s, const scenario::Lanelet& l,
                                  const Drivable& drivable, std::vector<int>& in_section) {
    // Walk to the rightmost lanelet, then collect the section from right to left.
    const scenario::Lanelet* cur = &l;
    bool same = true;
    auto step = [&](bool to_right) -> bool {
        const auto& adj = (to_right == same) ? cur->adjacent_right : cur->adjacent_left;
        if (!adj)
            return false;
        const scenario::Lanelet* next = s.find_lanelet(adj->ref);
        if (!drivable(next))
            return false;
        same = (same == (adj->direction == scenario::DrivingDirection::same));
        cur = next;
        return true;
    };
    const std::size_t limit = s.lanelets().size();
    for (std::size_t k = 0; k < limit && step(true); ++k) {
    }
    std::vector<OrientedBounds> section{oriented(*cur, same)};
    std::vector<int> ids{cur->id};
    for (std::size_t k = 0; k < limit && step(false); ++k) {
        if (std::find(ids.begin(), ids.end(), cur->id) != ids.end())
            break;  // an adjacency cycle (malformed map): the section ends here
        section.push_back(oriented(*cur, same));
        ids.push_back(cur->id);
    }
    in_section.insert(in_section.end(), ids.begin(), ids.end());
    std::vector<Vec2> sec;
    if (section.size() < 2)
        return sec;
    for (const Vec2 p : section.front().right)
        push_distinct(sec, p);
    for (const auto& b : section)
        if (!b.left.empty())
            push_distinct(sec, b.left.back());
    for (auto it = section.back().left.rbegin(); it != section.back().left.rend(); ++it)
        push_distinct(sec, *it);
    for (auto it = section.rbegin(); it != section.rend(); ++it)
        if (!it->left.empty())
            push_distinct(sec, it->left.front());
    return sec;
}

struct Edge {
    Vec2 a, b;
};

/// Every outline edge once, in one direction (an edge two outlines share, e.g. a section and its
/// own lanelet, is one boundary, not two).
std::vector<Edge> unique_edges(const std::vector<std::vector<Vec2>>& rings) {
    std::vector<Edge> edges;
    auto before = [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); };
    for (const auto& ring : rings) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
            Edge e{ring[i], ring[(i + 1) % ring.size()]};
            if (before(e.b, e.a))
                std::swap(e.a, e.b);  // one direction per edge, so twins compare equal
            edges.push_back(e);
        }
    }
    std::sort(edges.begin(), edges.end(), [&](const Edge& e, const Edge& f) {
        return before(e.a, f.a) || (!before(f.a, e.a) && before(e.b, f.b));
    });
    edges.erase(std::unique(edges.begin(), edges.end(),
                            [](const Edge& e, const Edge& f) {
                                return e.a.x == f.a.x && e.a.y == f.a.y && e.b.x == f.b.x &&
                                       e.b.y == f.b.y;
                            }),
                edges.end());
    return edges;
}

/// Where along edge k (as fractions, 0 and 1 included, sorted) other edges touch or cross it.
void cut_points(const std::vector<Edge>& edges, const std::vector<Aabb>& edge_boxes,
                const Grid& edge_grid, std::size_t k, std::vector<double>& cuts,
                std::vector<std::uint32_t>& near) {
    const Vec2 a = edges[k].a, b = edges[k].b;
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    cuts.assign({0.0, 1.0});
    near.clear();
    Aabb q = edge_boxes[k];
    q.min_x -= kOnEdge, q.min_y -= kOnEdge, q.max_x += kOnEdge, q.max_y += kOnEdge;
    edge_grid.query(q, [&](std::uint32_t j) { near.push_back(j); });
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (const std::uint32_t j : near) {
        if (j == k)
            continue;
        const Vec2 c = edges[j].a, d = edges[j].b;
        // Endpoints of the other edge on this one (collinear overlaps, T-joints).
        for (const Vec2 p : {c, d}) {
            const double t = dot(p - a, ab) / len2;
            if (t > 0.0 && t < 1.0 && distance(a + t * ab, p) <= kOnEdge)
                cuts.push_back(t);
        }
        // A proper crossing.
        const Vec2 cd = d - c;
        const double den = cross(ab, cd);
        if (den != 0.0) {
            const double t = cross(c - a, cd) / den;
            const double u = cross(c - a, ab) / den;
            if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0)
                cuts.push_back(t);
        }
    }
    std::sort(cuts.begin(), cuts.end());
}

}  // namespace

// The road is the union of lane sections: laterally adjacent lanelets (adjacentLeft/Right, either
// driving direction) form one section, outlined by its rightmost right bound, its end edge, its
// leftmost left bound and its start edge. This is how the public checker builds its road
// (commonroad_dc lane_sections/lane_hull): the bounds between adjacent lanelets are not
// boundaries there, so a sliver between two adjacent lanelets whose shared bound has different
// vertices on each side is road. The lanelet outlines are added too, so a lanelet reaching past
// its section still counts.
//
// No polygon union is computed: a union of hundreds of real lanelets (bounds that cross
// themselves, near-duplicate vertices) is where polygon clipping breaks (Boost.Geometry returned
// an empty union for ITA_Foggia-1). Instead, every outline edge is cut where another outline
// crosses or touches it, and each piece is kept as road boundary when road lies on one side of
// it only (probed kSide away). Inside/outside of a point is the point-in-polygon test against the
// outlines themselves. Both steps are local, so one bad lanelet cannot spoil the rest of the map.
// Lane ends without a continuation stay closed, as in the public checker.
void DrivableArea::Impl::add_ring(std::vector<Vec2> ring) {
    while (ring.size() > 1 && distance(ring.front(), ring.back()) == 0.0)
        ring.pop_back();
    double twice_area = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i)
        twice_area += cross(ring[i], ring[(i + 1) % ring.size()]);
    if (ring.size() < 3 || std::abs(twice_area) <= 2e-9)
        return;
    Aabb b{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
    for (const Vec2 q : ring) {
        b.min_x = std::min(b.min_x, q.x), b.max_x = std::max(b.max_x, q.x);
        b.min_y = std::min(b.min_y, q.y), b.max_y = std::max(b.max_y, q.y);
    }
    rings.push_back(std::move(ring));
    ring_boxes.push_back(b);
}

DrivableArea DrivableArea::build(const scenario::Scenario& s, const RoadConfig& config) {
    auto impl = std::make_unique<Impl>();
    auto drivable = [&](const scenario::Lanelet* l) {
        return l != nullptr &&
               std::none_of(config.excluded_types.begin(), config.excluded_types.end(),
                            [&](scenario::LaneletType t) { return l->has_type(t); });
    };
    // 1. Outlines: every drivable lanelet's, and every lane section's.
    std::vector<int> in_section;
    for (const auto& l : s.lanelets()) {
        if (!drivable(&l))
            continue;
        std::vector<Vec2> ring;
        for (const Vec2 p : l.right.points)
            push_distinct(ring, p);
        for (auto it = l.left.points.rbegin(); it != l.left.points.rend(); ++it)
            push_distinct(ring, *it);
        impl->add_ring(std::move(ring));
        if (std::find(in_section.begin(), in_section.end(), l.id) == in_section.end()) {
            if (auto sec = section_outline(s, l, drivable, in_section); !sec.empty())
                impl->add_ring(std::move(sec));
        }
    }
    impl->ring_grid.build(impl->ring_boxes);
    // 2. Boundary: each outline edge cut where others touch it; a piece with road on one side
    // only is boundary, oriented with the road on its left.
    const std::vector<Edge> edges = unique_edges(impl->rings);
    std::vector<Aabb> edge_boxes;
    for (const auto& e : edges)
        edge_boxes.push_back(box_of(e.a, e.b));
    Grid edge_grid;
    edge_grid.build(edge_boxes);
    std::vector<double> cuts;
    std::vector<std::uint32_t> near;
    for (std::size_t k = 0; k < edges.size(); ++k) {
        cut_points(edges, edge_boxes, edge_grid, k, cuts, near);
        const Vec2 a = edges[k].a, ab = edges[k].b - edges[k].a;
        const double n = std::sqrt(dot(ab, ab));
        const Vec2 left{-ab.y * kSide / n, ab.x * kSide / n};
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            const Vec2 p0 = a + cuts[i] * ab, p1 = a + cuts[i + 1] * ab;
            if (distance(p0, p1) <= 1e-12)
                continue;
            const Vec2 mid = 0.5 * (p0 + p1);
            const bool road_left = impl->on_road(mid + left);
            const bool road_right = impl->on_road(mid - left);
            if (road_left && road_right)
                continue;  // inside the road: shared by two lanelets
            if (road_right) {
                impl->segments.push_back({p1, p0});
            } else {
                impl->segments.push_back({p0, p1});
            }
            // Green's theorem over the oriented boundary; a sliver with road on neither side
            // bounds no area.
            if (road_left != road_right)
                impl->area += 0.5 * cross(impl->segments.back().a, impl->segments.back().b);
        }
    }
    std::vector<Aabb> segment_boxes;
    segment_boxes.reserve(impl->segments.size());
    for (const auto& sg : impl->segments)
        segment_boxes.push_back(box_of(sg.a, sg.b));
    impl->segment_grid.build(segment_boxes);
    return DrivableArea(std::move(impl));
}

bool DrivableArea::contains(Vec2 p) const {
    return is_finite(p) && impl_->on_road(p);  // a NaN point is nowhere on the road
}

bool DrivableArea::contains(const OrientedBox& box) const {
    for (const Vec2 q : box.corners()) {
        if (!is_finite(q))
            return false;  // fails closed: a NaN box is not on the road
    }
    // Inside iff the centre is on the road and no boundary piece meets the box (a hole or a
    // notch inside the box always has a boundary piece crossing or inside it).
    const auto& c = box.corners();
    // The grid gives every piece in the cells the box touches (some twice): a piece whose bounds
    // miss the box's, grown by far more than the rounding of the tests below, can neither end
    // inside the box nor cross its sides.
    const Aabb b = box.aabb();
    const double grow = 1e-6 + 1e-9 * std::max({std::abs(b.min_x), std::abs(b.max_x),
                                                std::abs(b.min_y), std::abs(b.max_y)});
    const Aabb near{b.min_x - grow, b.min_y - grow, b.max_x + grow, b.max_y + grow};
    bool crossed = false;
    impl_->segment_grid.query(b, [&](std::uint32_t k) {
        if (crossed)
            return;
        const auto& sg = impl_->segments[k];
        if (std::max(sg.a.x, sg.b.x) < near.min_x || std::min(sg.a.x, sg.b.x) > near.max_x ||
            std::max(sg.a.y, sg.b.y) < near.min_y || std::min(sg.a.y, sg.b.y) > near.max_y)
            return;
        if (box.contains(sg.a) || box.contains(sg.b)) {
            crossed = true;
            return;
        }
        for (int e = 0; e < 4 && !crossed; ++e) {
            crossed = segments_intersect(sg.a, sg.b, c[static_cast<std::size_t>(e)],
                                         c[static_cast<std::size_t>((e + 1) % 4)]);
        }
    });
    return !crossed && contains(box.center());
}

double DrivableArea::area() const {
    return impl_->area;
}
std::size_t DrivableArea::boundary_segments() const {
    return impl_->segments.size();
}

}  // namespace frenetix::checks
