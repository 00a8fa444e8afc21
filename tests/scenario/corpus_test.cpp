// Every scenario of the shared corpus loads, its counts match MANIFEST.tsv, and the 2020a writer
// reproduces it exactly.
#include <set>

#include <gtest/gtest.h>

#include <frenetix/corpus/manifest.hpp>
#include <frenetix/scenario/summary.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix::corpus {

// gtest prints parameters in test names and failures; the benchmark ID says it all.
void PrintTo(const ManifestRow& row, std::ostream* os) {
    *os << row.benchmark_id;
}

}  // namespace frenetix::corpus

namespace frenetix::scenario {

using corpus::ManifestRow;
using corpus::read_manifest;

namespace {

std::vector<ManifestRow> rows() {
    const auto dir = test::corpus_dir();
    return dir ? read_manifest(*dir / "MANIFEST.tsv") : std::vector<ManifestRow>{};
}

class Corpus : public ::testing::TestWithParam<ManifestRow> {
  protected:
    void SetUp() override {
        if (!test::corpus_dir()) {
            GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                            "../shared/scenarios";
        }
    }
};

TEST(CorpusManifest, IsPresentOrSkippedWithReason) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    // The manifest and the folders agree both ways: every row names a file (or folder) that
    // exists, every scenario on disk has exactly one row, and no benchmark ID repeats. Nothing
    // here knows how large the corpus is.
    const auto all = rows();
    ASSERT_FALSE(all.empty());
    std::set<std::string> listed, ids;
    for (const auto& row : all) {
        EXPECT_TRUE(ids.insert(row.benchmark_id).second) << "duplicate row " << row.benchmark_id;
        EXPECT_TRUE(std::filesystem::exists(row.scenario_file(*dir))) << row.path;
        EXPECT_TRUE(row.kind == "noninteractive" || row.kind == "interactive") << row.path;
        std::string path = row.path;
        if (!path.empty() && path.back() == '/')
            path.pop_back();
        listed.insert(path);
    }
    std::set<std::string> on_disk;
    for (const auto& e : std::filesystem::directory_iterator(*dir / "noninteractive")) {
        if (e.path().extension() == ".xml")
            on_disk.insert("noninteractive/" + e.path().filename().string());
    }
    if (std::filesystem::is_directory(*dir / "interactive")) {
        for (const auto& e : std::filesystem::directory_iterator(*dir / "interactive")) {
            if (e.is_directory())
                on_disk.insert("interactive/" + e.path().filename().string());
        }
    }
    for (const auto& f : on_disk)
        EXPECT_TRUE(listed.count(f)) << f << " is in the corpus but not in MANIFEST.tsv";
    for (const auto& f : listed)
        EXPECT_TRUE(on_disk.count(f)) << f << " is in MANIFEST.tsv but not in the corpus";
}

TEST_P(Corpus, LoadsAndCountsMatchManifest) {
    const ManifestRow& row = GetParam();
    const Scenario s = read_scenario(row.scenario_file(*test::corpus_dir()));
    const ScenarioSummary sum = summarize(s);
    EXPECT_EQ(sum.benchmark_id, row.benchmark_id);
    EXPECT_EQ(sum.format_version, row.format_version);
    EXPECT_DOUBLE_EQ(sum.dt, row.dt);
    EXPECT_EQ(sum.lanelets, row.lanelets);
    EXPECT_EQ(sum.dynamic_obstacles, row.dynamic_obstacles);
    EXPECT_EQ(sum.static_obstacles, row.static_obstacles);
    EXPECT_EQ(sum.planning_problems, row.planning_problems);
    const auto id = parse_benchmark_id(row.benchmark_id);
    ASSERT_TRUE(id.has_value()) << row.benchmark_id;
    if (row.kind == "interactive") {
        EXPECT_EQ(id->prediction_type, 'I');
    } else {
        EXPECT_TRUE(id->prediction_type == 'T' || id->prediction_type == 'S') << row.benchmark_id;
    }
    if (row.kind == "interactive") {
        // Interactive files describe only the current traffic: no future states at all.
        for (const auto& o : s.obstacles()) {
            EXPECT_TRUE(o.trajectory.empty() && o.occupancy_set.empty()) << o.id;
        }
    }
}

TEST_P(Corpus, WriterRoundTrip) {
    const ManifestRow& row = GetParam();
    const Scenario a = read_scenario(row.scenario_file(*test::corpus_dir()));
    const Scenario b = read_scenario_from_string(to_xml_string(a), row.benchmark_id + " rewritten");
    if (row.format_version == "2020a") {
        EXPECT_EQ(a.data(), b.data());
        return;
    }
    // 2018b becomes 2020a: speed limits move to signs, lanelets gain a type; all else is equal.
    ASSERT_EQ(a.lanelets().size(), b.lanelets().size());
    for (const auto& l : a.lanelets()) {
        EXPECT_EQ(a.speed_limit(l.id), b.speed_limit(l.id)) << l.id;
        EXPECT_EQ(l.left, b.find_lanelet(l.id)->left);
        EXPECT_EQ(l.successors, b.find_lanelet(l.id)->successors);
    }
    for (const auto& o : a.obstacles()) {
        ASSERT_NE(b.find_obstacle(o.id), nullptr);
        EXPECT_EQ(o, *b.find_obstacle(o.id));
    }
    EXPECT_EQ(a.data().planning_problems, b.data().planning_problems);
}

INSTANTIATE_TEST_SUITE_P(Shared, Corpus, ::testing::ValuesIn(rows()),
                         [](const ::testing::TestParamInfo<ManifestRow>& param_info) {
                             std::string name = param_info.param.benchmark_id;
                             for (auto& c : name) {
                                 if (!std::isalnum(static_cast<unsigned char>(c)))
                                     c = '_';
                             }
                             return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Corpus);

}  // namespace
}  // namespace frenetix::scenario
