#include <algorithm>
#include <array>
#include <charconv>
#include <limits>
#include <regex>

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
    int max_id = 0;
    for (const auto& l : data.lanelets)
        max_id = std::max(max_id, l.id);
    for (const auto& s : data.traffic_signs)
        max_id = std::max(max_id, s.id);
    for (const auto& t : data.traffic_lights)
        max_id = std::max(max_id, t.id);
    for (const auto& x : data.intersections) {
        max_id = std::max(max_id, x.id);
        for (const auto& in : x.incomings)
            max_id = std::max(max_id, in.id);
    }
    for (const auto& o : data.obstacles)
        max_id = std::max(max_id, o.id);
    for (const auto& p : data.planning_problems)
        max_id = std::max(max_id, p.id);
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
    // [C-]CCC_Map-Id[_Config[_P-Pred]]; the map name may itself contain letters, digits and dots.
    static const std::regex re(
        R"(^(C-)?([A-Z]{3})_([A-Za-z0-9.]+)-([0-9]+)(?:_([0-9]+)(?:_([TSPI])-([0-9]+))?)?$)");
    std::match_results<std::string_view::const_iterator> m;
    if (!std::regex_match(text.begin(), text.end(), m, re)) {
        return std::nullopt;
    }
    BenchmarkId id;
    id.cooperative = m[1].matched;
    id.country = m[2].str();
    id.map_name = m[3].str();
    id.map_id = m[4].str();
    if (m[5].matched)
        id.configuration_id = m[5].str();
    if (m[6].matched) {
        id.prediction_type = m[6].str().front();
        id.prediction_id = m[7].str();
    }
    return id;
}

}  // namespace frenetix::scenario
