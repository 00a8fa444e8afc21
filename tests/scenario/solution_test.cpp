#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/scenario/scenario_error.hpp>
#include <frenetix/scenario/solution.hpp>

#include "../support/test_support.hpp"

namespace frenetix::scenario {
namespace {

Solution ks_solution(int states) {
    Solution s;
    s.scenario_id = "DEU_Frankfurt-34_11_I-1";
    s.date = "2026-12-14T10:00:00";
    s.computation_time = 1.25;
    s.processor_name = "test cpu";
    PlanningProblemSolution pp;
    pp.planning_problem_id = 30315;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < states; ++k) {
        SolutionState st;
        st.time = k;
        st.x = 468632.1998 + 3.4 * k + u(rng) * 1e-3;
        st.y = 5544562.3802 - 1.0 * k;
        st.orientation = -2.851 + 0.001 * u(rng);
        st.velocity = 34.401 + u(rng);
        st.steering_angle = 0.01 * u(rng);
        pp.states.push_back(st);
    }
    s.problems.push_back(pp);
    return s;
}

TEST(Solution, BenchmarkIdAndFileName) {
    const Solution s = ks_solution(3);
    EXPECT_EQ(s.benchmark_id(), "KS1:TR1:DEU_Frankfurt-34_11_I-1:2020a");
    EXPECT_EQ(s.file_name(), "solution_KS1:TR1:DEU_Frankfurt-34_11_I-1:2020a.xml");
    Solution two = s;
    two.problems.push_back(s.problems[0]);
    two.problems[1].vehicle_type = 2;
    two.problems[1].cost_function = CostFunction::SA1;
    EXPECT_EQ(two.benchmark_id(), "[KS1,KS2]:[TR1,SA1]:DEU_Frankfurt-34_11_I-1:2020a");
}

TEST(Solution, KsRoundTripIsExact) {
    const Solution s = ks_solution(201);
    const std::string xml = solution_to_xml_string(s);
    EXPECT_NE(xml.find("<ksTrajectory planningProblem=\"30315\">"), std::string::npos);
    EXPECT_NE(xml.find("<steeringAngle>"), std::string::npos);
    EXPECT_EQ(read_solution_from_string(xml), s);
}

TEST(Solution, OtherModelsAndInputVectorsRoundTrip) {
    Solution s = ks_solution(4);
    s.problems[0].vehicle_model = VehicleModel::ST;
    s.problems[0].vehicle_type = 2;
    s.problems[0].cost_function = CostFunction::SM1;
    for (auto& st : s.problems[0].states) {
        st.yaw_rate = 0.1 * st.time;
        st.slip_angle = -0.01 * st.time;
    }
    PlanningProblemSolution pm;
    pm.planning_problem_id = 2;
    pm.vehicle_model = VehicleModel::PM;
    pm.vehicle_type = 3;
    pm.cost_function = CostFunction::WX1;
    pm.states = {{0, 1.0, 2.0, 0.0, 3.0, 0.0, -0.5}, {1, 1.3, 1.95, 0.0, 3.1, 0.0, -0.4}};
    s.problems.push_back(pm);
    PlanningProblemSolution in;
    in.planning_problem_id = 3;
    in.is_input_vector = true;
    in.inputs = {{0, 1.5, 0.1}, {1, -2.0, -0.05}};
    s.problems.push_back(in);
    const std::string xml = solution_to_xml_string(s);
    EXPECT_EQ(read_solution_from_string(xml), s);
    EXPECT_EQ(s.benchmark_id(), "[ST2,PM3,KS1]:[SM1,WX1,TR1]:DEU_Frankfurt-34_11_I-1:2020a");
}

TEST(Solution, WritesAtomicallyUnderConventionalName) {
    test::TempDir dir;
    const Solution s = ks_solution(10);
    const auto file = dir.path() / s.file_name();
    write_solution(s, file);
    EXPECT_EQ(read_solution(file), s);
}

/// Sets SOURCE_DATE_EPOCH for one scope (unset: nullptr), restoring what was there.
class SourceDateEpoch {
  public:
    explicit SourceDateEpoch(const char* value) {
        if (const char* old = std::getenv("SOURCE_DATE_EPOCH"))
            old_ = old;
        if (value != nullptr)
            ::setenv("SOURCE_DATE_EPOCH", value, 1);
        else
            ::unsetenv("SOURCE_DATE_EPOCH");
    }
    ~SourceDateEpoch() {
        if (old_)
            ::setenv("SOURCE_DATE_EPOCH", old_->c_str(), 1);
        else
            ::unsetenv("SOURCE_DATE_EPOCH");
    }
    SourceDateEpoch(const SourceDateEpoch&) = delete;
    SourceDateEpoch& operator=(const SourceDateEpoch&) = delete;

  private:
    std::optional<std::string> old_;
};

// A solution without a date gets the time of writing, or SOURCE_DATE_EPOCH's (86,400 s after
// 1970 is 2 January 1970, 00:00:00 UTC), so that the same run writes the same bytes.
TEST(Solution, TheDateFollowsSourceDateEpochAndABadOneIsRefusedByName) {
    Solution s = ks_solution(3);
    s.date.clear();
    {
        const SourceDateEpoch epoch("86400");
        const std::string xml = solution_to_xml_string(s);
        EXPECT_NE(xml.find("date=\"1970-01-02T00:00:00\""), std::string::npos) << xml;
        EXPECT_EQ(solution_to_xml_string(s), xml);
    }
    for (const char* bad : {"", "12abc", "-5", "1.5", " 7"}) {
        const SourceDateEpoch epoch(bad);
        try {
            (void)solution_to_xml_string(s);
            ADD_FAILURE() << "'" << bad << "' was accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("SOURCE_DATE_EPOCH"), std::string::npos)
                << e.what();
        }
    }
    const SourceDateEpoch unset(nullptr);
    EXPECT_EQ(solution_to_xml_string(s).find("date=\"1970-"), std::string::npos);
}

TEST(Solution, RefusesNonFiniteValuesAndEmptySolutions) {
    Solution s = ks_solution(3);
    s.problems[0].states[1].velocity = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW((void)solution_to_xml_string(s), std::invalid_argument);
    Solution empty;
    empty.scenario_id = "X";
    EXPECT_THROW((void)solution_to_xml_string(empty), std::invalid_argument);
}

TEST(Solution, ReadsThePublicFixtureLayout) {
    // The element layout of commonroad-io's solution fixture (values made up here).
    const std::string xml = R"(<?xml version="1.0" ?>
<CommonRoadSolution benchmark_id="KS2:SM1:DEU_Ibbenbueren-10_2_T-1:2020a" computation_time="27.66" date="2021-01-02">
  <ksTrajectory planningProblem="1">
    <ksState><x>622.2</x><y>950.4</y><steeringAngle>0.0</steeringAngle><velocity>8.0</velocity><orientation>-0.23</orientation><time>0</time></ksState>
    <ksState><time>1</time><orientation>-0.231</orientation><x>623.0</x><y>950.2</y><velocity>8.1</velocity><steeringAngle>0.001</steeringAngle></ksState>
  </ksTrajectory>
</CommonRoadSolution>)";
    const Solution s = read_solution_from_string(xml);
    EXPECT_EQ(s.scenario_id, "DEU_Ibbenbueren-10_2_T-1");
    EXPECT_EQ(s.date, "2021-01-02");
    EXPECT_DOUBLE_EQ(*s.computation_time, 27.66);
    ASSERT_EQ(s.problems.size(), 1u);
    EXPECT_EQ(s.problems[0].vehicle_type, 2);
    EXPECT_EQ(s.problems[0].cost_function, CostFunction::SM1);
    ASSERT_EQ(s.problems[0].states.size(), 2u);
    EXPECT_DOUBLE_EQ(s.problems[0].states[1].x, 623.0);
    EXPECT_DOUBLE_EQ(s.problems[0].states[1].steering_angle, 0.001);
}

TEST(Solution, MalformedInputNamesTheElement) {
    const std::string good = solution_to_xml_string(ks_solution(3));
    struct Case {
        std::string from, to, message;
    };
    const std::vector<Case> cases = {
        {"KS1:TR1:DEU_Frankfurt-34_11_I-1:2020a", "KS1:TR1:2020a", "four parts"},
        {"KS1:TR1:", "XX1:TR1:", "unknown vehicle ID 'XX1'"},
        {"KS1:TR1:", "KS1:ZZ9:", "unknown cost function 'ZZ9'"},
        {"<time>1</time>", "<time>5</time>", "does not follow"},
        {"<ksTrajectory", "<pmTrajectory", "expected <ksTrajectory>"},
        {"</ksTrajectory>", "</pmTrajectory>", "malformed XML"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.message);
        std::string xml = good;
        const auto pos = xml.find(c.from);
        ASSERT_NE(pos, std::string::npos);
        xml.replace(pos, c.from.size(), c.to);
        if (c.from == "<ksTrajectory") {  // keep the XML well formed
            xml.replace(xml.find("</ksTrajectory>"), 15, "</pmTrajectory>");
        }
        try {
            (void)read_solution_from_string(xml, "sol.xml");
            FAIL() << "no error";
        } catch (const ScenarioError& e) {
            EXPECT_EQ(e.file(), "sol.xml");
            EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
        }
    }
    // A missing field in a state names the state element.
    std::string xml = good;
    const auto pos = xml.find("<velocity>");
    xml.erase(pos, xml.find("</velocity>", pos) + 11 - pos);
    try {
        (void)read_solution_from_string(xml, "sol.xml");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_NE(e.element().find("ksTrajectory[planningProblem"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace frenetix::scenario
