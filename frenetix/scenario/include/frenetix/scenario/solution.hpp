#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace frenetix::scenario {

enum class VehicleModel { PM, ST, KS, MB, KST };
enum class CostFunction { JB1, SA1, WX1, SM1, SM2, SM3, MW1, TR1 };

[[nodiscard]] std::string_view to_string(VehicleModel m);
[[nodiscard]] std::string_view to_string(CostFunction c);
[[nodiscard]] std::optional<VehicleModel> vehicle_model_from(std::string_view text);
[[nodiscard]] std::optional<CostFunction> cost_function_from(std::string_view text);

/// One state of a solution trajectory. Which fields a model needs: PM x, y, velocity, velocityY;
/// KS x, y, steeringAngle, velocity, orientation; ST adds yawRate and slipAngle; KST adds
/// hitchAngle. x and y are the vehicle centre (CommonRoad's convention for solutions).
struct SolutionState {
    int time = 0;
    double x = 0.0;
    double y = 0.0;
    double orientation = 0.0;
    double velocity = 0.0;
    double steering_angle = 0.0;
    double velocity_y = 0.0;
    double yaw_rate = 0.0;
    double slip_angle = 0.0;
    double hitch_angle = 0.0;
    friend bool operator==(const SolutionState&, const SolutionState&) = default;
};

/// The name of the first NaN or infinite value of a state ("x", "velocity", ...), nullptr when
/// every value is finite. The checks name it when they fail such a state.
[[nodiscard]] inline const char* non_finite_field(const SolutionState& s) {
    const std::pair<const char*, double> fields[] = {{"x", s.x},
                                                     {"y", s.y},
                                                     {"orientation", s.orientation},
                                                     {"velocity", s.velocity},
                                                     {"steering_angle", s.steering_angle},
                                                     {"velocity_y", s.velocity_y},
                                                     {"yaw_rate", s.yaw_rate},
                                                     {"slip_angle", s.slip_angle},
                                                     {"hitch_angle", s.hitch_angle}};
    for (const auto& [name, value] : fields) {
        if (!std::isfinite(value))
            return name;
    }
    return nullptr;
}

/// One input of an input-vector solution (constant over a step).
struct SolutionInput {
    int time = 0;
    double acceleration = 0.0;
    double steering_angle_speed = 0.0;
    friend bool operator==(const SolutionInput&, const SolutionInput&) = default;
};

/// The answer to one planning problem: states (a trajectory) or inputs (an input vector).
struct PlanningProblemSolution {
    int planning_problem_id = 0;
    VehicleModel vehicle_model = VehicleModel::KS;
    int vehicle_type = 1;  ///< 1 Ford Escort, 2 BMW 320i, 3 VW Vanagon, 4 truck (KST)
    CostFunction cost_function = CostFunction::TR1;
    bool is_input_vector = false;
    std::vector<SolutionState> states;
    std::vector<SolutionInput> inputs;
    friend bool operator==(const PlanningProblemSolution&,
                           const PlanningProblemSolution&) = default;
};

struct Solution {
    std::string scenario_id;
    std::string version = "2020a";
    std::string date;  ///< "%Y-%m-%dT%H:%M:%S"; filled with the current time when written empty
    std::optional<double> computation_time;
    std::optional<std::string> processor_name;
    std::vector<PlanningProblemSolution> problems;

    /// `KS1:TR1:<scenario>:2020a`, or `[KS1,KS2]:[TR1,TR1]:<scenario>:2020a` for several problems.
    [[nodiscard]] std::string benchmark_id() const;
    /// `solution_<benchmark_id>.xml`.
    [[nodiscard]] std::string file_name() const;
    friend bool operator==(const Solution&, const Solution&) = default;
};

/// Serialises a solution as CommonRoad solution XML. Throws std::invalid_argument for a solution
/// that cannot be written (no problems, MB model, non-finite values, model fields missing).
[[nodiscard]] std::string solution_to_xml_string(const Solution& solution);

/// Writes the solution atomically to `file`.
void write_solution(const Solution& solution, const std::filesystem::path& file);

/// Reads a solution file; throws frenetix::ScenarioError naming file, line and element.
[[nodiscard]] Solution read_solution(const std::filesystem::path& file);
[[nodiscard]] Solution read_solution_from_string(std::string_view xml,
                                                 const std::string& origin = "<string>");

}  // namespace frenetix::scenario
