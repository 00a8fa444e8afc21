#include <gtest/gtest.h>

#include <frenetix/checks/road.hpp>
#include <frenetix/corpus/manifest.hpp>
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

/// Two adjacent lanes (x 0..60, right y -1.75..1.75, left y 1.75..5.25) whose shared marking is
/// drawn with other vertices on each side: the left lane's right bound bulges 2 cm to the left
/// at x = 30, leaving a sliver between the lanes.
scenario::Scenario sliver_lanes(bool adjacent) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_RoadTest-1_1_T-1";
    scenario::Lanelet r, l;
    r.id = 1, l.id = 2;
    for (double x : {0.0, 60.0}) {
        r.right.points.push_back({x, -1.75});
        r.left.points.push_back({x, 1.75});
    }
    l.right.points = {{0.0, 1.75}, {30.0, 1.77}, {60.0, 1.75}};
    l.left.points = {{0.0, 5.25}, {30.0, 5.25}, {60.0, 5.25}};
    if (adjacent) {
        r.adjacent_left = scenario::Adjacent{2, scenario::DrivingDirection::same};
        l.adjacent_right = scenario::Adjacent{1, scenario::DrivingDirection::same};
    }
    d.lanelets = {r, l};
    d.planning_problems = fixture().data().planning_problems;  // a scenario needs one
    return scenario::Scenario::create(std::move(d));
}

TEST(Road, ASliverBetweenAdjacentLanesIsRoadAsInThePublicChecker) {
    // The public checker outlines a lane section (adjacent lanelets) as a whole, so the sliver
    // between the two drawings of the marking is road there.
    const OrientedBox across({30.0, 1.75}, 0.0, 4.0, 1.8);
    const DrivableArea section = DrivableArea::build(sliver_lanes(true), RoadConfig{});
    EXPECT_TRUE(section.contains(across));
    EXPECT_NEAR(section.area(), 60.0 * 7.0, 1e-6);
    // Without declared adjacency the lanelets are separate outlines, and the sliver is a gap.
    const DrivableArea apart = DrivableArea::build(sliver_lanes(false), RoadConfig{});
    EXPECT_FALSE(apart.contains(across));
    EXPECT_NEAR(apart.area(), 60.0 * 7.0 - 0.5 * 60.0 * 0.02, 1e-6);
    // Away from the marking both agree.
    EXPECT_TRUE(apart.contains(OrientedBox({30.0, 0.0}, 0.0, 4.0, 1.8)));
    EXPECT_FALSE(apart.contains(OrientedBox({59.0, 0.0}, 0.0, 4.0, 1.8)));  // closed lane end
}

TEST(Road, ALaneletWhoseBoundsCrossDoesNotSpoilTheRestOfTheMap) {
    // Lanelet 3's bounds swap sides halfway (a bow tie); lanelets 1 and 2 stay road as before.
    scenario::ScenarioData d = fixture().data();
    scenario::Lanelet bow;
    bow.id = 99;
    bow.left.points = {{200.0, 1.0}, {220.0, -1.0}};
    bow.right.points = {{200.0, -1.0}, {220.0, 1.0}};
    d.lanelets.push_back(bow);
    const auto s = scenario::Scenario::create(std::move(d));
    const DrivableArea area = DrivableArea::build(s, RoadConfig{});
    EXPECT_TRUE(area.contains(OrientedBox({50.0, 0.0}, 0.0, 4.0, 1.8)));
    EXPECT_TRUE(area.contains(Vec2{75.0, 0.0}));
    EXPECT_FALSE(area.contains(OrientedBox({210.0, 0.0}, 0.0, 4.0, 1.8)));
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
    std::size_t problems = 0;
    std::size_t expected_problems = 0;
    for (const auto& row : corpus::read_manifest(*dir / "MANIFEST.tsv")) {
        expected_problems += row.planning_problems;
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
    EXPECT_EQ(problems, expected_problems);
    EXPECT_TRUE(off.empty()) << [&] {
        std::string all;
        for (const auto& o : off)
            all += "\n  " + o;
        return all;
    }();
}

}  // namespace
}  // namespace frenetix::checks
