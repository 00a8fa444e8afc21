#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/common/polyline.hpp>
#include <frenetix/costs/lanelet_route_match.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>

#include "tr1_frames.hpp"

namespace frenetix::costs {

namespace {

using curvilinear::FrameStatus;

/// A candidate path. The checker starts paths with a placeholder (None) or with the last
/// committed lanelet and drops that first element when committing: `head` is it (0 = None).
struct Path {
    std::vector<int> ids;  ///< ids[0] is the head
};

constexpr int kNone = 0;  // lanelet IDs are positive

bool intersects(const std::vector<int>& a, const std::vector<int>& b) {
    for (int x : a) {
        if (x != kNone && std::find(b.begin(), b.end(), x) != b.end())
            return true;
    }
    return false;
}

class Matcher {
  public:
    Matcher(const scenario::Scenario& s, std::span<const scenario::SolutionState> states,
            double radius)
        : s_(s), states_(states) {
        for (const auto& l : s.lanelets())
            polygons_.emplace(l.id, curvilinear::lanelet_polygon(l));
        for (std::size_t i = 0; i < states.size(); ++i) {
            std::vector<int> touching;
            for (const auto& l : s.lanelets()) {  // file order, as the checker's dict
                if (circle_intersects_polygon({states[i].x, states[i].y}, radius,
                                              polygons_.at(l.id)))
                    touching.push_back(l.id);
            }
            for (int id : touching)
                on_lanelet_[id].push_back(i);
            touching_.push_back(std::move(touching));
        }
    }

    [[nodiscard]] const std::vector<int>& touching(std::size_t i) const { return touching_[i]; }

    /// Lanelet::find_lanelet_successors_in_range: every successor path until its length (from
    /// the first successor on) reaches max_length, without loops.
    [[nodiscard]] std::vector<std::vector<int>> successors_in_range(int from,
                                                                    double max_length) const {
        const scenario::Lanelet* start = s_.find_lanelet(from);
        std::vector<std::vector<int>> paths, done;
        std::vector<double> lengths;
        for (int id : start->successors) {
            paths.push_back({id});
            lengths.push_back(length(id));
        }
        while (!paths.empty()) {
            std::vector<std::vector<int>> next;
            std::vector<double> next_lengths;
            for (std::size_t k = 0; k < paths.size(); ++k) {
                const auto& p = paths[k];
                const auto& succ = s_.find_lanelet(p.back())->successors;
                if (succ.empty()) {
                    done.push_back(p);
                    continue;
                }
                for (int id : succ) {
                    if (std::find(p.begin(), p.end(), id) != p.end() || id == from ||
                        lengths[k] >= max_length) {
                        done.push_back(p);
                        continue;
                    }
                    std::vector<int> q = p;
                    q.push_back(id);
                    const double l = lengths[k] + length(id);
                    if (l < max_length) {
                        next.push_back(std::move(q));
                        next_lengths.push_back(l);
                    } else {
                        done.push_back(std::move(q));
                    }
                }
            }
            paths = std::move(next);
            lengths = std::move(next_lengths);
        }
        return done;
    }

    /// Whether a point projects into the lanelet's own frame (its centre line, as the run frame).
    [[nodiscard]] bool in_domain(int lanelet, std::size_t state) {
        auto it = lanelet_frames_.find(lanelet);
        if (it == lanelet_frames_.end())
            it = lanelet_frames_.emplace(lanelet, lanelet_run_frame(s_, {lanelet})).first;
        if (!it->second)
            return false;
        return it->second->to_frenet({states_[state].x, states_[state].y}).status ==
               FrameStatus::ok;
    }

    /// _select_by_best_alignment: the candidate whose joined centre line the states on its
    /// lanelets follow best (least mean squared heading difference); nullopt when none can be
    /// judged. A single candidate is returned as it is.
    [[nodiscard]] std::optional<Path> best_aligned(const std::vector<Path>& candidates) const {
        if (candidates.size() == 1)
            return candidates.front();
        std::optional<std::size_t> best;
        double best_error = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < candidates.size(); ++c) {
            std::vector<Vec2> vertices;
            for (int id : candidates[c].ids) {
                if (id == kNone)
                    continue;
                const auto& centre = s_.find_lanelet(id)->center;
                vertices.insert(vertices.end(), centre.begin(), centre.end());
            }
            const auto frame = alignment_frame(std::move(vertices));
            if (!frame)
                continue;
            double sum = 0.0;
            std::size_t count = 0;
            for (int id : candidates[c].ids) {
                const auto it = on_lanelet_.find(id);
                if (it == on_lanelet_.end())
                    continue;
                for (std::size_t i : it->second) {
                    const auto f = frame->to_frenet({states_[i].x, states_[i].y});
                    if (f.status != FrameStatus::ok)
                        continue;
                    const double e = wrap_to_pi(states_[i].orientation - frame->tangent_angle(f.s));
                    sum += e * e;
                    ++count;
                }
            }
            if (count == 0)
                continue;
            const double error = sum / static_cast<double>(count);
            if (error < best_error) {  // strict: ties keep the earlier candidate
                best_error = error;
                best = c;
            }
        }
        if (!best)
            return std::nullopt;
        return candidates[*best];
    }

  private:
    [[nodiscard]] double length(int id) const {
        return polyline_length(s_.find_lanelet(id)->center);
    }

    const scenario::Scenario& s_;
    std::span<const scenario::SolutionState> states_;
    std::map<int, std::vector<Vec2>> polygons_;
    std::vector<std::vector<int>> touching_;
    std::map<int, std::vector<std::size_t>> on_lanelet_;
    std::map<int, std::optional<ClcsFrame>> lanelet_frames_;
};

void commit(std::vector<int>& sequence, const Path& p) {
    sequence.insert(sequence.end(), p.ids.begin() + 1, p.ids.end());
}

/// How candidate c continues into the lanelets `here` of state i: itself when it already reaches
/// one; else every successor path (within one step's travel) up to its first lanelet here; else a
/// lane change to a same-direction neighbour here (ascending ID, as a Python set of small
/// integers iterates). Appends to `next`.
void extend(Matcher& m, const scenario::Scenario& s, const Path& c, const std::vector<int>& here,
            double max_dist, std::vector<Path>& next) {
    if (intersects(c.ids, here)) {
        next.push_back(c);
        return;
    }
    const int last = c.ids.back();
    bool reached = false;
    for (const auto& sp : m.successors_in_range(last, max_dist)) {
        if (!intersects(sp, here))
            continue;
        Path p = c;
        for (int id : sp) {
            p.ids.push_back(id);
            if (std::find(here.begin(), here.end(), id) != here.end())
                break;
        }
        next.push_back(std::move(p));
        reached = true;
    }
    if (reached)
        return;
    const scenario::Lanelet* prev = s.find_lanelet(last);
    std::set<int> adjacent;
    for (const auto& adj : {prev->adjacent_left, prev->adjacent_right}) {
        if (adj && adj->direction == scenario::DrivingDirection::same &&
            std::find(here.begin(), here.end(), adj->ref) != here.end())
            adjacent.insert(adj->ref);
    }
    for (int id : adjacent) {
        Path p = c;
        p.ids.push_back(id);
        next.push_back(std::move(p));
    }
}

/// The trajectory left every candidate (a diagonal successor, a U-turn): keep a candidate whose
/// last lanelet's frame still holds state i, or continue along the best-aligned successor path
/// whose frames hold it; failing both, commit the best-aligned candidate and start afresh from
/// the lanelets here.
void recover(Matcher& m, std::size_t i, const std::vector<Path>& current,
             const std::vector<int>& here, std::vector<int>& sequence, std::vector<Path>& next) {
    for (const Path& c : current) {
        if (intersects(c.ids, here))
            continue;
        if (m.in_domain(c.ids.back(), i)) {
            next.push_back(c);
            continue;
        }
        std::vector<Path> continued;
        for (const auto& path : m.successors_in_range(c.ids.back(), 10.0)) {
            // The checker keeps the path up to and including the first lanelet whose frame does
            // not hold the state, if the first one does.
            if (path.empty() || !m.in_domain(path[0], i))
                continue;
            std::size_t k = 0;
            while (k + 1 < path.size() && m.in_domain(path[k], i))
                ++k;
            Path p = c;
            p.ids.insert(p.ids.end(), path.begin(),
                         path.begin() + static_cast<std::ptrdiff_t>(k + 1));
            continued.push_back(std::move(p));
        }
        if (!continued.empty()) {
            if (auto best = m.best_aligned(continued)) {
                best->ids.erase(best->ids.begin());  // the checker's best_path[1:]
                next.push_back(std::move(*best));
            }
        }
    }
    if (next.empty() && !current.empty()) {
        if (auto best = m.best_aligned(current)) {
            commit(sequence, *best);
            for (int id : here)
                next.push_back(Path{{kNone, id}});
        }
    }
}

}  // namespace

std::vector<int> match_lanelet_route(const scenario::Scenario& s,
                                     std::span<const scenario::SolutionState> states, double radius,
                                     double dt) {
    Matcher m(s, states, radius);
    double max_speed = 0.0;
    for (const auto& st : states)
        max_speed = std::max(max_speed, st.velocity);
    const double max_dist = max_speed * dt;  // one step's travel
    std::vector<int> sequence;
    std::vector<Path> next;
    for (std::size_t i = 0; i < states.size(); ++i) {
        std::vector<Path> current = std::move(next);
        next.clear();
        if (current.empty() && !sequence.empty())
            current.push_back(Path{{sequence.back()}});
        const std::vector<int>& here = m.touching(i);
        if (here.empty())
            continue;  // the open candidates are dropped
        if (current.empty()) {
            for (int id : here)
                next.push_back(Path{{kNone, id}});
        } else {
            for (const Path& c : current)
                extend(m, s, c, here, max_dist, next);
            if (next.empty())
                recover(m, i, current, here, sequence, next);
        }
        if (next.size() == 1) {
            commit(sequence, next.front());
            next.clear();
        }
    }
    if (!next.empty()) {
        if (auto best = m.best_aligned(next))
            commit(sequence, *best);
    }
    return sequence;
}

}  // namespace frenetix::costs
