"""The typed result of a collocation solve: IPOPT's status, the worst constraint violations, the NLP's
size, and per phase the time histories at the collocation points."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Violation:
    """One constraint at the returned point: its name (``phase.kind.quantity[index]``), the amount by
    which it misses its bounds, in the transcription's scaled units (defects in state scales, path
    constraints in their limits)."""

    name: str
    amount: float


@dataclass(frozen=True)
class NLPSize:
    """Variables, constraints, and non-zeros of the constraint Jacobian and the Lagrangian's Hessian
    (lower triangle)."""

    variables: int
    constraints: int
    jacobian_nonzeros: int
    hessian_nonzeros: int


@dataclass(frozen=True)
class PhaseSolution:
    """One phase at its collocation points (mesh nodes and, for Hermite–Simpson, the interval
    midpoints, in time order): ``time`` [s] (n,), and the states, controls and outputs by name."""

    name: str
    time: FloatArray
    states: Mapping[str, FloatArray]
    controls: Mapping[str, FloatArray]
    outputs: Mapping[str, FloatArray]

    def final(self, name: str) -> float:
        """The final value of a state, control or output."""
        for table in (self.states, self.controls, self.outputs):
            if name in table:
                return float(table[name][-1])
        raise KeyError(name)

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0])


@dataclass(frozen=True)
class CollocationResult:
    """``success``: IPOPT reported an optimum (``Solve_Succeeded`` or ``Solved_To_Acceptable_Level``)
    and no constraint misses its bounds by more than ``feasibility_tolerance``; ``status``: IPOPT's
    return status; ``message``: one line saying what happened; ``violations``: the worst constraint
    violations at the returned point, largest first (empty when feasible); ``objective``: the
    unscaled objective; ``solve_time`` [s] wall time in IPOPT (including derivative evaluations)."""

    success: bool
    status: str
    message: str
    iterations: int
    objective: float
    phases: tuple[PhaseSolution, ...]
    parameters: Mapping[str, float]
    violations: tuple[Violation, ...]
    size: NLPSize
    solve_time: float
    method: str
    max_violation: float = 0.0
    extras: Mapping[str, float] = field(default_factory=dict)

    def phase(self, name: str) -> PhaseSolution:
        return next(p for p in self.phases if p.name == name)

    def summary(self) -> dict:
        """A JSON-ready summary: status, objective, size, time, parameters, final states by phase."""
        return {
            "success": self.success,
            "status": self.status,
            "message": self.message,
            "method": self.method,
            "iterations": self.iterations,
            "objective": self.objective,
            "solve_time_s": self.solve_time,
            "max_violation": self.max_violation,
            "violations": [{"name": v.name, "amount": v.amount} for v in self.violations],
            "nlp": {
                "variables": self.size.variables,
                "constraints": self.size.constraints,
                "jacobian_nonzeros": self.size.jacobian_nonzeros,
                "hessian_nonzeros": self.size.hessian_nonzeros,
            },
            "parameters": dict(self.parameters),
            "phases": {
                p.name: {
                    "duration_s": p.duration,
                    "final_states": {k: float(v[-1]) for k, v in p.states.items()},
                    "points": int(p.time.size),
                }
                for p in self.phases
            },
            **dict(self.extras),
        }


def worst_violations(
    g: FloatArray, lower: FloatArray, upper: FloatArray, names: list[str], count: int = 10
) -> tuple[float, tuple[Violation, ...]]:
    """The largest constraint violation and the ``count`` worst, by name."""
    miss = np.maximum(np.maximum(lower - g, g - upper), 0.0)
    miss = np.where(np.isfinite(miss), miss, np.inf)
    order = np.argsort(-miss)[:count]
    worst = tuple(Violation(names[i], float(miss[i])) for i in order if miss[i] > 0.0)
    return (float(miss.max()) if miss.size else 0.0), worst
