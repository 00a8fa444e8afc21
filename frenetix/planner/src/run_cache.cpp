#include <algorithm>
#include <stdexcept>

#include <frenetix/planner/run_cache.hpp>

namespace frenetix::planner {

void RunCache::check_scenario(const scenario::Scenario& s) {
    const std::string id = s.meta().benchmark_id + " (" + s.origin() + ")";
    if (!scenario_)
        scenario_ = id;
    else if (*scenario_ != id)
        throw std::logic_error("RunCache of " + *scenario_ + " asked for " + id);
}

std::shared_ptr<const curvilinear::RouteReport> RunCache::route(
    const scenario::Scenario& s, const scenario::PlanningProblem& p,
    const curvilinear::RouteSettings& settings) {
    check_scenario(s);
    auto by_settings = std::find_if(routes_.begin(), routes_.end(),
                                    [&](const auto& e) { return e.first == settings; });
    if (by_settings == routes_.end())
        by_settings = routes_.insert(routes_.end(), {settings, Routes{}});
    Routes& routes = by_settings->second;
    auto it = routes.find(p.id);
    if (it == routes.end())
        it = routes
                 .emplace(p.id, std::make_shared<const curvilinear::RouteReport>(
                                    curvilinear::analyze_route(s, p, settings)))
                 .first;
    return it->second;
}

const checks::DrivableArea& RunCache::road(const scenario::Scenario& s,
                                           const checks::RoadConfig& config) {
    check_scenario(s);
    if (!road_config_) {
        road_config_ = config;
        road_.emplace(checks::DrivableArea::build(s, config));
    } else if (!(*road_config_ == config)) {
        throw std::logic_error("RunCache of " + *scenario_ + " asked with other road settings");
    }
    return *road_;
}

}  // namespace frenetix::planner
