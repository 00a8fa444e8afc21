// CommonRoad scenario XML (2018b, 2020a) -> ScenarioData -> validated Scenario.
#include <cstring>
#include <set>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include <spdlog/spdlog.h>

#include <frenetix/scenario/xml_reader.hpp>

#include "state_fields.hpp"
#include "xml_util.hpp"

namespace frenetix::scenario {
namespace {

using tinyxml2::XMLElement;

/// Iterates the child elements with a given name.
template <class F>
void for_each(const XMLElement* parent, const char* name, F&& f) {
    for (const XMLElement* c = parent->FirstChildElement(name); c != nullptr;
         c = c->NextSiblingElement(name)) {
        f(c);
    }
}

class ScenarioReader {
  public:
    explicit ScenarioReader(std::string origin) : x_(std::move(origin)) {}

    Scenario read(const tinyxml2::XMLDocument& doc) {
        const XMLElement* root = doc.RootElement();
        if (root == nullptr || std::strcmp(root->Name(), "commonRoad") != 0) {
            x_.fail(root, "the root element must be <commonRoad>");
        }
        read_root(root);
        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            read_top_level(e);
        }
        drop_dangling_regulatory_refs();
        auto problems = validate(data_);
        if (!problems.empty()) {
            const auto& p = problems.front();
            const auto& lines = p.element == "planningProblem" ? problem_lines_ : lines_;
            auto it = lines.find(p.id);
            throw ScenarioError(x_.file(), it == lines.end() ? 0 : it->second,
                                p.element + (p.id ? "[id=" + std::to_string(p.id) + "]" : ""),
                                p.message);
        }
        return Scenario::create(std::move(data_), x_.file(), std::move(warnings_));
    }

  private:
    void warn(int id, const std::string& element, const std::string& message) {
        auto it = lines_.find(id);
        std::string w = x_.file();
        if (it != lines_.end())
            w += ":" + std::to_string(it->second);
        w += ": <" + element + "[id=" + std::to_string(id) + "]>: " + message;
        spdlog::debug("{}", w);
        warnings_.push_back(std::move(w));
    }

    /// Published scenarios reference traffic signs that are not in the file
    /// (DEU_AAH1-2_76900_T-7049) and give a lanelet as isLeftOf (ZAM_Tjunction-1_277_T-1). The
    /// Python reader accepts both; neither changes where a vehicle may drive, so the reference is
    /// dropped with a warning. Dangling lanelet references stay errors (validate.cpp): they change
    /// the road graph.
    void drop_dangling_regulatory_refs() {
        std::set<int> signs, lights;
        for (const auto& t : data_.traffic_signs)
            signs.insert(t.id);
        for (const auto& t : data_.traffic_lights)
            lights.insert(t.id);
        auto filter = [&](int owner, const char* element, std::vector<int>& refs,
                          const std::set<int>& known, const char* what) {
            std::erase_if(refs, [&](int r) {
                if (known.count(r))
                    return false;
                warn(owner, element,
                     std::string(what) + " " + std::to_string(r) +
                         " does not exist; reference ignored");
                return true;
            });
        };
        for (auto& l : data_.lanelets) {
            filter(l.id, "lanelet", l.traffic_sign_refs, signs, "trafficSign");
            filter(l.id, "lanelet", l.traffic_light_refs, lights, "trafficLight");
            if (l.stop_line) {
                filter(l.id, "lanelet", l.stop_line->traffic_sign_refs, signs, "trafficSign");
                filter(l.id, "lanelet", l.stop_line->traffic_light_refs, lights, "trafficLight");
            }
        }
        for (auto& x : data_.intersections) {
            for (auto& in : x.incomings) {
                if (!in.is_left_of)
                    continue;
                bool found = false;
                for (const auto& other : x.incomings)
                    found = found || other.id == *in.is_left_of;
                if (!found) {
                    warn(x.id, "intersection",
                         "isLeftOf of incoming " + std::to_string(in.id) + " refers to " +
                             std::to_string(*in.is_left_of) +
                             ", which is not an incoming of this intersection; ignored");
                    in.is_left_of.reset();
                }
            }
        }
    }

    bool v2018b() const { return data_.meta.format_version == FormatVersion::v2018b; }

    int claim_id(const XMLElement* e) {
        const int id = x_.int_attribute(e, "id");
        auto [it, fresh] = lines_.emplace(id, e->GetLineNum());
        if (!fresh) {
            x_.fail(e, "ID " + std::to_string(id) + " is already used by the element on line " +
                           std::to_string(it->second) + " (CommonRoad has one ID space)");
        }
        return id;
    }

    int ref(const XMLElement* e) { return x_.int_attribute(e, "ref"); }

    void read_root(const XMLElement* root) {
        auto& m = data_.meta;
        const std::string version = x_.attribute(root, "commonRoadVersion");
        auto v = from_xml<FormatVersion>(version);
        if (!v) {
            x_.fail(root,
                    "format version '" + version + "' is not supported (supported: 2018b, 2020a)");
        }
        m.format_version = *v;
        m.benchmark_id = x_.attribute(root, "benchmarkID");
        m.dt = x_.real_attribute(root, "timeStepSize");
        if (m.dt <= 0.0) {
            x_.fail(root, "timeStepSize must be positive");
        }
        m.date = x_.opt_attribute(root, "date").value_or("");
        m.author = x_.opt_attribute(root, "author").value_or("");
        m.affiliation = x_.opt_attribute(root, "affiliation").value_or("");
        m.source = x_.opt_attribute(root, "source").value_or("");
        if (auto tags = x_.opt_attribute(root, "tags")) {  // 2018b: space-separated attribute
            std::istringstream in(*tags);
            for (std::string t; in >> t;) {
                m.tags.push_back(t);
            }
        }
    }

    void read_top_level(const XMLElement* e) {
        const std::string_view name = e->Name();
        if (name == "location") {
            read_location(e);
        } else if (name == "scenarioTags") {
            for (const XMLElement* t = e->FirstChildElement(); t; t = t->NextSiblingElement()) {
                data_.meta.tags.emplace_back(t->Name());
            }
        } else if (name == "lanelet") {
            data_.lanelets.push_back(read_lanelet(e));
        } else if (name == "trafficSign") {
            data_.traffic_signs.push_back(read_traffic_sign(e));
        } else if (name == "trafficLight") {
            data_.traffic_lights.push_back(read_traffic_light(e));
        } else if (name == "intersection") {
            data_.intersections.push_back(read_intersection(e));
        } else if (name == "staticObstacle") {
            data_.obstacles.push_back(read_obstacle(e, ObstacleRole::static_obstacle));
        } else if (name == "dynamicObstacle") {
            data_.obstacles.push_back(read_obstacle(e, ObstacleRole::dynamic_obstacle));
        } else if (name == "environmentObstacle") {
            data_.obstacles.push_back(read_obstacle(e, ObstacleRole::environment));
        } else if (name == "phantomObstacle") {
            data_.obstacles.push_back(read_obstacle(e, ObstacleRole::phantom));
        } else if (name == "obstacle") {  // 2018b: role given inside
            const std::string role = x_.text(x_.child(e, "role"));
            if (role == "static") {
                data_.obstacles.push_back(read_obstacle(e, ObstacleRole::static_obstacle));
            } else if (role == "dynamic") {
                data_.obstacles.push_back(read_obstacle(e, ObstacleRole::dynamic_obstacle));
            } else {
                x_.fail(x_.child(e, "role"),
                        "role must be static or dynamic, found '" + role + "'");
            }
        } else if (name == "planningProblem") {
            data_.planning_problems.push_back(read_planning_problem(e));
        } else {
            spdlog::debug("{}:{}: ignoring unknown element <{}>", x_.file(), e->GetLineNum(), name);
        }
    }

    void read_location(const XMLElement* e) {
        Location loc;
        if (const auto* c = x_.opt_child(e, "geoNameId"))
            loc.geo_name_id = x_.integer(c);
        if (const auto* c = x_.opt_child(e, "gpsLatitude"))
            loc.gps_latitude = x_.real(c);
        if (const auto* c = x_.opt_child(e, "gpsLongitude"))
            loc.gps_longitude = x_.real(c);
        if (const auto* g = x_.opt_child(e, "geoTransformation")) {
            GeoTransformation t;
            if (const auto* r = x_.opt_child(g, "geoReference")) {
                t.geo_reference = r->GetText() ? r->GetText() : "";
            }
            if (const auto* a = x_.opt_child(g, "additionalTransformation")) {
                if (const auto* c = x_.opt_child(a, "xTranslation"))
                    t.x_translation = x_.real(c);
                if (const auto* c = x_.opt_child(a, "yTranslation"))
                    t.y_translation = x_.real(c);
                if (const auto* c = x_.opt_child(a, "zRotation"))
                    t.z_rotation = x_.real(c);
                if (const auto* c = x_.opt_child(a, "scaling"))
                    t.scaling = x_.real(c);
            }
            loc.geo_transformation = std::move(t);
        }
        if (const auto* env = x_.opt_child(e, "environment")) {
            Environment en;
            auto get = [&](const char* n) {
                const auto* c = x_.opt_child(env, n);
                return c && c->GetText() ? std::string(detail::trim(c->GetText())) : std::string();
            };
            en.time = get("time");
            en.time_of_day = get("timeOfDay");
            en.weather = get("weather");
            en.underground = get("underground");
            loc.environment = std::move(en);
        }
        data_.meta.location = std::move(loc);
    }

    template <class E>
    E enum_text(const XMLElement* e, const char* what) {
        const std::string t = x_.text(e);
        auto v = from_xml<E>(t);
        if (!v) {
            x_.fail(e, "unknown " + std::string(what) + " '" + t + "'");
        }
        return *v;
    }

    std::vector<Vec2> points(const XMLElement* e) {
        std::vector<Vec2> pts;
        for_each(e, "point", [&](const XMLElement* p) { pts.push_back(x_.point(p)); });
        return pts;
    }

    Bound read_bound(const XMLElement* e) {
        Bound b;
        b.points = points(e);
        if (b.points.size() < 2) {
            x_.fail(e,
                    "a bound needs at least 2 <point>s, found " + std::to_string(b.points.size()));
        }
        if (const auto* m = x_.opt_child(e, "lineMarking")) {
            b.line_marking = enum_text<LineMarking>(m, "lineMarking");
        }
        return b;
    }

    std::optional<Adjacent> read_adjacent(const XMLElement* lanelet, const char* name) {
        const auto* a = x_.opt_child(lanelet, name);
        if (!a) {
            return std::nullopt;
        }
        Adjacent adj;
        adj.ref = ref(a);
        const std::string dir = x_.attribute(a, "drivingDir");
        auto d = from_xml<DrivingDirection>(dir);
        if (!d) {
            x_.fail(a, "drivingDir must be same or opposite, found '" + dir + "'");
        }
        adj.direction = *d;
        return adj;
    }

    Lanelet read_lanelet(const XMLElement* e) {
        Lanelet l;
        l.id = claim_id(e);
        l.left = read_bound(x_.child(e, "leftBound"));
        l.right = read_bound(x_.child(e, "rightBound"));
        if (l.left.points.size() != l.right.points.size()) {
            x_.fail(e, "leftBound has " + std::to_string(l.left.points.size()) +
                           " points but rightBound has " + std::to_string(l.right.points.size()) +
                           " (CommonRoad computes the centre line point-wise, so they must match)");
        }
        for_each(e, "predecessor", [&](const XMLElement* c) { l.predecessors.push_back(ref(c)); });
        for_each(e, "successor", [&](const XMLElement* c) { l.successors.push_back(ref(c)); });
        l.adjacent_left = read_adjacent(e, "adjacentLeft");
        l.adjacent_right = read_adjacent(e, "adjacentRight");
        if (const auto* s = x_.opt_child(e, "stopLine")) {
            StopLine sl;
            sl.points = points(s);
            if (!sl.points.empty() && sl.points.size() != 2) {
                x_.fail(s,
                        "a stop line has 0 or 2 points, found " + std::to_string(sl.points.size()));
            }
            sl.line_marking = enum_text<LineMarking>(x_.child(s, "lineMarking"), "lineMarking");
            for_each(s, "trafficSignRef",
                     [&](const XMLElement* c) { sl.traffic_sign_refs.push_back(ref(c)); });
            for_each(s, "trafficLightRef",
                     [&](const XMLElement* c) { sl.traffic_light_refs.push_back(ref(c)); });
            l.stop_line = std::move(sl);
        }
        for_each(e, "laneletType", [&](const XMLElement* c) {
            l.types.push_back(enum_text<LaneletType>(c, "laneletType"));
        });
        if (!v2018b() && l.types.empty()) {
            x_.fail(e, "missing required element <laneletType> (required in 2020a)");
        }
        for_each(e, "userOneWay", [&](const XMLElement* c) {
            l.user_one_way.push_back(enum_text<RoadUser>(c, "road user"));
        });
        for_each(e, "userBidirectional", [&](const XMLElement* c) {
            l.user_bidirectional.push_back(enum_text<RoadUser>(c, "road user"));
        });
        for_each(e, "trafficSignRef",
                 [&](const XMLElement* c) { l.traffic_sign_refs.push_back(ref(c)); });
        for_each(e, "trafficLightRef",
                 [&](const XMLElement* c) { l.traffic_light_refs.push_back(ref(c)); });
        if (const auto* s = x_.opt_child(e, "speedLimit")) {
            l.speed_limit_2018b = x_.real(s);
            if (*l.speed_limit_2018b <= 0.0) {
                x_.fail(s, "speedLimit must be positive");
            }
        }
        return l;
    }

    TrafficSign read_traffic_sign(const XMLElement* e) {
        TrafficSign s;
        s.id = claim_id(e);
        for_each(e, "trafficSignElement", [&](const XMLElement* el) {
            TrafficSignElement tse;
            tse.sign_id = x_.text(x_.child(el, "trafficSignID"));
            for_each(el, "additionalValue",
                     [&](const XMLElement* v) { tse.additional_values.push_back(x_.text(v)); });
            s.elements.push_back(std::move(tse));
        });
        if (s.elements.empty()) {
            x_.fail(e, "missing required element <trafficSignElement>");
        }
        if (const auto* p = x_.opt_child(e, "position")) {
            s.position = x_.point(x_.child(p, "point"));
        }
        if (const auto* v = x_.opt_child(e, "virtual"))
            s.is_virtual = x_.boolean(v);
        return s;
    }

    TrafficLight read_traffic_light(const XMLElement* e) {
        TrafficLight t;
        t.id = claim_id(e);
        const auto* cycle = x_.child(e, "cycle");
        for_each(cycle, "cycleElement", [&](const XMLElement* c) {
            TrafficLightCycleElement ce;
            ce.duration = x_.int_child(c, "duration");
            if (ce.duration < 0) {
                x_.fail(x_.child(c, "duration"), "a duration cannot be negative");
            }
            ce.color = enum_text<TrafficLightColor>(x_.child(c, "color"), "traffic light color");
            t.cycle.push_back(ce);
        });
        if (t.cycle.empty()) {
            x_.fail(cycle, "missing required element <cycleElement>");
        }
        // The offset sits inside <cycle> in 2020a files; some writers put it beside it.
        if (const auto* o = x_.opt_child(cycle, "timeOffset")) {
            t.time_offset = x_.integer(o);
        } else if (const auto* o2 = x_.opt_child(e, "timeOffset")) {
            t.time_offset = x_.integer(o2);
        }
        if (const auto* p = x_.opt_child(e, "position")) {
            t.position = x_.point(x_.child(p, "point"));
        }
        if (const auto* d = x_.opt_child(e, "direction")) {
            t.direction = enum_text<TrafficLightDirection>(d, "traffic light direction");
        }
        if (const auto* a = x_.opt_child(e, "active"))
            t.active = x_.boolean(a);
        return t;
    }

    Intersection read_intersection(const XMLElement* e) {
        Intersection x;
        x.id = claim_id(e);
        for_each(e, "incoming", [&](const XMLElement* in) {
            Incoming inc;
            inc.id = x_.int_attribute(in, "id");
            auto refs = [&](const char* n, std::vector<int>& out) {
                for_each(in, n, [&](const XMLElement* c) { out.push_back(ref(c)); });
            };
            refs("incomingLanelet", inc.incoming_lanelets);
            refs("successorsRight", inc.successors_right);
            refs("successorsStraight", inc.successors_straight);
            refs("successorsLeft", inc.successors_left);
            if (inc.incoming_lanelets.empty()) {
                x_.fail(in, "missing required element <incomingLanelet>");
            }
            if (const auto* l = x_.opt_child(in, "isLeftOf"))
                inc.is_left_of = ref(l);
            x.incomings.push_back(std::move(inc));
        });
        if (const auto* c = x_.opt_child(e, "crossing")) {
            for_each(c, "crossingLanelet",
                     [&](const XMLElement* l) { x.crossing_lanelets.push_back(ref(l)); });
        }
        return x;
    }

    Shape read_one_shape(const XMLElement* s) {
        const std::string_view n = s->Name();
        if (n == "rectangle") {
            Rectangle r;
            r.length = x_.real_child(s, "length");
            r.width = x_.real_child(s, "width");
            if (r.length <= 0.0 || r.width <= 0.0) {
                x_.fail(s, "a rectangle needs a positive length and width");
            }
            if (const auto* o = x_.opt_child(s, "orientation"))
                r.orientation = x_.real(o);
            if (const auto* c = x_.opt_child(s, "center"))
                r.center = x_.point(c);
            return r;
        }
        if (n == "circle") {
            Circle c;
            c.radius = x_.real_child(s, "radius");
            if (c.radius <= 0.0) {
                x_.fail(s, "a circle needs a positive radius");
            }
            if (const auto* ce = x_.opt_child(s, "center"))
                c.center = x_.point(ce);
            return c;
        }
        Polygon p;
        p.vertices = points(s);
        // Some writers repeat the first vertex at the end; the model keeps polygons open.
        if (p.vertices.size() > 1 && p.vertices.front() == p.vertices.back()) {
            p.vertices.pop_back();
        }
        if (p.vertices.size() < 3) {
            x_.fail(s, "a polygon needs at least 3 distinct points, found " +
                           std::to_string(p.vertices.size()));
        }
        return p;
    }

    static bool is_shape_name(std::string_view n) {
        return n == "rectangle" || n == "circle" || n == "polygon";
    }

    ShapeGroup read_shape_group(const XMLElement* e) {
        ShapeGroup g;
        for (const XMLElement* s = e->FirstChildElement(); s; s = s->NextSiblingElement()) {
            if (is_shape_name(s->Name())) {
                g.push_back(read_one_shape(s));
            }
        }
        if (g.empty()) {
            x_.fail(e, "expected at least one <rectangle>, <circle> or <polygon>");
        }
        return g;
    }

    /// `<exact>` or `<intervalStart>`/`<intervalEnd>` of reals or of integer time steps.
    template <class T>
    Range<T> range(const XMLElement* e) {
        auto value = [&](const XMLElement* v) {
            if constexpr (std::is_integral_v<T>) {
                return x_.integer(v);
            } else {
                return x_.real(v);
            }
        };
        if (const auto* ex = x_.opt_child(e, "exact")) {
            return Range<T>::of(value(ex));
        }
        const auto* a = x_.opt_child(e, "intervalStart");
        const auto* b = x_.opt_child(e, "intervalEnd");
        if (!a || !b) {
            x_.fail(e, "expected <exact> or <intervalStart> and <intervalEnd>");
        }
        const T lo = value(a);
        const T hi = value(b);
        if (lo > hi) {
            x_.fail(e, "intervalStart " + std::to_string(lo) + " is greater than intervalEnd " +
                           std::to_string(hi));
        }
        return Range<T>::between(lo, hi);
    }
    RealRange real_range(const XMLElement* e) { return range<double>(e); }
    StepRange step_range(const XMLElement* e) { return range<int>(e); }

    std::optional<RealRange> opt_real_range(const XMLElement* e, const char* name) {
        const auto* c = x_.opt_child(e, name);
        return c ? std::optional<RealRange>(real_range(c)) : std::nullopt;
    }

    /// A state of an obstacle or an initial state. Its position is a `<point>` or, as the XSD
    /// allows and commonroad-io reads, a region: one or more of rectangle, circle, polygon.
    State read_state(const XMLElement* e) {
        State s;
        const auto* pos = x_.child(e, "position");
        if (const auto* pt = x_.opt_child(pos, "point")) {
            if (pos->FirstChildElement() != pt || pt->NextSiblingElement()) {
                x_.fail(pos, "a state position holds one <point> or shapes, not both");
            }
            s.position = x_.point(pt);
        } else {
            ShapeGroup region;
            for (const XMLElement* c = pos->FirstChildElement(); c; c = c->NextSiblingElement()) {
                if (!is_shape_name(c->Name())) {
                    x_.fail(c,
                            "a state position holds <point>, <rectangle>, <circle> or "
                            "<polygon>, not <" +
                                std::string(c->Name()) + ">");
                }
                region.push_back(read_one_shape(c));
            }
            if (region.empty()) {
                x_.fail(pos, "an empty <position>: expected <point> or a region");
            }
            s.position = region_center(region);
            s.position_region = std::move(region);
        }
        s.orientation = real_range(x_.child(e, "orientation"));
        s.time = step_range(x_.child(e, "time"));
        for (const auto& f : detail::kOptionalStateFields)
            s.*f.member = opt_real_range(e, f.xml);
        return s;
    }

    SignalState read_signal_state(const XMLElement* e) {
        SignalState s;
        s.time = step_range(x_.child(e, "time"));
        for (const auto& f : detail::kSignalFields) {
            if (const auto* c = x_.opt_child(e, f.xml))
                s.*f.member = x_.boolean(c);
        }
        return s;
    }

    Obstacle read_obstacle(const XMLElement* e, ObstacleRole role) {
        Obstacle o;
        o.id = claim_id(e);
        o.role = role;
        if (role != ObstacleRole::phantom) {
            o.type = enum_text<ObstacleType>(x_.child(e, "type"), "obstacle type");
            o.shape = read_shape_group(x_.child(e, "shape"));
        }
        if (role == ObstacleRole::static_obstacle || role == ObstacleRole::dynamic_obstacle) {
            o.initial_state = read_state(x_.child(e, "initialState"));
        }
        if (const auto* t = x_.opt_child(e, "trajectory")) {
            if (role == ObstacleRole::static_obstacle) {
                x_.fail(t, "a static obstacle cannot have a trajectory");
            }
            // The first state may repeat the initial time step (see validate.cpp).
            int previous = o.initial_state ? o.initial_state->time.end - 1 : -1;
            for_each(t, "state", [&](const XMLElement* s) {
                State st = read_state(s);
                if (st.time.start <= previous) {
                    x_.fail(s, "state time " + std::to_string(st.time.start) +
                                   " does not come after time " + std::to_string(previous));
                }
                previous = st.time.end;
                o.trajectory.push_back(std::move(st));
            });
            if (o.trajectory.empty()) {
                x_.fail(t, "missing required element <state>");
            }
        }
        if (const auto* os = x_.opt_child(e, "occupancySet")) {
            for_each(os, "occupancy", [&](const XMLElement* oc) {
                Occupancy occ;
                occ.time = step_range(x_.child(oc, "time"));
                occ.shape = read_shape_group(x_.child(oc, "shape"));
                o.occupancy_set.push_back(std::move(occ));
            });
        }
        if (const auto* s = x_.opt_child(e, "initialSignalState")) {
            o.initial_signal_state = read_signal_state(s);
        }
        if (const auto* ss = x_.opt_child(e, "signalSeries")) {
            for_each(ss, "signalState",
                     [&](const XMLElement* s) { o.signal_series.push_back(read_signal_state(s)); });
        }
        return o;
    }

    GoalRegion read_goal_region(const XMLElement* e) {
        GoalRegion g;
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string_view n = c->Name();
            if (n == "point") {
                g.points.push_back(x_.point(c));
            } else if (is_shape_name(n)) {
                g.shapes.push_back(read_one_shape(c));
            } else if (n == "lanelet") {
                g.lanelets.push_back(ref(c));
            } else {
                x_.fail(c,
                        "a goal position holds <point>, <rectangle>, <circle>, <polygon> or "
                        "<lanelet>, not <" +
                            std::string(n) + ">");
            }
        }
        if (g.empty()) {
            x_.fail(e, "an empty <position> (leave it out for a goal without position)");
        }
        return g;
    }

    PlanningProblem read_planning_problem(const XMLElement* e) {
        PlanningProblem p;
        p.id = x_.int_attribute(e, "id");
        if (auto [it, fresh] = problem_lines_.emplace(p.id, e->GetLineNum()); !fresh) {
            x_.fail(e, "planning problem ID " + std::to_string(p.id) + " is already used on line " +
                           std::to_string(it->second));
        }
        if (auto it = lines_.find(p.id); it != lines_.end()) {
            warnings_.push_back(x_.file() + ":" + std::to_string(e->GetLineNum()) +
                                ": <planningProblem[id=" + std::to_string(p.id) +
                                "]>: ID is also used by the element on line " +
                                std::to_string(it->second) +
                                " (allowed: planning problems have their own ID set)");
        }
        const auto* init = x_.child(e, "initialState");
        p.initial_state = read_state(init);
        // The XSD requires these for the ego's initial state. Velocity is compared by the
        // checker and stays required; commonroad-io fills a missing yaw rate or slip angle with
        // 0, and so do we, with a warning.
        (void)x_.child(init, "velocity");
        for (const char* name : {"yawRate", "slipAngle"}) {
            if (x_.opt_child(init, name))
                continue;
            warnings_.push_back(x_.file() + ":" + std::to_string(init->GetLineNum()) +
                                ": <planningProblem[id=" + std::to_string(p.id) +
                                "]/initialState>: no <" + name + ">; taken as 0");
            (name[0] == 'y' ? p.initial_state.yaw_rate : p.initial_state.slip_angle) =
                RealRange::of(0.0);
        }
        if (p.initial_state.position_region) {
            warnings_.push_back(x_.file() + ":" + std::to_string(init->GetLineNum()) +
                                ": <planningProblem[id=" + std::to_string(p.id) +
                                "]/initialState>: the position is a region; the ego starts at its "
                                "centre");
        }
        for_each(e, "goalState", [&](const XMLElement* g) {
            GoalState gs;
            gs.time = step_range(x_.child(g, "time"));
            if (const auto* pos = x_.opt_child(g, "position")) {
                gs.position = read_goal_region(pos);
            }
            gs.orientation = opt_real_range(g, "orientation");
            gs.velocity = opt_real_range(g, "velocity");
            p.goal_states.push_back(std::move(gs));
        });
        return p;
    }

    detail::XmlContext x_;
    ScenarioData data_;
    std::unordered_map<int, int> lines_;  // id -> line of the element that declared it
    std::unordered_map<int, int> problem_lines_;
    std::vector<std::string> warnings_;
};

}  // namespace

Scenario read_scenario(const std::filesystem::path& file) {
    ScenarioReader reader(file.string());
    tinyxml2::XMLDocument doc;
    detail::XmlContext(file.string()).load_file(doc);
    return reader.read(doc);
}

Scenario read_scenario_from_string(std::string_view xml, const std::string& origin) {
    ScenarioReader reader(origin);
    tinyxml2::XMLDocument doc;
    detail::XmlContext(origin).load_text(doc, xml);
    return reader.read(doc);
}

}  // namespace frenetix::scenario
