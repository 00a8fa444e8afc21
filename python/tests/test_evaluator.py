"""crfrenet.Evaluator: the same counts as frenetix-bench's BM_Evaluate for the same grid, and
arrays that agree with each other and with the grid."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import crfrenet


def linspace(lo: float, hi: float, n: int) -> list:
    """sampling::linspace exactly (lo + step * i, the last entry hi)."""
    step = (hi - lo) / (n - 1)
    return [lo + step * i for i in range(n - 1)] + [hi]


def bench_arc() -> np.ndarray:
    """frenetix-bench's reference: a 300 m arc of radius 500 m, a point every 0.5 m (math.sin is
    the C library's, as in the benchmark)."""
    r, length, n = 500.0, 300.0, 600
    phis = [length / r * i / n for i in range(n + 1)]
    return np.array([[r * math.sin(p), r - r * math.cos(p)] for p in phis])


GRID = dict(
    start=[10.0, 10.0, 0.0, 0.5, 0.0, 0.0],
    end_times=linspace(1.1, 3.0, 25),
    end_speeds=linspace(0.1, 20.0, 60),
    end_offsets=linspace(-3.0, 3.0, 60),
    desired_speed=15.0,
)


@pytest.fixture(scope="module")
def candidates() -> crfrenet.Candidates:
    return crfrenet.Evaluator(bench_arc(), vehicle_type=2, threads=2).evaluate(**GRID)


def test_counts_equal_the_benchmark(candidates):
    bench = os.environ.get("FRENETIX_BENCH")
    if not bench or not os.path.isfile(bench):
        pytest.skip("FRENETIX_BENCH (frenetix-bench) not built")
    out = subprocess.run(
        [bench, "--benchmark_filter=BM_Evaluate/90000/2/", "--benchmark_min_time=0.01",
         "--benchmark_format=json"],
        capture_output=True, text=True, check=True,
    ).stdout
    (run,) = [b for b in json.loads(out)["benchmarks"] if b["name"].startswith("BM_Evaluate/90000/2/")]
    assert candidates.sampled == 90000
    assert candidates.feasible == int(run["feasible"])
    assert candidates.feasible > 0


def test_arrays_agree(candidates):
    c = candidates
    n = c.evaluated
    for a in (c.end_time, c.end_s, c.end_velocity, c.end_offset, c.cost, c.feasible_mask, c.reason):
        assert a.shape == (n,)
    assert c.sampled == c.prefiltered + c.evaluated
    assert int(c.feasible_mask.sum()) == c.feasible
    assert sum(c.rejections.values()) + c.feasible == c.sampled
    np.testing.assert_array_equal(c.feasible_mask, c.reason == 0)
    assert c.reason_names[0] == "none"
    # the ranking: feasible candidates by ascending cost (ties by index), then the others
    ranked = c.ranking
    assert sorted(ranked.tolist()) == list(range(n))
    head = ranked[: c.feasible]
    assert c.feasible_mask[head].all() and not c.feasible_mask[ranked[c.feasible:]].any()
    costs = c.cost[head]
    assert (np.diff(costs) >= 0).all()
    assert c.best == int(head[0])
    # end states come from the grid: the quartic ends at the sampled speed, the quintic at the offset
    assert set(np.unique(c.end_time)).issubset(GRID["end_times"])
    assert set(np.unique(c.end_offset)).issubset(GRID["end_offsets"])
    speeds = np.array(GRID["end_speeds"])
    assert np.abs(c.end_velocity[:, None] - speeds[None, :]).min(axis=1).max() < 1e-9


def test_trajectory_of_the_best(candidates):
    ev = crfrenet.Evaluator(bench_arc(), vehicle_type=2, threads=2)
    c = ev.evaluate(**GRID)
    t = ev.trajectory(c.best)
    assert set(t) == {"x", "y", "orientation", "velocity", "acceleration", "curvature"}
    assert all(len(v) == ev.steps == 31 for v in t.values())
    assert t["velocity"][0] == pytest.approx(10.0 * (1 - 0.5 / 500.0), rel=1e-3)
    with pytest.raises(IndexError):
        ev.trajectory(c.evaluated)


def test_thread_count_does_not_change_the_arrays(candidates):
    one = crfrenet.Evaluator(bench_arc(), vehicle_type=2, threads=1).evaluate(**GRID)
    for name in ("end_time", "end_s", "end_velocity", "cost", "reason", "ranking"):
        np.testing.assert_array_equal(getattr(one, name), getattr(candidates, name))


def test_planner_config_sections(candidates):
    cfg = crfrenet.config_dir() / "planner.yaml"
    c = crfrenet.Evaluator(bench_arc(), vehicle_type=2, config=cfg).evaluate(**GRID)
    assert c.sampled == 90000 and c.evaluated > 0
