"""crfrenet.plan on corpus scenarios: several planning problems, the planner's log."""

import numpy as np
import pytest

import crfrenet
from conftest import run_cli

# Four planning problems, one starting on an obstacle (tests/data/corpus_unsolvable.tsv): the run
# ends at once, with fallback cycles the planner logs at level info.
MULTI = "noninteractive/C-DEU_MONAWest-2_1_T-299.xml"


@pytest.fixture(scope="module")
def multi(corpus):
    return corpus / MULTI


def test_every_planning_problem_and_the_command_lines_figures(frenetix_bin, multi, tmp_path):
    r = crfrenet.plan(multi)
    line = run_cli(frenetix_bin, "plan", str(multi), "--out", str(tmp_path))
    # everything but the wall-clock figures (cycle_ms_*, each run's seconds)
    def timeless(report):
        out = {k: v for k, v in report.items() if not k.startswith("cycle_ms")}
        out["runs"] = [{k: v for k, v in x.items() if k != "seconds"} for x in report["runs"]]
        return out

    assert timeless(r.report) == timeless(line)
    assert r.status == "collision" and not r.valid and r.collision["step"] == 0
    assert sorted(r.trajectories) == [100005, 100099, 100136, 100142]
    assert r.trajectory.planning_problem_id == next(iter(r.trajectories))
    for pid, t in r.trajectories.items():
        assert t.planning_problem_id == pid and len(t) >= 1
        np.testing.assert_array_equal(t.time_step, np.arange(len(t)))
    assert r.states(100136)[0]["time_step"] == 0


def test_log_is_quiet_unless_asked(multi, capfd):
    crfrenet.plan(multi)
    assert capfd.readouterr().err == ""
    crfrenet.set_log_level("info")
    try:
        crfrenet.plan(multi)
    finally:
        crfrenet.set_log_level("warn")
    captured = capfd.readouterr()
    assert "fallback" in captured.err and captured.out == ""
    with pytest.raises(crfrenet.InputError):
        crfrenet.set_log_level("loud")
