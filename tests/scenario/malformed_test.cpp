// Bad input: every case must throw ScenarioError naming the file, the line and the element, and
// never return a model.
#include <gtest/gtest.h>

#include <frenetix/scenario/scenario_error.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::scenario {
namespace {

using test::replace_once;
using test::small_scenario_xml;

struct Expected {
    int line = 0;         // 0: any line > 0; -1: not checked (no line exists)
    std::string element;  // substring of the element path
    std::string message;  // substring of the message
};

void expect_error(const std::string& xml, const Expected& e) {
    test::TempDir dir;
    const auto file = dir.write("bad.xml", xml);
    try {
        (void)read_scenario(file);
        FAIL() << "no error for expected '" << e.message << "'";
    } catch (const ScenarioError& err) {
        EXPECT_EQ(err.file(), file.string());
        if (e.line > 0) {
            EXPECT_EQ(err.line(), e.line) << err.what();
        } else if (e.line == 0) {
            EXPECT_GT(err.line(), 0) << err.what();
        }
        EXPECT_NE(err.element().find(e.element), std::string::npos) << err.what();
        EXPECT_NE(err.message().find(e.message), std::string::npos) << err.what();
        // The one-line form carries all of it.
        EXPECT_NE(std::string(err.what()).find(file.string()), std::string::npos);
    }
}

int line_of(const std::string& xml, const std::string& needle) {
    const auto pos = xml.find(needle);
    EXPECT_NE(pos, std::string::npos) << needle;
    return 1 +
           static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(pos), '\n'));
}

TEST(Malformed, FixtureItselfIsValid) {
    EXPECT_NO_THROW((void)read_scenario_from_string(small_scenario_xml()));
}

TEST(Malformed, MissingFile) {
    try {
        (void)read_scenario("/nonexistent/dir/scenario.xml");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(e.file(), "/nonexistent/dir/scenario.xml");
        EXPECT_NE(e.message().find("not found"), std::string::npos) << e.what();
    }
}

TEST(Malformed, EmptyFile) {
    expect_error("", {-1, "", "empty"});
}

TEST(Malformed, TruncatedFile) {
    const std::string xml = small_scenario_xml();
    expect_error(xml.substr(0, xml.size() / 2), {0, "", "malformed XML"});
}

TEST(Malformed, WrongRootElement) {
    expect_error("<?xml version=\"1.0\"?>\n<scenario/>\n", {2, "scenario", "<commonRoad>"});
}

TEST(Malformed, UnknownVersion2017aIsRefusedByName) {
    const auto xml = replace_once(small_scenario_xml(), "commonRoadVersion=\"2020a\"",
                                  "commonRoadVersion=\"2017a\"");
    expect_error(xml, {2, "commonRoad", "format version '2017a' is not supported"});
}

TEST(Malformed, MissingVersionAttribute) {
    const auto xml = replace_once(small_scenario_xml(), "commonRoadVersion=\"2020a\" ", "");
    expect_error(xml, {2, "commonRoad", "missing required attribute 'commonRoadVersion'"});
}

TEST(Malformed, BadTimeStepSize) {
    expect_error(
        replace_once(small_scenario_xml(), "timeStepSize=\"0.1\"", "timeStepSize=\"fast\""),
        {2, "commonRoad", "timeStepSize"});
    expect_error(replace_once(small_scenario_xml(), "timeStepSize=\"0.1\"", "timeStepSize=\"0\""),
                 {2, "commonRoad", "positive"});
}

TEST(Malformed, WrongNumberFormat) {
    const std::string xml = replace_once(
        small_scenario_xml(), "<x>50.0</x><y>1.75</y></point>\n      <lineMarking>dashed",
        "<x>5O.0</x><y>1.75</y></point>\n      <lineMarking>dashed");
    expect_error(xml, {line_of(xml, "5O.0"), "lanelet[id=1]/leftBound/point/x", "'5O.0'"});
}

TEST(Malformed, NaNAndInfinityAreRejected) {
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "1e999"}) {
        const std::string xml = replace_once(small_scenario_xml(), "<velocity><exact>8.0</exact>",
                                             std::string("<velocity><exact>") + bad + "</exact>");
        expect_error(xml, {line_of(xml, std::string("<exact>") + bad), "planningProblem[id=40]",
                           "finite number"});
    }
}

TEST(Malformed, NonIntegerTimeStep) {
    const std::string xml = replace_once(small_scenario_xml(), "<time><exact>2</exact></time>",
                                         "<time><exact>2.5</exact></time>");
    expect_error(xml, {line_of(xml, "2.5"), "trajectory/state/time/exact", "integer"});
}

TEST(Malformed, MissingRequiredElements) {
    struct Case {
        std::string from, to, element, message;
    };
    const std::vector<Case> cases = {
        {"    <rightBound>\n      <point><x>0.0</x><y>-1.75</y></point>\n      "
         "<point><x>50.0</x><y>-1.75</y></point>\n      <lineMarking>solid</lineMarking>\n    "
         "</rightBound>\n",
         "", "lanelet[id=1]", "<rightBound>"},
        {"    <laneletType>sidewalk</laneletType>\n", "", "lanelet[id=3]", "<laneletType>"},
        {"    <type>car</type>\n", "", "dynamicObstacle[id=31]", "<type>"},
        {"    <shape><rectangle><length>4.0</length><width>1.8</width></rectangle></shape>\n", "",
         "dynamicObstacle[id=31]", "<shape>"},
        {"<length>4.0</length>", "", "rectangle", "<length>"},
        {"      <velocity><exact>8.0</exact></velocity>\n", "",
         "planningProblem[id=40]/initialState", "<velocity>"},
        {"      <time><intervalStart>70</intervalStart><intervalEnd>80</intervalEnd></time>\n", "",
         "goalState", "<time>"},
        {"<orientation><exact>0.0</exact></orientation>\n      <time><exact>0</exact></time>\n     "
         " <velocity><exact>10.0</exact></velocity>",
         "<time><exact>0</exact></time>\n      <velocity><exact>10.0</exact></velocity>",
         "dynamicObstacle[id=31]/initialState", "<orientation>"},
        {"<trafficSignID>274</trafficSignID>", "", "trafficSignElement", "<trafficSignID>"},
        {"<exact>0.5</exact>", "<intervalStart>0.5</intervalStart>", "acceleration",
         "<intervalEnd>"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.message);
        expect_error(replace_once(small_scenario_xml(), c.from, c.to), {0, c.element, c.message});
    }
}

TEST(Malformed, UnknownEnumerationValues) {
    expect_error(replace_once(small_scenario_xml(), "<type>car</type>", "<type>spaceship</type>"),
                 {0, "dynamicObstacle[id=31]/type", "unknown obstacle type 'spaceship'"});
    expect_error(replace_once(small_scenario_xml(), "<laneletType>sidewalk</laneletType>",
                              "<laneletType>river</laneletType>"),
                 {0, "lanelet[id=3]/laneletType", "'river'"});
    expect_error(replace_once(small_scenario_xml(), "<adjacentLeft ref=\"3\" drivingDir=\"same\"/>",
                              "<adjacentLeft ref=\"3\" drivingDir=\"sideways\"/>"),
                 {0, "adjacentLeft", "drivingDir"});
}

TEST(Malformed, DanglingLaneletReferences) {
    {
        const std::string xml =
            replace_once(small_scenario_xml(), "<successor ref=\"2\"/>", "<successor ref=\"77\"/>");
        expect_error(
            xml, {line_of(xml, "<lanelet id=\"1\">"), "lanelet[id=1]", "77, which does not exist"});
    }
    {
        const std::string xml =
            replace_once(small_scenario_xml(), "<lanelet ref=\"2\"/>", "<lanelet ref=\"88\"/>");
        expect_error(xml, {line_of(xml, "<planningProblem id=\"40\">"), "planningProblem[id=40]",
                           "88, which does not exist"});
    }
    {
        // A reference to an element of the wrong kind is dangling too.
        const std::string xml = replace_once(small_scenario_xml(), "<adjacentLeft ref=\"3\"",
                                             "<adjacentLeft ref=\"31\"");
        expect_error(xml, {0, "lanelet[id=1]", "31, which is not a lanelet"});
    }
    {
        const std::string xml = replace_once(small_scenario_xml(), "<incomingLanelet ref=\"3\"/>",
                                             "<incomingLanelet ref=\"4\"/>");
        expect_error(xml, {0, "intersection[id=20]", "4, which does not exist"});
    }
}

TEST(Malformed, DuplicateIds) {
    const std::string xml = replace_once(small_scenario_xml(), "<dynamicObstacle id=\"31\">",
                                         "<dynamicObstacle id=\"2\">");
    expect_error(xml, {line_of(xml, "<dynamicObstacle id=\"2\">"), "dynamicObstacle[id=2]",
                       "already used by the element on line " +
                           std::to_string(line_of(xml, "<lanelet id=\"2\">"))});
}

TEST(Malformed, MismatchedBoundPointCounts) {
    const std::string xml =
        replace_once(small_scenario_xml(), "      <point><x>75.0</x><y>1.75</y></point>\n", "");
    expect_error(xml, {line_of(xml, "<lanelet id=\"2\">"), "lanelet[id=2]",
                       "leftBound has 2 points but rightBound has 3"});
}

TEST(Malformed, BoundWithOnePoint) {
    const std::string xml = replace_once(
        small_scenario_xml(),
        "      <point><x>0.0</x><y>5.25</y></point>\n      <point><x>50.0</x><y>5.25</y></point>\n",
        "      <point><x>0.0</x><y>5.25</y></point>\n");
    expect_error(xml, {0, "lanelet[id=3]/leftBound", "at least 2"});
}

TEST(Malformed, TrajectoryTimeGoingBackwards) {
    const std::string xml = replace_once(small_scenario_xml(), "<time><exact>2</exact></time>",
                                         "<time><exact>1</exact></time>");
    expect_error(xml, {0, "dynamicObstacle[id=31]/trajectory/state", "does not come after"});
}

TEST(Malformed, InvertedInterval) {
    const std::string xml = replace_once(
        small_scenario_xml(), "<intervalStart>70</intervalStart><intervalEnd>80</intervalEnd>",
        "<intervalStart>80</intervalStart><intervalEnd>70</intervalEnd>");
    expect_error(xml, {0, "goalState/time", "greater than intervalEnd"});
}

TEST(Malformed, DegenerateShapes) {
    expect_error(replace_once(small_scenario_xml(), "<radius>0.5</radius>", "<radius>-1</radius>"),
                 {0, "circle", "positive radius"});
    expect_error(
        replace_once(small_scenario_xml(), "          <point><x>65.0</x><y>1.0</y></point>\n", ""),
        {0, "polygon", "at least 3"});
}

TEST(Malformed, NoPlanningProblem) {
    std::string xml = small_scenario_xml();
    const auto begin = xml.find("  <planningProblem");
    const auto end = xml.find("</planningProblem>\n") + std::string("</planningProblem>\n").size();
    xml.erase(begin, end - begin);
    try {
        (void)read_scenario_from_string(xml, "nopp.xml");
        FAIL();
    } catch (const ScenarioError& e) {
        EXPECT_EQ(e.file(), "nopp.xml");
        EXPECT_NE(e.message().find("no <planningProblem>"), std::string::npos) << e.what();
    }
}

TEST(Malformed, QuirksOfPublishedFilesAreWarnings) {
    std::string xml = replace_once(small_scenario_xml(), "<trafficSignRef ref=\"10\"/>",
                                   "<trafficSignRef ref=\"10\"/><trafficSignRef ref=\"4000\"/>");
    xml = replace_once(xml, "<isLeftOf ref=\"22\"/>", "<isLeftOf ref=\"3\"/>");
    xml = replace_once(xml, "<planningProblem id=\"40\">", "<planningProblem id=\"31\">");
    const Scenario s = read_scenario_from_string(xml, "quirks.xml");
    ASSERT_EQ(s.warnings().size(), 3u);
    auto warned = [&](const std::string& text) {
        return std::any_of(s.warnings().begin(), s.warnings().end(), [&](const std::string& w) {
            return w.find(text) != std::string::npos && w.find("quirks.xml:") == 0;
        });
    };
    EXPECT_TRUE(warned("<lanelet[id=1]>: trafficSign 4000 does not exist"));
    EXPECT_TRUE(warned("isLeftOf of incoming 21 refers to 3"));
    EXPECT_TRUE(warned("<planningProblem[id=31]>: ID is also used"));
    EXPECT_EQ(s.find_lanelet(1)->traffic_sign_refs, std::vector<int>{10});
    EXPECT_FALSE(s.data().intersections[0].incomings[0].is_left_of.has_value());
    EXPECT_NE(s.find_planning_problem(31), nullptr);
    EXPECT_NE(s.find_obstacle(31), nullptr);
}

}  // namespace
}  // namespace frenetix::scenario
