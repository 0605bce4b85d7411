"""Type stubs of the uuvsmc package (docs/python.md)."""

from os import PathLike
from typing import Any, Callable, Dict, List, NamedTuple, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, PathLike]
_Array = npt.NDArray[np.float64]
ControlLaw = Callable[[float, _Array, _Array, _Array, _Array, _Array, _Array], Sequence[float]]

class InputError(ValueError):
    field: str
    value: str
    allowed: str

class SimulationError(RuntimeError):
    time: float
    state: _Array
    code: str

class Scenario:
    name: str
    description: str
    t_end: float
    dt: float
    observer_substeps: int
    default_controller: str
    default_observer: str
    def __init__(self, source: Union[str, PathLike, Dict[str, Any]]) -> None: ...
    @staticmethod
    def builtin_names() -> List[str]: ...
    @property
    def reference_kind(self) -> str: ...
    @property
    def eta0(self) -> _Array: ...
    def reference(self, t: float) -> _Array: ...
    def to_yaml(self) -> str: ...

class Gains:
    def __init__(self, mapping: Optional[Dict[str, Any]] = ..., **sections: Any) -> None: ...
    @staticmethod
    def from_yaml(path: str) -> Gains: ...
    @staticmethod
    def from_yaml_text(text: str) -> Gains: ...
    @property
    def controller_type(self) -> str: ...
    @property
    def observer_type(self) -> str: ...
    @property
    def controller_given(self) -> bool: ...
    @property
    def observer_given(self) -> bool: ...
    path: str
    def to_yaml(self) -> str: ...

class Vehicle:
    def __init__(self, source: Union[str, PathLike, Dict[str, Any]]) -> None: ...
    @staticmethod
    def builtin_names() -> List[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def mass(self) -> float: ...
    @property
    def thruster_count(self) -> int: ...
    def mass_matrix(self) -> _Array: ...
    def model(self) -> VehicleModel: ...
    def to_yaml(self) -> str: ...

class SimulationResult:
    """Time series: read-only float64 views (N+1 rows), .base is the result."""
    @property
    def t(self) -> _Array: ...
    @property
    def eta(self) -> _Array: ...
    @property
    def eta_d(self) -> _Array: ...
    @property
    def error(self) -> _Array: ...
    @property
    def v_r(self) -> _Array: ...
    @property
    def v_f(self) -> _Array: ...
    @property
    def v_f_hat(self) -> _Array: ...
    @property
    def tau_md(self) -> _Array: ...
    @property
    def tau_md_hat(self) -> _Array: ...
    @property
    def tau_command(self) -> _Array: ...
    @property
    def tau_applied(self) -> _Array: ...
    @property
    def thrust(self) -> _Array: ...
    @property
    def saturated_mask(self) -> npt.NDArray[np.uint16]: ...
    @property
    def q(self) -> _Array: ...
    @property
    def metrics(self) -> Dict[str, Any]: ...
    @property
    def metrics_json(self) -> str: ...
    @property
    def scenario(self) -> Scenario: ...
    @property
    def controller(self) -> str: ...
    @property
    def observer(self) -> str: ...
    @property
    def wall_time_s(self) -> float: ...
    @property
    def integrator_stats(self) -> Dict[str, int]: ...
    def trajectory_csv(self, every: int = 10) -> str: ...
    def to_pandas(self) -> Any: ...
    def __len__(self) -> int: ...

def simulate(scenario: Union[Scenario, str, PathLike, Dict[str, Any]],
             controller: Union[str, ControlLaw, None] = ..., observer: Optional[str] = ...,
             gains: Union[Gains, Dict[str, Any], str, PathLike, None] = ...,
             vehicle: Union[Vehicle, str, PathLike, None] = ..., integrator: str = ..., *,
             attitude: Optional[str] = ..., rtol: Optional[float] = ..., atol: Optional[float] = ...,
             dt: Optional[float] = ..., t_end: Optional[float] = ..., seed: Optional[int] = ...,
             observer_substeps: Optional[int] = ...,
             plant_vehicle: Union[Vehicle, str, PathLike, None] = ...,
             keep_log: bool = ...) -> SimulationResult: ...

def scenarios() -> List[str]: ...
def vehicles() -> List[str]: ...
def controllers() -> List[str]: ...
def observers() -> List[str]: ...
def integrators() -> List[str]: ...

class Check(NamedTuple):
    id: str
    dof: Optional[int]
    holds: bool
    margin: Optional[float]
    certificate: Optional[str]
    note: str

class TheoremVerdict(NamedTuple):
    id: str
    verdict: str
    checks: List[Check]

class VerifyResult:
    mode: str
    verdict: str
    exit_code: int
    report: Dict[str, Any]
    theorems: Dict[str, TheoremVerdict]
    checks: List[Check]

def verify(gains: Union[Gains, Dict[str, Any], str, PathLike, None] = ..., scenario: Union[str, PathLike] = ...,
           vehicle: Union[Vehicle, str, PathLike, None] = ..., mode: str = ..., assume: Optional[_Path] = ...,
           certificate: Optional[_Path] = ...) -> VerifyResult: ...

class TuneResult:
    fields: Dict[str, Any]
    gains: Gains
    start: Gains
    verified: bool
    ipopt_status: int
    ipopt_status_text: str
    iterations: int
    projection_iterations: int
    evaluations: int
    wall_time_s: float
    objective_start: float
    objective_final: float
    returned_best_feasible: bool
    tracking_start: Optional[Dict[str, Any]]
    tracking_final: Optional[Dict[str, Any]]
    tracking_reference: Optional[Dict[str, Any]]
    constraint_min: float
    history: List[Dict[str, Any]]
    certification_verdict: str
    verification_all_hold: bool
    outcome: str
    outcome_reason: str
    accepted: bool
    passed: List[str]
    failed: List[str]
    time_limit_hit: bool
    objective_final_exact: Optional[float]
    report: str

def tune(objective: str = ..., constraints: str = ..., scenario: Union[Scenario, str, PathLike, None] = ...,
         vehicle: Union[Vehicle, str, PathLike, None] = ..., margin: Optional[float] = ...,
         max_iter: Optional[int] = ..., threads: Optional[int] = ..., thrust_fraction: Optional[float] = ...,
         free_m: bool = ..., progress: Optional[Callable[[Dict[str, Any]], None]] = ..., *,
         gradient: Optional[str] = ..., smoothing: Optional[float] = ..., smooth_clip: Optional[float] = ...,
         smooth_tv: Optional[float] = ..., smooth_excess: Optional[float] = ..., max_time: Optional[float] = ...,
         robust: Optional[_Path] = ..., robust_samples: Optional[int] = ..., robust_holdout: Optional[int] = ...,
         risk: Optional[str] = ..., method: Optional[str] = ..., evaluations: Optional[int] = ...,
         seed: Optional[int] = ..., fix: Optional[str] = ..., hessian: Optional[str] = ...) -> TuneResult: ...

class CampaignResult:
    fields: Dict[str, Any]
    total: int
    ran: int
    resumed: int
    summary: Dict[str, Any]
    table: str
    wall_s: float
    out: str

def campaign(file: _Path, out: Optional[_Path] = ..., threads: Optional[int] = ...,
             resume: bool = ...) -> CampaignResult: ...

class VehicleModel:
    def mass_matrix(self) -> _Array: ...
    def mass_matrix_inverse(self) -> _Array: ...
    def f(self, v_r: npt.ArrayLike, eta: npt.ArrayLike) -> _Array: ...

def kinematics(eta: npt.ArrayLike, v_r: npt.ArrayLike) -> tuple[_Array, _Array, _Array]: ...
def pose_error(eta: npt.ArrayLike, eta_d: npt.ArrayLike) -> _Array: ...
