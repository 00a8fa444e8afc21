#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <frenetix/scenario/enums.hpp>
#include <frenetix/scenario/lanelet.hpp>
#include <frenetix/scenario/obstacle.hpp>
#include <frenetix/scenario/planning_problem.hpp>
#include <frenetix/scenario/traffic.hpp>

namespace frenetix::scenario {

struct GeoTransformation {
    std::string geo_reference;
    std::optional<double> x_translation;
    std::optional<double> y_translation;
    std::optional<double> z_rotation;
    std::optional<double> scaling;
    friend bool operator==(const GeoTransformation&, const GeoTransformation&) = default;
};

/// 2020a `<environment>`; values kept as written (time, timeOfDay, weather, underground).
struct Environment {
    std::string time;
    std::string time_of_day;
    std::string weather;
    std::string underground;
    friend bool operator==(const Environment&, const Environment&) = default;
};

struct Location {
    int geo_name_id = -999;
    double gps_latitude = 999.0;
    double gps_longitude = 999.0;
    std::optional<GeoTransformation> geo_transformation;
    std::optional<Environment> environment;
    friend bool operator==(const Location&, const Location&) = default;
};

struct ScenarioMetadata {
    std::string benchmark_id;
    FormatVersion format_version = FormatVersion::v2020a;
    double dt = 0.1;  ///< timeStepSize, seconds
    std::string date;
    std::string author;
    std::string affiliation;
    std::string source;
    std::vector<std::string> tags;
    std::optional<Location> location;  ///< 2020a only
    friend bool operator==(const ScenarioMetadata&, const ScenarioMetadata&) = default;
};

/// The plain contents of a scenario, in file order. Build one of these (reader, tests, the embedded
/// default scenario) and hand it to Scenario::create, which validates it.
struct ScenarioData {
    ScenarioMetadata meta;
    std::vector<Lanelet> lanelets;
    std::vector<TrafficSign> traffic_signs;
    std::vector<TrafficLight> traffic_lights;
    std::vector<Intersection> intersections;
    std::vector<Obstacle> obstacles;  ///< every role, in file order
    std::vector<PlanningProblem> planning_problems;
    friend bool operator==(const ScenarioData&, const ScenarioData&) = default;
};

/// Parsed pieces of a benchmark ID `[C-]CCC_Map-Id[_Config[_P-Pred]]`.
struct BenchmarkId {
    bool cooperative = false;
    std::string country;   ///< e.g. "DEU"; "ZAM" for synthetic maps
    std::string map_name;  ///< e.g. "Frankfurt"
    std::string map_id;
    std::optional<std::string> configuration_id;
    std::optional<char> prediction_type;  ///< 'T', 'S', 'P' or 'I'
    std::optional<std::string> prediction_id;
};
/// nullopt when the text does not follow the pattern.
[[nodiscard]] std::optional<BenchmarkId> parse_benchmark_id(std::string_view text);

/// A validated, immutable scenario. Copies are cheap (shared, read-only contents) and safe to use
/// from many threads.
class Scenario {
  public:
    /// Validates `data` (unique IDs, resolvable references, well-formed geometry, consistent
    /// obstacles) and computes lanelet centre lines. Throws ScenarioError naming the element.
    /// `origin` names the source in error messages (a file path, or "<memory>").
    /// `warnings` are what a reader repaired on the way in (kept for the user to see).
    [[nodiscard]] static Scenario create(ScenarioData data, std::string origin = "<memory>",
                                         std::vector<std::string> warnings = {});

    [[nodiscard]] const ScenarioData& data() const { return impl_->data; }
    [[nodiscard]] const ScenarioMetadata& meta() const { return impl_->data.meta; }
    [[nodiscard]] const std::string& origin() const { return impl_->origin; }
    [[nodiscard]] double dt() const { return impl_->data.meta.dt; }
    /// Input quirks the reader accepted and repaired, each naming file, line and element.
    [[nodiscard]] const std::vector<std::string>& warnings() const { return impl_->warnings; }

    [[nodiscard]] std::span<const Lanelet> lanelets() const { return impl_->data.lanelets; }
    [[nodiscard]] std::span<const Obstacle> obstacles() const { return impl_->data.obstacles; }
    [[nodiscard]] std::span<const PlanningProblem> planning_problems() const {
        return impl_->data.planning_problems;
    }

    /// nullptr when no element of that kind has the ID.
    [[nodiscard]] const Lanelet* find_lanelet(int id) const;
    [[nodiscard]] const Obstacle* find_obstacle(int id) const;
    [[nodiscard]] const TrafficSign* find_traffic_sign(int id) const;
    [[nodiscard]] const TrafficLight* find_traffic_light(int id) const;
    [[nodiscard]] const PlanningProblem* find_planning_problem(int id) const;

    [[nodiscard]] std::size_t count(ObstacleRole role) const;

    /// The speed limit of a lanelet in m/s: the minimum over its 2018b `<speedLimit>` and every
    /// referenced max-speed sign (code by country: 274 everywhere, R2-1 USA, r301 ESP, 3.24 RUS,
    /// R15 ARG). nullopt when the lanelet has none.
    [[nodiscard]] std::optional<double> speed_limit(int lanelet_id) const;

    /// The largest ID in use (for creating new elements in the shared ID space).
    [[nodiscard]] int max_id() const { return impl_->max_id; }

  private:
    struct Impl {
        ScenarioData data;
        std::string origin;
        std::vector<std::string> warnings;
        int max_id = 0;
        // (id, index) sorted by id: binary search, no hashing, deterministic.
        std::vector<std::pair<int, std::size_t>> lanelet_index;
        std::vector<std::pair<int, std::size_t>> obstacle_index;
        std::vector<std::pair<int, std::size_t>> sign_index;
        std::vector<std::pair<int, std::size_t>> light_index;
        std::vector<std::pair<int, std::size_t>> problem_index;
    };
    explicit Scenario(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
    std::shared_ptr<const Impl> impl_;
};

/// A validation finding: which element (kind and ID) and what is wrong with it.
struct ValidationProblem {
    std::string element;  ///< XML element name, e.g. "lanelet"
    int id = 0;
    std::string message;
};

/// Every rule Scenario::create enforces, as data, so the XML reader can attach line numbers.
[[nodiscard]] std::vector<ValidationProblem> validate(const ScenarioData& data);

}  // namespace frenetix::scenario
