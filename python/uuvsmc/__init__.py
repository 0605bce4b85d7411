"""uuvsmc: UUV trajectory tracking with super-twisting sliding-mode control, from Python (docs/python.md).

The C++ library runs the work; this package gives it Python names and types:

- ``Scenario``, ``Gains``, ``Vehicle``: the inputs, from built-in names, YAML files or dicts, with ``.to_yaml()``;
- ``simulate(...)``: one closed-loop run, as ``uuvsmc simulate`` (same numbers), its time series as numpy views;
- ``verify(...)``: ``uuvsmc verify`` (certify or audit mode), its checks and verdict per theorem;
- ``tune(...)``: FSTSMC gain synthesis (``uuvsmc tune``); ``campaign(...)``: a Monte Carlo campaign or sweep.

Bad input raises ``ValueError`` (``uuvsmc.InputError``) with the one-line message the CLI prints; a numerical
failure raises ``uuvsmc.SimulationError`` (a ``RuntimeError``) carrying ``.time`` and ``.state``.
"""

from __future__ import annotations

import json as _json
from typing import Any, Callable, Dict, List, NamedTuple, Optional

from ._uuvsmc import (  # noqa: F401  (re-exported)
    Gains,
    InputError,
    Scenario,
    SimulationError,
    SimulationResult,
    Vehicle,
    VehicleModel,
    __version__,
    controllers,
    integrators,
    kinematics,
    observers,
    pose_error,
    scenarios,
    simulate,
    vehicles,
)
from . import _uuvsmc

__all__ = [
    "Check", "Gains", "InputError", "Scenario", "SimulationError", "SimulationResult", "TheoremVerdict",
    "TuneResult", "CampaignResult", "VerifyResult", "Vehicle", "VehicleModel", "campaign", "controllers",
    "integrators", "kinematics", "observers", "pose_error", "scenarios", "simulate", "tune", "vehicles", "verify",
]

_DOF = ("x", "y", "z", "phi", "theta", "psi")


# ------------------------------------------------------------------------------------------------ SimulationResult

def _metrics(self: SimulationResult) -> Dict[str, Any]:
    """metrics.json as a dict: the same numbers as ``uuvsmc simulate`` prints for the same inputs (angles in deg)."""
    return _json.loads(self.metrics_json)


def _to_pandas(self: SimulationResult):
    """The log as a ``pandas.DataFrame`` indexed by t (s): columns eta_x ... tau_applied_psi, u1 ... un,
    saturated_mask, q_w ... q_z, SI units with angles in rad (unlike trajectory.csv, which is in degrees).
    Raises ImportError when pandas is not installed."""
    import pandas as pd  # optional dependency

    columns: Dict[str, Any] = {}
    for name in ("eta", "eta_d", "error", "v_r", "v_f", "v_f_hat", "tau_md", "tau_md_hat", "tau_command",
                 "tau_applied"):
        a = getattr(self, name)
        for i, dof in enumerate(_DOF):
            columns[f"{name}_{dof}"] = a[:, i]
    u = self.thrust
    for i in range(u.shape[1]):
        columns[f"u{i + 1}"] = u[:, i]
    columns["saturated_mask"] = self.saturated_mask
    q = self.q
    for i, c in enumerate("wxyz"):
        columns[f"q_{c}"] = q[:, i]
    return pd.DataFrame(columns, index=pd.Index(self.t, name="t"))


SimulationResult.metrics = property(_metrics)  # type: ignore[attr-defined]
SimulationResult.to_pandas = _to_pandas  # type: ignore[attr-defined]


# ------------------------------------------------------------------------------------------------------ verify

class Check(NamedTuple):
    """One condition of a theorem: its stable id (as ``verify --json``), DOF (or None), whether it holds, its
    margin, the kind of certificate behind the verdict (or None) and the note / reason line."""

    id: str
    dof: Optional[int]
    holds: bool
    margin: Optional[float]
    certificate: Optional[str]
    note: str


class TheoremVerdict(NamedTuple):
    """A theorem's verdict: certify mode ``proven`` / ``refuted`` / ``inconclusive``; audit mode ``holds`` /
    ``fails`` (or ``not_in_scope`` for Theorem 1 of a loop without observer)."""

    id: str
    verdict: str
    checks: List[Check]


class VerifyResult:
    """The result of ``verify``: ``verdict`` (certify: proven / refuted / inconclusive; audit: holds / fails),
    ``exit_code`` (what ``uuvsmc verify`` exits with), ``theorems`` (a dict id -> TheoremVerdict), ``checks`` (all
    of them, in the report's order), and ``report``: the JSON the CLI prints, as a dict."""

    def __init__(self, mode: str, exit_code: int, report: Dict[str, Any]):
        self.mode = mode
        self.exit_code = exit_code
        self.report = report
        self.theorems: Dict[str, TheoremVerdict] = {}
        if mode == "audit":
            groups: Dict[str, List[Check]] = {"theorem1": [], "theorem2": []}
            for c in report["checks"]:
                check = Check(c["id"], c.get("dof"), bool(c["holds"]), c.get("margin"), c.get("certificate"),
                              c.get("note", ""))
                groups["theorem1" if c["id"].startswith("observer.") else "theorem2"].append(check)
            for tid in ("theorem1", "theorem2"):
                hold = report.get(f"{tid}_hold")
                verdict = "not_in_scope" if hold is None else ("holds" if hold else "fails")
                self.theorems[tid] = TheoremVerdict(tid, verdict, groups[tid])
            self.verdict = "holds" if report["all_hold"] else "fails"
        else:
            for t in report["theorems"]:
                checks = [Check(c["id"], c.get("dof"), bool(c["holds"]), c.get("margin"), c.get("certificate"),
                                c.get("reason", "")) for c in t["conditions"]]
                self.theorems[t["id"]] = TheoremVerdict(t["id"], t["verdict"], checks)
            self.verdict = report["verdict"]
        self.checks: List[Check] = [c for t in self.theorems.values() for c in t.checks]

    def __repr__(self) -> str:
        per = ", ".join(f"{t.id}: {t.verdict}" for t in self.theorems.values())
        return f"<uuvsmc.VerifyResult {self.mode}: {self.verdict} ({per})>"


def verify(gains: Any = None, scenario: Any = "paper-s2", vehicle: Any = None, mode: str = "certify",
           assume: Any = None, certificate: Any = None) -> VerifyResult:
    """Checks the stability conditions of the gains, as ``uuvsmc verify --json`` does for the same inputs.

    gains: a Gains (a file's keeps its path; one built in Python is handed over as a temporary file), a dict, a
    gains file path, or None for the paper's gains. scenario: a built-in name or a scenario file (default
    paper-s2, as the CLI). vehicle: a built-in name, a vehicle file or a Vehicle read from one. mode: certify
    (Theorems 1-2 proven / refuted / inconclusive, docs/certify.md) or audit (every condition of the paper).
    assume, certificate: certify mode's --assume FILE and --certificate FILE.json.
    The GIL is released while it runs."""
    code, text, from_object = _uuvsmc._verify(gains, scenario, vehicle, mode, assume, certificate)
    report = _json.loads(text)
    if from_object:
        report["gains"] = "python"
    return VerifyResult("audit" if mode == "audit" else "certify", code, report)


# -------------------------------------------------------------------------------------------------------- tune

class TuneResult:
    """The result of ``tune``, what ``uuvsmc tune`` decides and prints: ``outcome`` (converged, stopped,
    infeasible or failed) and ``outcome_reason``; ``accepted`` (converged and every re-check holds: the CLI's exit
    0); ``passed`` / ``failed`` (every check of the returned point, "NAME: TEXT"); ``gains`` (a controller-only
    Gains: simulate keeps the scenario's observer); ``verified`` (the final check: certify mode's Theorem 2
    proven, or audit-mode verify with ``constraints='audit'``); the Ipopt status and counts; the objective at start
    and end (``objective_final_exact``: on the exact loop when the smooth surrogate ran); the tracking terms
    (``tracking_start`` / ``tracking_final`` / ``tracking_reference``, dicts; tracking objective only); the
    per-iteration ``history``; ``report``, the text the CLI prints on stdout. Every field is also in ``fields``."""

    def __init__(self, fields: Dict[str, Any]):
        self.fields = fields
        for k, v in fields.items():
            setattr(self, k, v)

    def __repr__(self) -> str:
        return (f"<uuvsmc.TuneResult {self.fields['outcome']} accepted={self.fields['accepted']} "
                f"objective {self.fields['objective_start']:.6g} -> {self.fields['objective_final']:.6g}>")


def tune(objective: str = "tracking", constraints: str = "certify", scenario: Any = None,
         vehicle: Any = None, margin: Optional[float] = None, max_iter: Optional[int] = None,
         threads: Optional[int] = None, thrust_fraction: Optional[float] = None, free_m: bool = False,
         progress: Optional[Callable[[Dict[str, Any]], None]] = None, *, gradient: Optional[str] = None,
         smoothing: Optional[float] = None, smooth_clip: Optional[float] = None, smooth_tv: Optional[float] = None,
         smooth_excess: Optional[float] = None, max_time: Optional[float] = None, robust: Any = None,
         robust_samples: Optional[int] = None, robust_holdout: Optional[int] = None, risk: Optional[str] = None,
         method: Optional[str] = None, evaluations: Optional[int] = None, seed: Optional[int] = None,
         fix: Optional[str] = None, hessian: Optional[str] = None) -> TuneResult:
    """FSTSMC gain synthesis (``uuvsmc tune``, docs/tuning.md), without the files.

    Every option is the CLI's of the same name (``--objective``, ``--constraints``, ``--scenario`` (default
    paper-s1), ``--vehicle``, ``--margin``, ``--max-iter``, ``--threads``, ``--thrust-fraction``, ``--free-m``,
    ``--gradient``, ``--smoothing``, ``--smooth-clip``, ``--smooth-tv``, ``--smooth-excess``, ``--max-time``,
    ``--robust`` CAMPAIGN.yaml, ``--robust-samples``, ``--robust-holdout``, ``--risk``, ``--method``,
    ``--evaluations``, ``--seed``, ``--fix`` e.g. "K1,K2,K3,K4", ``--hessian`` lbfgs, gauss-newton or
    differences), resolved by the CLI's own code: the same ranges, the same messages
    (InputError naming the flag). progress, if given, is called with a dict per Ipopt iteration of the nominal
    solve (iteration, objective, constraint_violation, dual_infeasibility, evaluations, projection). Nothing is
    written; ``result.gains.to_yaml()`` is the gains of the file ``uuvsmc tune`` writes when ``accepted`` (or with
    --write-best). The GIL is released while it runs (taken for each progress call)."""
    options = dict(objective=objective, constraints=constraints, margin=margin, max_iter=max_iter,
                   threads=threads, thrust_fraction=thrust_fraction, gradient=gradient, smoothing=smoothing,
                   smooth_clip=smooth_clip, smooth_tv=smooth_tv, smooth_excess=smooth_excess, max_time=max_time,
                   robust=robust, robust_samples=robust_samples, robust_holdout=robust_holdout, risk=risk,
                   method=method, evaluations=evaluations, seed=seed, fix=fix, hessian=hessian)
    return TuneResult(_uuvsmc._tune(scenario, vehicle, options, free_m, progress))


# ---------------------------------------------------------------------------------------------------- campaign

class CampaignResult:
    """The result of ``campaign``: ``total``, ``ran`` and ``resumed`` sample counts, ``summary`` (summary.json
    as a dict), ``table`` (the printed summary), ``wall_s`` and ``out`` (the directory holding results.sqlite,
    results.csv, summary.json and replay/)."""

    def __init__(self, fields: Dict[str, Any]):
        self.fields = fields
        for k, v in fields.items():
            setattr(self, k, v)

    def __repr__(self) -> str:
        return f"<uuvsmc.CampaignResult {self.fields['total']} samples in {self.fields['out']}>"


def campaign(file: Any, out: Any = None, threads: Optional[int] = None, resume: bool = False) -> CampaignResult:
    """Runs a Monte Carlo campaign or sweep file as ``uuvsmc campaign FILE --out DIR --threads N [--resume]``
    (docs/campaigns.md); out defaults to out/campaign-NAME as the CLI's. The GIL is released while it runs."""
    return CampaignResult(_uuvsmc._campaign(file, out, threads, resume))
