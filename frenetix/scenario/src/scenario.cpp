#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <limits>

#include <frenetix/common/polyline.hpp>
#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/scenario_error.hpp>

namespace frenetix::scenario {
namespace {

template <class T>
std::vector<std::pair<int, std::size_t>> index_of(const std::vector<T>& items) {
    std::vector<std::pair<int, std::size_t>> idx;
    idx.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        idx.emplace_back(items[i].id, i);
    }
    std::sort(idx.begin(), idx.end());
    return idx;
}

template <class T>
const T* lookup(const std::vector<std::pair<int, std::size_t>>& idx, const std::vector<T>& items,
                int id) {
    auto it = std::lower_bound(idx.begin(), idx.end(), std::pair<int, std::size_t>{id, 0});
    return (it != idx.end() && it->first == id) ? &items[it->second] : nullptr;
}

bool is_max_speed_code(std::string_view country, std::string_view code) {
    // The Python reader maps 274 to MAX_SPEED for every country; the others are country-specific.
    if (code == "274") {
        return true;
    }
    return (country == "USA" && code == "R2-1") || (country == "ESP" && code == "r301") ||
           (country == "RUS" && code == "3.24") || (country == "ARG" && code == "R15");
}

std::optional<double> to_double(std::string_view s) {
    double v = 0.0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || p != s.data() + s.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

}  // namespace

Scenario Scenario::create(ScenarioData data, std::string origin,
                          std::vector<std::string> warnings) {
    auto problems = validate(data);
    if (!problems.empty()) {
        const auto& p = problems.front();
        throw ScenarioError(origin, 0, p.element + (p.id ? " id=" + std::to_string(p.id) : ""),
                            p.message);
    }
    for (auto& l : data.lanelets) {
        l.center = pointwise_mean(l.left.points, l.right.points);
    }
    auto impl = std::make_shared<Impl>();
    impl->origin = std::move(origin);
    impl->warnings = std::move(warnings);
    // The largest ID of any element (new elements, e.g. simulated vehicles, are numbered above).
    int max_id = 0;
    const auto raise = [&max_id](const auto& elements) {
        for (const auto& e : elements)
            max_id = std::max(max_id, e.id);
    };
    raise(data.lanelets);
    raise(data.traffic_signs);
    raise(data.traffic_lights);
    raise(data.intersections);
    for (const auto& x : data.intersections)
        raise(x.incomings);
    raise(data.obstacles);
    raise(data.planning_problems);
    impl->max_id = max_id;
    impl->lanelet_index = index_of(data.lanelets);
    impl->obstacle_index = index_of(data.obstacles);
    impl->sign_index = index_of(data.traffic_signs);
    impl->light_index = index_of(data.traffic_lights);
    impl->problem_index = index_of(data.planning_problems);
    impl->data = std::move(data);
    return Scenario(std::move(impl));
}

const Lanelet* Scenario::find_lanelet(int id) const {
    return lookup(impl_->lanelet_index, impl_->data.lanelets, id);
}
const Obstacle* Scenario::find_obstacle(int id) const {
    return lookup(impl_->obstacle_index, impl_->data.obstacles, id);
}
const TrafficSign* Scenario::find_traffic_sign(int id) const {
    return lookup(impl_->sign_index, impl_->data.traffic_signs, id);
}
const TrafficLight* Scenario::find_traffic_light(int id) const {
    return lookup(impl_->light_index, impl_->data.traffic_lights, id);
}
const PlanningProblem* Scenario::find_planning_problem(int id) const {
    return lookup(impl_->problem_index, impl_->data.planning_problems, id);
}

std::size_t Scenario::count(ObstacleRole role) const {
    return static_cast<std::size_t>(
        std::count_if(impl_->data.obstacles.begin(), impl_->data.obstacles.end(),
                      [role](const auto& o) { return o.role == role; }));
}

std::optional<double> Scenario::speed_limit(int lanelet_id) const {
    const Lanelet* l = find_lanelet(lanelet_id);
    if (!l) {
        return std::nullopt;
    }
    std::optional<double> limit = l->speed_limit_2018b;
    const auto id = parse_benchmark_id(meta().benchmark_id);
    const std::string country = id ? id->country : "ZAM";
    for (int ref : l->traffic_sign_refs) {
        const TrafficSign* sign = find_traffic_sign(ref);
        if (!sign) {
            continue;
        }
        for (const auto& e : sign->elements) {
            if (!is_max_speed_code(country, e.sign_id) || e.additional_values.empty()) {
                continue;
            }
            if (auto v = to_double(e.additional_values.front())) {
                limit = limit ? std::min(*limit, *v) : *v;
            }
        }
    }
    return limit;
}

std::optional<BenchmarkId> parse_benchmark_id(std::string_view text) {
    // [C-]CCC_Map-Id[_Config[_P-Pred]]; the map name holds letters, digits and dots.
    auto all_of = [](std::string_view t, auto pred) {
        return !t.empty() && std::all_of(t.begin(), t.end(), [&](char c) {
            return pred(static_cast<unsigned char>(c));
        });
    };
    auto is_digits = [&](std::string_view t) { return all_of(t, ::isdigit); };
    BenchmarkId id;
    if (text.starts_with("C-")) {
        id.cooperative = true;
        text.remove_prefix(2);
    }
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        const auto sep = text.find('_', start);
        parts.push_back(text.substr(start, sep == std::string_view::npos ? sep : sep - start));
        if (sep == std::string_view::npos)
            break;
        start = sep + 1;
    }
    if (parts.size() < 2 || parts.size() > 4 || parts[0].size() != 3 ||
        !all_of(parts[0], ::isupper)) {
        return std::nullopt;
    }
    id.country = std::string(parts[0]);
    const auto dash = parts[1].rfind('-');
    if (dash == std::string_view::npos)
        return std::nullopt;
    const auto map_name = parts[1].substr(0, dash);
    const auto map_id = parts[1].substr(dash + 1);
    if (!all_of(map_name, [](unsigned char c) { return std::isalnum(c) || c == '.'; }) ||
        !is_digits(map_id)) {
        return std::nullopt;
    }
    id.map_name = std::string(map_name);
    id.map_id = std::string(map_id);
    if (parts.size() >= 3) {
        if (!is_digits(parts[2]))
            return std::nullopt;
        id.configuration_id = std::string(parts[2]);
    }
    if (parts.size() == 4) {
        const auto pred = parts[3];
        if (pred.size() < 3 || pred[1] != '-' ||
            std::string_view("TSPI").find(pred[0]) == std::string_view::npos ||
            !is_digits(pred.substr(2))) {
            return std::nullopt;
        }
        id.prediction_type = pred[0];
        id.prediction_id = std::string(pred.substr(2));
    }
    return id;
}

}  // namespace frenetix::scenario
