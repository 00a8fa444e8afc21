#include <charconv>
#include <ctime>
#include <variant>

#include <tinyxml2.h>

#include <frenetix/common/clock.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "state_fields.hpp"

namespace frenetix::scenario {

std::string format_real(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, end);
}

namespace {

std::string today() {
    const std::time_t now = file_timestamp();
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[16];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
    return buf;
}

std::string_view max_speed_code(std::string_view country) {
    if (country == "USA")
        return "R2-1";
    if (country == "ESP")
        return "r301";
    if (country == "RUS")
        return "3.24";
    if (country == "ARG")
        return "R15";
    return "274";
}

class Writer {
  public:
    explicit Writer(const Scenario& s) : s_(s), p_(nullptr, false) {}

    std::string run() {
        const auto& m = s_.meta();
        p_.PushHeader(false, true);
        p_.OpenElement("commonRoad");
        p_.PushAttribute("timeStepSize", format_real(m.dt).c_str());
        p_.PushAttribute("commonRoadVersion", "2020a");
        p_.PushAttribute("author", m.author.c_str());
        p_.PushAttribute("affiliation", m.affiliation.c_str());
        p_.PushAttribute("source", m.source.c_str());
        p_.PushAttribute("benchmarkID", m.benchmark_id.c_str());
        p_.PushAttribute("date", (m.date.empty() ? today() : m.date).c_str());
        location(m.location.value_or(Location{}));
        p_.OpenElement("scenarioTags");
        for (const auto& t : m.tags) {
            p_.OpenElement(t.c_str());
            p_.CloseElement();
        }
        p_.CloseElement();
        plan_speed_signs();
        for (const auto& l : s_.lanelets())
            lanelet(l);
        for (const auto& t : s_.data().traffic_signs)
            traffic_sign(t);
        for (const auto& [lanelet_id, sign_id] : speed_signs_) {
            TrafficSign sign;
            sign.id = sign_id;
            sign.elements.push_back(
                {std::string(max_speed_code(country())),
                 {format_real(*s_.find_lanelet(lanelet_id)->speed_limit_2018b)}});
            sign.is_virtual = false;
            traffic_sign(sign);
        }
        for (const auto& t : s_.data().traffic_lights)
            traffic_light(t);
        for (const auto& x : s_.data().intersections)
            intersection(x);
        // 2020a groups obstacles by kind, in this order.
        for (auto role : {ObstacleRole::static_obstacle, ObstacleRole::dynamic_obstacle,
                          ObstacleRole::environment, ObstacleRole::phantom}) {
            for (const auto& o : s_.obstacles()) {
                if (o.role == role)
                    obstacle(o);
            }
        }
        for (const auto& p : s_.planning_problems())
            planning_problem(p);
        p_.CloseElement();
        return std::string(p_.CStr(), static_cast<std::size_t>(p_.CStrSize() - 1));
    }

  private:
    std::string country() const {
        auto id = parse_benchmark_id(s_.meta().benchmark_id);
        return id ? id->country : "ZAM";
    }

    void plan_speed_signs() {
        int next = s_.max_id();
        for (const auto& l : s_.lanelets()) {
            if (l.speed_limit_2018b)
                speed_signs_.emplace_back(l.id, ++next);
        }
    }

    void text(const char* name, const std::string& v) {
        p_.OpenElement(name);
        p_.PushText(v.c_str());
        p_.CloseElement();
    }
    void real(const char* name, double v) { text(name, format_real(v)); }
    void integer(const char* name, int v) { text(name, std::to_string(v)); }
    void boolean(const char* name, bool v) { text(name, v ? "true" : "false"); }
    void ref(const char* name, int id) {
        p_.OpenElement(name);
        p_.PushAttribute("ref", id);
        p_.CloseElement();
    }

    void point(const char* name, Vec2 v) {
        p_.OpenElement(name);
        real("x", v.x);
        real("y", v.y);
        p_.CloseElement();
    }

    template <class T>
    void range(const char* name, const Range<T>& r) {
        p_.OpenElement(name);
        auto put = [&](const char* n, T v) {
            if constexpr (std::is_integral_v<T>) {
                integer(n, v);
            } else {
                real(n, v);
            }
        };
        if (r.exact) {
            put("exact", r.start);
        } else {
            put("intervalStart", r.start);
            put("intervalEnd", r.end);
        }
        p_.CloseElement();
    }
    template <class T>
    void opt_range(const char* name, const std::optional<Range<T>>& r) {
        if (r)
            range(name, *r);
    }

    void location(const Location& l) {
        p_.OpenElement("location");
        integer("geoNameId", l.geo_name_id);
        real("gpsLatitude", l.gps_latitude);
        real("gpsLongitude", l.gps_longitude);
        if (const auto& g = l.geo_transformation) {
            p_.OpenElement("geoTransformation");
            text("geoReference", g->geo_reference);
            if (g->x_translation || g->y_translation || g->z_rotation || g->scaling) {
                p_.OpenElement("additionalTransformation");
                if (g->x_translation)
                    real("xTranslation", *g->x_translation);
                if (g->y_translation)
                    real("yTranslation", *g->y_translation);
                if (g->z_rotation)
                    real("zRotation", *g->z_rotation);
                if (g->scaling)
                    real("scaling", *g->scaling);
                p_.CloseElement();
            }
            p_.CloseElement();
        }
        if (const auto& e = l.environment) {
            p_.OpenElement("environment");
            if (!e->time.empty())
                text("time", e->time);
            if (!e->time_of_day.empty())
                text("timeOfDay", e->time_of_day);
            if (!e->weather.empty())
                text("weather", e->weather);
            if (!e->underground.empty())
                text("underground", e->underground);
            p_.CloseElement();
        }
        p_.CloseElement();
    }

    void bound(const char* name, const Bound& b) {
        p_.OpenElement(name);
        for (const auto& pt : b.points)
            point("point", pt);
        if (b.line_marking)
            text("lineMarking", std::string(to_xml(*b.line_marking)));
        p_.CloseElement();
    }

    void adjacent(const char* name, const Adjacent& a) {
        p_.OpenElement(name);
        p_.PushAttribute("ref", a.ref);
        p_.PushAttribute("drivingDir", std::string(to_xml(a.direction)).c_str());
        p_.CloseElement();
    }

    void lanelet(const Lanelet& l) {
        p_.OpenElement("lanelet");
        p_.PushAttribute("id", l.id);
        bound("leftBound", l.left);
        bound("rightBound", l.right);
        for (int r : l.predecessors)
            ref("predecessor", r);
        for (int r : l.successors)
            ref("successor", r);
        if (l.adjacent_left)
            adjacent("adjacentLeft", *l.adjacent_left);
        if (l.adjacent_right)
            adjacent("adjacentRight", *l.adjacent_right);
        if (const auto& s = l.stop_line) {
            p_.OpenElement("stopLine");
            for (const auto& pt : s->points)
                point("point", pt);
            text("lineMarking", std::string(to_xml(s->line_marking)));
            for (int r : s->traffic_sign_refs)
                ref("trafficSignRef", r);
            for (int r : s->traffic_light_refs)
                ref("trafficLightRef", r);
            p_.CloseElement();
        }
        if (l.types.empty()) {
            text("laneletType", "unknown");  // required in 2020a; 2018b had no types
        }
        for (auto t : l.types)
            text("laneletType", std::string(to_xml(t)));
        for (auto u : l.user_one_way)
            text("userOneWay", std::string(to_xml(u)));
        for (auto u : l.user_bidirectional)
            text("userBidirectional", std::string(to_xml(u)));
        for (int r : l.traffic_sign_refs)
            ref("trafficSignRef", r);
        for (const auto& [lanelet_id, sign_id] : speed_signs_) {
            if (lanelet_id == l.id)
                ref("trafficSignRef", sign_id);
        }
        for (int r : l.traffic_light_refs)
            ref("trafficLightRef", r);
        p_.CloseElement();
    }

    void traffic_sign(const TrafficSign& t) {
        p_.OpenElement("trafficSign");
        p_.PushAttribute("id", t.id);
        for (const auto& e : t.elements) {
            p_.OpenElement("trafficSignElement");
            text("trafficSignID", e.sign_id);
            for (const auto& v : e.additional_values)
                text("additionalValue", v);
            p_.CloseElement();
        }
        if (t.position) {
            p_.OpenElement("position");
            point("point", *t.position);
            p_.CloseElement();
        }
        if (t.is_virtual)
            boolean("virtual", *t.is_virtual);
        p_.CloseElement();
    }

    void traffic_light(const TrafficLight& t) {
        p_.OpenElement("trafficLight");
        p_.PushAttribute("id", t.id);
        p_.OpenElement("cycle");
        for (const auto& c : t.cycle) {
            p_.OpenElement("cycleElement");
            integer("duration", c.duration);
            text("color", std::string(to_xml(c.color)));
            p_.CloseElement();
        }
        integer("timeOffset", t.time_offset);
        p_.CloseElement();
        if (t.position) {
            p_.OpenElement("position");
            point("point", *t.position);
            p_.CloseElement();
        }
        if (t.direction)
            text("direction", std::string(to_xml(*t.direction)));
        if (t.active)
            boolean("active", *t.active);
        p_.CloseElement();
    }

    void intersection(const Intersection& x) {
        p_.OpenElement("intersection");
        p_.PushAttribute("id", x.id);
        for (const auto& in : x.incomings) {
            p_.OpenElement("incoming");
            p_.PushAttribute("id", in.id);
            for (int r : in.incoming_lanelets)
                ref("incomingLanelet", r);
            for (int r : in.successors_right)
                ref("successorsRight", r);
            for (int r : in.successors_straight)
                ref("successorsStraight", r);
            for (int r : in.successors_left)
                ref("successorsLeft", r);
            if (in.is_left_of)
                ref("isLeftOf", *in.is_left_of);
            p_.CloseElement();
        }
        if (!x.crossing_lanelets.empty()) {
            p_.OpenElement("crossing");
            for (int r : x.crossing_lanelets)
                ref("crossingLanelet", r);
            p_.CloseElement();
        }
        p_.CloseElement();
    }

    void shape(const Shape& s) {
        if (const auto* r = std::get_if<Rectangle>(&s)) {
            p_.OpenElement("rectangle");
            real("length", r->length);
            real("width", r->width);
            if (r->orientation != 0.0)
                real("orientation", r->orientation);
            if (r->center != Vec2{})
                point("center", r->center);
            p_.CloseElement();
        } else if (const auto* c = std::get_if<Circle>(&s)) {
            p_.OpenElement("circle");
            real("radius", c->radius);
            if (c->center != Vec2{})
                point("center", c->center);
            p_.CloseElement();
        } else {
            p_.OpenElement("polygon");
            for (const auto& v : std::get<Polygon>(s).vertices)
                point("point", v);
            p_.CloseElement();
        }
    }

    void shape_group(const ShapeGroup& g) {
        p_.OpenElement("shape");
        for (const auto& s : g)
            shape(s);
        p_.CloseElement();
    }

    void state(const char* name, const State& s) {
        p_.OpenElement(name);
        p_.OpenElement("position");
        if (s.position_region) {
            for (const auto& sh : *s.position_region)
                shape(sh);
        } else {
            point("point", s.position);
        }
        p_.CloseElement();
        range("orientation", s.orientation);
        range("time", s.time);
        for (const auto& f : detail::kOptionalStateFields)
            opt_range(f.xml, s.*f.member);
        p_.CloseElement();
    }

    void signal_state(const char* name, const SignalState& s) {
        p_.OpenElement(name);
        range("time", s.time);
        for (const auto& f : detail::kSignalFields) {
            if (const auto& v = s.*f.member)
                boolean(f.xml, *v);
        }
        p_.CloseElement();
    }

    void obstacle(const Obstacle& o) {
        static constexpr const char* kNames[] = {"staticObstacle", "dynamicObstacle",
                                                 "environmentObstacle", "phantomObstacle"};
        p_.OpenElement(kNames[static_cast<int>(o.role)]);
        p_.PushAttribute("id", o.id);
        if (o.role != ObstacleRole::phantom) {
            text("type", std::string(to_xml(o.type)));
            shape_group(o.shape);
        }
        if (o.initial_state)
            state("initialState", *o.initial_state);
        if (o.initial_signal_state)
            signal_state("initialSignalState", *o.initial_signal_state);
        if (!o.trajectory.empty()) {
            p_.OpenElement("trajectory");
            for (const auto& s : o.trajectory)
                state("state", s);
            p_.CloseElement();
        }
        if (!o.occupancy_set.empty()) {
            p_.OpenElement("occupancySet");
            for (const auto& occ : o.occupancy_set) {
                p_.OpenElement("occupancy");
                shape_group(occ.shape);
                range("time", occ.time);
                p_.CloseElement();
            }
            p_.CloseElement();
        }
        if (!o.signal_series.empty()) {
            p_.OpenElement("signalSeries");
            for (const auto& s : o.signal_series)
                signal_state("signalState", s);
            p_.CloseElement();
        }
        p_.CloseElement();
    }

    void planning_problem(const PlanningProblem& p) {
        p_.OpenElement("planningProblem");
        p_.PushAttribute("id", p.id);
        state("initialState", p.initial_state);
        for (const auto& g : p.goal_states) {
            p_.OpenElement("goalState");
            if (g.position) {
                p_.OpenElement("position");
                for (const auto& pt : g.position->points)
                    point("point", pt);
                for (const auto& s : g.position->shapes)
                    shape(s);
                for (int l : g.position->lanelets)
                    ref("lanelet", l);
                p_.CloseElement();
            }
            range("time", g.time);
            opt_range("orientation", g.orientation);
            opt_range("velocity", g.velocity);
            p_.CloseElement();
        }
        p_.CloseElement();
    }

    const Scenario& s_;
    tinyxml2::XMLPrinter p_;
    std::vector<std::pair<int, int>> speed_signs_;  // (lanelet, new sign ID) for 2018b limits
};

}  // namespace

std::string to_xml_string(const Scenario& scenario) {
    return Writer(scenario).run();
}

void write_scenario(const Scenario& scenario, const std::filesystem::path& file) {
    write_file_atomically(file, to_xml_string(scenario));
}

}  // namespace frenetix::scenario
