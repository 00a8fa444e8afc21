#include <array>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <utility>

#include <tinyxml2.h>

#include <frenetix/common/clock.hpp>
#include <frenetix/scenario/atomic_file.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "xml_util.hpp"

namespace frenetix::scenario {
namespace {

constexpr std::array<std::pair<VehicleModel, std::string_view>, 5> kModels{
    {{VehicleModel::PM, "PM"},
     {VehicleModel::ST, "ST"},
     {VehicleModel::KS, "KS"},
     {VehicleModel::MB, "MB"},
     {VehicleModel::KST, "KST"}}};
constexpr std::array<std::pair<CostFunction, std::string_view>, 8> kCosts{
    {{CostFunction::JB1, "JB1"},
     {CostFunction::SA1, "SA1"},
     {CostFunction::WX1, "WX1"},
     {CostFunction::SM1, "SM1"},
     {CostFunction::SM2, "SM2"},
     {CostFunction::SM3, "SM3"},
     {CostFunction::MW1, "MW1"},
     {CostFunction::TR1, "TR1"}}};

/// The state fields each model's trajectory carries, as XML element names.
std::vector<const char*> fields_of(VehicleModel m) {
    switch (m) {
        case VehicleModel::PM:
            return {"x", "y", "velocity", "velocityY"};
        case VehicleModel::KS:
            return {"x", "y", "steeringAngle", "velocity", "orientation"};
        case VehicleModel::ST:
            return {"x", "y", "steeringAngle", "velocity", "orientation", "yawRate", "slipAngle"};
        case VehicleModel::KST:
            return {"x", "y", "steeringAngle", "velocity", "orientation", "hitchAngle"};
        case VehicleModel::MB:
            return {};
    }
    return {};
}

double& field(SolutionState& s, std::string_view name) {
    if (name == "x")
        return s.x;
    if (name == "y")
        return s.y;
    if (name == "orientation")
        return s.orientation;
    if (name == "velocity")
        return s.velocity;
    if (name == "steeringAngle")
        return s.steering_angle;
    if (name == "velocityY")
        return s.velocity_y;
    if (name == "yawRate")
        return s.yaw_rate;
    if (name == "slipAngle")
        return s.slip_angle;
    return s.hitch_angle;  // "hitchAngle"; callers pass only names from fields_of
}

std::string lower_prefix(VehicleModel m) {
    std::string p(to_string(m));
    for (auto& c : p)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return p;
}

std::string now_timestamp() {
    const std::time_t now = file_timestamp();
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    return buf;
}

/// Splits "[a,b]" or "a" into its items.
std::vector<std::string> list_items(std::string_view t) {
    if (t.size() >= 2 && t.front() == '[' && t.back() == ']') {
        t = t.substr(1, t.size() - 2);
    }
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= t.size()) {
        const auto comma = t.find(',', start);
        const auto end = comma == std::string_view::npos ? t.size() : comma;
        out.emplace_back(detail::trim(t.substr(start, end - start)));
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return out;
}

}  // namespace

std::string_view to_string(VehicleModel m) {
    for (const auto& [k, n] : kModels) {
        if (k == m)
            return n;
    }
    return "?";
}
std::string_view to_string(CostFunction c) {
    for (const auto& [k, n] : kCosts) {
        if (k == c)
            return n;
    }
    return "?";
}
std::optional<VehicleModel> vehicle_model_from(std::string_view t) {
    for (const auto& [k, n] : kModels) {
        if (n == t)
            return k;
    }
    return std::nullopt;
}
std::optional<CostFunction> cost_function_from(std::string_view t) {
    for (const auto& [k, n] : kCosts) {
        if (n == t)
            return k;
    }
    return std::nullopt;
}

std::string Solution::benchmark_id() const {
    std::string vehicles;
    std::string costs;
    for (const auto& p : problems) {
        if (!vehicles.empty()) {
            vehicles += ',';
            costs += ',';
        }
        vehicles += std::string(to_string(p.vehicle_model)) + std::to_string(p.vehicle_type);
        costs += to_string(p.cost_function);
    }
    if (problems.size() > 1) {
        vehicles = "[" + vehicles + "]";
        costs = "[" + costs + "]";
    }
    return vehicles + ":" + costs + ":" + scenario_id + ":" + version;
}

std::string Solution::file_name() const {
    return "solution_" + benchmark_id() + ".xml";
}

std::string solution_to_xml_string(const Solution& s) {
    if (s.problems.empty()) {
        throw std::invalid_argument("a solution needs at least one planning problem");
    }
    tinyxml2::XMLPrinter p(nullptr, false);
    p.PushHeader(false, true);
    p.OpenElement("CommonRoadSolution");
    p.PushAttribute("benchmark_id", s.benchmark_id().c_str());
    if (s.computation_time) {
        p.PushAttribute("computation_time", format_real(*s.computation_time).c_str());
    }
    p.PushAttribute("date", (s.date.empty() ? now_timestamp() : s.date).c_str());
    if (s.processor_name)
        p.PushAttribute("processor_name", s.processor_name->c_str());
    auto put = [&](const char* name, const std::string& v) {
        p.OpenElement(name);
        p.PushText(v.c_str());
        p.CloseElement();
    };
    for (const auto& pp : s.problems) {
        if (pp.vehicle_model == VehicleModel::MB) {
            throw std::invalid_argument("writing MB trajectories is not supported");
        }
        const std::string prefix = lower_prefix(pp.vehicle_model);
        if (pp.is_input_vector) {
            p.OpenElement("inputVector");
            p.PushAttribute("planningProblem", pp.planning_problem_id);
            for (const auto& in : pp.inputs) {
                if (!std::isfinite(in.acceleration) || !std::isfinite(in.steering_angle_speed)) {
                    throw std::invalid_argument("input at time " + std::to_string(in.time) +
                                                " is not finite");
                }
                p.OpenElement("input");
                put("acceleration", format_real(in.acceleration));
                put("steeringAngleSpeed", format_real(in.steering_angle_speed));
                put("time", std::to_string(in.time));
                p.CloseElement();
            }
            p.CloseElement();
            continue;
        }
        // XMLPrinter keeps the name pointer until CloseElement: the strings must outlive it.
        const std::string trajectory_name = prefix + "Trajectory";
        const std::string state_name = prefix + "State";
        p.OpenElement(trajectory_name.c_str());
        p.PushAttribute("planningProblem", pp.planning_problem_id);
        for (auto st : pp.states) {
            p.OpenElement(state_name.c_str());
            for (const char* f : fields_of(pp.vehicle_model)) {
                const double v = field(st, f);
                if (!std::isfinite(v)) {
                    throw std::invalid_argument(std::string(f) + " at time " +
                                                std::to_string(st.time) + " is not finite");
                }
                put(f, format_real(v));
            }
            put("time", std::to_string(st.time));
            p.CloseElement();
        }
        p.CloseElement();
    }
    p.CloseElement();
    return std::string(p.CStr(), static_cast<std::size_t>(p.CStrSize() - 1));
}

void write_solution(const Solution& solution, const std::filesystem::path& file) {
    write_file_atomically(file, solution_to_xml_string(solution));
}

namespace {

using tinyxml2::XMLElement;

/// benchmark_id = VEHICLES:COSTS:SCENARIO:VERSION; sets the scenario and version, returns the
/// vehicle IDs and cost functions (as many of each).
std::pair<std::vector<std::string>, std::vector<std::string>> parse_benchmark_id(
    const detail::XmlContext& x, const XMLElement* root, Solution& s) {
    const std::string id = x.attribute(root, "benchmark_id");
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= id.size(); ++i) {
        // Colons inside [..] never occur; split on every colon.
        if (i == id.size() || id[i] == ':') {
            parts.push_back(id.substr(start, i - start));
            start = i + 1;
        }
    }
    if (parts.size() != 4) {
        x.fail(root,
               "benchmark_id '" + id + "' must have four parts VEHICLES:COSTS:SCENARIO:VERSION");
    }
    s.scenario_id = parts[2];
    s.version = parts[3];
    auto vehicles = list_items(parts[0]);
    auto costs = list_items(parts[1]);
    if (vehicles.size() != costs.size()) {
        x.fail(root, "benchmark_id '" + id + "' names " + std::to_string(vehicles.size()) +
                         " vehicles but " + std::to_string(costs.size()) + " cost functions");
    }
    return {std::move(vehicles), std::move(costs)};
}

/// Model, type and cost function of one trajectory from its benchmark_id entries ("KS1", "TR1").
void parse_vehicle(const detail::XmlContext& x, const XMLElement* root, const std::string& vid,
                   const std::string& cost_name, PlanningProblemSolution& pp) {
    const auto digit = vid.find_first_of("0123456789");
    if (digit == std::string::npos || digit == 0) {
        x.fail(root, "unknown vehicle ID '" + vid + "' in benchmark_id");
    }
    const auto model = vehicle_model_from(vid.substr(0, digit));
    const auto type = detail::parse_int(vid.substr(digit));
    const auto cost = cost_function_from(cost_name);
    if (!model.has_value() || !type.has_value() || *type < 1 || *type > 4) {
        x.fail(root, "unknown vehicle ID '" + vid + "' in benchmark_id");
    }
    if (!cost) {
        x.fail(root, "unknown cost function '" + cost_name + "' in benchmark_id");
    }
    pp.vehicle_model = *model;
    pp.vehicle_type = *type;
    pp.cost_function = *cost;
}

void parse_inputs(const detail::XmlContext& x, const XMLElement* t, PlanningProblemSolution& pp) {
    pp.is_input_vector = true;
    for (const XMLElement* in = t->FirstChildElement("input"); in;
         in = in->NextSiblingElement("input")) {
        SolutionInput si;
        si.acceleration = x.real_child(in, "acceleration");
        si.steering_angle_speed = x.real_child(in, "steeringAngleSpeed");
        si.time = x.int_child(in, "time");
        pp.inputs.push_back(si);
    }
    if (pp.inputs.empty())
        x.fail(t, "missing required element <input>");
}

/// The states of a <xxTrajectory>: the model's fields, consecutive time steps.
void parse_states(const detail::XmlContext& x, const XMLElement* t, const std::string& prefix,
                  PlanningProblemSolution& pp) {
    if (pp.vehicle_model == VehicleModel::MB) {
        x.fail(t, "MB trajectories are not supported");
    }
    const std::string state_name = prefix + "State";
    for (const XMLElement* st = t->FirstChildElement(state_name.c_str()); st;
         st = st->NextSiblingElement(state_name.c_str())) {
        SolutionState ss;
        for (const char* f : fields_of(pp.vehicle_model)) {
            field(ss, f) = x.real_child(st, f);
        }
        ss.time = x.int_child(st, "time");
        if (!pp.states.empty() && ss.time != pp.states.back().time + 1) {
            x.fail(st, "time " + std::to_string(ss.time) + " does not follow time " +
                           std::to_string(pp.states.back().time));
        }
        pp.states.push_back(ss);
    }
    if (pp.states.empty())
        x.fail(t, "missing required element <" + state_name + ">");
}

Solution parse_solution(const detail::XmlContext& x, const tinyxml2::XMLDocument& doc) {
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::strcmp(root->Name(), "CommonRoadSolution") != 0) {
        x.fail(root, "the root element must be <CommonRoadSolution>");
    }
    Solution s;
    const auto [vehicles, costs] = parse_benchmark_id(x, root, s);
    if (auto d = x.opt_attribute(root, "date"))
        s.date = *d;
    if (root->Attribute("computation_time")) {
        s.computation_time = x.real_attribute(root, "computation_time");
    }
    s.processor_name = x.opt_attribute(root, "processor_name");

    std::size_t index = 0;
    for (const XMLElement* t = root->FirstChildElement(); t; t = t->NextSiblingElement()) {
        if (index >= vehicles.size()) {
            x.fail(t, "more trajectories than the " + std::to_string(vehicles.size()) +
                          " vehicles named in benchmark_id");
        }
        PlanningProblemSolution pp;
        parse_vehicle(x, root, vehicles[index], costs[index], pp);
        pp.planning_problem_id = x.int_attribute(t, "planningProblem");
        const std::string name = t->Name();
        const std::string prefix = lower_prefix(pp.vehicle_model);
        if (name == "inputVector") {
            parse_inputs(x, t, pp);
        } else if (name == prefix + "Trajectory") {
            parse_states(x, t, prefix, pp);
        } else {
            x.fail(t, "expected <" + prefix + "Trajectory> or <inputVector> for vehicle " +
                          vehicles[index]);
        }
        s.problems.push_back(std::move(pp));
        ++index;
    }
    if (index != vehicles.size()) {
        x.fail(root, "benchmark_id names " + std::to_string(vehicles.size()) +
                         " vehicles but the file has " + std::to_string(index) + " trajectories");
    }
    return s;
}

}  // namespace

Solution read_solution(const std::filesystem::path& file) {
    detail::XmlContext x(file.string());
    tinyxml2::XMLDocument doc;
    x.load_file(doc);
    return parse_solution(x, doc);
}

Solution read_solution_from_string(std::string_view xml, const std::string& origin) {
    detail::XmlContext x(origin);
    tinyxml2::XMLDocument doc;
    x.load_text(doc, xml);
    return parse_solution(x, doc);
}

}  // namespace frenetix::scenario
