// Interactive scenarios with the real SUMO: conversions, the fixture co-simulated end to end, the
// traffic reacting to the ego, and every fault ending cleanly (no SUMO process left behind).
#include <cerrno>
#include <cmath>
#include <fstream>

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/config.hpp>
#include <frenetix/common/spawn.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/sim/cosimulation.hpp>
#include <frenetix/sim/interactive_scenario.hpp>
#include <frenetix/sim/sumo_simulator.hpp>

#include "../support/test_support.hpp"
#include "sumo_fixture.hpp"

namespace frenetix::sim {
namespace {

const std::string kExe = FRENETIX_CLI_PATH;
const std::string kConfigs = FRENETIX_TEST_CONFIG_DIR;

bool process_alive(pid_t pid) {
    return pid > 0 && (::kill(pid, 0) == 0 || errno != ESRCH);
}

/// No sumo process listening on `port` remains (the command line names the port).
bool sumo_gone(int port) {
    return test::run_command("pgrep -f -- '--remote-port " + std::to_string(port) + "( |$)'")
               .exit_code != 0;
}

planner::PlannerSetup setup() {
    return test::shipped_setup();
}

SumoOptions options_for(const InteractiveScenario& is, const std::filesystem::path& log) {
    SumoOptions o;
    o.config = is.sumo_config;
    o.seed = is.config.random_seed;
    o.dt = is.config.dt;
    o.presimulation_steps = is.config.presimulation_steps;
    o.log = log;
    return o;
}

TEST(SumoConversion, FrontBumperAndHeading) {
    EXPECT_NEAR(sumo_angle_to_theta(0.0), kPi / 2, 1e-12);  // north
    EXPECT_NEAR(sumo_angle_to_theta(90.0), 0.0, 1e-12);     // east
    EXPECT_NEAR(sumo_angle_to_theta(180.0), -kPi / 2, 1e-12);
    EXPECT_NEAR(sumo_angle_to_theta(270.0), kPi, 1e-12);  // (-pi, pi]
    EXPECT_NEAR(theta_to_sumo_angle(0.0), 90.0, 1e-12);
    for (double t : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1})
        EXPECT_NEAR(sumo_angle_to_theta(theta_to_sumo_angle(t)), t, 1e-12);
    const Vec2 f = centre_to_sumo_front({10.0, 5.0}, kPi / 2, 4.0);
    EXPECT_NEAR(f.x, 10.0, 1e-12);
    EXPECT_NEAR(f.y, 7.0, 1e-12);
    const Vec2 c = sumo_front_to_centre(f, kPi / 2, 4.0);
    EXPECT_NEAR(c.y, 5.0, 1e-12);
}

TEST(InteractiveScenario, LoadsTheFolderAndNamesWhatIsMissing) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    const auto is = load_interactive(folder);
    EXPECT_EQ(is.config.presimulation_steps, 40);
    EXPECT_EQ(is.config.simulation_steps, 200);
    EXPECT_DOUBLE_EQ(is.config.ego_length, 4.5);
    EXPECT_EQ(is.scenario.meta().benchmark_id, "ZAM_SumoFixture-1_1_I-1");
    std::filesystem::remove(folder / "simulation_config.yaml");
    try {
        (void)load_interactive(folder);
        FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("simulation_config.yaml"), std::string::npos);
    }
    // Read by the strict config reader: the error names the file and the key.
    std::ofstream(folder / "simulation_config.yaml") << "dt: 0.1\npresimulation_steps: 3\n";
    try {
        (void)load_interactive(folder);
        FAIL() << "no error";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("simulation_config.yaml: simulation_steps"),
                  std::string::npos)
            << e.what();
    }
}

// The co-simulation on the project's own fixture: the solution is valid by `frenetix check`
// against the simulated scenario the command wrote.
TEST(InteractiveScenario, HandedOverObstaclesAreReadAsWholeIdsAndAnythingElseFails) {
    const std::string base =
        "dt: 0.1\npresimulation_steps: 1\nsimulation_steps: 50\nrandom_seed: 0\n"
        "ego_veh_length: 4.5\nego_veh_width: 1.6\n";
    auto load = [&](const std::string& extra) {
        return simulation_config_from(ConfigNode::load_text(base + extra, "sc.yaml"), "sc.yaml");
    };
    EXPECT_TRUE(load("").handed_over.empty());
    EXPECT_EQ(load("handed_over: [55, 7]\n").handed_over, (std::vector<int>{55, 7}));
    EXPECT_THROW((void)load("handed_over: [5.5]\n"), ConfigError);
    EXPECT_THROW((void)load("handed_over: [x]\n"), ConfigError);
}

TEST(Simulate, FixtureEndToEndIsValidAgainstTheSimulatedScenario) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    const auto out = dir.path() / "out";
    const auto r = test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                                     out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\"status\": \"solved\""), std::string::npos) << r.out;
    const auto simulated = out / "ZAM_SumoFixture-1_1_I-1_simulated.xml";
    const auto solution = out / "solution_KS1:TR1:ZAM_SumoFixture-1_1_I-1:2020a.xml";
    ASSERT_TRUE(std::filesystem::exists(simulated));
    const auto check =
        test::run_command(kExe + " check '" + simulated.string() + "' '" + solution.string() + "'");
    EXPECT_EQ(check.exit_code, 0) << check.out;
    // The simulated scenario holds SUMO's vehicles with trajectories.
    const auto s = scenario::read_scenario(simulated);
    EXPECT_GT(s.obstacles().size(), 5u);
    std::size_t with_trajectory = 0;
    for (const auto& o : s.obstacles())
        with_trajectory += o.trajectory.size() > 10;
    EXPECT_GT(with_trajectory, 3u);
}

// Interactive, not replayed: the ego brakes hard in front of a follower, which slows down and
// stays behind it (a replayed trajectory would drive on at 15 m/s through the ego).
TEST(Sumo, FollowerReactsToAnEgoThatBrakes) {
    test::TempDir dir;
    test::SumoFixtureOptions fo;
    fo.traffic = false;
    fo.presimulation_steps = 0;
    fo.lanes = 1;  // on two lanes the follower overtakes instead (a reaction too, harder to test)
    fo.ego_y = 0.0;
    const auto is = load_interactive(test::write_sumo_fixture(dir.path(), fo));
    SumoSimulator sumo(options_for(is, dir.path() / "sumo.log"));
    EgoPose ego{{60.0, 0.0}, 0.0, 15.0};
    sumo.insert_ego(ego, 4.5, 1.8);
    double follower_start = -1.0, follower_min = 1e9, gap_min = 1e9;
    for (int k = 1; k <= 120; ++k) {
        ego.v = std::max(0.0, ego.v - 8.0 * 0.1);  // hard braking to a stop
        ego.center.x += ego.v * 0.1;
        sumo.move_ego(ego);
        sumo.step();
        for (const auto& v : sumo.vehicles()) {
            if (v.id != "follower")
                continue;
            if (follower_start < 0.0)
                follower_start = v.v;
            follower_min = std::min(follower_min, v.v);
            gap_min = std::min(gap_min, (ego.center.x - 2.25) - (v.center.x + 0.5 * v.length));
        }
    }
    ASSERT_GT(follower_start, 10.0);
    EXPECT_LT(follower_min, 1.0);  // it stopped behind the standing ego
    EXPECT_GT(gap_min, 0.0);       // and never drove into it
}

TEST(Sumo, LeavesTheProcessSignalDispositionAndEnvironmentAlone) {
    test::TempDir dir;
    const auto is = load_interactive(test::write_sumo_fixture(dir.path()));
    struct sigaction before {};
    ASSERT_EQ(::sigaction(SIGPIPE, nullptr, &before), 0);
    const char* home = std::getenv("SUMO_HOME");
    const std::string home_before = home != nullptr ? home : "<unset>";
    {
        SumoSimulator sumo(options_for(is, dir.path() / "sumo.log"));
        sumo.insert_ego({{60.0, 0.0}, 0.0, 10.0}, 4.5, 1.8);
        sumo.step();
        EXPECT_FALSE(sumo.vehicles().empty());
    }
    struct sigaction after {};
    ASSERT_EQ(::sigaction(SIGPIPE, nullptr, &after), 0);
    EXPECT_EQ(after.sa_handler, before.sa_handler);  // SIGPIPE is not ignored process-wide
    home = std::getenv("SUMO_HOME");
    EXPECT_EQ(home != nullptr ? home : "<unset>", home_before);  // only SUMO's child gets it
    sigset_t mask;
    ASSERT_EQ(::pthread_sigmask(SIG_BLOCK, nullptr, &mask), 0);
    EXPECT_FALSE(sigismember(&mask, SIGPIPE));  // the thread's mask is restored
}

TEST(SumoFaults, MissingBinaryFailsWithTheCauseAndWritesTheInitialState) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    const auto out = dir.path() / "out";
    const auto r =
        test::run_command("FRENETIX_SUMO_BINARY=/nonexistent/sumo " + kExe + " simulate '" +
                          folder.string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cannot run '/nonexistent/sumo'"), std::string::npos) << r.err;
    const auto sol =
        scenario::read_solution(out / "solution_KS1:TR1:ZAM_SumoFixture-1_1_I-1:2020a.xml");
    ASSERT_EQ(sol.problems.size(), 1u);
    EXPECT_EQ(sol.problems[0].states.size(), 1u);
}

/// `frenetix simulate` on a folder SUMO cannot run: exit 2, an error saying SUMO exited and
/// naming `what`, and no SUMO left behind.
void expect_sumo_exits_naming(const std::filesystem::path& folder, const std::filesystem::path& out,
                              const std::string& what) {
    const int port = SumoSimulator::free_port();
    const auto r = test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                                     out.string() + "' --sumo-port " + std::to_string(port));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("exited"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_TRUE(sumo_gone(port));
}

TEST(SumoFaults, MalformedNetworkFailsNamingSumosError) {
    test::TempDir dir;
    test::SumoFixtureOptions fo;
    fo.corrupt_network = true;
    const auto folder = test::write_sumo_fixture(dir.path(), fo);
    expect_sumo_exits_naming(folder, dir.path() / "out", "rror");  // SUMO's own error line
}

TEST(SumoFaults, MalformedSumoConfigFailsNamingSumosError) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    std::ofstream(folder / "ZAM_SumoFixture-1_1_I-1.sumo.cfg") << "<configuration><input><net-file";
    expect_sumo_exits_naming(folder, dir.path() / "out", ".sumo.cfg");
}

TEST(SumoFaults, PortInUseFails) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    // Hold a listening socket on a port, then ask for that port.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(::listen(fd, 1), 0);
    ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    const int port = ntohs(a.sin_port);
    const auto r =
        test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                          (dir.path() / "out").string() + "' --sumo-port " + std::to_string(port));
    ::close(fd);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.err.find(std::to_string(port)), std::string::npos) << r.err;
    EXPECT_TRUE(sumo_gone(port));
}

// The port chosen was free, but another process (a second co-simulation of a batch) listens
// on it by the time SUMO binds it: SUMO starts again on a fresh one.
TEST(SumoFaults, APortTakenAfterItWasChosenIsChosenAgain) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    const auto is = load_interactive(folder);
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    socklen_t len = sizeof a;
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(::listen(fd, 1), 0);
    ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    const int taken = ntohs(a.sin_port);
    int chosen = 0;
    SumoOptions o = options_for(is, dir.path() / "sumo.log");
    o.choose_port = [&] { return ++chosen == 1 ? taken : SumoSimulator::free_port(); };
    {
        SumoSimulator sumo(o);
        EXPECT_EQ(chosen, 2);
        EXPECT_NE(sumo.port(), taken);
        EXPECT_FALSE(sumo.vehicles().empty()) << "it runs";
    }
    // A port the caller named is not changed: the clash is an error naming it.
    o.port = taken;
    try {
        SumoSimulator sumo(o);
        ADD_FAILURE() << "SUMO started on a port in use";
    } catch (const SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(taken)), std::string::npos) << e.what();
    }
    ::close(fd);
}

TEST(SumoFaults, EgoThatCannotBeInsertedFails) {
    test::TempDir dir;
    test::SumoFixtureOptions fo;
    fo.ego_in_routes = true;  // SUMO already has a vehicle called "ego"
    const auto folder = test::write_sumo_fixture(dir.path(), fo);
    const int port = SumoSimulator::free_port();
    const auto out = dir.path() / "out";
    const auto r = test::run_command(kExe + " simulate '" + folder.string() + "' --out '" +
                                     out.string() + "' --sumo-port " + std::to_string(port));
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.err.find("ego insertion failed"), std::string::npos) << r.err;
    EXPECT_TRUE(
        std::filesystem::exists(out / "solution_KS1:TR1:ZAM_SumoFixture-1_1_I-1:2020a.xml"));
    EXPECT_TRUE(sumo_gone(port));
}

// SUMO dies mid-run: the co-simulation stops with the cause, keeps the states executed so far,
// and no process is left.
TEST(SumoFaults, SumoKilledMidRunKeepsTheExecutedStates) {
    test::TempDir dir;
    const auto is = load_interactive(test::write_sumo_fixture(dir.path()));
    struct KillAfter final : TrafficSimulator {
        SumoSimulator& sumo;
        int steps = 0;
        explicit KillAfter(SumoSimulator& s) : sumo(s) {}
        void insert_ego(const EgoPose& p, double l, double w) override { sumo.insert_ego(p, l, w); }
        void move_ego(const EgoPose& p) override { sumo.move_ego(p); }
        void step() override {
            if (++steps == 20)
                ::kill(sumo.pid(), SIGKILL);
            sumo.step();
        }
        std::vector<VehicleState> vehicles() override { return sumo.vehicles(); }
    };
    pid_t pid = -1;
    int step_calls = 0;
    CosimResult r = [&] {
        SumoSimulator sumo(options_for(is, dir.path() / "sumo.log"));
        pid = sumo.pid();
        KillAfter k(sumo);
        CosimResult result = cosimulate(is.scenario, k, setup(), is.config);
        step_calls = k.steps;
        return result;
    }();
    EXPECT_NE(r.error.find("SUMO exited mid-run"), std::string::npos) << r.error;
    EXPECT_EQ(r.run.status, planner::RunStatus::aborted);
    // The initial state and one state per step call: the last one the ego executed before the
    // SUMO step failed (the kill comes at call 20; SUMO may still answer that one).
    EXPECT_GE(step_calls, 20);
    EXPECT_EQ(r.run.states.size(), static_cast<std::size_t>(step_calls) + 1);
    ASSERT_TRUE(r.simulated.has_value());
    EXPECT_FALSE(process_alive(pid));
}

// `frenetix simulate` killed with SIGKILL (it cleans up nothing) at moments from before SUMO
// has its client to mid-run: SUMO must end too. Before it connects, SUMO would wait for a client
// forever; the kernel kills it with its parent (SpawnRequest::die_with_parent).
TEST(SumoFaults, SumoEndsWhenSimulateIsKilledBySigkill) {
    test::TempDir dir;
    const auto folder = test::write_sumo_fixture(dir.path());
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    ASSERT_GE(null, 0);
    for (const int delay_ms : {10, 30, 50, 80, 120, 200, 350}) {
        const int port = SumoSimulator::free_port();
        SpawnRequest r;
        r.argv = {kExe,
                  "simulate",
                  folder.string(),
                  "--out",
                  (dir.path() / ("out" + std::to_string(delay_ms))).string(),
                  "--sumo-port",
                  std::to_string(port)};
        r.stdout_fd = r.stderr_fd = null;
        const pid_t simulate = spawn_process(r);
        ::usleep(static_cast<useconds_t>(delay_ms) * 1000);
        ::kill(simulate, SIGKILL);
        ::waitpid(simulate, nullptr, 0);
        bool gone = false;
        for (int i = 0; i < 30 && !gone; ++i) {  // up to 3 s
            gone = sumo_gone(port);
            if (!gone)
                ::usleep(100000);
        }
        EXPECT_TRUE(gone) << "SUMO on port " << port << " outlived simulate killed after "
                          << delay_ms << " ms";
        if (!gone)
            (void)test::run_command("pkill -KILL -f -- '--remote-port " + std::to_string(port) +
                                    "( |$)'");
    }
    ::close(null);
}

TEST(Simulate, CorpusInteractiveScenariosRun) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    test::TempDir out;
    // The shipped configuration: its cycle budget counts work, so planning is the same however
    // loaded the machine is (with the old wall-clock budget, DEU_Aachen-2 beside other tests had
    // cycles cut and missed its goal).
    for (const char* id :
         {"DEU_Aachen-2_1_I-1", "DEU_Cologne-63_5_I-1", "DEU_Frankfurt-34_11_I-1"}) {
        const auto r =
            test::run_command(kExe + " simulate '" + (*dir / "interactive" / id).string() +
                              "' --out '" + (out.path() / id).string() + "'");
        EXPECT_EQ(r.exit_code, 0) << id << ": " << r.out << r.err;
    }
}

}  // namespace
}  // namespace frenetix::sim
