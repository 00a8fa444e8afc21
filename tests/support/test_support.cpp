#include "test_support.hpp"

#include <array>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>

#include <frenetix/corpus/manifest.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>

namespace frenetix::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
    std::random_device rd;
    for (int attempt = 0; attempt < 100; ++attempt) {
        fs::path p = fs::temp_directory_path() / ("frenetix-test-" + std::to_string(rd()));
        if (fs::create_directory(p)) {
            path_ = p;
            return;
        }
    }
    throw std::runtime_error("cannot create a temporary directory");
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, std::string_view content) const {
    const fs::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!out) {
        throw std::runtime_error("cannot write " + p.string());
    }
    return p;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw std::runtime_error("cannot read " + file.string());
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CommandResult run_command(const std::string& command_line) {
    TempDir dir;
    const fs::path out = dir.path() / "out";
    const fs::path err = dir.path() / "err";
    const std::string full = command_line + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(full.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

std::optional<fs::path> corpus_dir() {
    return corpus::find_corpus(FRENETIX_TEST_CORPUS_DIR);
}

std::string replace_once(std::string text, std::string_view from, std::string_view to) {
    const auto pos = text.find(from);
    if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos) {
        throw std::logic_error("fixture text '" + std::string(from) + "' must occur exactly once");
    }
    text.replace(pos, from.size(), to);
    return text;
}

std::string small_scenario_xml() {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Test-1_1_T-1" date="2026-12-14" author="tests" affiliation="frenetix" source="hand-written" timeStepSize="0.1">
  <location>
    <geoNameId>123</geoNameId>
    <gpsLatitude>48.1</gpsLatitude>
    <gpsLongitude>11.5</gpsLongitude>
  </location>
  <scenarioTags>
    <urban/>
    <critical/>
  </scenarioTags>
  <lanelet id="1">
    <leftBound>
      <point><x>0.0</x><y>1.75</y></point>
      <point><x>50.0</x><y>1.75</y></point>
      <lineMarking>dashed</lineMarking>
    </leftBound>
    <rightBound>
      <point><x>0.0</x><y>-1.75</y></point>
      <point><x>50.0</x><y>-1.75</y></point>
      <lineMarking>solid</lineMarking>
    </rightBound>
    <successor ref="2"/>
    <adjacentLeft ref="3" drivingDir="same"/>
    <laneletType>urban</laneletType>
    <userOneWay>vehicle</userOneWay>
    <trafficSignRef ref="10"/>
  </lanelet>
  <lanelet id="2">
    <leftBound>
      <point><x>50.0</x><y>1.75</y></point>
      <point><x>75.0</x><y>1.75</y></point>
      <point><x>100.0</x><y>1.75</y></point>
    </leftBound>
    <rightBound>
      <point><x>50.0</x><y>-1.75</y></point>
      <point><x>75.0</x><y>-1.75</y></point>
      <point><x>100.0</x><y>-1.75</y></point>
    </rightBound>
    <predecessor ref="1"/>
    <stopLine>
      <point><x>100.0</x><y>-1.75</y></point>
      <point><x>100.0</x><y>1.75</y></point>
      <lineMarking>solid</lineMarking>
      <trafficLightRef ref="11"/>
    </stopLine>
    <laneletType>urban</laneletType>
    <laneletType>busLane</laneletType>
    <trafficLightRef ref="11"/>
  </lanelet>
  <lanelet id="3">
    <leftBound>
      <point><x>0.0</x><y>5.25</y></point>
      <point><x>50.0</x><y>5.25</y></point>
    </leftBound>
    <rightBound>
      <point><x>0.0</x><y>1.75</y></point>
      <point><x>50.0</x><y>1.75</y></point>
    </rightBound>
    <adjacentRight ref="1" drivingDir="same"/>
    <laneletType>sidewalk</laneletType>
    <userBidirectional>pedestrian</userBidirectional>
  </lanelet>
  <trafficSign id="10">
    <trafficSignElement>
      <trafficSignID>274</trafficSignID>
      <additionalValue>13.89</additionalValue>
    </trafficSignElement>
    <position><point><x>1.0</x><y>-3.0</y></point></position>
    <virtual>false</virtual>
  </trafficSign>
  <trafficLight id="11">
    <cycle>
      <cycleElement><duration>30</duration><color>red</color></cycleElement>
      <cycleElement><duration>5</duration><color>redYellow</color></cycleElement>
      <cycleElement><duration>40</duration><color>green</color></cycleElement>
      <cycleElement><duration>5</duration><color>yellow</color></cycleElement>
      <timeOffset>10</timeOffset>
    </cycle>
    <position><point><x>100.0</x><y>-3.0</y></point></position>
    <direction>all</direction>
    <active>true</active>
  </trafficLight>
  <intersection id="20">
    <incoming id="21">
      <incomingLanelet ref="2"/>
      <successorsStraight ref="1"/>
      <isLeftOf ref="22"/>
    </incoming>
    <incoming id="22">
      <incomingLanelet ref="3"/>
      <successorsLeft ref="1"/>
      <successorsRight ref="2"/>
    </incoming>
  </intersection>
  <staticObstacle id="30">
    <type>parkedVehicle</type>
    <shape>
      <rectangle>
        <length>4.5</length>
        <width>2.0</width>
        <orientation>0.1</orientation>
        <center><x>1.0</x><y>0.5</y></center>
      </rectangle>
      <circle><radius>0.5</radius></circle>
    </shape>
    <initialState>
      <position><point><x>80.0</x><y>0.0</y></point></position>
      <orientation><exact>0.0</exact></orientation>
      <time><exact>0</exact></time>
    </initialState>
  </staticObstacle>
  <dynamicObstacle id="31">
    <type>car</type>
    <shape><rectangle><length>4.0</length><width>1.8</width></rectangle></shape>
    <initialState>
      <position><point><x>10.0</x><y>0.0</y></point></position>
      <orientation><exact>0.0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>10.0</exact></velocity>
      <acceleration><exact>0.5</exact></acceleration>
    </initialState>
    <initialSignalState>
      <time><exact>0</exact></time>
      <indicatorLeft>true</indicatorLeft>
      <indicatorRight>false</indicatorRight>
    </initialSignalState>
    <trajectory>
      <state>
        <time><exact>1</exact></time>
        <position><point><x>11.0</x><y>0.0</y></point></position>
        <orientation><intervalStart>-0.1</intervalStart><intervalEnd>0.1</intervalEnd></orientation>
        <velocity><exact>10.0</exact></velocity>
      </state>
      <state>
        <position><point><x>12.0</x><y>0.0</y></point></position>
        <orientation><exact>0.0</exact></orientation>
        <time><exact>2</exact></time>
        <velocity><exact>10.0</exact></velocity>
        <yawRate><exact>0.01</exact></yawRate>
      </state>
    </trajectory>
    <signalSeries>
      <signalState><time><exact>1</exact></time><brakingLights>true</brakingLights></signalState>
    </signalSeries>
  </dynamicObstacle>
  <planningProblem id="40">
    <initialState>
      <position><point><x>2.0</x><y>0.0</y></point></position>
      <orientation><exact>0.0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>8.0</exact></velocity>
      <yawRate><exact>0.0</exact></yawRate>
      <slipAngle><exact>0.0</exact></slipAngle>
    </initialState>
    <goalState>
      <position><lanelet ref="2"/></position>
      <time><intervalStart>20</intervalStart><intervalEnd>50</intervalEnd></time>
      <velocity><intervalStart>0.0</intervalStart><intervalEnd>15.0</intervalEnd></velocity>
    </goalState>
    <goalState>
      <position>
        <rectangle><length>10.0</length><width>3.0</width><orientation>0.0</orientation><center><x>90.0</x><y>0.0</y></center></rectangle>
        <polygon>
          <point><x>60.0</x><y>-1.0</y></point>
          <point><x>70.0</x><y>-1.0</y></point>
          <point><x>65.0</x><y>1.0</y></point>
        </polygon>
      </position>
      <time><intervalStart>10</intervalStart><intervalEnd>60</intervalEnd></time>
      <orientation><intervalStart>-0.5</intervalStart><intervalEnd>0.5</intervalEnd></orientation>
    </goalState>
    <goalState>
      <time><intervalStart>70</intervalStart><intervalEnd>80</intervalEnd></time>
    </goalState>
  </planningProblem>
</commonRoad>
)";
}

std::string small_2018b_xml() {
    return R"(<?xml version="1.0"?>
<commonRoad commonRoadVersion="2018b" benchmarkID="USA_Test-1_1_T-1" timeStepSize="0.1" tags="highway multi_lane" date="2019-01-01" author="a" affiliation="b" source="c">
  <lanelet id="1">
    <leftBound><point><x>0</x><y>2</y></point><point><x>10</x><y>2</y></point></leftBound>
    <rightBound><point><x>0</x><y>-2</y></point><point><x>10</x><y>-2</y></point></rightBound>
    <speedLimit>13.4112</speedLimit>
  </lanelet>
  <obstacle id="6">
    <role>dynamic</role>
    <type>car</type>
    <shape><rectangle><length>4</length><width>2</width></rectangle></shape>
    <initialState><position><point><x>0</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>1</exact></velocity></initialState>
    <occupancySet>
      <occupancy><shape><polygon><point><x>0</x><y>0</y></point><point><x>1</x><y>0</y></point><point><x>1</x><y>1</y></point><point><x>0</x><y>0</y></point></polygon></shape><time><exact>1</exact></time></occupancy>
    </occupancySet>
  </obstacle>
  <obstacle id="5">
    <role>static</role>
    <type>parkedVehicle</type>
    <shape><rectangle><length>4</length><width>2</width></rectangle></shape>
    <initialState><position><point><x>5</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time></initialState>
  </obstacle>
  <planningProblem id="9">
    <initialState><position><point><x>0</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>5</exact></velocity><yawRate><exact>0</exact></yawRate><slipAngle><exact>0</exact></slipAngle></initialState>
    <goalState><time><intervalStart>1</intervalStart><intervalEnd>2</intervalEnd></time></goalState>
  </planningProblem>
</commonRoad>)";
}

namespace {
scenario::Lanelet lane(int id, double y) {
    scenario::Lanelet l;
    l.id = id;
    for (int i = 0; i <= 40; ++i) {
        l.left.points.push_back({5.0 * i, y + 1.75});
        l.right.points.push_back({5.0 * i, y - 1.75});
    }
    l.types = {scenario::LaneletType::urban};
    return l;
}

}  // namespace

/// Right lane 1 (y = 0) and left lane 2 (y = 3.5), x from 0 to 200; start (10, 0) at 10 m/s;
/// goal x in [100, 120] across both lanes, any time up to step 120. Optionally a car standing at
/// (60, 0) from step 0 to 120 (id 50).
scenario::PlanningProblem planning_problem(int id, Vec2 position, double heading, double speed) {
    scenario::PlanningProblem p;
    p.id = id;
    p.initial_state.position = position;
    p.initial_state.orientation = scenario::RealRange::of(heading);
    p.initial_state.velocity = scenario::RealRange::of(speed);
    p.initial_state.yaw_rate = scenario::RealRange::of(0.0);
    p.initial_state.slip_angle = scenario::RealRange::of(0.0);
    return p;
}

scenario::Scenario straight_road_scenario(bool with_car) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_CheckTest-1_1_T-1";
    d.lanelets = {lane(1, 0.0), lane(2, 3.5)};
    d.lanelets[0].adjacent_left = scenario::Adjacent{2, scenario::DrivingDirection::same};
    d.lanelets[1].adjacent_right = scenario::Adjacent{1, scenario::DrivingDirection::same};
    if (with_car) {
        std::vector<scenario::State> states;
        for (int k = 0; k <= 120; ++k)
            states.push_back(scenario::exact_state({60.0, 0.0}, 0.0, 0.0, k));
        scenario::Obstacle o =
            scenario::rectangle_obstacle(50, scenario::ObstacleRole::dynamic_obstacle,
                                         scenario::ObstacleType::car, 4.5, 1.8, std::move(states));
        d.obstacles.push_back(o);
    }
    scenario::PlanningProblem p = planning_problem(7, {10.0, 0.0}, 0.0, 10.0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 120);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{20.0, 7.0, {110.0, 1.75}, 0.0}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
}

}  // namespace frenetix::test
