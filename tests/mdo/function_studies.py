"""Small studies whose evaluation is a closed-form function (for the optimizer's wiring)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reentry.mdo.study import StudyRecord


@dataclass(frozen=True)
class Named:
    name: str
    sense: str = "minimize"


@dataclass(frozen=True)
class AtLeast:
    """value ≥ lower, violation in the study's relative form."""

    name: str
    lower: float

    def violation(self, value: float) -> float:
        return max(0.0, (self.lower - value) / max(abs(self.lower), 1.0))


@dataclass(frozen=True)
class FunctionStudy:
    """A study protocol object (what ``optimize`` uses) over ``f(x) -> (objectives, constraint values)``."""

    name: str
    lower: np.ndarray
    upper: np.ndarray
    f: object
    objectives: tuple = (Named("f1"), Named("f2"))
    constraints: tuple = ()
    variables: tuple = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "variables", tuple(Named(f"x{i}") for i in range(len(self.lower))))

    def fingerprint(self) -> str:
        return self.name

    def evaluate(self, x) -> StudyRecord:
        x = tuple(float(v) for v in x)
        obj, con = self.f(np.asarray(x))
        vio = tuple(c.violation(v) for c, v in zip(self.constraints, con, strict=True))
        ok = all(v <= 0 for v in vio)
        return StudyRecord(
            x, tuple(map(float, obj)), tuple(map(float, con)), vio, ok, None if ok else "constraint"
        )


def sphere_study(n=4) -> FunctionStudy:
    """min Σ (x − 0.3)², subject to x₀ ≥ 0.5 (optimum 0.5, 0.3, 0.3, …; value 0.04)."""

    def f(x):
        return (float(np.sum((x - 0.3) ** 2)),), (float(x[0]),)

    return FunctionStudy("sphere", np.zeros(n), np.ones(n), f, (Named("f"),), (AtLeast("x0", 0.5),))
