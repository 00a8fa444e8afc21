#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <frenetix/checks/road.hpp>
#include <frenetix/curvilinear/route_report.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::planner {

/// What the runs `solve` makes of one scenario share: each planning problem's route, reference
/// path and frame, and the drivable area. They depend on the lanelets, the problem and the route
/// and road settings only, not on what the runs vary (sampling, loop, costs), and building the
/// frame's domain alone was a tenth of a short scenario's time when every run built its own.
/// Serves one scenario: asked for another, it throws std::logic_error (a stale route would be a
/// silent wrong answer); routes are kept per route settings (runs may follow other continuations),
/// the road under one road configuration. Not thread-safe (solve's runs are sequential).
class RunCache {
  public:
    /// Problem p's route report, analysed on first use.
    [[nodiscard]] std::shared_ptr<const curvilinear::RouteReport> route(
        const scenario::Scenario& s, const scenario::PlanningProblem& p,
        const curvilinear::RouteSettings& settings);
    /// The drivable area of the scenario's lanelets, built on first use.
    [[nodiscard]] const checks::DrivableArea& road(const scenario::Scenario& s,
                                                   const checks::RoadConfig& config);

  private:
    void check_scenario(const scenario::Scenario& s);
    std::optional<std::string> scenario_;  ///< benchmark ID and origin of the scenario served
    using Routes = std::map<int, std::shared_ptr<const curvilinear::RouteReport>>;  ///< by problem
    std::vector<std::pair<curvilinear::RouteSettings, Routes>> routes_;  ///< per route settings
    std::optional<checks::RoadConfig> road_config_;
    std::optional<checks::DrivableArea> road_;
};

}  // namespace frenetix::planner
