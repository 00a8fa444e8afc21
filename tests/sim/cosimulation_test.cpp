// The co-simulation loop against a scripted traffic simulator (no SUMO): the traffic is recorded
// as the simulated scenario, and a non-finite number from the simulator ends the run with an
// error naming the vehicle, the executed states kept.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/sim/cosimulation.hpp>
#include <frenetix/sim/traffic_record.hpp>

#include "../support/test_support.hpp"
#include "sumo_fixture.hpp"

namespace frenetix::sim {
namespace {

/// One car in the left lane driving at 8 m/s; from step `broken_from` on its position is NaN.
class ScriptedTraffic : public TrafficSimulator {
  public:
    explicit ScriptedTraffic(int broken_from) : broken_from_(broken_from) {}
    void insert_ego(const EgoPose&, double, double) override {}
    void move_ego(const EgoPose&) override {}
    void step() override { ++steps_; }
    std::vector<VehicleState> vehicles() override {
        VehicleState v;
        v.id = "lead";
        v.center = {40.0 + 0.8 * steps_, 3.5};
        if (steps_ >= broken_from_)
            v.center.x = std::numeric_limits<double>::quiet_NaN();
        v.v = 8.0;
        v.length = 4.5;
        v.width = 1.8;
        v.vehicle_class = "passenger";
        return {v};
    }

  private:
    int broken_from_;
    int steps_ = 0;
};

planner::PlannerSetup setup() {
    return test::shipped_setup();
}

/// A car far ahead that leaves after step 2, then from step 3 on a car exactly where the ego is:
/// the second vehicle of the run is the first of the list when it hits.
class Rammer : public TrafficSimulator {
  public:
    void insert_ego(const EgoPose& e, double, double) override { ego_ = e; }
    void move_ego(const EgoPose& e) override { ego_ = e; }
    void step() override { ++steps_; }
    std::vector<VehicleState> vehicles() override {
        VehicleState v;
        v.v = 8.0;
        v.length = 4.5;
        v.width = 1.8;
        v.vehicle_class = "passenger";
        if (steps_ < 3) {
            v.id = "gone";
            v.center = {180.0, 3.5};
        } else {
            v.id = "hit";
            v.center = ego_.center;
            v.theta = ego_.theta;
        }
        return {v};
    }

  private:
    EgoPose ego_{};
    int steps_ = 0;
};

TEST(Cosimulation, RecordsTheTrafficItDroveAmong) {
    const auto scenario = test::straight_road_scenario(false);
    ScriptedTraffic traffic(std::numeric_limits<int>::max());
    const CosimResult r = cosimulate(scenario, traffic, setup(), SimulationConfig{});
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.run.status, planner::RunStatus::goal_reached) << r.run.message;
    ASSERT_TRUE(r.simulated.has_value());
    ASSERT_EQ(r.simulated->obstacles().size(), 1u);
    // Its initial state and one state per executed step.
    const auto& lead = r.simulated->obstacles()[0];
    EXPECT_EQ(lead.trajectory.size() + 1, r.run.states.size());
    EXPECT_DOUBLE_EQ(lead.trajectory.back().position.x,
                     40.0 + 0.8 * static_cast<double>(lead.trajectory.size()));
}

// The loop names a collision's obstacle by the simulated scenario's ID, the one `frenetix check`
// names (it used to count the vehicles of each step: here it said the first vehicle's ID).
TEST(Cosimulation, ACollisionNamesTheObstacleAsTheSimulatedScenarioHasIt) {
    const auto scenario = frenetix::test::straight_road_scenario(false);
    Rammer traffic;
    const CosimResult r = cosimulate(scenario, traffic, setup(), SimulationConfig{});
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.run.status, planner::RunStatus::collision) << r.run.message;
    ASSERT_TRUE(r.simulated.has_value());
    ASSERT_EQ(r.simulated->obstacles().size(), 2u);
    const int gone = r.simulated->obstacles()[0].id, hit = r.simulated->obstacles()[1].id;
    EXPECT_NE(gone, hit);
    EXPECT_NE(r.run.message.find("collision with obstacle " + std::to_string(hit) + " "),
              std::string::npos)
        << r.run.message << " (the recorded IDs: " << gone << ", " << hit << ")";
}

TEST(Cosimulation, ImplausibleNumbersFromTheSimulatorAreRefusedNamingTheVehicle) {
    // Each field NaN, infinite, or finite but absurd (a size whose box corners would overflow):
    // refused before any obstacle is built from it; plausible numbers pass.
    const VehicleState good{"car7", {120.0, -4.0}, 0.3, 12.0, 4.5, 1.8, "passenger"};
    EXPECT_NO_THROW(require_plausible({good}));
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    for (int f = 0; f < 6; ++f) {
        for (const double bad : {nan, inf, -inf, 1e300, 0.0, -1.0}) {
            VehicleState v = good;
            double* fields[] = {&v.center.x, &v.center.y, &v.theta, &v.v, &v.length, &v.width};
            *fields[f] = bad;
            const bool plausible = (bad == 0.0 || bad == -1.0) && f < 4;  // 0 or -1 m, rad, m/s
            if (plausible) {
                EXPECT_NO_THROW(require_plausible({good, v})) << f << " " << bad;
                continue;
            }
            try {
                require_plausible({good, v});
                ADD_FAILURE() << "accepted field " << f << " = " << bad;
            } catch (const SimulationError& e) {
                EXPECT_NE(std::string(e.what()).find("'car7'"), std::string::npos) << e.what();
            }
        }
    }
}

TEST(Cosimulation, ANonFiniteStateFromTheSimulatorEndsTheRunNamingTheVehicle) {
    const auto scenario = test::straight_road_scenario(false);
    ScriptedTraffic traffic(5);
    const CosimResult r = cosimulate(scenario, traffic, setup(), SimulationConfig{});
    EXPECT_NE(r.error.find("impossible state for vehicle 'lead'"), std::string::npos) << r.error;
    EXPECT_EQ(r.run.status, planner::RunStatus::aborted);
    EXPECT_EQ(r.run.states.size(), 6u);  // the initial state and the 5 steps executed before
    ASSERT_TRUE(r.simulated.has_value());
    for (const auto& st : r.simulated->obstacles()[0].trajectory)
        EXPECT_TRUE(std::isfinite(st.position.x));
    // Broken from the start: the initial state is kept and nothing is planned.
    ScriptedTraffic broken(0);
    const CosimResult b = cosimulate(scenario, broken, setup(), SimulationConfig{});
    EXPECT_NE(b.error.find("impossible state"), std::string::npos);
    EXPECT_EQ(b.run.states.size(), 1u);
}

}  // namespace
}  // namespace frenetix::sim

namespace frenetix::sim {
namespace {

/// Whether the ego drove through the box of the car standing at (60, 0).
bool drove_through_standing_car(const CosimResult& r) {
    for (const auto& st : r.run.states) {
        if (std::abs(st.x - 60.0) < 4.5 && std::abs(st.y) < 1.7)
            return true;
    }
    return false;
}

// A converted real map keeps what SUMO does not drive in its .cr.xml, replayed as recorded: the
// planner avoids it and the simulated scenario keeps it beside SUMO's traffic. Without the key
// the .cr.xml's obstacles are SUMO's snapshot, which the co-simulation leaves to SUMO.
TEST(Cosimulation, ObstaclesOfTheScenarioAreReplayedBesideTheTrafficWhenTheFolderSaysSo) {
    const auto scenario = test::straight_road_scenario(true);  // car 50 standing in lane 1
    SimulationConfig replay;
    replay.replay_obstacles = true;
    ScriptedTraffic traffic(std::numeric_limits<int>::max());
    const CosimResult r = cosimulate(scenario, traffic, setup(), replay);
    EXPECT_EQ(r.run.status, planner::RunStatus::goal_reached) << r.run.message;
    ASSERT_TRUE(r.simulated.has_value());
    ASSERT_EQ(r.simulated->obstacles().size(), 2u);
    EXPECT_EQ(r.simulated->obstacles()[0].id, 50);
    EXPECT_FALSE(drove_through_standing_car(r));

    ScriptedTraffic again(std::numeric_limits<int>::max());
    const CosimResult snapshot = cosimulate(scenario, again, setup(), SimulationConfig{});
    ASSERT_TRUE(snapshot.simulated.has_value());
    ASSERT_EQ(snapshot.simulated->obstacles().size(), 1u);
    EXPECT_NE(snapshot.simulated->obstacles()[0].id, 50);
    EXPECT_TRUE(drove_through_standing_car(snapshot)) << "the snapshot is not an obstacle";
}

/// From step `from` on, a car standing at x = 40 m in lane 1: SUMO's once it takes over.
class StandingFrom : public TrafficSimulator {
  public:
    explicit StandingFrom(int from) : from_(from) {}
    void insert_ego(const EgoPose&, double, double) override {}
    void move_ego(const EgoPose&) override {}
    void step() override { ++steps_; }
    std::vector<VehicleState> vehicles() override {
        if (steps_ < from_)
            return {};
        return {{"51", {40.0, 0.0}, 0.0, 0.0, 4.5, 1.8, "passenger"}};
    }

  private:
    int from_;
    int steps_ = 0;
};

// A vehicle replayed until step 20 and SUMO's from step 21 (a handover, standing 30 m ahead of
// the ego at 10 m/s): predicted on past its replay's end, the planner stops or passes in time;
// taken for gone after step 20, the ego reaches it when SUMO inserts it with 4.5 m left.
TEST(Cosimulation, AHandedOverVehicleIsPredictedPastItsReplaysEnd) {
    auto d = test::straight_road_scenario(false).data();
    std::vector<scenario::State> states;
    for (int k = 0; k <= 20; ++k)
        states.push_back(scenario::exact_state({40.0, 0.0}, 0.0, 0.0, k));
    d.obstacles.push_back(scenario::rectangle_obstacle(51, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, 4.5, 1.8,
                                                       std::move(states)));
    const auto scenario = scenario::Scenario::create(std::move(d));
    SimulationConfig config;
    config.replay_obstacles = true;
    config.handed_over = {51};
    StandingFrom traffic(21);
    const CosimResult r = cosimulate(scenario, traffic, setup(), config);
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.run.status, planner::RunStatus::goal_reached) << r.run.message;

    config.handed_over.clear();
    StandingFrom again(21);
    const CosimResult blind = cosimulate(scenario, again, setup(), config);
    EXPECT_EQ(blind.run.status, planner::RunStatus::collision) << blind.run.message;
}

}  // namespace
}  // namespace frenetix::sim
