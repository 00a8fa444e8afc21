// Geometric reachability of the vehicle's box over short arcs (box_reach.hpp): the diagnostic
// behind "no forward path through this corner", e.g. CHN_Sha-12's lanelet 15.

#include <cmath>
#include <cstdint>
#include <deque>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <frenetix/checks/box_reach.hpp>
#include <frenetix/common/oriented_box.hpp>

namespace frenetix::checks {

ReachPose arc_pose(const ReachPose& from, double kappa, double length) {
    const double h0 = from.heading;
    if (std::abs(kappa) < 1e-12)
        return {from.rear + length * Vec2{std::cos(h0), std::sin(h0)}, h0};
    const double h1 = h0 + kappa * length;
    return {from.rear +
                Vec2{(std::sin(h1) - std::sin(h0)) / kappa, (std::cos(h0) - std::cos(h1)) / kappa},
            h1};
}

namespace {

/// The cell of a pose: position cells and the heading's cell on the circle, packed in 64 bits.
class Cells {
  public:
    explicit Cells(const ReachSearch& s)
        : cell_(s.cell_m),
          heading_cell_(s.heading_cell_rad),
          headings_(std::llround(2.0 * std::numbers::pi / s.heading_cell_rad)) {}
    [[nodiscard]] std::uint64_t of(const ReachPose& q) const {
        const auto ix = static_cast<std::uint64_t>(std::llround(q.rear.x / cell_) + (1LL << 23));
        const auto iy = static_cast<std::uint64_t>(std::llround(q.rear.y / cell_) + (1LL << 23));
        double h = std::fmod(q.heading, 2.0 * std::numbers::pi);
        if (h < 0.0)
            h += 2.0 * std::numbers::pi;
        const auto ih = static_cast<std::uint64_t>(std::llround(h / heading_cell_) % headings_);
        return (ix & 0xFFFFFF) << 40 | (iy & 0xFFFFFF) << 16 | (ih & 0xFFFF);
    }

  private:
    double cell_, heading_cell_;
    long long headings_;
};

void validate(const ReachSearch& s) {
    if (!(s.arc_m > 0.0) || !(s.cell_m > 0.0) || !(s.heading_cell_rad > 0.0) ||
        s.heading_cell_rad > 1.0 || s.curvatures_per_side < 1 || s.max_poses == 0)
        throw std::invalid_argument(
            "reach_by_arcs: arc, cells and max_poses must be positive, curvatures_per_side >= 1");
}

/// The poses still to expand: first in, first out (breadth first), or with a distance to the goal
/// the nearest first, ties by insertion (best first; deterministic either way).
class Frontier {
  public:
    explicit Frontier(bool by_distance) : by_distance_(by_distance) {}
    void push(std::size_t node, double distance) {
        if (by_distance_)
            heap_.emplace(distance, node);
        else
            fifo_.push_back(node);
    }
    [[nodiscard]] bool empty() const { return by_distance_ ? heap_.empty() : fifo_.empty(); }
    std::size_t pop() {
        std::size_t n = 0;
        if (by_distance_) {
            n = heap_.top().second;
            heap_.pop();
        } else {
            n = fifo_.front();
            fifo_.pop_front();
        }
        return n;
    }

  private:
    bool by_distance_;
    std::deque<std::size_t> fifo_;
    std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>,
                        std::greater<>>
        heap_;
};

struct Node {
    ReachPose pose;
    std::size_t parent;  ///< index into the node list (itself for a start)
};

std::vector<ReachPose> path_to(const std::vector<Node>& nodes, std::size_t i) {
    std::vector<ReachPose> out;
    while (true) {
        out.push_back(nodes[i].pose);
        if (nodes[i].parent == i)
            break;
        i = nodes[i].parent;
    }
    return {out.rbegin(), out.rend()};
}

}  // namespace

ReachResult reach_by_arcs(const DrivableArea& road, const VehicleParameters& p,
                          std::span<const ReachPose> starts,
                          const std::function<bool(Vec2 centre, double heading)>& goal,
                          const std::function<bool(const ReachPose&)>& within,
                          const ReachSearch& search,
                          const std::function<double(Vec2 centre)>& to_goal) {
    validate(search);
    const Cells cells(search);
    const double kmax = p.kappa_max();
    auto centre = [&](const ReachPose& q) {
        return q.rear + p.b_r * Vec2{std::cos(q.heading), std::sin(q.heading)};
    };
    auto allowed = [&](const ReachPose& q) {
        return within(q) && road.contains(OrientedBox(centre(q), q.heading, p.length, p.width));
    };
    std::vector<Node> nodes;
    std::unordered_map<std::uint64_t, std::size_t> seen;
    Frontier queue(static_cast<bool>(to_goal));
    // Adds a pose not yet in its cell; true when it is in the goal.
    auto add = [&](const ReachPose& q, std::optional<std::size_t> parent) {
        const std::uint64_t cell = cells.of(q);
        if (seen.contains(cell) || !allowed(q))
            return false;
        seen.emplace(cell, nodes.size());
        nodes.push_back({q, parent.value_or(nodes.size())});
        const Vec2 c = centre(q);
        queue.push(nodes.size() - 1, to_goal ? to_goal(c) : 0.0);
        return goal(c, q.heading);
    };
    ReachResult r;
    for (const ReachPose& s : starts) {
        if (add(s, std::nullopt)) {
            r.path = {s};
            r.poses = nodes.size();
            return r;
        }
    }
    const int n = search.curvatures_per_side;
    while (!queue.empty() && nodes.size() < search.max_poses) {
        const std::size_t i = queue.pop();
        for (const double length : {search.arc_m, -search.arc_m}) {
            if (length < 0.0 && !search.reverse)
                break;
            for (int k = -n; k <= n; ++k) {
                if (add(arc_pose(nodes[i].pose, kmax * k / n, length), i)) {
                    r.path = path_to(nodes, nodes.size() - 1);
                    r.poses = nodes.size();
                    return r;
                }
            }
        }
    }
    r.poses = nodes.size();
    r.complete = queue.empty();
    return r;
}

}  // namespace frenetix::checks
