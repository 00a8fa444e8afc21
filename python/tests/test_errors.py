"""Bad input raises crfrenet's exceptions, naming the file, line and element; never a crash."""

import pathlib

import numpy as np
import pytest

import crfrenet


def test_hierarchy():
    for cls in (crfrenet.ScenarioError, crfrenet.ConfigError, crfrenet.InputError):
        assert issubclass(cls, ValueError) and issubclass(cls, crfrenet.Error)
    for cls in (crfrenet.SimulationError, crfrenet.InternalError):
        assert issubclass(cls, RuntimeError) and issubclass(cls, crfrenet.Error)


def test_malformed_scenario_names_file_line_and_element(tmp_path):
    xml = crfrenet.default_scenario()
    broken = xml.replace("<leftBound>", "<leftBound><point><x>nan</x><y>0</y></point>", 1)
    path = tmp_path / "broken.xml"
    path.write_text(broken)
    with pytest.raises(crfrenet.ScenarioError) as info:
        crfrenet.plan(path)
    e = info.value
    assert e.file == str(path) and str(path) in str(e)
    assert e.line > 1 and e.element


def test_truncated_xml_text():
    with pytest.raises(ValueError) as info:
        crfrenet.plan(crfrenet.default_scenario()[:500])
    assert "<scenario XML>" in str(info.value)


def test_missing_file(tmp_path):
    with pytest.raises(crfrenet.ScenarioError) as info:
        crfrenet.plan(tmp_path / "nope.xml")
    assert "nope.xml" in str(info.value)


def test_bad_solution_names_it(tmp_path):
    path = tmp_path / "solution.xml"
    path.write_text("<CommonRoadSolution><notAProblem/></CommonRoadSolution>")
    scenario = tmp_path / "s.xml"
    scenario.write_text(crfrenet.default_scenario())
    with pytest.raises(crfrenet.ScenarioError) as info:
        crfrenet.check(scenario, path)
    assert info.value.file == str(path)


def test_bad_config(tmp_path):
    config = tmp_path / "planner.yaml"
    config.write_text("not_a_section: 1\n")
    with pytest.raises(crfrenet.ConfigError) as info:
        crfrenet.plan(crfrenet.default_scenario(), config=config)
    assert str(config) in str(info.value)


def test_bad_arguments():
    with pytest.raises(crfrenet.InputError):
        crfrenet.plan(crfrenet.default_scenario(), threads=0)
    with pytest.raises(crfrenet.InputError):
        crfrenet.plan(42)
    with pytest.raises(crfrenet.InputError):
        crfrenet.plan(crfrenet.default_scenario(), time_limit=float("nan"))


def test_bad_evaluator_input():
    with pytest.raises(crfrenet.InputError):
        crfrenet.Evaluator(np.zeros((5, 3)))
    with pytest.raises(crfrenet.InputError):
        crfrenet.Evaluator([[0, 0], [1, 0]])  # fewer than 3 points
    with pytest.raises(crfrenet.InputError):
        crfrenet.Evaluator([[0, 0], [1, np.nan], [2, 0]])
    ev = crfrenet.Evaluator(np.column_stack([np.arange(50.0), np.zeros(50)]))
    with pytest.raises(crfrenet.InputError):
        ev.evaluate([0, 5, 0, 0, 0, 0], [2.0, 1.0], [5.0], [0.0], 5.0)  # not ascending
    with pytest.raises(crfrenet.InputError):
        ev.evaluate([0, 5, 0, 0, 0, 0], [1.0, 9.0], [5.0], [0.0], 5.0)  # beyond the horizon
    with pytest.raises(crfrenet.InputError):
        ev.evaluate([0, np.inf, 0, 0, 0, 0], [1.0], [5.0], [0.0], 5.0)
    with pytest.raises(IndexError):
        ev.trajectory(0)  # nothing evaluated yet
