// The `frenetix` binary as a user runs it: JSON on stdout, errors on stderr, exit codes.
#include <gtest/gtest.h>

#include <frenetix/scenario/corpus.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix {
namespace {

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
    const auto rows = scenario::read_manifest(*dir / "MANIFEST.tsv");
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
