#include <gtest/gtest.h>

#include <checks/road.hpp>
#include <frenetix/scenario/corpus.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

// Fixture lanelets: 1 (x 0..50, |y| <= 1.75) -> 2 (x 50..100), 3 (sidewalk, x 0..50,
// y 1.75..5.25) left of 1.
const scenario::Scenario& fixture() {
    static const auto s = scenario::read_scenario_from_string(test::small_scenario_xml());
    return s;
}

TEST(Road, UnionMergesSharedEdgesAndClosesLaneEnds) {
    const DrivableArea all = DrivableArea::build(fixture(), RoadConfig{});
    EXPECT_EQ(all.polygon_count(), 1u);
    EXPECT_NEAR(all.area(), 100.0 * 3.5 + 50.0 * 3.5, 1e-6);
    // Across the joint of lanelets 1 and 2 (x = 50) and across the 1/3 boundary (y = 1.75).
    EXPECT_TRUE(all.contains(OrientedBox({50.0, 0.0}, 0.0, 4.0, 1.8)));
    EXPECT_TRUE(all.contains(OrientedBox({25.0, 1.75}, 0.0, 4.0, 1.8)));
    // Over the outer edge, past the closed end (x = 100), fully outside.
    EXPECT_FALSE(all.contains(OrientedBox({25.0, -1.2}, 0.0, 4.0, 1.8)));
    EXPECT_FALSE(all.contains(OrientedBox({99.0, 0.0}, 0.0, 4.0, 1.8)));
    EXPECT_FALSE(all.contains(OrientedBox({25.0, -10.0}, 0.0, 4.0, 1.8)));
    // Touching the boundary counts as leaving the road.
    EXPECT_FALSE(all.contains(OrientedBox({25.0, -0.85}, 0.0, 4.0, 1.8)));
    EXPECT_TRUE(all.contains(OrientedBox({25.0, -0.84}, 0.0, 4.0, 1.8)));
    // Rotated across the corner where lanelet 3 ends (x = 50, y = 1.75..5.25): a notch.
    EXPECT_FALSE(all.contains(OrientedBox({51.0, 2.5}, 0.3, 4.0, 1.8)));
}

TEST(Road, SidewalksCountForThePublicCheckerButNotForTheCompetitionRule) {
    const OrientedBox on_sidewalk({25.0, 3.5}, 0.0, 4.0, 1.8);
    EXPECT_TRUE(DrivableArea::build(fixture(), RoadConfig{}).contains(on_sidewalk));
    const DrivableArea strict = DrivableArea::build(fixture(), RoadConfig::competition());
    EXPECT_FALSE(strict.contains(on_sidewalk));
    EXPECT_NEAR(strict.area(), 100.0 * 3.5, 1e-6);  // lanelets 1 and 2, 50 m each
    ConfigNode n = ConfigNode::load_text("excluded_types: [sidewalk, riverbank]\n", "road.yaml");
    EXPECT_THROW((void)RoadConfig::from_config(std::move(n)), ConfigError);
}

TEST(Road, DefaultScenarioAndCorpusStartsAreOnTheRoad) {
    const auto d = scenario::make_default_scenario();
    const DrivableArea road = DrivableArea::build(d, RoadConfig{});
    const auto& init = d.planning_problems()[0].initial_state;
    EXPECT_TRUE(road.contains(OrientedBox(init.position, init.orientation.value(), 4.298, 1.674)));
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    std::vector<std::string> off;
    int problems = 0;
    for (const auto& row : scenario::read_manifest(*dir / "MANIFEST.tsv")) {
        const auto s = scenario::read_scenario(row.scenario_file(*dir));
        const DrivableArea area = DrivableArea::build(s, RoadConfig{});
        EXPECT_GT(area.area(), 0.0) << row.benchmark_id;
        for (const auto& p : s.planning_problems()) {
            ++problems;
            if (!area.contains(p.initial_state.position)) {
                off.push_back(row.benchmark_id + " problem " + std::to_string(p.id));
            }
        }
    }
    EXPECT_EQ(problems, 74);
    EXPECT_TRUE(off.empty()) << [&] {
        std::string all;
        for (const auto& o : off)
            all += "\n  " + o;
        return all;
    }();
}

}  // namespace
}  // namespace frenetix::checks
