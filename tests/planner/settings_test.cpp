#include <gtest/gtest.h>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/settings.hpp>

#include "../support/test_support.hpp"

namespace frenetix::planner {
namespace {

TEST(PlannerSettings, ShippedFileLoadsAndGivesTheDocumentedLevels) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_DOUBLE_EQ(s.sampling.horizon, 3.0);
    EXPECT_EQ(s.sampling.horizon_steps(), 30);
    EXPECT_EQ(s.evaluator.threads, 2);
    EXPECT_DOUBLE_EQ(s.costs.distance_to_reference_path, 10.0);
    EXPECT_DOUBLE_EQ(s.costs.distance_to_obstacles, 60.0);
    EXPECT_EQ(s.loop.replan_every_steps, 1);
    EXPECT_DOUBLE_EQ(s.loop.steering_rate_factor, 4.0);
    ASSERT_EQ(s.loop.emergency_decelerations.size(), 3u);
    EXPECT_DOUBLE_EQ(s.loop.emergency_decelerations[2], 1.0);
    EXPECT_EQ(s.road.excluded_types.size(), 2u);
    const auto v = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", s.vehicle_type);
    EXPECT_EQ(sampling::level_grid(s.sampling, s.sampling.level_min, 10.123, 0.33, v).size(), 800u);
    EXPECT_EQ(sampling::level_grid(s.sampling, s.sampling.level_max, 10.123, 0.33, v).size(),
              12716u);
}

TEST(PlannerSettings, UnknownAndMissingKeysFail) {
    test::TempDir dir;
    const std::string good = test::read_text(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    const auto typo =
        dir.write("typo.yaml", test::replace_once(good, "  block_size: 64", "  blocksize: 64"));
    try {
        (void)load_planner_settings(typo);
        FAIL();
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("evaluator.block_size: missing required key"),
                  std::string::npos)
            << e.what();
    }
    const auto extra = dir.write("extra.yaml", good + "surprise: 1\n");
    EXPECT_THROW((void)load_planner_settings(extra), ConfigError);
}

/// Loading the shipped planner.yaml with `from` replaced by `to` fails with an error naming `key`.
void expect_config_error(const std::string& from, const std::string& to, const std::string& key) {
    test::TempDir dir;
    const std::string good = test::read_text(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    const auto f = dir.write("bad.yaml", test::replace_once(good, from, to));
    try {
        (void)load_planner_settings(f);
        FAIL() << to;
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
}

/// The shipped settings with one text replaced.
PlannerSettings parse_with(const std::string& from, const std::string& to) {
    test::TempDir dir;
    const std::string good = test::read_text(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    return load_planner_settings(dir.write("changed.yaml", test::replace_once(good, from, to)));
}

TEST(PlannerSettings, FormerlyHardCodedLoopSettingsComeFromTheFileAndAreChecked) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.selection_batch, 1);
    EXPECT_DOUBLE_EQ(s.loop.obstacle_band_m, 3.0);
    EXPECT_EQ(s.loop.steps_without_goal_time, 200);
    EXPECT_DOUBLE_EQ(s.loop.reach_margin_m, 2.0);
    // Checks beyond one getter name the file too.
    expect_config_error("  selection_batch: 1 ", "  selection_batch: 0 ",
                        "bad.yaml: loop.selection_batch: must be at least 1");
    expect_config_error("  steps_without_goal_time: 200 ", "  steps_without_goal_time: 0 ",
                        "bad.yaml: loop.steps_without_goal_time");
    expect_config_error("  t_min_s: 1.1", "  t_min_s: 9.0", "bad.yaml: sampling.t_min_s");
    expect_config_error("  obstacle_band_m: 3.0 ", "  obstacle_band_m: -1.0 ", "obstacle_band_m");
}

TEST(PlannerSettings, TheCycleBudgetIsWorkAndTheOldMillisecondKeyIsRefusedByName) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.cycle_budget_work, 1'900'000u);
    EXPECT_EQ(parse_with("  cycle_budget_work: 1900000 ", "  cycle_budget_work: 0 ")
                  .loop.cycle_budget_work,
              0u);  // no budget
    expect_config_error("  cycle_budget_work: 1900000 ", "  cycle_budget_work: -1 ",
                        "bad.yaml: loop.cycle_budget_work: must be >= 0");
    expect_config_error("  cycle_budget_work: 1900000 ", "  cycle_budget_ms: 50.0 ",
                        "loop.cycle_budget_ms: replaced by cycle_budget_work");
}

TEST(PlannerSettings, ApproachSpeedFactorsAreFractionsAndTheFirstIsTheLoops) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.approach_speed_factors, (std::vector<double>{1.0, 0.5, 0.75, 0.25}));
    EXPECT_DOUBLE_EQ(s.loop.approach_speed_factor, 1.0);
    for (const char* bad : {"[]", "[1.0, 1.5]", "[-0.5]"}) {
        expect_config_error("approach_speed_factors: [1.0, 0.5, 0.75, 0.25]",
                            std::string("approach_speed_factors: ") + bad,
                            "approach_speed_factors");
    }
}

TEST(PlannerSettings, LongitudinalJerkFactorsArePositiveAndAtLeastOne) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    ASSERT_FALSE(s.loop.longitudinal_jerk_factors.empty());
    EXPECT_EQ(s.loop.longitudinal_jerk_factors.front(), 1.0);  // the regular run's weight
    const std::string text = test::read_text(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    const std::size_t at = text.find("longitudinal_jerk_factors: [");
    ASSERT_NE(at, std::string::npos);
    const std::string shipped = text.substr(at, text.find(']', at) + 1 - at);
    for (const char* bad : {"[]", "[1.0, 0.0]", "[-0.5]", "[1000]"}) {
        expect_config_error(shipped, std::string("longitudinal_jerk_factors: ") + bad,
                            "longitudinal_jerk_factors");
    }
}

TEST(PlannerSettings, InitialSteeringFactorsAreApproachFactorsAndSteerTheirRuns) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.initial_steering_factors, (std::vector<double>{1.0}));
    EXPECT_TRUE(s.loop.steered(1.0));
    EXPECT_FALSE(s.loop.steered(0.5));
    // The loop's own setting is the first factor's (what `simulate` runs).
    EXPECT_TRUE(s.loop.initial_steering_from_reference);
    expect_config_error("initial_steering_factors: [1.0]", "initial_steering_factors: [0.7]",
                        "bad.yaml: loop.initial_steering_factors: each must be one of "
                        "approach_speed_factors");
    const auto none = parse_with("initial_steering_factors: [1.0]", "initial_steering_factors: []");
    EXPECT_FALSE(none.loop.initial_steering_from_reference);
    EXPECT_FALSE(none.loop.steered(1.0));
    const auto both =
        parse_with("initial_steering_factors: [1.0]", "initial_steering_factors: [0.5, 1.0]");
    EXPECT_TRUE(both.loop.steered(0.5));
    EXPECT_TRUE(both.loop.steered(1.0));
}

TEST(PlannerSettings, LastResortMarginsAreSmallerThanTheSafetyMargin) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.last_resort_margins_m, (std::vector<double>{0.1, 0.05, 0.0}));
    for (const char* bad : {"[0.1, 0.2]", "[-0.01]"})
        expect_config_error("[0.1, 0.05, 0.0]", bad, "last_resort_margins_m");
}

TEST(PlannerSettings, RetryVariantsAreEachOptionAloneThenBoth) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    // As when the first factor's run starts with straight wheels.
    const auto v = s.retry.variants(s.sampling, s.loop.goal_search_level_max, false);
    ASSERT_EQ(v.size(), 9u);
    EXPECT_EQ(v[0].name, "accel_up_fraction 0.5");
    EXPECT_DOUBLE_EQ(v[0].sampling.accel_up_fraction, 0.5);
    EXPECT_DOUBLE_EQ(v[0].sampling.d_max, s.sampling.d_max);
    EXPECT_EQ(v[1].name, "lateral_span_m 5");
    EXPECT_DOUBLE_EQ(v[1].sampling.d_min, -5.0);
    EXPECT_DOUBLE_EQ(v[1].sampling.d_max, 5.0);
    EXPECT_DOUBLE_EQ(v[1].sampling.accel_up_fraction, s.sampling.accel_up_fraction);
    EXPECT_DOUBLE_EQ(v[2].sampling.accel_up_fraction, 0.5);
    EXPECT_DOUBLE_EQ(v[2].sampling.d_min, -5.0);
    EXPECT_TRUE(v[2].sampling.lateral_delays.empty());
    EXPECT_EQ(v[3].name, "lateral_delays_s 0.5 1 1.5, lateral_span_m 5");
    EXPECT_EQ(v[3].sampling.lateral_delays, (std::vector<double>{0.5, 1.0, 1.5}));
    EXPECT_DOUBLE_EQ(v[3].sampling.d_max, 5.0);
    EXPECT_DOUBLE_EQ(v[3].sampling.accel_up_fraction, s.sampling.accel_up_fraction);
    EXPECT_FALSE(v[3].initial_steering_from_reference);
    EXPECT_EQ(v[4].name, "initial_steering");
    EXPECT_TRUE(v[4].initial_steering_from_reference);
    EXPECT_DOUBLE_EQ(v[4].sampling.d_max, s.sampling.d_max);
    EXPECT_FALSE(v[4].goal_search_level_max.has_value());
    // Last, the acceleration with the dense goal search; none while the regular runs search as
    // densely already.
    EXPECT_EQ(v[5].name, "accel_up_fraction 0.5, goal_search_level_max 4");
    EXPECT_DOUBLE_EQ(v[5].sampling.accel_up_fraction, 0.5);
    EXPECT_DOUBLE_EQ(v[5].sampling.d_max, s.sampling.d_max);
    EXPECT_EQ(v[5].goal_search_level_max, 4);
    EXPECT_FALSE(v[5].initial_steering_from_reference);
    // Very last, the acceleration with the hurry factor as the approach speed factor.
    EXPECT_EQ(v[6].name, "approach_speed_factor 1.5, accel_up_fraction 0.5");
    EXPECT_EQ(v[6].approach_speed_factor, 1.5);
    EXPECT_DOUBLE_EQ(v[6].sampling.accel_up_fraction, 0.5);
    EXPECT_FALSE(v[6].goal_search_level_max.has_value());
    // Then the goal dashes, with the lateral span as their offsets' and the regular sampling.
    EXPECT_EQ(v[7].name, "goal_dash");
    ASSERT_TRUE(v[7].goal_dash.has_value());
    EXPECT_EQ(v[7].goal_dash->accel_fractions, (std::vector<double>{0.6, 0.8, 1.0}));
    EXPECT_DOUBLE_EQ(v[7].goal_dash->offset_span_m, 5.0);
    EXPECT_DOUBLE_EQ(v[7].goal_dash->offset_step_m, 0.5);
    EXPECT_EQ(v[7].goal_dash->turns, 12);
    EXPECT_EQ(v[7].goal_dash->max_steps, 3'000'000u);
    EXPECT_DOUBLE_EQ(v[7].sampling.accel_up_fraction, s.sampling.accel_up_fraction);
    // After them the yield run: the regular sampling, every rung preferring ends that can stop
    // clear for 5 s (braking at half a_max).
    EXPECT_EQ(v[8].name, "yield_hold_s 5");
    ASSERT_TRUE(v[8].end_hold.has_value());
    EXPECT_DOUBLE_EQ(v[8].end_hold->seconds, 5.0);
    EXPECT_DOUBLE_EQ(v[8].end_hold->brake_fraction, 0.5);
    EXPECT_DOUBLE_EQ(v[8].sampling.d_max, s.sampling.d_max);
    EXPECT_FALSE(v[8].goal_dash.has_value());
    for (std::size_t i = 0; i < 8; ++i)
        EXPECT_FALSE(v[i].end_hold.has_value()) << i;
    for (std::size_t i = 0; i < 7; ++i)
        EXPECT_FALSE(v[i].goal_dash.has_value()) << i;
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_FALSE(v[i].approach_speed_factor.has_value()) << i;
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_FALSE(v[i].goal_search_level_max.has_value()) << i;
    EXPECT_EQ(s.retry.variants(s.sampling, 4, false).size(), 8u);
    // The first factor's run started steered: the same variants but the steered one, each
    // with straight wheels.
    const auto w = s.retry.variants(s.sampling, s.loop.goal_search_level_max, true);
    ASSERT_EQ(w.size(), 8u);
    for (std::size_t i = 0; i < w.size(); ++i) {
        EXPECT_EQ(w[i].name, v[i < 4 ? i : i + 1].name) << i;
        EXPECT_FALSE(w[i].initial_steering_from_reference) << i;
    }
    RetryConfig goal_only{0.0, 0.0, {}, false, 3, 0.0, {}, 0.5, 12, 0, 0.0, 0.5};
    const auto g = goal_only.variants(s.sampling, 2, false);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].name, "goal_search_level_max 3");
    EXPECT_DOUBLE_EQ(g[0].sampling.accel_up_fraction, s.sampling.accel_up_fraction);
    // An option no wider than the regular sampling is no variant.
    RetryConfig narrow{0.0, 2.0, {}, false, 2, 0.0, {}, 0.5, 12, 0, 0.0, 0.5};
    EXPECT_TRUE(narrow.variants(s.sampling, 2, false).empty());
    expect_config_error("  lateral_span_m: 5.0", "  lateral_span_m: -1.0", "lateral_span_m");
    expect_config_error("  goal_search_level_max: 4  ", "  goal_search_level_max: 9  ",
                        "goal_search_level_max");
    expect_config_error("  accel_up_fraction: 0.5 ", "  accel_up_fraction: 1.5 ",
                        "accel_up_fraction");
    for (const char* bad : {"  hurry_speed_factor: 0.9 ", "  hurry_speed_factor: 3.5 "})
        expect_config_error("  hurry_speed_factor: 1.5 ", bad, "hurry_speed_factor");
    for (const char* bad : {"goal_dash_accel_fractions: [0.0]", "goal_dash_accel_fractions: [1.5]"})
        expect_config_error("goal_dash_accel_fractions: [0.6, 0.8, 1.0]", bad,
                            "goal_dash_accel_fractions");
    expect_config_error("goal_dash_turns: 12", "goal_dash_turns: 0", "goal_dash_turns");
    expect_config_error("yield_hold_s: 5.0", "yield_hold_s: -1.0", "yield_hold_s");
    expect_config_error("yield_brake_fraction: 0.5", "yield_brake_fraction: 0.0",
                        "yield_brake_fraction");
    expect_config_error("goal_dash_max_steps: 3000000", "goal_dash_max_steps: -1",
                        "goal_dash_max_steps");
    expect_config_error("goal_dash_offset_step_m: 0.5", "goal_dash_offset_step_m: 0.0",
                        "goal_dash_offset_step_m");
    expect_config_error("lateral_delays_s: [0.5, 1.0, 1.5]", "lateral_delays_s: [0.0]",
                        "lateral_delays_s");
    expect_config_error("  lateral_delays_s: []  ", "  lateral_delays_s: [4.0]  ",
                        "sampling.lateral_delays_s");
}

TEST(PlannerSettings, ManoeuvreAccelerationsAreFractionsOfAMax) {
    const auto s = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    EXPECT_EQ(s.loop.manoeuvre_accelerations.size(), 5u);
    EXPECT_EQ(s.loop.manoeuvre_steering_angles, 9);
    expect_config_error("manoeuvre_accelerations: [-1.0,", "manoeuvre_accelerations: [-1.5,",
                        "manoeuvre_accelerations");
    expect_config_error("manoeuvre_steering_angles: 9", "manoeuvre_steering_angles: -1",
                        "manoeuvre_steering_angles");
}

}  // namespace
}  // namespace frenetix::planner

namespace frenetix::planner {
namespace {

// A settings struct built in code (a library user's, a test's) plans as the shipped files do:
// every default equals the YAML's value, section by section.
TEST(SettingsDefaults, EqualTheShippedYaml) {
    const std::string dir = FRENETIX_TEST_CONFIG_DIR;
    const PlannerSettings shipped = load_planner_settings(dir + "/planner.yaml");
    const PlannerSettings built;
    EXPECT_EQ(shipped.vehicle_type, built.vehicle_type);
    EXPECT_TRUE(shipped.sampling == built.sampling) << "sampling";
    EXPECT_TRUE(shipped.evaluator == built.evaluator) << "evaluator";
    EXPECT_TRUE(shipped.costs == built.costs) << "costs";
    EXPECT_TRUE(shipped.loop == built.loop) << "loop";
    EXPECT_TRUE(shipped.prediction == built.prediction) << "prediction";
    EXPECT_TRUE(shipped.road == built.road) << "road";
    EXPECT_TRUE(shipped.retry == built.retry) << "retry";
    EXPECT_TRUE(shipped == built);

    const curvilinear::RouteSettings route = curvilinear::load_route_settings(dir + "/route.yaml");
    const curvilinear::RouteSettings route_built;
    EXPECT_TRUE(route.route == route_built.route) << "route";
    EXPECT_TRUE(route.reference_path == route_built.reference_path) << "reference_path";
    EXPECT_TRUE(route.frame == route_built.frame) << "frame";

    ConfigNode checker = ConfigNode::load_file(dir + "/checker.yaml");
    EXPECT_TRUE(costs::Tr1Weights::from_config(checker.child("tr1")) == costs::Tr1Weights{});
    EXPECT_TRUE(checks::RoadConfig::from_config(checker.child("road")) == checks::RoadConfig{});
    checker.finish();
}

// The comparison sees every field: one changed value makes the structs differ.
TEST(SettingsDefaults, ComparisonSeesAChangedField) {
    PlannerSettings a, b;
    EXPECT_TRUE(a == b);
    b.loop.reach_margin_m += 1.0;
    EXPECT_FALSE(a == b);
    b = a;
    b.retry.lateral_delays_s.pop_back();
    EXPECT_FALSE(a == b);
    b = a;
    b.sampling.lateral_delays.push_back(0.5);
    EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace frenetix::planner
