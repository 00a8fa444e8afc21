// Random traffic on a converted map: arrivals on every entry edge at the drawn density, routes
// along the network's connections, the presimulation as long as the traffic takes to reach the
// ego, the ego's entry cleared, and the folder passing its checks with the same files twice.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/scenario/xml_writer.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/map_network.hpp>
#include <frenetix/sim/random_traffic.hpp>
#include <frenetix/sim/real_map.hpp>

#include "../support/test_support.hpp"
#include "map_fixtures.hpp"
#include "replay_faults.hpp"

namespace frenetix::sim {
namespace {

namespace fs = std::filesystem;
using test_maps::t_junction;

constexpr double kDt = 0.1;
const EgoEntry kEgo{{10.0, 3.5}, 0.0, 8.0};  // the T junction's planning problem

TEST(RandomTraffic, ArrivalsEnterAtTheEntryAtTheDrawnDensityAndFollowTheConnections) {
    const MapNetwork n = plan_network(t_junction());
    const RandomTraffic t = draw_random_traffic(n, 11, 20000, kDt);
    EXPECT_EQ(t.entries, (std::vector<std::string>{"1"}));  // 6 and 8 are successors
    EXPECT_GE(t.density_per_km, 8.0);
    EXPECT_LT(t.density_per_km, 20.0);
    // Poisson arrivals: two lanes at density x 80 % of 50 km/h, within four standard deviations.
    const double duration = (t.presimulation_steps + 20000) * kDt;
    const double expected = 2.0 * t.density_per_km / 1000.0 * 0.8 * (50.0 / 3.6) * duration;
    EXPECT_NEAR(static_cast<double>(t.departures.size()), expected, 4.0 * std::sqrt(expected));
    std::map<std::vector<std::string>, int> routes;
    int trucks = 0;
    double last = 0.0;
    for (const auto& d : t.departures) {
        EXPECT_GE(d.time, last);
        EXPECT_LT(d.time, duration);
        last = d.time;
        ++routes[d.route];
        trucks += d.truck ? 1 : 0;
    }
    // Straight on or the left turn, the only two ways through the junction, both drawn.
    ASSERT_EQ(routes.size(), 2U);
    EXPECT_GT((routes[{"1", "6"}]), 0);
    EXPECT_GT((routes[{"1", "8"}]), 0);
    const double share = static_cast<double>(trucks) / static_cast<double>(t.departures.size());
    EXPECT_NEAR(share, 0.1, 0.03);
}

TEST(RandomTraffic, TheSameSeedDrawsTheSameTrafficAndAnotherSeedOther) {
    const MapNetwork n = plan_network(t_junction());
    const auto a = random_routes_xml(draw_random_traffic(n, 5, 200, kDt));
    EXPECT_EQ(a, random_routes_xml(draw_random_traffic(n, 5, 200, kDt)));
    EXPECT_NE(a, random_routes_xml(draw_random_traffic(n, 6, 200, kDt)));
    EXPECT_NE(a.find("<vType id=\"car\""), std::string::npos);
    EXPECT_NE(a.find("<route edges=\"1 "), std::string::npos);
}

TEST(RandomTraffic, ThePresimulationLastsWhatTrafficTakesToReachEveryEdgesEnd) {
    // The farthest end is edge 6's: 90 m of edge 1, the 20 m straight through the junction and
    // 90 m of edge 6 at 50 km/h, 14.4 s; the left turn's end (90 + 15.7 + 86.5 m) is nearer.
    // ceil(1.2 x 14.4 s / 0.1 s) = 173 steps, plus 50.
    EXPECT_EQ(draw_random_traffic(plan_network(t_junction()), 1, 100, kDt).presimulation_steps,
              223);
    // At half the speed twice as long: ceil(1.2 x 28.8 / 0.1) = 346, plus 50.
    SpeedDefaults slow;
    slow.urban_mps = 25.0 / 3.6;
    const MapNetwork n = plan_network(t_junction(), {}, slow);
    EXPECT_EQ(draw_random_traffic(n, 1, 100, kDt).presimulation_steps, 396);
}

TEST(RandomTraffic, VehiclesInTheEgosWayAreThoseItCouldNotAvoidOrTheyCouldNotBrakeFor) {
    // The ego at the origin heading east (SUMO's angle 90: clockwise from north); a vehicle's
    // pose is its front, its centre 2.3 m behind.
    const EgoEntry ego{{0.0, 0.0}, 0.0, 8.0};
    const std::vector<FcdPose> vs = {
        {"behind", {-12.0, 0.0}, 90.0, 5.0},        // centre 14.3 m behind, within 2.5+10+8
        {"far_behind", {-30.0, 0.0}, 90.0, 5.0},    // 32.3 m behind, beyond 20.5
        {"fast_behind", {-30.0, 0.0}, 90.0, 20.0},  // beyond 20.5 but within 2.5+40+8
        {"ahead", {20.0, 3.5}, 90.0, 10.0},         // 17.7 m ahead in the next lane
        {"far_ahead", {30.0, 0.0}, 90.0, 10.0},     // 27.7 m ahead: beyond 22.5
        {"oncoming", {10.0, -3.5}, 270.0, 10.0},    // opposite way, 12.8 m off: not in the way
        {"crossing", {2.0, -1.5}, 0.0, 3.0},        // northbound, centre 4.3 m from the ego
        {"beside", {10.0, 6.0}, 90.0, 8.0},         // 6 m across: another lane than the next
        // Standing 25 m ahead, turned away: the ego at 8 m/s passes it 1.3 m off after 3 s.
        {"standing", {25.0, 1.0}, 0.0, 0.0},
        // Northbound at 8 m/s from 24 m south of the ego's path at x = 24: both there at 3 s.
        {"meets", {24.0, -21.7}, 0.0, 8.0},
        // The same 6 m further east: it crosses the path at 3 s, 6 m ahead of the ego.
        {"crosses_ahead", {30.0, -21.7}, 0.0, 8.0}};
    EXPECT_EQ(in_the_ego_way(ego, vs), (std::vector<std::string>{"behind", "fast_behind", "ahead",
                                                                 "crossing", "standing", "meets"}));
}

// With its path the ego turns: a car standing in the lane it turns into, 4 m left of where it
// would drive straight on, is in its way only when the clearing follows the path.
TEST(RandomTraffic, AVehicleWhereTheEgoTurnsIsInItsWayAlongItsPath) {
    EgoEntry ego{{0.0, 0.0}, 0.0, 8.0};
    // 10 m east, then a left turn of radius 10 m about (10, 10).
    ego.path = {{-5.0, 0.0}, {10.0, 0.0}};
    for (int i = 1; i <= 18; ++i) {
        const double phi = i * 5.0 * kPi / 180.0;
        ego.path.push_back({10.0 + 10.0 * std::sin(phi), 10.0 - 10.0 * std::cos(phi)});
    }
    // Standing headed north at (20, 8), its front 2.3 m ahead: on the arc after 24 m (3 s).
    const std::vector<FcdPose> vs = {{"in_the_turn", {20.0, 10.3}, 0.0, 0.0}};
    EXPECT_EQ(in_the_ego_way(ego, vs), (std::vector<std::string>{"in_the_turn"}));
    ego.path.clear();
    EXPECT_TRUE(in_the_ego_way(ego, vs).empty()) << "straight on it passes 8 m to its right";
}

// After the ego enters (SUMO time 10 s), east at 10 m/s from the origin: the vehicles whose
// bodies SUMO drives into its body (0.5 m around it) from beside or behind in the next 3 s.
TEST(RandomTraffic, VehiclesDrivingIntoTheEgoFromBesideOrBehindAfterItEnters) {
    const EgoEntry ego{{0.0, 0.0}, 0.0, 10.0};
    // A pose from a car's centre and heading (degrees, counter-clockwise from east).
    auto pose = [](const std::string& id, Vec2 centre, double heading_deg, double length) {
        const double h = heading_deg * kPi / 180.0;
        return FcdPose{id, centre + 0.5 * length * Vec2{std::cos(h), std::sin(h)},
                       90.0 - heading_deg, 10.0};
    };
    const std::vector<FcdStep> steps = {
        // At the entry itself: in_the_ego_way's to judge.
        {10.0, {pose("at_entry", {0.0, 0.0}, 0.0, 5.0)}},
        // At 1 s (ego at x = 10): merging at -20 degrees, its right front corner 0.4 m left of
        // the ego's centre line; a neighbour 3.5 m left (its side 2.5 m off, the ego's margin
        // 1.35 m); a leader overlapping the ego's front, its centre 3 m ahead (past the front).
        {11.0,
         {pose("merging", {9.0, 2.2}, -20.0, 5.0), pose("neighbour", {10.0, 3.5}, 0.0, 5.0),
          pose("leader", {13.0, 0.0}, 0.0, 5.0)}},
        // At 2 s (ego at x = 20): from behind, its front 1.9 m into the ego's rear margin; a
        // truck 2.6 m to the right reaches into the margin (1.3 m wide half), a car there not.
        {12.0,
         {pose("rear", {15.6, 0.0}, 0.0, 5.0), pose("truck", {20.0, -2.6}, 0.0, 7.5),
          pose("car", {20.0, 2.6}, 0.0, 5.0)}},
        // Past the 3 s horizon.
        {13.5, {pose("late", {35.0, 0.0}, 0.0, 5.0)}}};
    EXPECT_EQ(driving_into_the_ego(ego, steps, 10.0, {"truck"}),
              (std::vector<std::string>{"merging", "rear", "truck"}));
    EXPECT_EQ(driving_into_the_ego(ego, steps, 10.0, {}),
              (std::vector<std::string>{"merging", "rear"}));
    // Along a path the ego's body follows it: north from the origin, nothing is in its way.
    EgoEntry north = ego;
    north.path = {{0.0, -5.0}, {0.0, 100.0}};
    EXPECT_TRUE(driving_into_the_ego(north, steps, 10.0, {"truck"}).empty());
}

class RandomMapFolderTest : public ::testing::Test {
  protected:
    test::TempDir dir;
};

/// SUMO run over the folder's presimulation, the vehicles at its end.
std::vector<FcdPose> at_presimulation_end(const RealMapFolder& f, const fs::path& fcd) {
    const auto r = test::run_command("sumo -c '" + (f.folder / (f.id + ".sumo.cfg")).string() +
                                     "' --end " + std::to_string(f.presimulation_steps * kDt) +
                                     " --fcd-output '" + fcd.string() + "' --seed " +
                                     std::to_string(f.sumo_seed) + " --no-step-log true");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return last_fcd_poses(fcd);
}

// What a replay's outputs say went wrong: colliders (not their victims) and teleported
// vehicles, as SUMO 1.15 writes them.
TEST(RandomTraffic, TheVehiclesThatCrashAreTheCollidersAndTheTeleported) {
    const std::string collisions =
        "<?xml version=\"1.0\"?>\n<collisions>\n"
        "    <collision time=\"29.40\" type=\"junction\" lane=\":n0_5_0\" pos=\"13.19\" "
        "collider=\"8\" victim=\"6\" colliderType=\"car\" victimType=\"truck\"/>\n"
        "    <collision time=\"29.50\" type=\"junction\" lane=\":n0_5_0\" pos=\"13.19\" "
        "collider=\"8\" victim=\"6\"/>\n"
        "    <collision time=\"31.00\" type=\"collision\" lane=\"3_0\" collider=\"r12\" "
        "victim=\"8\"/>\n</collisions>\n";
    const std::string log =
        "Warning: Teleporting vehicle 'r40'; waited too long (yield), lane=':n3_2_0', "
        "time=88.00.\nWarning: Vehicle 'r40' ends teleporting on edge '7', time=88.00.\n"
        "Warning: Teleporting vehicle 'r41'; waited too long (jam), lane='5_0', time=90.00.\n";
    EXPECT_EQ(crashing_vehicles(collisions, log),
              (std::set<std::string>{"8", "r12", "r40", "r41"}));
    EXPECT_EQ(crashing_vehicles(collisions, ""), (std::set<std::string>{"8", "r12"}));
    EXPECT_TRUE(crashing_vehicles("", "").empty());
    EXPECT_TRUE(crashing_vehicles("<collisions", "Teleporting vehicle 'cut").empty());
}

TEST_F(RandomMapFolderTest, TheTJunctionWithRandomTrafficPassesItsChecksWithTheEgosEntryClear) {
    std::size_t cleared = 0;
    for (const std::uint64_t seed : {1U, 2U, 3U}) {
        RealMapOptions o;
        o.traffic = MapTraffic::random;
        o.seed = seed;
        const fs::path out = dir.path() / std::to_string(seed);
        const RealMapFolder f = write_real_map(t_junction(), out, o);
        const RealMapCheck c = check_real_map(f);
        std::string problems;
        for (const auto& p : c.problems)
            problems += p + "\n";
        EXPECT_TRUE(c.ok) << "seed " << seed << ":\n" << problems;
        EXPECT_GT(c.inserted, 0);
        EXPECT_EQ(c.teleports, 0);
        EXPECT_EQ(c.collisions, 0);
        EXPECT_EQ(c.vehicles, 0);  // no recorded vehicle to place
        EXPECT_TRUE(in_the_ego_way(kEgo, at_presimulation_end(f, out / "fcd.xml")).empty())
            << "seed " << seed;
        cleared += f.random.cleared.size();
        EXPECT_TRUE(f.random.crashed.empty()) << "a T junction's traffic crashes nowhere";
        // No obstacle of the recording stays: SUMO's vehicles would drive through it.
        const auto in = load_interactive(f.folder);
        EXPECT_TRUE(in.scenario.obstacles().empty());
        EXPECT_FALSE(in.config.replay_obstacles);
        EXPECT_EQ(in.config.presimulation_steps, 223);
        EXPECT_EQ(in.config.random_seed, static_cast<int>(seed));
        // The same options, the same files.
        const RealMapFolder again = write_real_map(t_junction(), out / "again", o);
        for (const auto& e : fs::directory_iterator(f.folder)) {
            EXPECT_EQ(test::read_text(e.path()),
                      test::read_text(again.folder / e.path().filename()))
                << e.path().filename();
        }
    }
    EXPECT_GT(cleared, 0U) << "no seed put a vehicle in the ego's way: the clearing is untested";
}

// The command line: --traffic random with --seed writes a folder that passes its checks and
// co-simulates to its last step; a seed for recorded traffic is bad usage.
TEST_F(RandomMapFolderTest, MakeInteractiveWritesRandomTrafficThatSimulateRuns) {
    const fs::path file = dir.path() / "t_junction.xml";
    scenario::write_scenario(t_junction(), file);
    const std::string cli = std::string(FRENETIX_CLI_PATH) + " make-interactive --from '" +
                            file.string() + "' --out '" + (dir.path() / "out").string() + "'";
    const auto made = test::run_command(cli + " --traffic random --seed 4");
    EXPECT_EQ(made.exit_code, 0) << made.out << made.err;
    EXPECT_NE(made.out.find("\"ok\": true, \"traffic\": \"random\", \"seed\": 4"),
              std::string::npos)
        << made.out;
    EXPECT_NE(made.out.find("\"entries\": [\"1\"]"), std::string::npos) << made.out;
    const auto bad = test::run_command(cli + " --seed 4");
    EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
    EXPECT_NE(bad.err.find("--seed: recorded traffic draws nothing"), std::string::npos) << bad.err;
    const auto sim = test::run_command(std::string(FRENETIX_CLI_PATH) + " simulate '" +
                                       (dir.path() / "out" / "ZAM_RealMapTest-1_1_I-1").string() +
                                       "' --out '" + (dir.path() / "sim").string() + "'");
    // It runs to its end with SUMO (exit 0 valid, 1 not: here the left turn through the random
    // traffic misses the goal window) and writes the simulated scenario.
    EXPECT_TRUE(sim.exit_code == 0 || sim.exit_code == 1) << sim.out << sim.err;
    EXPECT_NE(sim.out.find("\"steps\": 150"), std::string::npos) << sim.out << sim.err;
    EXPECT_TRUE(fs::exists(dir.path() / "sim" / "ZAM_RealMapTest-1_1_I-1_simulated.xml"));
}

}  // namespace
}  // namespace frenetix::sim
