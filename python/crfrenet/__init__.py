"""crfrenet: the frenetix motion planner for CommonRoad, from Python, at C++ speed.

    import crfrenet
    result = crfrenet.plan("DEU_Flensburg-1_1_T-1.xml")
    print(result.status, result.valid, result.tr1)
    result.write_solution("solutions/")

plan, check and simulate do what `frenetix plan`, `frenetix check` and `frenetix simulate` do, and
report the same figures (the command line's JSON, parsed). Evaluator runs the planner's parallel
candidate evaluator on a reference path of your own. The C++ work runs without the GIL, so other
Python threads (another plan, say) run meanwhile.

The name is not frenetix: the FRENETIX project's own Python packages are called frenetix and
frenetix_motion_planner, and both may be installed beside this one.
"""

from __future__ import annotations

import dataclasses
import json
import os
import pathlib
import tempfile
from typing import Any, Dict, List, Optional, Protocol, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import _core
from ._core import (
    ConfigError,
    Error,
    InputError,
    InternalError,
    ScenarioError,
    SimulationError,
)

__version__: str = _core.__version__

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

__all__ = [
    "Candidates",
    "ConfigError",
    "Cost",
    "Error",
    "Evaluator",
    "InputError",
    "InternalError",
    "Result",
    "ScenarioError",
    "SimulationError",
    "Trajectory",
    "Verdict",
    "check",
    "config_dir",
    "default_scenario",
    "plan",
    "set_log_level",
    "simulate",
]


class FileWriterLike(Protocol):
    """Anything with commonroad-io's CommonRoadFileWriter interface."""

    def write_to_file(self, filename: str) -> Any: ...


ScenarioInput = Union[str, bytes, "os.PathLike[str]", FileWriterLike]


def config_dir() -> pathlib.Path:
    """The configuration folder (planner.yaml, route.yaml, checker.yaml, vehicles/) used when no
    config is given: $FRENETIX_CONFIG_DIR, else the package's own configs/ (installed), else the
    source tree's configs/ the module was built from (build tree)."""
    tried = []
    env = os.environ.get("FRENETIX_CONFIG_DIR")
    candidates = [pathlib.Path(env)] if env else []
    candidates += [pathlib.Path(__file__).parent / "configs", pathlib.Path(_core.source_config_dir)]
    for c in candidates:
        if (c / "planner.yaml").is_file():
            return c
        tried.append(str(c))
    raise ConfigError(
        "no configuration folder found (one holding planner.yaml); pass config= or set "
        "FRENETIX_CONFIG_DIR. Tried: " + ", ".join(tried)
    )


def _config_file(config: Union[None, str, "os.PathLike[str]"], name: str) -> str:
    return os.fspath(config) if config is not None else str(config_dir() / name)


def _threads(threads: Optional[int]) -> int:
    if threads is None:
        return 0
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise InputError(f"threads: expected a positive int or None, got {threads!r}")
    return threads


def _is_xml(text: str) -> bool:
    return text.lstrip().startswith("<")


class _Input:
    """A scenario or solution argument as (text, is_xml) for _core; objects with commonroad-io's
    write_to_file are written to a temporary file first (removed on exit)."""

    def __init__(self, value: Any, what: str) -> None:
        self._tmp: Optional[tempfile.TemporaryDirectory[str]] = None
        if hasattr(value, "write_to_file"):
            self._tmp = tempfile.TemporaryDirectory(prefix="crfrenet-")
            path = os.path.join(self._tmp.name, f"{what}.xml")
            value.write_to_file(path)
            if not os.path.isfile(path):
                raise InputError(f"{what}: {type(value).__name__}.write_to_file wrote no file")
            self.text, self.is_xml = path, False
        elif isinstance(value, bytes):
            self.text, self.is_xml = value.decode("utf-8"), True
        elif isinstance(value, str):
            self.text, self.is_xml = value, _is_xml(value)
        elif isinstance(value, os.PathLike):
            self.text, self.is_xml = os.fspath(value), False
        else:
            raise InputError(
                f"{what}: expected a path, XML text or an object with write_to_file, "
                f"got {type(value).__name__}"
            )

    def __enter__(self) -> "_Input":
        return self

    def __exit__(self, *exc: object) -> None:
        if self._tmp is not None:
            self._tmp.cleanup()


@dataclasses.dataclass(frozen=True)
class Cost:
    """TR1 and its partial costs (unweighted), as the public checker computes them; None where
    not computable."""

    tr1: Optional[float]
    jerk_lon: Optional[float]
    steering_rate: Optional[float]
    distance_obstacles: Optional[float]
    lane_center: Optional[float]

    @staticmethod
    def _from(d: Dict[str, Any]) -> "Cost":
        return Cost(
            d["TR1"], d["jerk_lon"], d["steering_rate"], d["distance_obstacles"], d["lane_center"]
        )


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """One planning problem's executed states, one entry per time step (vehicle centre)."""

    planning_problem_id: int
    time_step: IntArray
    x: FloatArray
    y: FloatArray
    steering_angle: FloatArray
    velocity: FloatArray
    orientation: FloatArray

    def __len__(self) -> int:
        return len(self.time_step)

    def states(self) -> List[Dict[str, Any]]:
        """Per time step a dict with commonroad-io's state attribute names: time_step, position
        (array [x, y]), steering_angle, velocity, orientation (e.g. KSState(**d))."""
        return [
            {
                "time_step": int(self.time_step[i]),
                "position": np.array([self.x[i], self.y[i]]),
                "steering_angle": float(self.steering_angle[i]),
                "velocity": float(self.velocity[i]),
                "orientation": float(self.orientation[i]),
            }
            for i in range(len(self))
        ]


def _trajectories(solution: _core.Solution) -> Dict[int, Trajectory]:
    return {pid: Trajectory(pid, **arrays) for pid, arrays in solution.trajectories().items()}


class Result:
    """What plan (or simulate) gave: the figures of `frenetix plan`'s JSON line as attributes
    (report holds the whole line), the trajectories as NumPy arrays, and the solution."""

    def __init__(
        self, report: Dict[str, Any], solution: _core.Solution, warnings: Sequence[str] = ()
    ) -> None:
        self.report: Dict[str, Any] = report
        self._solution = solution
        self.warnings: List[str] = list(warnings)
        self.benchmark_id: str = report["benchmark_id"]
        self.status: str = report["status"]
        self.message: str = report["message"]
        self.valid: bool = report["valid"]
        self.steps: int = report["steps"]
        self.cost: Cost = Cost._from(report["cost"])
        self.min_clearance_m: Optional[float] = report["min_clearance_m"]
        self.cycles: int = report["cycles"]
        self.fallbacks: int = report["fallbacks"]
        self.over_budget: int = report["over_budget"]
        self.cycle_ms_median: float = report["cycle_ms_median"]
        self.cycle_ms_max: float = report["cycle_ms_max"]
        self.cycle_work_median: int = report["cycle_work_median"]
        self.cycle_work_max: int = report["cycle_work_max"]
        self.rungs: Dict[str, int] = report["rungs"]
        self.time_limit_hit: bool = report["time_limit_hit"]
        self.collision: Optional[Dict[str, Any]] = report.get("collision")
        self.goal_miss: Optional[Dict[str, Any]] = report.get("goal_miss")
        self.runs: List[Dict[str, Any]] = report.get("runs", [])
        self.simulated: Optional[pathlib.Path] = (
            pathlib.Path(report["simulated"]) if "simulated" in report else None
        )
        self.trajectories: Dict[int, Trajectory] = _trajectories(solution)

    @property
    def tr1(self) -> Optional[float]:
        """The TR1 cost (None where not computable)."""
        return self.cost.tr1

    @property
    def trajectory(self) -> Trajectory:
        """The first planning problem's trajectory."""
        return next(iter(self.trajectories.values()))

    def states(self, planning_problem_id: Optional[int] = None) -> List[Dict[str, Any]]:
        """The states of one planning problem (default: the first) as commonroad-io dicts."""
        if planning_problem_id is None:
            return self.trajectory.states()
        return self.trajectories[planning_problem_id].states()

    def solution_xml(self) -> str:
        """The CommonRoad solution XML."""
        return self._solution.xml()

    def write_solution(self, path: Union[str, "os.PathLike[str]"]) -> pathlib.Path:
        """Writes the solution XML to path (a folder: solution_<benchmark_id>.xml in it)."""
        return pathlib.Path(self._solution.write(os.fspath(path)))

    def __repr__(self) -> str:
        return f"Result({self.benchmark_id!r}, status={self.status!r}, tr1={self.tr1!r})"


@dataclasses.dataclass(frozen=True)
class Verdict:
    """What check gave, as `frenetix check` prints it."""

    valid: bool
    reasons: List[str]
    checks: Dict[str, bool]
    cost: Cost
    report: Dict[str, Any]

    @property
    def tr1(self) -> Optional[float]:
        return self.cost.tr1


def set_log_level(level: str) -> None:
    """The planner's log on stderr: "warn" by default (nothing unless something is wrong);
    "info" shows every fallback cycle with its rungs, "debug" every rung tried; also "trace",
    "error", "critical", "off". Raises InputError for another name."""
    _core.set_log_level(level)


def default_scenario() -> str:
    """The embedded default scenario (ZAM_FrenetixDemo-1_1_T-1) as CommonRoad 2020a XML."""
    return _core.default_scenario_xml()


def plan(
    scenario: ScenarioInput,
    config: Union[None, str, "os.PathLike[str]"] = None,
    threads: Optional[int] = None,
    time_limit: Optional[float] = None,
) -> Result:
    """Plans every planning problem of a scenario as `frenetix plan` does.

    scenario: a path, CommonRoad XML text (2018b or 2020a), or an object with commonroad-io's
    file-writer interface (write_to_file), e.g. CommonRoadFileWriter(scenario, problems).
    config: planner.yaml (route.yaml, checker.yaml and vehicles/ beside it); default config_dir().
    threads: evaluator threads (default: the config's). time_limit: wall-time seconds for the whole
    scenario (then, and only then, the result may depend on the machine's speed).
    Raises ScenarioError (file, line, element named), ConfigError, InputError."""
    if time_limit is not None and not (time_limit >= 0):
        raise InputError(f"time_limit: expected seconds >= 0 or None, got {time_limit!r}")
    with _Input(scenario, "scenario") as s:
        line, solution, warnings = _core.plan(
            s.text, s.is_xml, _config_file(config, "planner.yaml"), _threads(threads), time_limit
        )
    return Result(json.loads(line), solution, warnings)


def check(
    scenario: ScenarioInput,
    solution: Union[str, bytes, "os.PathLike[str]", Result],
    config: Union[None, str, "os.PathLike[str]"] = None,
) -> Verdict:
    """Judges a solution by the public CommonRoad checker's rules, as `frenetix check` does.

    solution: a solution file, its XML text, or a Result. config: checker.yaml (default
    config_dir()'s)."""
    if isinstance(solution, Result):
        solution = solution.solution_xml()
    with _Input(scenario, "scenario") as s, _Input(solution, "solution") as sol:
        text = _core.check(
            s.text, s.is_xml, sol.text, sol.is_xml, _config_file(config, "checker.yaml")
        )
    d = json.loads(text)
    return Verdict(d["valid"], d["reasons"], d["checks"], Cost._from(d["cost"]), d)


def simulate(
    folder: Union[str, "os.PathLike[str]"],
    out: Union[None, str, "os.PathLike[str]"] = None,
    config: Union[None, str, "os.PathLike[str]"] = None,
    threads: Optional[int] = None,
    sumo_port: int = 0,
    gui: bool = False,
) -> Result:
    """Co-simulates an interactive scenario folder with SUMO, as `frenetix simulate` does: the
    traffic reacts to the ego. Writes the solution, <id>_simulated.xml (what the solution is
    judged against; Result.simulated), <id>.svg and sumo.log into out (default: a new temporary
    folder, kept). sumo_port 0: a free loopback port.
    Raises SimulationError when SUMO is missing or dies (its .result holds the run so far)."""
    if not _core.with_sumo:
        raise SimulationError("this crfrenet was built without SUMO (FRENETIX_WITH_SUMO=OFF)")
    out_dir = os.fspath(out) if out is not None else tempfile.mkdtemp(prefix="crfrenet-sim-")
    line, error, solution, _ = _core.simulate(
        os.fspath(folder),
        out_dir,
        _config_file(config, "planner.yaml"),
        _threads(threads),
        int(sumo_port),
        bool(gui),
    )
    result = Result(json.loads(line), solution)
    if error:
        exc = SimulationError(error)
        exc.result = result  # type: ignore[attr-defined]
        raise exc
    return result


@dataclasses.dataclass(frozen=True)
class Candidates:
    """One evaluation's candidates, one array entry per evaluated candidate (index c)."""

    sampled: int
    prefiltered: int
    evaluated: int
    feasible: int
    low_velocity_mode: bool
    rejections: Dict[str, int]
    end_time: FloatArray
    end_s: FloatArray
    end_velocity: FloatArray
    end_offset: FloatArray
    cost: FloatArray
    feasible_mask: npt.NDArray[np.bool_]
    reason: npt.NDArray[np.uint8]
    ranking: npt.NDArray[np.uint32]

    reason_names = tuple(_core.infeasibility_names)

    @property
    def best(self) -> Optional[int]:
        """The lowest-cost feasible candidate, None when none is feasible."""
        return int(self.ranking[0]) if self.feasible > 0 else None


class Evaluator:
    """The planner's TBB-parallel candidate evaluator on a reference path of your own.

    reference: (N, 2) array of x, y (N >= 3). vehicle_type: CommonRoad's 1 Ford Escort, 2 BMW 320i,
    3 VW Vanagon. config: planner.yaml whose sampling and costs sections to use (default: the
    built-in defaults, as frenetix-bench uses them). Keeps its buffers between evaluations: make
    one and call evaluate many times."""

    def __init__(
        self,
        reference: Any,
        vehicle_type: int = 2,
        threads: int = 2,
        block_size: int = 64,
        config: Union[None, str, "os.PathLike[str]"] = None,
    ) -> None:
        ref = np.ascontiguousarray(reference, dtype=np.float64)
        vehicles = (
            pathlib.Path(config).parent / "vehicles" if config is not None else config_dir() / "vehicles"
        )
        self._core = _core.Evaluator(
            ref,
            str(vehicles),
            int(vehicle_type),
            int(threads),
            int(block_size),
            os.fspath(config) if config is not None else "",
        )

    @property
    def steps(self) -> int:
        """States per candidate (horizon / dt + 1)."""
        return self._core.steps

    def evaluate(
        self,
        start: Sequence[float],
        end_times: Sequence[float],
        end_speeds: Sequence[float],
        end_offsets: Sequence[float],
        desired_speed: float,
    ) -> Candidates:
        """Samples every (end time, end speed, end offset) of the grid from the Frenet start state
        (s, s_dot, s_ddot, d, d_dot, d_ddot), converts, checks and costs each candidate and ranks
        them (feasible by ascending cost first)."""
        d = self._core.evaluate(
            [float(x) for x in start],
            [float(x) for x in end_times],
            [float(x) for x in end_speeds],
            [float(x) for x in end_offsets],
            float(desired_speed),
        )
        return Candidates(**d)

    def trajectory(self, candidate: int) -> Dict[str, FloatArray]:
        """Candidate c of the last evaluation in Cartesian form, one value per step: x, y,
        orientation, velocity, acceleration, curvature (up to its first failing step when it is
        infeasible)."""
        return self._core.trajectory(int(candidate))
