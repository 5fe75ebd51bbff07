"""Mesh refinement with an error estimate: each mesh interval of a solution is re-integrated (DOP853,
tight tolerances) from the solution's state at its start, with the solution's controls interpolated
in time by the polynomial through the interval's collocation points (linear for the trapezoid,
quadratic for Hermite–Simpson, degree K for Radau: the method's own control representation; linear
interpolation, as the simulator's re-integration flies them, is second order and would hide a higher
order method's error below its own), and the miss at its end, relative to
each state's magnitude over the phase (1 + max |x|), is the interval's error. Intervals whose error
exceeds the tolerance are split, into 2 to 4 equal parts by (error / tolerance)^(1/(p+1)), p the
method's order (2 trapezoid, 4 Hermite–Simpson, 2K − 1 Radau), and the problem is solved again from
the last solution, until every interval meets the tolerance (Betts §4.7's idea, in a simple form).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import BarycentricInterpolator

from reentry.mdo.collocation.models import guess_from_solution
from reentry.mdo.collocation.problem import Phase, Problem, SolverOptions
from reentry.mdo.collocation.result import CollocationResult, PhaseSolution
from reentry.mdo.collocation.solve import solve
from reentry.mdo.collocation.transcription import _ode_function


@dataclass(frozen=True)
class Refinement:
    """The last solve, the per-interval errors of each phase at it, and per pass (intervals of every
    phase, largest error)."""

    result: CollocationResult
    errors: dict[str, np.ndarray]
    passes: tuple[tuple[tuple[int, ...], float], ...]
    tolerance: float

    @property
    def converged(self) -> bool:
        return self.result.success and max(float(e.max()) for e in self.errors.values()) <= self.tolerance


def _order(options: SolverOptions) -> int:
    return {"trapezoid": 2, "hermite-simpson": 4}.get(options.method, 2 * options.radau_degree - 1)


def interval_errors(
    phase: Phase, solution: PhaseSolution, parameters: dict[str, float], method: str = "hermite-simpson"
) -> np.ndarray:
    """The relative re-integration miss at the end of every mesh interval of ``phase`` (Radau: the
    last point's control is not collocated, so the last interval's controls are the polynomial through
    its LGR points only)."""
    names = tuple(parameters)
    f, _ = _ode_function(phase, names)
    p = np.array([parameters[n] for n in names], float)
    t = np.asarray(solution.time, float)
    X = np.array([solution.states[n] for n in phase.states])
    U = np.array([solution.controls[n] for n in phase.controls])
    mesh_t = t[0] + phase.mesh_points() * (t[-1] - t[0])
    idx = np.array([int(np.argmin(np.abs(t - tm))) for tm in mesh_t])
    scale = 1.0 + np.max(np.abs(X), axis=1)

    err = np.empty(idx.size - 1)
    for k in range(idx.size - 1):
        a, b = idx[k], idx[k + 1]
        end = b if (method == "radau" and k == idx.size - 2) else b + 1
        poly = BarycentricInterpolator(t[a:end] - t[a], U[:, a:end], axis=1)

        def rhs(time, x, poly=poly, t0=t[a]):
            return np.asarray(f(x, poly(time - t0), p)[0], float).ravel()

        sol = solve_ivp(rhs, (t[a], t[b]), X[:, a], method="DOP853", rtol=1e-10, atol=1e-12 * scale)
        err[k] = float(np.max(np.abs(sol.y[:, -1] - X[:, b]) / scale))
    return err


def split_mesh(mesh: np.ndarray, errors: np.ndarray, tolerance: float, order: int) -> np.ndarray:
    """Each interval over the tolerance cut into 2–4 equal parts (by (e / tol)^(1/(order+1)))."""
    out = [mesh[0]]
    for k, e in enumerate(errors):
        parts = 1
        if e > tolerance:
            parts = int(np.clip(np.ceil((e / tolerance) ** (1.0 / (order + 1))), 2, 4))
        out.extend(mesh[k] + (mesh[k + 1] - mesh[k]) * np.arange(1, parts + 1) / parts)
    out[-1] = 1.0
    return np.asarray(out)


def refine(
    problem: Problem,
    options: SolverOptions | None = None,
    tolerance: float = 1e-6,
    max_passes: int = 6,
    max_intervals: int = 2000,
    first: CollocationResult | None = None,
) -> Refinement:
    """Solve, estimate, split and solve again (from the last solution) until every interval's error is
    within ``tolerance``, ``max_passes`` solves are spent, or a phase would pass ``max_intervals``.
    ``first``: the solution of ``problem`` on its own mesh, if already solved (it is then the first
    pass, counted in ``max_passes``, and not solved again)."""
    opt = options or SolverOptions()
    passes = []
    while True:
        result = solve(problem, opt) if first is None or passes else first
        errors = {
            ph.name: interval_errors(ph, result.phase(ph.name), dict(result.parameters), opt.method)
            for ph in problem.phases
        }
        worst = max(float(e.max()) for e in errors.values())
        passes.append((tuple(ph.mesh_points().size - 1 for ph in problem.phases), worst))
        if not result.success or worst <= tolerance or len(passes) >= max_passes:
            return Refinement(result, errors, tuple(passes), tolerance)
        phases = []
        for ph in problem.phases:
            mesh = split_mesh(ph.mesh_points(), errors[ph.name], tolerance, _order(opt))
            if mesh.size - 1 > max_intervals:
                return Refinement(result, errors, tuple(passes), tolerance)
            guess = guess_from_solution(result.phase(ph.name))
            phases.append(replace(ph, mesh=tuple(mesh), intervals=mesh.size - 1, guess=guess))
        problem = replace(problem, phases=tuple(phases))
