#include "fuzz_bodies.hpp"

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include <frenetix/checks/collision.hpp>
#include <frenetix/checks/road.hpp>
#include <frenetix/common/config.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/settings.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/scenario_error.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#ifdef FRENETIX_FUZZ_WITH_SIM
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/traffic_record.hpp>
#endif

namespace frenetix::fuzz {

namespace {

std::string text_of(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// Runs a YAML loader on the bytes; its documented answer to bad input is ConfigError.
template <class Load>
int config_body(const std::uint8_t* data, std::size_t size, Load&& load) {
    try {
        load(ConfigNode::load_text(text_of(data, size), "fuzz.yaml"));
    } catch (const ConfigError&) {
    }
    return 0;
}

/// Reads doubles from the bytes, 8 at a time (zero once they run out).
class Numbers {
  public:
    Numbers(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    double next() {
        std::array<std::uint8_t, 8> b{};
        for (auto& x : b)
            x = at_ < size_ ? data_[at_++] : 0;
        double v = 0.0;
        std::memcpy(&v, b.data(), sizeof v);
        return v;
    }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    [[nodiscard]] bool done() const { return at_ >= size_; }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

}  // namespace

int scenario_reader(const std::uint8_t* data, std::size_t size) {
    try {
        const scenario::Scenario s =
            scenario::read_scenario_from_string(text_of(data, size), "fuzz.xml");
        // What every command does next with a scenario it has read: its obstacles' occupancy
        // over its first steps.
        (void)prediction::Occupancy::build(s, 0, 5, prediction::PredictionConfig{});
    } catch (const ScenarioError&) {
    }
    return 0;
}

int solution_reader(const std::uint8_t* data, std::size_t size) {
    try {
        const scenario::Solution sol =
            scenario::read_solution_from_string(text_of(data, size), "fuzz.xml");
        (void)sol.benchmark_id();
        (void)sol.file_name();
    } catch (const ScenarioError&) {
    }
    return 0;
}

int planner_config(const std::uint8_t* data, std::size_t size) {
    return config_body(data, size,
                       [](ConfigNode n) { (void)planner::planner_settings_from(std::move(n)); });
}

int route_config(const std::uint8_t* data, std::size_t size) {
    return config_body(data, size,
                       [](ConfigNode n) { (void)curvilinear::route_settings_from(std::move(n)); });
}

int checker_config(const std::uint8_t* data, std::size_t size) {
    // As load_plan_config reads checker.yaml.
    return config_body(data, size, [](ConfigNode root) {
        (void)costs::Tr1Weights::from_config(root.child("tr1"));
        (void)checks::RoadConfig::from_config(root.child("road"));
        root.finish();
    });
}

int vehicle_config(const std::uint8_t* data, std::size_t size) {
    return config_body(data, size,
                       [](ConfigNode n) { (void)VehicleParameters::from_config(std::move(n)); });
}

int simulation_config(const std::uint8_t* data, std::size_t size) {
#ifdef FRENETIX_FUZZ_WITH_SIM
    return config_body(data, size, [](ConfigNode n) {
        (void)sim::simulation_config_from(std::move(n), "simulation_config.yaml");
    });
#else
    (void)data, (void)size;
    return 0;
#endif
}

int traci_vehicles(const std::uint8_t* data, std::size_t size) {
#ifdef FRENETIX_FUZZ_WITH_SIM
    // The numbers the co-simulation takes from SUMO each step (centre, heading, speed, size and
    // class per vehicle), through the same checks and conversions into the world the planner
    // checks an ego path against.
    static const char* const kClasses[] = {"passenger",  "truck",      "bus", "bicycle",
                                           "pedestrian", "motorcycle", ""};
    Numbers in(data, size);
    sim::TrafficRecorder recorder(1000);
    std::vector<sim::VehicleState> vehicles;
    int step = 0;
    try {
        while (!in.done() && step < 50) {
            vehicles.clear();
            const int n = in.byte() % 6;
            for (int k = 0; k < n; ++k) {
                sim::VehicleState v;
                v.id = "v" + std::to_string(in.byte() % 8);
                v.center = {in.next(), in.next()};
                v.theta = in.next();
                v.v = in.next();
                v.length = in.next();
                v.width = in.next();
                v.vehicle_class = kClasses[in.byte() % 7];
                vehicles.push_back(v);
            }
            sim::require_plausible(vehicles);
            recorder.record(step, vehicles);
            std::vector<scenario::Obstacle> now;
            int id = 1;
            for (const auto& v : vehicles)
                now.push_back(sim::traffic_obstacle(v, id++, step));
            const auto world = prediction::Occupancy::build(now, 0.1, step, 10, {});
            const std::vector<double> x{0.0, 1.0, 2.0}, y{0.0, 0.0, 0.0}, th{0.0, 0.0, 0.0};
            (void)checks::first_collision(world, step, x, y, th, {4.5, 1.8, 0.0});
            ++step;
        }
        (void)prediction::Occupancy::build(recorder.obstacles(), 0.1, 0, step + 1, {});
    } catch (const sim::SimulationError&) {
    }
#else
    (void)data, (void)size;
#endif
    return 0;
}

std::span<const Target> targets() {
    static const Target all[] = {
        {"scenario_reader", scenario_reader},     {"solution_reader", solution_reader},
        {"planner_config", planner_config},       {"route_config", route_config},
        {"checker_config", checker_config},       {"vehicle_config", vehicle_config},
        {"simulation_config", simulation_config}, {"traci_vehicles", traci_vehicles}};
    return all;
}

}  // namespace frenetix::fuzz
