"""ZDT1 (Zitzler, Deb & Thiele, Evolutionary Computation 8(2), 2000): 30 variables in [0, 1],
f1 = x1, f2 = g (1 − sqrt(f1/g)), g = 1 + 9 mean(x2..x30); Pareto front f2 = 1 − sqrt(f1). Through the
study engine's recorded NSGA-II run, the inverted generational distance of the recorded front to 500
points of the true front is below 0.01 within 10,000 evaluations (the engine's wiring: ask–tell,
records, constraint handling, front extraction — not pymoo itself)."""

from __future__ import annotations

import numpy as np
from pymoo.indicators.igd import IGD

from reentry.mdo.optimize import OptimizerSettings, optimize
from reentry.mdo.study import StudyRecord


class Named:
    def __init__(self, name: str) -> None:
        self.name, self.sense = name, "minimize"


class ZDT1:
    """The study protocol ``optimize`` uses, over the closed-form ZDT1 (no constraints)."""

    name, n = "zdt1", 30
    objectives, constraints = (Named("f1"), Named("f2")), ()
    variables = tuple(Named(f"x{i}") for i in range(n))
    lower, upper = np.zeros(n), np.ones(n)

    def fingerprint(self) -> str:
        return self.name

    def evaluate(self, x) -> StudyRecord:
        x = np.asarray(x, float)
        g = 1.0 + 9.0 * np.mean(x[1:])
        f = (float(x[0]), float(g * (1.0 - np.sqrt(x[0] / g))))
        return StudyRecord(tuple(map(float, x)), f, (), (), True, None)


def test_zdt1_igd_within_10000_evaluations(tmp_path):
    res = optimize(ZDT1(), OptimizerSettings("nsga2", 40, 250, 1), tmp_path / "zdt1.sqlite")
    assert len(res.records) <= 10_000
    f1 = np.linspace(0.0, 1.0, 500)
    front = np.array([r.objectives for r in res.front])
    assert IGD(np.c_[f1, 1.0 - np.sqrt(f1)])(front) < 0.01
