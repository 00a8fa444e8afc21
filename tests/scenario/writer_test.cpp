// The 2020a writer: read -> write -> read reproduces the model exactly; 2018b input becomes valid
// 2020a; numbers survive in full precision.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "../support/test_support.hpp"

namespace frenetix::scenario {
namespace {

TEST(Writer, FixtureRoundTripIsExact) {
    const Scenario a = read_scenario_from_string(test::small_scenario_xml());
    const std::string xml = to_xml_string(a);
    const Scenario b = read_scenario_from_string(xml, "rewritten");
    EXPECT_EQ(a.data(), b.data());
    // And writing again gives the same text (the writer is deterministic).
    EXPECT_EQ(xml, to_xml_string(b));
}

TEST(Writer, FormatRealRoundTripsRandomDoubles) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-30, 30);
    for (int i = 0; i < 10000; ++i) {
        const double v = std::ldexp(mantissa(rng), exponent(rng));
        const std::string text = format_real(v);
        EXPECT_EQ(std::stod(text), v) << text;
    }
    EXPECT_EQ(format_real(0.1), "0.1");
    EXPECT_EQ(format_real(-2.0), "-2");
    EXPECT_EQ(format_real(468632.1998), "468632.1998");
}

TEST(Writer, Converts2018bTo2020a) {
    const std::string xml = test::small_2018b_xml();
    const Scenario old = read_scenario_from_string(xml);
    const Scenario now = read_scenario_from_string(to_xml_string(old));
    EXPECT_EQ(now.meta().format_version, FormatVersion::v2020a);
    EXPECT_EQ(now.meta().tags, old.meta().tags);
    // The 2018b speed limit became a US max-speed sign with a fresh ID.
    EXPECT_DOUBLE_EQ(*now.speed_limit(1), 13.4112);
    ASSERT_EQ(now.find_lanelet(1)->traffic_sign_refs.size(), 1u);
    const TrafficSign* sign = now.find_traffic_sign(now.find_lanelet(1)->traffic_sign_refs[0]);
    ASSERT_NE(sign, nullptr);
    EXPECT_GT(sign->id, 9);
    EXPECT_EQ(sign->elements[0].sign_id, "R2-1");
    EXPECT_EQ(now.find_lanelet(1)->types, std::vector<LaneletType>{LaneletType::unknown});
    // Static obstacles come first in 2020a; nothing else changes.
    EXPECT_EQ(now.obstacles()[0].id, 5);
    EXPECT_EQ(*now.find_obstacle(6), *old.find_obstacle(6));
    EXPECT_EQ(*now.find_planning_problem(9), *old.find_planning_problem(9));
}

TEST(Writer, WritesFileAtomically) {
    test::TempDir dir;
    const Scenario s = read_scenario_from_string(test::small_scenario_xml());
    const auto file = dir.path() / "out.xml";
    write_scenario(s, file);
    EXPECT_EQ(read_scenario(file).data(), s.data());
    // No temporary file is left behind.
    int entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) {
        ++entries;
    }
    EXPECT_EQ(entries, 1);
    EXPECT_THROW(write_scenario(s, dir.path() / "missing" / "out.xml"), std::runtime_error);
}

}  // namespace
}  // namespace frenetix::scenario
