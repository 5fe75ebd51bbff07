"""Trajectory optimization by direct collocation (layer 5): trapezoidal and Hermite–Simpson
transcriptions of the project's own equations of motion, solved by IPOPT through CasADi with exact sparse
derivatives; multiple phases with linkage and shared static parameters; smooth B-spline models of the
aerodynamics and the atmosphere inside the NLP; re-integration of every optimum by the simulator."""

from reentry.mdo.collocation.problem import (
    Ends,
    Guess,
    Linkage,
    Objective,
    Parameter,
    Phase,
    Problem,
    SolverOptions,
    maximize_final,
    minimize_integral,
    minimize_time,
)
from reentry.mdo.collocation.result import CollocationResult, NLPSize, PhaseSolution, Violation
from reentry.mdo.collocation.solve import solve, transcribe

__all__ = [
    "CollocationResult",
    "Ends",
    "Guess",
    "Linkage",
    "NLPSize",
    "Objective",
    "Parameter",
    "Phase",
    "PhaseSolution",
    "Problem",
    "SolverOptions",
    "Violation",
    "maximize_final",
    "minimize_integral",
    "minimize_time",
    "solve",
    "transcribe",
]
