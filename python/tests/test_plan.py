"""crfrenet.plan against `frenetix plan` on the embedded default scenario, and its inputs."""

import os
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import crfrenet
from conftest import run_cli


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    path = tmp_path_factory.mktemp("scenario") / "default.xml"
    path.write_text(crfrenet.default_scenario())
    return path


@pytest.fixture(scope="module")
def result(scenario_file: pathlib.Path) -> crfrenet.Result:
    return crfrenet.plan(scenario_file)


def test_same_figures_as_the_command_line(frenetix_bin, scenario_file, result, tmp_path):
    line = run_cli(frenetix_bin, "plan", str(scenario_file), "--out", str(tmp_path))
    assert result.status == line["status"] == "solved"
    assert result.valid is True
    # the same doubles, not merely close: both come from the same C++ and its shortest
    # round-trip formatting
    assert result.tr1 == line["cost"]["TR1"]
    assert result.tr1 is not None and result.tr1 > 0.0
    assert result.cost.jerk_lon == line["cost"]["jerk_lon"]
    assert result.cost.lane_center == line["cost"]["lane_center"]
    for key in ("steps", "cycles", "fallbacks", "rungs", "collision", "goal_miss",
                "approach_speed_factor", "retry", "continuation", "benchmark_id"):
        assert result.report[key] == line[key], key
    assert [r["TR1"] for r in result.runs] == [r["TR1"] for r in line["runs"]]
    # the command line's solution file has the same states as the module's
    cli_solution = (tmp_path / f"solution_{line['benchmark_id']}.xml").read_text()
    assert _states(cli_solution) == _states(result.solution_xml())


def _states(xml: str) -> list:
    root = ET.fromstring(xml)
    return [[(c.tag, "".join(c.itertext()).strip()) for c in s] for s in root.iter("ksState")]


def test_trajectory_arrays_match_the_solution(result):
    t = result.trajectory
    states = _states(result.solution_xml())
    assert len(t) == len(states) == result.steps + 1
    for name in ("x", "y", "steering_angle", "velocity", "orientation"):
        assert getattr(t, name).dtype == np.float64
    assert t.time_step.dtype == np.int64
    np.testing.assert_array_equal(t.time_step, np.arange(len(t)))
    # the XML writes every double so that it reads back exactly
    root = ET.fromstring(result.solution_xml())
    for i, s in enumerate(root.iter("ksState")):
        assert float(s.find("x").text) == t.x[i]
        assert float(s.find("y").text) == t.y[i]
        assert float(s.find("steeringAngle").text) == t.steering_angle[i]
        assert float(s.find("velocity").text) == t.velocity[i]
        assert float(s.find("orientation").text) == t.orientation[i]
        assert int(s.find("time").text) == t.time_step[i]


def test_states_use_commonroad_io_names(result):
    states = result.states()
    assert set(states[0]) == {"time_step", "position", "steering_angle", "velocity", "orientation"}
    assert states[-1]["time_step"] == result.steps
    np.testing.assert_array_equal(states[5]["position"], [result.trajectory.x[5], result.trajectory.y[5]])
    by_id = result.states(next(iter(result.trajectories)))
    assert len(by_id) == len(states)
    for a, b in zip(states, by_id):
        assert a.keys() == b.keys()
        np.testing.assert_array_equal(a["position"], b["position"])
        assert a["velocity"] == b["velocity"] and a["time_step"] == b["time_step"]


def test_write_solution_to_folder_and_file(result, tmp_path):
    written = result.write_solution(tmp_path)
    assert written == tmp_path / f"solution_{result.benchmark_id}.xml"
    file = result.write_solution(tmp_path / "mine.xml")
    assert _states(file.read_text()) == _states(written.read_text()) == _states(result.solution_xml())


class FakeFileWriter:
    """commonroad-io's CommonRoadFileWriter interface: write_to_file(filename)."""

    def __init__(self, xml: str) -> None:
        self.xml = xml
        self.written = []

    def write_to_file(self, filename, overwrite_existing_file=None, check_validity=False):
        assert not os.path.exists(filename)  # no overwrite prompt can be triggered
        pathlib.Path(filename).write_text(self.xml)
        self.written.append(filename)


def test_every_kind_of_input_plans_the_same(scenario_file, result):
    xml = scenario_file.read_text()
    writer = FakeFileWriter(xml)
    results = [
        crfrenet.plan(str(scenario_file)),
        crfrenet.plan(xml),
        crfrenet.plan(xml.encode()),
        crfrenet.plan(writer),
    ]
    for r in results:
        assert r.tr1 == result.tr1
        np.testing.assert_array_equal(r.trajectory.x, result.trajectory.x)
    assert len(writer.written) == 1 and not os.path.exists(writer.written[0])  # cleaned up


def test_threads_do_not_change_the_result(scenario_file, result):
    one = crfrenet.plan(scenario_file, threads=1)
    assert one.tr1 == result.tr1
    np.testing.assert_array_equal(one.trajectory.velocity, result.trajectory.velocity)


def test_check_of_the_result_agrees(scenario_file, result):
    verdict = crfrenet.check(scenario_file, result)
    assert verdict.valid and verdict.tr1 == result.tr1
