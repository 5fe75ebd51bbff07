"""A design study: design variables mapped onto the analysis chain's inputs, objectives and constraints
read from its :class:`~reentry.mdo.evaluate.Evaluation`, and one isolated evaluation per design point.

A design variable's ``target`` names what it sets: ``vehicle.<family parameter>``, ``guidance.<field of
GuidanceDesign>``, ``thermal.<field of TPSOptions>`` or ``entry.<field of EntryState>``; the value the
optimizer sees is multiplied by ``scale`` on the way in (degrees in a study file, radians inside). The
chain is :func:`~reentry.mdo.evaluate.evaluate` itself — the study only changes its inputs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from reentry.errors import ParameterError
from reentry.mdo.chain import Mission
from reentry.mdo.evaluate import Evaluation, EvaluationOptions, VehicleDesign, evaluate
from reentry.mdo.outputs import output

#: violation recorded for a design whose evaluation failed (pymoo's constraint value, G > 0 infeasible)
FAILED_VIOLATION = 1e6
#: objective value recorded for a design whose objectives cannot be read (after the sign for maximizing)
FAILED_OBJECTIVE = 1e30

TARGETS = ("vehicle", "guidance", "thermal", "entry")


@dataclass(frozen=True)
class DesignVariable:
    """``name`` as the study file writes it, bounds in its units, where it goes (``target``) and the factor
    to the chain's units (``scale``); ``integer`` rounds it."""

    name: str
    lower: float
    upper: float
    target: str
    scale: float = 1.0
    integer: bool = False
    initial: float | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lower) and math.isfinite(self.upper) and self.lower < self.upper):
            raise ParameterError(
                self.name, f"bounds must be finite with lower < upper, got {self.lower}, {self.upper}"
            )
        kind, _, attr = self.target.partition(".")
        if kind not in TARGETS or not attr:
            raise ParameterError(
                self.name, f"target must be one of {', '.join(TARGETS)} '.<name>', got {self.target!r}"
            )


@dataclass(frozen=True)
class Objective:
    name: str
    sense: Literal["minimize", "maximize"] = "minimize"

    def __post_init__(self) -> None:
        output(self.name)
        if self.sense not in ("minimize", "maximize"):
            raise ParameterError(self.name, f"sense must be minimize or maximize, got {self.sense!r}")


@dataclass(frozen=True)
class Constraint:
    """lower ≤ quantity ≤ upper (either may be ``None``), in the quantity's units."""

    name: str
    lower: float | None = None
    upper: float | None = None

    def __post_init__(self) -> None:
        output(self.name)
        if self.lower is None and self.upper is None:
            raise ParameterError(self.name, "a constraint needs a lower or an upper limit")

    def violation(self, value: float) -> float:
        """Relative amount by which ``value`` breaks the limits (0 when met; NaN counts as broken)."""
        if not math.isfinite(value):
            return FAILED_VIOLATION
        out = 0.0
        if self.upper is not None:
            out = max(out, (value - self.upper) / max(abs(self.upper), 1.0))
        if self.lower is not None:
            out = max(out, (self.lower - value) / max(abs(self.lower), 1.0))
        return out


@dataclass(frozen=True)
class StudyRecord:
    """One evaluated design point: inputs, objective and constraint values (the quantities' own units and
    senses), relative violations, feasibility and the reason when infeasible, mass table, CPU seconds."""

    x: tuple[float, ...]
    objectives: tuple[float, ...]
    constraints: tuple[float, ...]
    violations: tuple[float, ...]
    feasible: bool
    reason: str | None
    mass: tuple[dict, ...] = ()
    seconds: float = 0.0

    def pymoo_f(self, senses: Sequence[str]) -> list[float]:
        """Objectives for minimization (maximized ones negated; unreadable ones a large value)."""
        return [
            (-v if s == "maximize" else v) if math.isfinite(v) else FAILED_OBJECTIVE
            for v, s in zip(self.objectives, senses, strict=True)
        ]

    def pymoo_g(self) -> list[float]:
        failed = self.reason is not None and not self.violations
        return [FAILED_VIOLATION] if failed else list(self.violations)


@dataclass(frozen=True)
class Study:
    """Design variables, objectives and constraints over one base design, mission and analysis options."""

    name: str
    variables: tuple[DesignVariable, ...]
    objectives: tuple[Objective, ...]
    constraints: tuple[Constraint, ...]
    design: VehicleDesign
    mission: Mission
    options: EvaluationOptions
    source: str = field(default="", compare=False)

    @property
    def lower(self) -> np.ndarray:
        return np.array([v.lower for v in self.variables])

    @property
    def upper(self) -> np.ndarray:
        return np.array([v.upper for v in self.variables])

    def fingerprint(self) -> str:
        """A hash of what the study computes (variables, objectives, constraints and the chain's inputs):
        a recorded run is reused only by the same study."""
        text = repr(
            (self.variables, self.objectives, self.constraints, self.design, self.mission, self.options)
        )
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def point(self, x: Sequence[float]) -> tuple[VehicleDesign, Mission, EvaluationOptions]:
        """The chain's inputs at design point ``x`` (one value per variable, in the study's units)."""
        if len(x) != len(self.variables):
            raise ParameterError("x", f"expected {len(self.variables)} values, got {len(x)}")
        design, mission, options = self.design, self.mission, self.options
        params, guidance, thermal, entry = {}, {}, {}, {}
        for v, value in zip(self.variables, x, strict=True):
            value = float(round(value)) if v.integer else float(value)
            if not (math.isfinite(value) and v.lower - 1e-9 <= value <= v.upper + 1e-9):
                raise ParameterError(v.name, f"{value} is outside [{v.lower}, {v.upper}]")
            kind, _, attr = v.target.partition(".")
            {"vehicle": params, "guidance": guidance, "thermal": thermal, "entry": entry}[kind][attr] = (
                value * v.scale
            )
        if params:
            design = design.with_parameters(**params)
        if guidance or entry:
            mission = dataclasses.replace(
                mission,
                guidance=dataclasses.replace(mission.guidance, **guidance),
                entry=dataclasses.replace(mission.entry, **entry),
            )
        if thermal:
            if options.tps is None:
                raise ParameterError("thermal", "a thermal design variable needs the study's TPS design")
            options = dataclasses.replace(options, tps=dataclasses.replace(options.tps, **thermal))
        return design, mission, options

    def read(self, ev: Evaluation) -> StudyRecord:
        """Objectives and constraints of one evaluation (its failure, if any, makes it infeasible)."""
        obj = tuple(_value(o.name, ev) for o in self.objectives)
        con = tuple(_value(c.name, ev) for c in self.constraints)
        vio = tuple(c.violation(v) for c, v in zip(self.constraints, con, strict=True))
        if ev.failure is not None:
            vio = tuple(max(v, FAILED_VIOLATION) for v in vio) or (FAILED_VIOLATION,)
        feasible = ev.failure is None and all(v <= 0.0 for v in vio) and all(math.isfinite(v) for v in obj)
        reason = ev.failure
        if reason is None and not feasible:
            broken = [c.name for c, v in zip(self.constraints, vio, strict=True) if v > 0.0]
            reason = "constraint " + ", ".join(broken) if broken else "an objective is not finite"
        return StudyRecord((), obj, con, vio, feasible, reason, tuple(ev.mass.table()))

    def evaluate(self, x: Sequence[float]) -> StudyRecord:
        """One isolated evaluation: any exception, NaN or physical failure becomes an infeasible record
        with its reason (exception type and message), never an error of the run."""
        t0 = time.process_time()
        xs = tuple(float(v) for v in x)
        try:
            rec = self.read(evaluate(*self.point(xs)))
        except Exception as exc:
            where = traceback.extract_tb(exc.__traceback__)[-1]
            reason = (
                f"{type(exc).__name__}: {str(exc)[:200]} ({where.filename.rsplit('/', 1)[-1]}:{where.lineno})"
            )
            n_o, n_c = len(self.objectives), len(self.constraints)
            rec = StudyRecord(
                (), (math.nan,) * n_o, (math.nan,) * n_c, (FAILED_VIOLATION,) * n_c, False, reason
            )
        return dataclasses.replace(rec, x=xs, seconds=time.process_time() - t0)


def _value(name: str, ev: Evaluation) -> float:
    try:
        v = float(output(name).read(ev))
    except (ParameterError, ValueError, ZeroDivisionError):
        return math.nan
    return v


def record_to_json(rec: StudyRecord) -> str:
    """A record as JSON (NaN written as null)."""

    def clean(v):
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, tuple | list):
            return [clean(i) for i in v]
        if isinstance(v, dict):
            return {k: clean(i) for k, i in v.items()}
        return v

    return json.dumps(clean(dataclasses.asdict(rec)))


def record_from_json(text: str) -> StudyRecord:
    d = json.loads(text)

    def num(v):
        return math.nan if v is None else float(v)

    return StudyRecord(
        tuple(num(v) for v in d["x"]),
        tuple(num(v) for v in d["objectives"]),
        tuple(num(v) for v in d["constraints"]),
        tuple(num(v) for v in d["violations"]),
        bool(d["feasible"]),
        d["reason"],
        tuple(d["mass"]),
        float(d["seconds"]),
    )
