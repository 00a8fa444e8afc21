// The `frenetix` binary as a user runs it: JSON on stdout, errors on stderr, exit codes.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>
#include <frenetix/corpus/manifest.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix {
namespace {

/// How often `needle` occurs in `text` (overlaps counted).
std::size_t occurrences(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
        ++n;
    return n;
}

const std::string kExe = FRENETIX_CLI_PATH;

std::string quote(const std::filesystem::path& p) {
    return "'" + p.string() + "'";
}

TEST(Cli, HelpDescribesEveryCommand) {
    const auto top = test::run_command(kExe + " --help");
    EXPECT_EQ(top.exit_code, 0);
    EXPECT_NE(top.out.find("info"), std::string::npos);
    EXPECT_NE(top.out.find("default-scenario"), std::string::npos);
    const auto info = test::run_command(kExe + " info --help");
    EXPECT_EQ(info.exit_code, 0);
    EXPECT_NE(info.out.find("benchmark_id"), std::string::npos);
    EXPECT_NE(info.out.find("SCENARIO"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(test::run_command(kExe).exit_code, 2);
    EXPECT_EQ(test::run_command(kExe + " info").exit_code, 2);
    EXPECT_EQ(test::run_command(kExe + " frobnicate").exit_code, 2);
}

TEST(Cli, DefaultScenarioThenInfo) {
    test::TempDir dir;
    const auto written = test::run_command(kExe + " default-scenario " + quote(dir.path()));
    ASSERT_EQ(written.exit_code, 0) << written.err;
    const auto file = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    EXPECT_EQ(written.out, file.string() + "\n");
    const auto info = test::run_command(kExe + " info " + quote(file));
    EXPECT_EQ(info.exit_code, 0) << info.err;
    EXPECT_EQ(info.out,
              "{\"benchmark_id\": \"ZAM_FrenetixDemo-1_1_T-1\", \"format_version\": \"2020a\", "
              "\"dt\": 0.1, \"lanelets\": 6, \"dynamic_obstacles\": 3, \"static_obstacles\": 1, "
              "\"planning_problems\": 1}\n");
    EXPECT_TRUE(info.err.empty()) << info.err;
}

TEST(Cli, BadInputExitsTwoNamingFileLineAndElement) {
    test::TempDir dir;
    const auto bad =
        dir.write("broken.xml",
                  test::replace_once(test::small_scenario_xml(),
                                     "<x>50.0</x><y>-1.75</y></point>\n      <lineMarking>solid",
                                     "<x>fifty</x><y>-1.75</y></point>\n      <lineMarking>solid"));
    const auto r = test::run_command(kExe + " info " + quote(bad));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(bad.string() + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("lanelet[id=1]/rightBound/point/x"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'fifty'"), std::string::npos) << r.err;

    const auto missing = test::run_command(kExe + " info " + quote(dir.path() / "nope.xml"));
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("nope.xml"), std::string::npos) << missing.err;
}

TEST(Cli, InfoMatchesManifestForEveryCorpusScenario) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    const auto rows = corpus::read_manifest(*dir / "MANIFEST.tsv");
    ASSERT_FALSE(rows.empty());
    for (const auto& row : rows) {
        const auto r = test::run_command(kExe + " info " + quote(row.scenario_file(*dir)));
        EXPECT_EQ(r.exit_code, 0) << row.benchmark_id << ": " << r.err;
        const std::string expected =
            "{\"benchmark_id\": \"" + row.benchmark_id + "\", \"format_version\": \"" +
            row.format_version + "\", \"dt\": " + scenario::format_real(row.dt) +
            ", \"lanelets\": " + std::to_string(row.lanelets) +
            ", \"dynamic_obstacles\": " + std::to_string(row.dynamic_obstacles) +
            ", \"static_obstacles\": " + std::to_string(row.static_obstacles) +
            ", \"planning_problems\": " + std::to_string(row.planning_problems) + "}\n";
        EXPECT_EQ(r.out, expected) << row.benchmark_id;
    }
}

}  // namespace
}  // namespace frenetix

namespace frenetix {
namespace {

TEST(CliRoute, DefaultScenarioJsonAndExitCodes) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto file = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    const auto r = test::run_command(kExe + " route " + quote(file));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("{\"planning_problem\": 300, \"found\": true, \"reason\": \"\", "
                          "\"lanelets\": [1, 2], \"lane_changes\": 0, \"reference_length_m\": ",
                          0),
              0u)
        << r.out;
    // The default reference is the centre line: the line optimiser did not run.
    EXPECT_NE(r.out.find("\"initial_in_domain\": true, \"goal_covered\": true, \"line\": "
                         "{\"optimised\": false, \"free_vertices\": 0, \"evaluations\": 0, "
                         "\"result\": \"\", \"max_offset_m\": 0}}"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST(CliRoute, CornerLineReportsTheOptimisation) {
    // The default scenario's curve is wider than the trigger: --corner-line changes nothing.
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto file = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    const auto plain = test::run_command(kExe + " route " + quote(file));
    const auto line = test::run_command(kExe + " route --corner-line " + quote(file));
    EXPECT_EQ(line.exit_code, 0) << line.err;
    EXPECT_EQ(line.out, plain.out);
    // USA_Peach-2's 3.8 m radius turn: the line is optimised and curves less.
    const auto corpus = test::corpus_dir();
    if (!corpus)
        GTEST_SKIP() << "scenario corpus absent (set FRENETIX_SCENARIOS)";
    const auto peach = *corpus / "noninteractive" / "USA_Peach-2_1_T-1.xml";
    const auto centre = test::run_command(kExe + " route " + quote(peach));
    const auto corner = test::run_command(kExe + " route --corner-line " + quote(peach));
    ASSERT_EQ(corner.exit_code, 0) << corner.err;
    EXPECT_NE(corner.out.find("\"line\": {\"optimised\": true"), std::string::npos) << corner.out;
    auto max_curvature = [](const std::string& json) {
        const auto at = json.find("\"max_curvature\": ");
        return at == std::string::npos ? -1.0 : std::stod(json.substr(at + 17));
    };
    EXPECT_GT(max_curvature(centre.out), 0.2);
    EXPECT_LT(max_curvature(corner.out), 0.8 * max_curvature(centre.out));
}

TEST(CliRoute, NoRouteExitsOneWithReason) {
    test::TempDir dir;
    // Move the fixture's start off every lanelet.
    const auto bad =
        dir.write("offroad.xml",
                  test::replace_once(test::small_scenario_xml(),
                                     "<position><point><x>2.0</x><y>0.0</y></point></position>",
                                     "<position><point><x>2.0</x><y>-40.0</y></point></position>"));
    const auto r = test::run_command(kExe + " route " + quote(bad));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.out.find("\"found\": false"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no drivable lanelet under the initial position (2, -40)"),
              std::string::npos)
        << r.out;
}

TEST(CliReach, DefaultScenarioReachedAndAPoseLimitReported) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto file = quote(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml");
    const auto r = test::run_command(kExe + " reach " + file);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("{\"planning_problem\": 300, \"reverse\": false, \"reached\": true, "
                          "\"complete\": false, \"poses\": ",
                          0),
              0u)
        << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    // The same again, byte for byte.
    EXPECT_EQ(test::run_command(kExe + " reach " + file).out, r.out);
    // One pose allowed: the start; the search stops before the goal and says so.
    const auto one = test::run_command(kExe + " reach --max-poses 1 " + file);
    EXPECT_EQ(one.exit_code, 1) << one.err;
    EXPECT_NE(one.out.find("\"reached\": false, \"complete\": false, \"poses\": 1, "
                           "\"path_m\": 0}"),
              std::string::npos)
        << one.out;
    EXPECT_EQ(test::run_command(kExe + " reach --vehicle 5 " + file).exit_code, 2);
    EXPECT_EQ(test::run_command(kExe + " reach " + quote(dir.path() / "none.xml")).exit_code, 2);
}

TEST(CliReach, ChnSha12sGoalHasNoForwardPathButOneWithReversing) {
    const auto corpus = test::corpus_dir();
    if (!corpus)
        GTEST_SKIP() << "scenario corpus absent (set FRENETIX_SCENARIOS)";
    const auto sha = quote(*corpus / "noninteractive" / "CHN_Sha-12_2_T-1.xml");
    const auto fw = test::run_command(kExe + " reach " + sha);
    EXPECT_EQ(fw.exit_code, 1) << fw.err;
    EXPECT_NE(fw.out.find("\"reverse\": false, \"reached\": false, \"complete\": true"),
              std::string::npos)
        << fw.out;
    const auto rev = test::run_command(kExe + " reach --reverse " + sha);
    EXPECT_EQ(rev.exit_code, 0) << rev.err;
    EXPECT_NE(rev.out.find("\"reverse\": true, \"reached\": true"), std::string::npos) << rev.out;
}

TEST(CliRoute, BadConfigExitsTwoNamingTheKey) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    std::string yaml = test::read_text(FRENETIX_TEST_CONFIG_DIR "/route.yaml");
    yaml = test::replace_once(yaml, "  spacing_m: 0.5", "  spacing_mm: 0.5");
    const auto cfg = dir.write("bad.yaml", yaml);
    const auto r =
        test::run_command(kExe + " route " + quote(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml") +
                          " --config " + quote(cfg));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("reference_path.spacing_m: missing required key"), std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace frenetix

#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_writer.hpp>

namespace frenetix {
namespace {

/// Constant 10 m/s along the lane centre from the straight road's start: exactly KS-feasible.
scenario::Solution straight_solution(int states) {
    scenario::Solution sol;
    sol.scenario_id = "ZAM_CheckTest-1_1_T-1";
    scenario::PlanningProblemSolution pp;
    pp.planning_problem_id = 7;
    for (int k = 0; k < states; ++k) {
        scenario::SolutionState st;
        st.time = k;
        st.x = 10.0 + k;
        st.velocity = 10.0;
        pp.states.push_back(st);
    }
    sol.problems.push_back(pp);
    return sol;
}

TEST(CliCheck, ValidInvalidAndInputErrors) {
    test::TempDir dir;
    const auto clear = dir.path() / "clear.xml";
    const auto blocked = dir.path() / "blocked.xml";
    scenario::write_scenario(test::straight_road_scenario(false), clear);
    scenario::write_scenario(test::straight_road_scenario(true), blocked);
    const auto sol = dir.path() / straight_solution(100).file_name();
    scenario::write_solution(straight_solution(100), sol);

    const auto ok = test::run_command(kExe + " check " + quote(clear) + " " + quote(sol));
    EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
    EXPECT_EQ(
        ok.out.rfind("{\"valid\": true, \"reasons\": [], \"checks\": {\"all_problems_solved\": "
                     "true, \"initial_state\": true, \"goal_reached\": true, \"collision_free\": "
                     "true, \"on_road\": true, \"feasible\": true}, \"cost\": {\"TR1\": ",
                     0),
        0u)
        << ok.out;

    const auto hit = test::run_command(kExe + " check " + quote(blocked) + " " + quote(sol));
    EXPECT_EQ(hit.exit_code, 1) << hit.err;
    EXPECT_NE(hit.out.find("\"valid\": false"), std::string::npos);
    EXPECT_NE(hit.out.find("collision with obstacle 50 at time step 46"), std::string::npos)
        << hit.out;
    EXPECT_NE(hit.out.find("\"collision_free\": false"), std::string::npos);

    auto other = straight_solution(100);
    other.scenario_id = "ZAM_Other-1_1_T-1";
    const auto wrong = dir.path() / "wrong.xml";
    scenario::write_solution(other, wrong);
    const auto bad = test::run_command(kExe + " check " + quote(clear) + " " + quote(wrong));
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("ZAM_Other-1_1_T-1"), std::string::npos) << bad.err;
    const auto missing =
        test::run_command(kExe + " check " + quote(clear) + " " + quote(dir.path() / "none.xml"));
    EXPECT_EQ(missing.exit_code, 2);
}

}  // namespace
}  // namespace frenetix

namespace frenetix {
namespace {

TEST(CliRender, DrawsLaneletsGoalObstaclesAndTheSolution) {
    test::TempDir dir;
    const auto scen = dir.path() / "road.xml";
    scenario::write_scenario(test::straight_road_scenario(true), scen);
    const auto sol = dir.path() / "sol.xml";
    scenario::write_solution(straight_solution(40), sol);
    const auto svg = dir.path() / "pic.svg";
    const auto r = test::run_command(kExe + " render " + quote(scen) + " " + quote(sol) +
                                     " --out " + quote(svg) + " --step 20");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string text = test::read_text(svg);
    EXPECT_EQ(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 5, true);
    auto count = [&](const std::string& needle) { return occurrences(text, needle); };
    EXPECT_EQ(count("class=\"drivable\""), 2u);  // both lanelets
    EXPECT_EQ(count("class=\"goal\""), 1u);
    EXPECT_EQ(count("class=\"obstacle\" data-id=\"50\""), 1u);  // the car at step 20
    EXPECT_EQ(count("class=\"ego-trajectory\""), 1u);
    EXPECT_EQ(count("class=\"ego\""), 1u);  // the ego box at step 20
    EXPECT_NE(text.find("time step 20"), std::string::npos);
    EXPECT_EQ(count("class=\"sumo-lane"), 0u);
    // A SUMO network over the lanelets, in a window 70 m by 30 m: one normal and one internal
    // lane, outline and centre line each; the window and its 5 m margins set the scale (1600 px
    // over 80 m: 20 px/m) and the height (40 m: 800 px).
    const auto net = dir.path() / "road.net.xml";
    {
        std::ofstream f(net);
        f << "<net><edge id=\"e\"><lane id=\"e_0\" index=\"0\" width=\"3.5\" "
             "length=\"100\" shape=\"0,0 100,0\"/></edge><edge id=\":j_0\" "
             "function=\"internal\"><lane id=\":j_0_0\" index=\"0\" length=\"5\" "
             "shape=\"100,0 105,0\"/></edge></net>";
    }
    const auto zoomed = dir.path() / "zoomed.svg";
    ASSERT_EQ(test::run_command(kExe + " render " + quote(scen) + " --net " + quote(net) +
                                " --view 5 -15 75 15 --out " + quote(zoomed))
                  .exit_code,
              0);
    const std::string over = test::read_text(zoomed);
    EXPECT_EQ(occurrences(over, "class=\"sumo-lane\""), 1u);
    EXPECT_EQ(occurrences(over, "class=\"sumo-lane internal\""), 1u);
    EXPECT_EQ(occurrences(over, "class=\"sumo-centre\""), 2u);
    EXPECT_EQ(occurrences(over, "class=\"lanelet-centre\""), 2u);  // under the SUMO lanes
    EXPECT_EQ(count("class=\"lanelet-centre\""), 0u);
    // The lane's centre line from x = 0 to 100 at y = 0: the window's left edge at x = 0, 20 m
    // below its top.
    EXPECT_NE(over.find("points=\"0.00,400.00 2000.00,400.00 \""), std::string::npos);
    EXPECT_NE(over.find("height=\"800\""), std::string::npos);
    for (const std::string& bad :
         std::vector<std::string>{" --view 10 0 5 10", " --view 0 0 nan 5",
                                  " --net " + quote(dir.path() / "none.net.xml")}) {
        EXPECT_EQ(
            test::run_command(kExe + " render " + quote(scen) + bad + " --out " + quote(zoomed))
                .exit_code,
            2)
            << bad;
    }
    // Bad input: exit 2.
    EXPECT_EQ(test::run_command(kExe + " render " + quote(dir.path() / "none.xml") + " --out " +
                                quote(svg))
                  .exit_code,
              2);
    EXPECT_EQ(
        test::run_command(kExe + " render " + quote(scen) + " --out " + quote(svg) + " --step -3")
            .exit_code,
        2);
}

}  // namespace
}  // namespace frenetix

namespace frenetix {
namespace {

std::size_t count_lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The straight road's goal (x from 100 m) due by step 30: from x = 10 at 10 m/s out of reach.
// plan says why: the state nearest to the goal, in time and short of it, or in it and late.
TEST(CliPlan, AMissedGoalIsReportedWithTheNearestStateAndByHowMuch) {
    test::TempDir dir;
    auto d = test::straight_road_scenario(false).data();
    d.planning_problems[0].goal_states[0].time = scenario::StepRange::between(0, 30);
    const auto file = dir.path() / "early.xml";
    scenario::write_scenario(scenario::Scenario::create(std::move(d)), file);
    const auto r = test::run_command(kExe + " plan " + quote(file) + " --out " +
                                     quote(dir.path() / "out") + " --threads 1");
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json.at("status"), "goal_not_reached") << r.out;
    const auto& miss = json.at("goal_miss");
    ASSERT_TRUE(miss.is_object()) << r.out;
    EXPECT_EQ(miss.at("goal_state"), 0);
    EXPECT_EQ(miss.at("orientation_rad"), 0.0);
    EXPECT_EQ(miss.at("velocity_mps"), 0.0);
    const std::string unmet = miss.at("unmet");
    if (unmet == "position") {
        EXPECT_LE(miss.at("time_step").get<int>(), 30);
        EXPECT_GT(miss.at("position_m").get<double>(), 30.0) << "3 s cover at most ~45 m of 90";
    } else {
        ASSERT_EQ(unmet, "time") << r.out;
        EXPECT_GT(miss.at("time_steps").get<int>(), 0);
        EXPECT_EQ(miss.at("time_step").get<int>() - 30, miss.at("time_steps").get<int>());
        EXPECT_EQ(miss.at("position_m"), 0.0);
    }
}

TEST(CliPlan, PlansTheDefaultScenarioToAValidSolutionAndPicture) {
    test::TempDir dir;
    const auto scen = test::run_command(kExe + " default-scenario " + quote(dir.path()));
    ASSERT_EQ(scen.exit_code, 0);
    const auto file = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    const auto r = test::run_command(kExe + " plan " + quote(file) + " --out " +
                                     quote(dir.path() / "out") + " --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\"status\": \"solved\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos);
    // The smallest gap to another vehicle is reported: a number, positive for a valid solution.
    const auto at = r.out.find("\"min_clearance_m\": ");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_GT(std::stod(r.out.substr(at + 19)), 0.0) << r.out;
    // The run kept is one of the configured approach-speed factors' (1.0, 0.5, 0.75, 0.25) and
    // longitudinal jerk factors' (1.0, 0.25, 0.1).
    const auto fa = r.out.find("\"approach_speed_factor\": ");
    ASSERT_NE(fa, std::string::npos) << r.out;
    const double factor = std::stod(r.out.substr(fa + 25));
    EXPECT_TRUE(factor == 1.0 || factor == 0.5 || factor == 0.75 || factor == 0.25) << r.out;
    const auto fj = r.out.find("\"longitudinal_jerk_factor\": ");
    ASSERT_NE(fj, std::string::npos) << r.out;
    const double jerk = std::stod(r.out.substr(fj + 28));
    EXPECT_TRUE(jerk == 1.0 || jerk == 0.25 || jerk == 0.1) << r.out;
    // Every cycle is decided by one rung of the ladder, each rung reported by name.
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_TRUE(json.at("goal_miss").is_null()) << "the goal is reached";
    std::size_t decided = 0;
    for (const char* rung : {"sampling", "densified", "reduced_margin", "relaxed", "emergency",
                             "manoeuvre", "previous_plan", "brake"}) {
        ASSERT_TRUE(json["rungs"].contains(rung)) << rung << " " << r.out;
        decided += json["rungs"][rung].get<std::size_t>();
    }
    EXPECT_EQ(decided, json["cycles"].get<std::size_t>());
    EXPECT_GT(json["rungs"]["sampling"].get<std::size_t>(), 0u);
    // Every run made is listed: one per approach and jerk factor here (4 x 3, solved without a
    // retry; the goal has a position, so one continuation), each with its status and time; the
    // kept run's TR1 is the reported one and no other valid run's is lower.
    ASSERT_EQ(json["runs"].size(), 12u) << r.out;
    bool kept_listed = false;
    for (const auto& run : json["runs"]) {
        EXPECT_EQ(run["retry"], "none");
        EXPECT_GT(run["seconds"].get<double>(), 0.0);
        EXPECT_GT(run["steps"].get<std::size_t>(), 0u);
        if (run["status"] != "solved")
            continue;
        EXPECT_GE(run["TR1"].get<double>(), json["cost"]["TR1"].get<double>());
        EXPECT_EQ(run["continuation"], "straightest");
        kept_listed |= run["approach_speed_factor"].get<double>() == factor &&
                       run["longitudinal_jerk_factor"].get<double>() == jerk &&
                       run["TR1"].get<double>() == json["cost"]["TR1"].get<double>();
    }
    EXPECT_TRUE(kept_listed) << r.out;
    const auto sol = dir.path() / "out" / "solution_KS1:TR1:ZAM_FrenetixDemo-1_1_T-1:2020a.xml";
    ASSERT_TRUE(std::filesystem::exists(sol));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "ZAM_FrenetixDemo-1_1_T-1.svg"));
    // The checker agrees, as a separate command.
    EXPECT_EQ(test::run_command(kExe + " check " + quote(file) + " " + quote(sol)).exit_code, 0);
    // Bad input: exit 2, naming the file.
    const auto broken = dir.write("broken.xml", "<commonRoad>");
    const auto b =
        test::run_command(kExe + " plan " + quote(broken) + " --out " + quote(dir.path() / "out2"));
    EXPECT_EQ(b.exit_code, 2);
    EXPECT_NE(b.err.find("broken.xml"), std::string::npos) << b.err;
}

TEST(CliBatch, KeepsGoingPastACorruptScenarioWritesTheSummaryAndResumes) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(in)).exit_code, 0);
    std::ofstream(in / "broken.xml") << "<commonRoad benchmarkID=";
    const auto out = dir.path() / "out";
    const auto r =
        test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out) + " --jobs 2");
    EXPECT_EQ(r.exit_code, 1) << r.err;  // not every scenario is valid
    EXPECT_NE(r.err.find("2/2 solved 1"), std::string::npos) << r.err;  // progress on stderr
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_EQ(count_lines(csv), 3u) << csv;  // header + 2 rows
    EXPECT_NE(csv.find("broken.xml,,input_error"), std::string::npos) << csv;
    EXPECT_NE(csv.find("malformed XML"), std::string::npos) << csv;
    EXPECT_NE(csv.find("KS1:TR1:ZAM_FrenetixDemo-1_1_T-1:2020a,solved,true"), std::string::npos)
        << csv;
    // Resume: a new scenario is planned, the two done ones are not run again.
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    std::filesystem::copy_file(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml", in / "again.xml");
    const auto again = test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out));
    EXPECT_NE(again.err.find("3/3"), std::string::npos) << again.err;
    const std::string csv2 = test::read_text(out / "summary.csv");
    EXPECT_EQ(count_lines(csv2), 4u) << csv2;
    EXPECT_EQ(csv2.rfind(csv, 0), 0u);  // the earlier rows are kept as they were
    EXPECT_NE(csv2.find("again.xml"), std::string::npos);
}

/// Processes whose command line mentions `needle` (a batch's children name their --out folder).
std::vector<int> processes_mentioning(const std::string& needle) {
    std::vector<int> found;
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        // POSIX reads: a process that ends between open and read makes the read fail with ESRCH,
        // which libstdc++'s filebuf turns into an exception; such a process is simply gone.
        std::string cmd;
        const int fd = ::open((e.path() / "cmdline").c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0)
            continue;
        char buf[4096];
        for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
            cmd.append(buf, static_cast<std::size_t>(n));
        ::close(fd);
        if (cmd.find(needle) != std::string::npos && std::stoi(name) != ::getpid())
            found.push_back(std::stoi(name));
    }
    return found;
}

// A batch killed at random moments (SIGINT, then SIGKILL) and resumed loses no finished row,
// leaves no partial row, solution or picture, and no child outlives it; the last run completes
// with exactly one row per scenario.
TEST(CliBatch, KilledAndResumedLosesNothingAndLeavesNoStrayChild) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    constexpr int kFiles = 50;
    for (int k = 0; k < kFiles; ++k) {
        std::filesystem::copy_file(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml",
                                   in / ("copy_" + std::to_string(k) + ".xml"));
    }
    const auto out = dir.path() / "out";
    const std::vector<std::string> args = {kExe,         "batch",  in.string(), "--out",
                                           out.string(), "--jobs", "2"};
    std::mt19937 rng(7);
    std::size_t rows_before = 0;
    for (const int sig : {SIGINT, SIGKILL, SIGKILL}) {
        frenetix::SpawnRequest r;
        r.argv = args;
        const int devnull = ::open("/dev/null", O_WRONLY);
        r.stdout_fd = r.stderr_fd = devnull;
        const pid_t batch = frenetix::spawn_process(r);
        ::close(devnull);
        std::this_thread::sleep_for(
            std::chrono::milliseconds(std::uniform_int_distribution<int>(1500, 4000)(rng)));
        ::kill(batch, sig);
        int status = 0;
        ::waitpid(batch, &status, 0);
        // No child outlives the batch (the kernel kills them; give it a moment).
        std::vector<int> stray;
        for (int wait = 0; wait < 50; ++wait) {
            stray = processes_mentioning(out.string());
            if (stray.empty())
                break;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        EXPECT_TRUE(stray.empty()) << stray.size() << " processes left after signal " << sig;
        // Rows written so far stay written.
        const std::string csv = test::read_text(out / "summary.csv");
        const std::size_t rows = count_lines(csv);
        EXPECT_GE(rows, rows_before) << "signal " << sig;
        rows_before = rows;
    }
    const auto last =
        test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out) + " --jobs 2");
    EXPECT_EQ(last.exit_code, 0) << last.err;
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_EQ(count_lines(csv), static_cast<std::size_t>(kFiles) + 1) << csv;  // header + rows
    EXPECT_EQ(csv.back(), '\n');
    std::set<std::string> files;
    std::istringstream rows(csv);
    std::string row;
    std::getline(rows, row);  // header
    while (std::getline(rows, row)) {
        EXPECT_NE(row.find(",solved,true,"), std::string::npos) << row;
        files.insert(row.substr(0, row.find(',')));
    }
    EXPECT_EQ(files.size(), static_cast<std::size_t>(kFiles));
    for (const auto& e : std::filesystem::recursive_directory_iterator(out))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(CliBatch, AChildThatCannotStartIsACrashRowAndTheBatchCompletes) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto out = dir.path() / "out";
    const auto r = test::run_command("FRENETIX_PLAN_BINARY=" + quote(dir.path() / "missing") + " " +
                                     kExe + " batch " + quote(dir.path()) + " --out " + quote(out));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_EQ(count_lines(csv), 2u) << csv;
    EXPECT_NE(csv.find(",crash,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("could not start the planner process: cannot run '" +
                       (dir.path() / "missing").string() + "': No such file or directory"),
              std::string::npos)
        << csv;
}

TEST(CliBatch, ReportsAScenarioThatTimesOut) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto out = dir.path() / "out";
    const auto r =
        test::run_command(kExe + " batch " + quote(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml") +
                          " --out " + quote(out) + " --timeout 0.05");
    EXPECT_EQ(r.exit_code, 1);
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_NE(csv.find(",timeout,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("time limit"), std::string::npos) << csv;
}

TEST(CliBatch, BudgetSharesTheTimeAndEveryStartedScenarioWritesASolution) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(in / "a.xml")).exit_code, 0);
    std::filesystem::copy_file(in / "a.xml", in / "b.xml");
    std::filesystem::copy_file(in / "a.xml", in / "c.xml");
    const auto out = dir.path() / "out";
    const auto r = test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out) +
                                     " --jobs 2 --budget 1.5s");
    // How the shares are computed is BatchBudget's test (on a fake clock); here: whatever the
    // machine's speed, every row is written, and what started left a solution.
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
    // Every scenario that started wrote its solution; a slow build (the sanitizers') may use the
    // budget up before the third starts, which then has a budget row and no solution.
    std::size_t started = 0;
    for (const char* name : {"a", "b", "c"}) {
        const auto row = csv.find(std::string("/") + name + ".xml,");
        ASSERT_NE(row, std::string::npos) << csv;
        if (csv.compare(csv.find(',', csv.find(',', row) + 1) + 1, 7, "budget,") == 0)
            continue;
        ++started;
        EXPECT_TRUE(std::filesystem::exists(out / name /
                                            "solution_KS1:TR1:ZAM_FrenetixDemo-1_1_T-1:2020a.xml"))
            << name << "\n"
            << csv;
    }
    EXPECT_GE(started, 2u) << csv;
}

TEST(CliBatch, AUsedUpBudgetStartsNothingAndSaysSo) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto out = dir.path() / "out";
    const auto r = test::run_command(kExe + " batch " + quote(dir.path()) + " --out " + quote(out) +
                                     " --budget 0s");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const std::string csv = test::read_text(out / "summary.csv");
    EXPECT_NE(csv.find(",,budget,false,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("not started: the time budget of 0s was used up"), std::string::npos) << csv;
    EXPECT_FALSE(std::filesystem::exists(out / "ZAM_FrenetixDemo-1_1_T-1" / "plan.log"));
}

TEST(CliBatch, ABudgetThatIsNoDurationIsAnInputError) {
    test::TempDir dir;
    for (const char* bad : {"1x", "h", "-5s", "30s1h", "1h1h", "2m30"}) {
        const auto r = test::run_command(kExe + " batch " + quote(dir.path()) + " --out " +
                                         quote(dir.path() / "out") + " --budget " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_NE(r.err.find("is not a duration"), std::string::npos) << bad << ": " << r.err;
    }
}

/// The paths `frenetix batch PATH --shard SHARD --dry-run` lists (all with an empty SHARD).
std::set<std::string> shard_list(const std::filesystem::path& in, const std::string& shard) {
    const auto r =
        test::run_command(kExe + " batch " + quote(in) + " --out " + quote(in / "unused") +
                          (shard.empty() ? "" : " --shard " + shard) + " --dry-run");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::set<std::string> out;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
        out.insert(line);
    return out;
}

// --shard K/N: every scenario in exactly one of the N parts, and adding scenarios to the set
// moves none of those already there (a scenario's part depends on its name and N only).
TEST(CliBatch, ShardsPartitionTheScenariosAndNewScenariosMoveNoOther) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    const auto one = dir.path() / "one.xml";
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(one)).exit_code, 0);
    auto add = [&](int from, int to) {
        for (int i = from; i < to; ++i) {
            std::filesystem::create_symlink(one,
                                            in / ("ZAM_Shard-" + std::to_string(i) + "_1_T-1.xml"));
        }
    };
    add(0, 60);
    std::map<std::string, int> part_of;
    const auto all = shard_list(in, "");
    ASSERT_EQ(all.size(), 60u);
    for (int k = 1; k <= 3; ++k) {
        const auto part = shard_list(in, std::to_string(k) + "/3");
        EXPECT_GE(part.size(), 5u) << k;  // none of the three parts is (nearly) empty
        for (const auto& f : part) {
            EXPECT_TRUE(all.contains(f)) << f;
            EXPECT_TRUE(part_of.emplace(f, k).second) << f << " is in two parts";
        }
    }
    EXPECT_EQ(part_of.size(), all.size());  // and every one is in a part
    add(60, 90);
    std::size_t new_ones = 0;
    for (int k = 1; k <= 3; ++k) {
        for (const auto& f : shard_list(in, std::to_string(k) + "/3")) {
            const auto was = part_of.find(f);
            if (was == part_of.end())
                ++new_ones;
            else
                EXPECT_EQ(was->second, k) << f << " moved";
        }
    }
    EXPECT_EQ(new_ones, 30u);
    EXPECT_EQ(shard_list(in, "1/1"), shard_list(in, ""));
    EXPECT_FALSE(std::filesystem::exists(in / "unused"));  // a dry run creates nothing
}

// A shard is a batch of its own: it plans only its scenarios and writes only their rows.
TEST(CliBatch, AShardPlansOnlyItsScenarios) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(in / "a.xml")).exit_code, 0);
    for (const char* name : {"b", "c", "d"})
        std::filesystem::copy_file(in / "a.xml", in / (std::string(name) + ".xml"));
    std::size_t rows = 0;
    for (const char* shard : {"1/2", "2/2"}) {
        const auto mine = shard_list(in, shard);
        const auto out = dir.path() / (std::string("out") + shard[0]);
        const auto r = test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out) +
                                         " --shard " + shard);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::string csv = test::read_text(out / "summary.csv");
        const auto lines = static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n'));
        EXPECT_EQ(lines, mine.size() + 1) << csv;
        for (const auto& f : mine)
            EXPECT_NE(csv.find(f + ","), std::string::npos) << f << "\n" << csv;
        rows += lines - 1;
    }
    EXPECT_EQ(rows, 4u);
}

TEST(CliBatch, AShardThatIsNoKOfNIsAnInputError) {
    test::TempDir dir;
    for (const char* bad : {"0/3", "4/3", "1/0", "2", "a/b", "1/-2", "/3", "1/"}) {
        const auto r = test::run_command(kExe + " batch " + quote(dir.path()) + " --out " +
                                         quote(dir.path() / "out") + " --shard " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_NE(r.err.find("expected K/N"), std::string::npos) << bad << ": " << r.err;
    }
}

/// file -> (status, TR1) of a summary.csv (the first four columns are never quoted here).
std::map<std::string, std::pair<std::string, std::string>> outcomes(
    const std::filesystem::path& csv) {
    std::map<std::string, std::pair<std::string, std::string>> out;
    std::istringstream lines(test::read_text(csv));
    std::string line;
    std::getline(lines, line);  // header
    while (std::getline(lines, line)) {
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string x; f.size() < 5 && std::getline(fields, x, ',');)
            f.push_back(x);
        if (f.size() == 5)
            out[f[0]] = {f[2], f[4]};
    }
    return out;
}

// The three shards of a batch merged: the same rows as the unsharded batch (statuses, TR1), in
// file order, and a report; a shard missing, given twice or cut short is refused.
TEST(CliSummary, MergedShardsEqualThePlainBatchAndGapsAreRefused) {
    test::TempDir dir;
    const auto in = dir.path() / "in";
    std::filesystem::create_directories(in);
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(in / "a.xml")).exit_code, 0);
    for (const char* name : {"b", "c", "d", "e", "f"})
        std::filesystem::copy_file(in / "a.xml", in / (std::string(name) + ".xml"));
    const auto plain = dir.path() / "plain";
    ASSERT_EQ(test::run_command(kExe + " batch " + quote(in) + " --out " + quote(plain)).exit_code,
              0);
    std::string shards;
    for (int k = 1; k <= 3; ++k) {
        const auto out = dir.path() / ("s" + std::to_string(k));
        const auto r = test::run_command(kExe + " batch " + quote(in) + " --out " + quote(out) +
                                         " --shard " + std::to_string(k) + "/3");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        shards += " " + quote(out);
    }
    const auto merged = dir.path() / "merged";
    const auto r = test::run_command(kExe + " summary" + shards + " --out " + quote(merged));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(outcomes(merged / "summary.csv"), outcomes(plain / "summary.csv"));
    EXPECT_EQ(outcomes(merged / "summary.csv").size(), 6u);
    const std::string csv = test::read_text(merged / "summary.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              test::read_text(plain / "summary.csv").substr(0, csv.find('\n')));
    EXPECT_LT(csv.find("/a.xml,"), csv.find("/f.xml,"));  // sorted by file
    EXPECT_NE(r.out.find("scenarios 6\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("valid 6 (100.0 %)"), std::string::npos) << r.out;
    EXPECT_EQ(test::read_text(merged / "report.txt"), r.out);
    // Each scenario's JSON line kept beside its log; the report sums their ladder counts.
    const std::string json = test::read_text(plain / "a" / "result.json");
    EXPECT_EQ(json.rfind("{\"benchmark_id\": ", 0), 0u) << json;
    EXPECT_NE(json.find("\"collision\": null"), std::string::npos) << json;
    EXPECT_NE(r.out.find("cycles decided by rung ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" cycles of 6 results): sampling "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("collisions 0: from behind"), std::string::npos) << r.out;

    const auto s1 = quote(dir.path() / "s1"), s2 = quote(dir.path() / "s2");
    const auto s3 = quote(dir.path() / "s3"), bad = quote(dir.path() / "bad");
    auto refused = [&](const std::string& args, const std::string& why) {
        const auto x = test::run_command(kExe + " summary " + args + " --out " + bad);
        EXPECT_EQ(x.exit_code, 2) << args;
        EXPECT_NE(x.err.find(why), std::string::npos) << args << ": " << x.err;
    };
    refused(s1 + " " + s3, "shard 2/3 is missing");
    refused(s1 + " " + s2 + " " + s3 + " " + s2, "shard 2/3 given twice");
    refused(quote(plain) + " " + quote(plain), "is in two summaries");
    // A shard cut short: its last row gone (its scenarios.txt still lists the scenario).
    std::string rows;
    for (int k = 1; k <= 3 && rows.empty(); ++k) {
        const auto file = dir.path() / ("s" + std::to_string(k)) / "summary.csv";
        const std::string text = test::read_text(file);
        if (std::count(text.begin(), text.end(), '\n') < 2)
            continue;
        rows = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
        std::ofstream(file, std::ios::trunc) << rows;
    }
    ASSERT_FALSE(rows.empty());
    refused(s1 + " " + s2 + " " + s3, "scenarios have no row");
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad" / "summary.csv"));
}

// Two summaries compared scenario by scenario; quoted fields (commas, quotes, line breaks in a
// message) survive a merge byte for byte.
TEST(CliSummary, ComparesTwoSummariesAndKeepsQuotedFields) {
    test::TempDir dir;
    const std::string header =
        "file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,"
        "lane_center,steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message\n";
    auto row = [](const std::string& file, const std::string& status, const std::string& valid,
                  const std::string& tr1, const std::string& message) {
        return file + ",ID," + status + "," + valid + "," + tr1 + ",1,0,0,0,30,1.5,9.0,2.0,0.5," +
               message + "\n";
    };
    const auto a = dir.path() / "a", b = dir.path() / "b";
    std::filesystem::create_directories(a);
    std::filesystem::create_directories(b);
    const std::string quoted = "\"collision with obstacle 5, \"\"the\"\" car\nat step 3\"";
    std::ofstream(a / "summary.csv") << header << row("x.xml", "solved", "true", "2.0", "")
                                     << row("y.xml", "solved", "true", "3.0", "")
                                     << row("z.xml", "collision", "false", "", quoted);
    std::ofstream(b / "summary.csv")
        << header << row("x.xml", "solved", "true", "1.5", "")
        << row("y.xml", "collision", "false", "", "") << row("z.xml", "solved", "true", "4.0", "");
    const auto out = dir.path() / "cmp";
    const auto r = test::run_command(kExe + " summary --compare " + quote(a) + " " + quote(b) +
                                     " --out " + quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "valid in both 1, only in A 1, only in B 1; TR1 (valid in both) lower in B 1, "
              "higher 0, equal 0\n");
    const std::string tsv = test::read_text(out / "compare.tsv");
    EXPECT_NE(tsv.find("x.xml\tsolved\tsolved\ttrue\ttrue\t2.0\t1.5\t-0.500000\n"),
              std::string::npos)
        << tsv;
    const auto m = dir.path() / "m";
    ASSERT_EQ(test::run_command(kExe + " summary " + quote(a) + " --out " + quote(m)).exit_code, 0);
    EXPECT_EQ(test::read_text(m / "summary.csv"), test::read_text(a / "summary.csv"));
    // An unterminated quote is an input error naming the file and line.
    std::ofstream(b / "summary.csv", std::ios::app) << "w.xml,ID,\"open\n";
    const auto x = test::run_command(kExe + " summary " + quote(b) + " --out " + quote(m));
    EXPECT_EQ(x.exit_code, 2);
    EXPECT_NE(x.err.find("summary.csv:5: a quoted field is not closed"), std::string::npos)
        << x.err;
}

// Three summaries side by side: per scenario each one's status and TR1 (only where valid) and
// the lowest; per summary its valid count, TR1 mean and median and how often it is lowest; the
// medians over the scenarios valid in all; a scenario missing from one summary is shown and
// counted. Labels come from LABEL=DIR or the folder (its parent's name for "merged").
TEST(CliSummary, SweepPutsSeveralSummariesSideBySide) {
    test::TempDir dir;
    const std::string header =
        "file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,"
        "lane_center,steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message\n";
    auto row = [](const std::string& file, const std::string& status, const std::string& tr1) {
        return file + ",ID," + status + "," + (status == "solved" ? "true" : "false") + "," + tr1 +
               ",1,0,0,0,30,1.5,9.0,2.0,0.5,\n";
    };
    const auto a = dir.path() / "a", b = dir.path() / "cfg_b" / "merged", c = dir.path() / "c";
    for (const auto& d : {a, b, c})
        std::filesystem::create_directories(d);
    std::ofstream(a / "summary.csv")
        << header << row("x.xml", "solved", "2.0") << row("y.xml", "solved", "3.0")
        << row("z.xml", "collision", "7.0");
    std::ofstream(b / "summary.csv")
        << header << row("x.xml", "solved", "1.0") << row("y.xml", "solved", "3.0")
        << row("z.xml", "solved", "4.0");
    std::ofstream(c / "summary.csv")
        << header << row("x.xml", "solved", "5.0") << row("y.xml", "goal_not_reached", "");
    const auto out = dir.path() / "sweep";
    const auto r = test::run_command(kExe + " summary --sweep " + quote(a) + " " + quote(b) +
                                     " third=" + c.string() + " --out " + quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "summaries 3, scenarios 3\n"
              "a: valid 2, TR1 over its valid mean 2.5000 median 2.5000, lowest TR1 in 1\n"
              "cfg_b: valid 3, TR1 over its valid mean 2.6667 median 3.0000, lowest TR1 in 3\n"
              "third: valid 1, TR1 over its valid mean 5.0000 median 5.0000, lowest TR1 in 0, "
              "no row for 1\n"
              "valid with a TR1 in every summary 1; TR1 median over them: a 2.0000 cfg_b 1.0000 "
              "third 5.0000\n");
    EXPECT_EQ(test::read_text(out / "sweep.txt"), r.out);
    EXPECT_EQ(test::read_text(out / "sweep.tsv"),
              "file\tstatus a\tTR1 a\tstatus cfg_b\tTR1 cfg_b\tstatus third\tTR1 third\tbest\n"
              "x.xml\tsolved\t2.0\tsolved\t1.0\tsolved\t5.0\tcfg_b\n"
              "y.xml\tsolved\t3.0\tsolved\t3.0\tgoal_not_reached\t\ta,cfg_b\n"
              "z.xml\tcollision\t\tsolved\t4.0\t-\t\tcfg_b\n");
    // One summary is no sweep; a label twice is refused.
    for (const std::string& args : {quote(a), "p=" + a.string() + " p=" + c.string()}) {
        const auto x =
            test::run_command(kExe + " summary --sweep " + args + " --out " + quote(out / "x"));
        EXPECT_EQ(x.exit_code, 2) << args;
        EXPECT_FALSE(x.err.empty());
    }
}

// make-interactive takes a seed of digits only: a sign, a fraction or too many digits is an input
// error naming the value (a negative seed would otherwise wrap to a huge one); so is a template
// it does not know. Nothing is written.
TEST(CliMakeInteractive, RefusesASeedThatIsNoWholeNumberAndAnUnknownTemplate) {
    test::TempDir dir;
    for (const std::string seed : {"-3", "1.5", "abc", "", "12345678901234567890"}) {
        const auto r = test::run_command(kExe + " make-interactive --template highway --seed '" +
                                         seed + "' --out " + quote(dir.path()));
        EXPECT_EQ(r.exit_code, 2) << seed;
        EXPECT_NE(r.err.find("--seed: '" + seed + "' is not a whole number"), std::string::npos)
            << seed << ": " << r.err;
    }
    const auto t = test::run_command(
        kExe + " make-interactive --template motorway --seed 1 --out " + quote(dir.path()));
    EXPECT_EQ(t.exit_code, 2);
    EXPECT_NE(t.err.find("unknown template 'motorway' (highway, overtake, merge, lane_drop, "
                         "t_junction, crossroads)"),
              std::string::npos)
        << t.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// Running out of memory is the machine's or frenetix's limit, not bad input: exit 3 and
// "internal error", never exit 2. The address-space limit is stepped up from below what the
// program needs to what it plans with, so some step fails inside the planner whatever the
// machine's libraries weigh.
TEST(CliPlan, OutOfMemoryIsAnInternalErrorNotBadInput) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v cannot run it";
#else
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto file = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    bool internal = false, solved = false;
    for (int mb = 8; mb <= 512 && !solved; mb = mb * 5 / 4) {
        const auto r =
            test::run_command("ulimit -v " + std::to_string(mb * 1024) + "; " + kExe + " plan " +
                              quote(file) + " --out " + quote(dir.path() / "out") + " --threads 1");
        EXPECT_NE(r.exit_code, 2) << mb << " MB: " << r.err;
        if (r.exit_code == 3) {
            internal = true;
            EXPECT_NE(r.err.find("internal error: out of memory"), std::string::npos) << r.err;
        }
        solved = r.exit_code == 0;
    }
    EXPECT_TRUE(internal);
    EXPECT_TRUE(solved);
#endif
}

TEST(CliPlan, ATimeLimitEndsTheRunAndStillWritesTheSolution) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto r =
        test::run_command(kExe + " plan " + quote(dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml") +
                          " --out " + quote(dir.path() / "out") + " --time-limit 0");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.out.find("\"status\": \"time_limit\""), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" /
                                        "solution_KS1:TR1:ZAM_FrenetixDemo-1_1_T-1:2020a.xml"));
}

TEST(CliRender, CandidatesAreDrawnByThePlannersOwnVerdicts) {
    test::TempDir dir;
    ASSERT_EQ(test::run_command(kExe + " default-scenario " + quote(dir.path())).exit_code, 0);
    const auto scen = dir.path() / "ZAM_FrenetixDemo-1_1_T-1.xml";
    const auto svg = dir.path() / "bundle.svg";
    const auto r = test::run_command(kExe + " render " + quote(scen) + " --out " + quote(svg) +
                                     " --step 25 --candidates");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string text = test::read_text(svg);
    auto count = [&](const std::string& needle) { return occurrences(text, needle); };
    // The selection stops at its first valid candidate: exactly one, and the executed plan.
    EXPECT_EQ(count("class=\"candidate valid\""), 1u);
    EXPECT_EQ(count("class=\"candidate chosen\""), 1u);
    EXPECT_GT(count("class=\"candidate unchecked\""), 0u);
    EXPECT_GT(count("class=\"candidate infeasible\""), 0u);
}

}  // namespace
}  // namespace frenetix
