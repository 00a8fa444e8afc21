// The rules a scenario model must satisfy, independent of where it came from.
#include <cmath>
#include <set>
#include <string>
#include <unordered_map>
#include <variant>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::scenario {
namespace {

enum class Kind { lanelet, traffic_sign, traffic_light, intersection, obstacle };

class Validator {
  public:
    explicit Validator(const ScenarioData& d) : d_(d) {}

    std::vector<ValidationProblem> run() {
        check_metadata();
        collect_ids();
        for (const auto& l : d_.lanelets) {
            check_lanelet(l);
        }
        for (const auto& s : d_.traffic_signs) {
            if (s.elements.empty()) {
                add("trafficSign", s.id, "has no <trafficSignElement>");
            }
            if (s.position && !is_finite(*s.position)) {
                add("trafficSign", s.id, "position is not finite");
            }
        }
        for (const auto& t : d_.traffic_lights) {
            for (const auto& e : t.cycle) {
                if (e.duration < 0) {
                    add("trafficLight", t.id,
                        "negative cycle duration " + std::to_string(e.duration));
                }
            }
        }
        for (const auto& x : d_.intersections) {
            check_intersection(x);
        }
        for (const auto& o : d_.obstacles) {
            check_obstacle(o);
        }
        for (const auto& p : d_.planning_problems) {
            check_problem(p);
        }
        if (d_.planning_problems.empty()) {
            add("commonRoad", 0, "has no <planningProblem>");
        }
        return std::move(problems_);
    }

  private:
    void add(std::string element, int id, std::string message) {
        problems_.push_back({std::move(element), id, std::move(message)});
    }

    void check_metadata() {
        if (!std::isfinite(d_.meta.dt) || d_.meta.dt <= 0.0) {
            add("commonRoad", 0,
                "timeStepSize must be a positive number, got " + std::to_string(d_.meta.dt));
        }
        if (d_.meta.benchmark_id.empty()) {
            add("commonRoad", 0, "benchmarkID is empty");
        }
    }

    void claim(int id, Kind kind, const char* element) {
        auto [it, fresh] = ids_.emplace(id, kind);
        if (!fresh) {
            add(element, id, "ID " + std::to_string(id) + " is used more than once");
        }
    }

    void collect_ids() {
        for (const auto& l : d_.lanelets)
            claim(l.id, Kind::lanelet, "lanelet");
        for (const auto& s : d_.traffic_signs)
            claim(s.id, Kind::traffic_sign, "trafficSign");
        for (const auto& t : d_.traffic_lights)
            claim(t.id, Kind::traffic_light, "trafficLight");
        for (const auto& x : d_.intersections) {
            claim(x.id, Kind::intersection, "intersection");
            // Incoming IDs only need to be unique within their intersection: real files (the
            // official DEU_Frankfurt-34_11_I-1) number them 0, 1, ... per intersection.
            std::set<int> incoming_ids;
            for (const auto& in : x.incomings) {
                if (!incoming_ids.insert(in.id).second) {
                    add("intersection", x.id,
                        "incoming ID " + std::to_string(in.id) + " is used more than once");
                }
            }
        }
        for (const auto& o : d_.obstacles)
            claim(o.id, Kind::obstacle, "obstacle");
        // Planning problems form their own set (as in commonroad-io): the official
        // DEU_Frankfurt-34_11_I-1 gives its planning problem the ID of a car.
        std::set<int> problem_ids;
        for (const auto& p : d_.planning_problems) {
            if (!problem_ids.insert(p.id).second) {
                add("planningProblem", p.id,
                    "ID " + std::to_string(p.id) + " is used more than once");
            }
        }
    }

    void ref(const char* element, int owner, int target, Kind kind, const char* what) {
        auto it = ids_.find(target);
        if (it == ids_.end() || it->second != kind) {
            add(element, owner,
                std::string(what) + " refers to " + std::to_string(target) +
                    (it == ids_.end() ? ", which does not exist"
                                      : ", which is not a " + std::string(what)));
        }
    }

    void check_points(const char* element, int id, const std::vector<Vec2>& pts, const char* what) {
        for (const auto& p : pts) {
            if (!is_finite(p)) {
                add(element, id, std::string(what) + " has a non-finite point");
                return;
            }
        }
    }

    void check_lanelet(const Lanelet& l) {
        if (l.left.points.size() < 2 || l.right.points.size() < 2) {
            add("lanelet", l.id, "each bound needs at least 2 points");
        }
        if (l.left.points.size() != l.right.points.size()) {
            add("lanelet", l.id,
                "leftBound has " + std::to_string(l.left.points.size()) +
                    " points but rightBound has " + std::to_string(l.right.points.size()) +
                    " (CommonRoad computes the centre line point-wise, so they must match)");
        }
        check_points("lanelet", l.id, l.left.points, "leftBound");
        check_points("lanelet", l.id, l.right.points, "rightBound");
        for (int r : l.predecessors)
            ref("lanelet", l.id, r, Kind::lanelet, "lanelet");
        for (int r : l.successors)
            ref("lanelet", l.id, r, Kind::lanelet, "lanelet");
        if (l.adjacent_left)
            ref("lanelet", l.id, l.adjacent_left->ref, Kind::lanelet, "lanelet");
        if (l.adjacent_right)
            ref("lanelet", l.id, l.adjacent_right->ref, Kind::lanelet, "lanelet");
        for (int r : l.traffic_sign_refs)
            ref("lanelet", l.id, r, Kind::traffic_sign, "trafficSign");
        for (int r : l.traffic_light_refs) {
            ref("lanelet", l.id, r, Kind::traffic_light, "trafficLight");
        }
        if (l.stop_line) {
            if (!l.stop_line->points.empty() && l.stop_line->points.size() != 2) {
                add("lanelet", l.id, "stopLine needs 0 or 2 points");
            }
            for (int r : l.stop_line->traffic_sign_refs) {
                ref("lanelet", l.id, r, Kind::traffic_sign, "trafficSign");
            }
            for (int r : l.stop_line->traffic_light_refs) {
                ref("lanelet", l.id, r, Kind::traffic_light, "trafficLight");
            }
        }
        if (l.speed_limit_2018b && !(*l.speed_limit_2018b > 0.0)) {
            add("lanelet", l.id, "speedLimit must be positive");
        }
    }

    void check_intersection(const Intersection& x) {
        for (const auto& in : x.incomings) {
            for (const auto* list : {&in.incoming_lanelets, &in.successors_right,
                                     &in.successors_straight, &in.successors_left}) {
                for (int r : *list)
                    ref("intersection", x.id, r, Kind::lanelet, "lanelet");
            }
            if (in.is_left_of) {
                bool found = false;
                for (const auto& other : x.incomings)
                    found = found || other.id == *in.is_left_of;
                if (!found) {
                    add("intersection", x.id,
                        "isLeftOf refers to " + std::to_string(*in.is_left_of) +
                            ", which is not an incoming of this intersection");
                }
            }
        }
        for (int r : x.crossing_lanelets)
            ref("intersection", x.id, r, Kind::lanelet, "lanelet");
    }

    void check_shapes(const char* element, int id, const ShapeGroup& g) {
        for (const auto& s : g) {
            if (const auto* r = std::get_if<Rectangle>(&s)) {
                if (!(r->length > 0.0) || !(r->width > 0.0)) {
                    add(element, id, "rectangle needs a positive length and width");
                }
            } else if (const auto* c = std::get_if<Circle>(&s)) {
                if (!(c->radius > 0.0)) {
                    add(element, id, "circle needs a positive radius");
                }
            } else if (std::get<Polygon>(s).vertices.size() < 3) {
                add(element, id, "polygon needs at least 3 distinct points");
            }
        }
    }

    static const char* element_of(ObstacleRole role) {
        switch (role) {
            case ObstacleRole::static_obstacle:
                return "staticObstacle";
            case ObstacleRole::dynamic_obstacle:
                return "dynamicObstacle";
            case ObstacleRole::environment:
                return "environmentObstacle";
            case ObstacleRole::phantom:
                return "phantomObstacle";
        }
        return "obstacle";
    }

    void check_obstacle(const Obstacle& o) {
        const char* el = element_of(o.role);
        if (o.role != ObstacleRole::phantom && o.shape.empty()) {
            add(el, o.id, "has no shape");
        }
        check_shapes(el, o.id, o.shape);
        const bool needs_state =
            o.role == ObstacleRole::static_obstacle || o.role == ObstacleRole::dynamic_obstacle;
        if (needs_state && !o.initial_state) {
            add(el, o.id, "has no initialState");
            return;
        }
        if (o.role == ObstacleRole::static_obstacle && (!o.trajectory.empty())) {
            add(el, o.id, "a static obstacle cannot have a trajectory");
        }
        // The first trajectory state may repeat the initial time step (ZAM_Zip-2_1_T-1 does, and
        // the Python reader accepts it); after that, time must strictly increase.
        int previous = o.initial_state ? o.initial_state->time.end - 1 : -1;
        for (const auto& s : o.trajectory) {
            if (s.time.start <= previous) {
                add(el, o.id,
                    "trajectory state at time " + std::to_string(s.time.start) +
                        " does not come after time " + std::to_string(previous));
                break;
            }
            previous = s.time.end;
        }
        for (const auto& occ : o.occupancy_set) {
            check_shapes(el, o.id, occ.shape);
        }
    }

    void check_problem(const PlanningProblem& p) {
        const auto& s = p.initial_state;
        if (!s.velocity) {
            add("planningProblem", p.id, "initialState has no velocity");
        }
        for (const auto& g : p.goal_states) {
            if (g.time.start > g.time.end) {
                add("planningProblem", p.id, "goal time interval is empty");
            }
            if (g.position) {
                for (int r : g.position->lanelets) {
                    ref("planningProblem", p.id, r, Kind::lanelet, "lanelet");
                }
                check_shapes("planningProblem", p.id, g.position->shapes);
            }
            for (const auto* r :
                 {g.orientation ? &*g.orientation : nullptr, g.velocity ? &*g.velocity : nullptr}) {
                if (r && r->start > r->end) {
                    add("planningProblem", p.id, "goal interval start is greater than its end");
                }
            }
        }
    }

    const ScenarioData& d_;
    std::unordered_map<int, Kind> ids_;
    std::vector<ValidationProblem> problems_;
};

}  // namespace

std::vector<ValidationProblem> validate(const ScenarioData& data) {
    return Validator(data).run();
}

}  // namespace frenetix::scenario
