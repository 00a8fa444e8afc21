# Type stub of crfrenet._core, the C++ part of crfrenet (python/src). Use crfrenet's functions;
# these are their building blocks.
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
source_config_dir: str
with_sumo: bool
infeasibility_names: List[str]

class Error(Exception): ...

class ScenarioError(Error, ValueError):
    file: str
    line: int
    element: str
    message: str

class ConfigError(Error, ValueError): ...
class InputError(Error, ValueError): ...
class SimulationError(Error, RuntimeError): ...
class InternalError(Error, RuntimeError): ...

class Solution:
    @property
    def benchmark_id(self) -> str: ...
    @property
    def file_name(self) -> str: ...
    def xml(self) -> str: ...
    def write(self, path: str) -> str: ...
    def trajectories(self) -> Dict[int, Dict[str, npt.NDArray[Any]]]: ...

def plan(
    scenario: str, is_xml: bool, config: str, threads: int, time_limit: Optional[float]
) -> Tuple[str, Solution, List[str]]: ...
def check(
    scenario: str, scenario_is_xml: bool, solution: str, solution_is_xml: bool, config: str
) -> str: ...
def default_scenario_xml() -> str: ...
def set_log_level(level: str) -> None: ...
def simulate(
    folder: str, out: str, config: str, threads: int, port: int, gui: bool
) -> Tuple[str, str, Solution, str]: ...

class Evaluator:
    def __init__(
        self,
        reference: npt.NDArray[np.float64],
        vehicles: str,
        vehicle_type: int,
        threads: int,
        block_size: int,
        planner_config: str,
    ) -> None: ...
    @property
    def steps(self) -> int: ...
    def evaluate(
        self,
        start: List[float],
        end_times: List[float],
        end_speeds: List[float],
        end_offsets: List[float],
        desired_speed: float,
    ) -> Dict[str, Any]: ...
    def trajectory(self, candidate: int) -> Dict[str, npt.NDArray[np.float64]]: ...
