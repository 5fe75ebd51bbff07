"""Johann Bernoulli's brachistochrone (Acta Eruditorum, 1696; the cycloid): the minimum time of descent
from rest at (0, 10 m) to (10 m, 5 m) under g = 9.80665 m/s^2, through the collocation machinery
(the same transcription, scaling and IPOPT path as the entry problems).

Closed form: the cycloid x = R(φ − sin φ), drop = R(1 − cos φ) through the end point, so
(φ_f − sin φ_f)/(1 − cos φ_f) = Δx/Δy fixes φ_f, R = Δy/(1 − cos φ_f) and t_f = φ_f √(R/g) =
1.801 s. Tolerance 1e-4 relative: Hermite–Simpson is 4th order, 40 intervals put its error near 1e-7;
the trapezoidal rule (2nd order) at 80 intervals is held to 1e-3; Legendre–Gauss–Radau (3 points, 5th
order) at 10 intervals to 1e-6. Mesh refinement (:mod:`reentry.mdo.collocation.refine`) from 4–8
intervals to a re-integration error of 1e-6 (trapezoid) or 1e-8 meets the closed form to 1e-4 / 1e-6.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from reentry.mdo.collocation import Guess, Phase, Problem, SolverOptions, minimize_time, solve

G = 9.80665
DX, DY = 10.0, 5.0


def closed_form_time() -> float:
    phi = brentq(lambda p: (p - np.sin(p)) / (1 - np.cos(p)) - DX / DY, 1e-3, 2 * np.pi - 1e-3)
    radius = DY / (1 - np.cos(phi))
    return phi * np.sqrt(radius / G)


def ode(x, u, p):
    import casadi as ca

    v, th = x["v"], u["theta"]
    return (v * ca.sin(th), -v * ca.cos(th), G * ca.cos(th)), {"speed": v}


def problem(intervals: int) -> Problem:
    phase = Phase(
        name="descent",
        states=("x", "y", "v"),
        controls=("theta",),
        ode=ode,
        duration=(0.5, 10.0),
        guess=Guess(
            np.array([0.0, 2.0]),
            {"x": np.array([0.0, DX]), "y": np.array([10.0, 10.0 - DY])},
            {"theta": np.array([0.1, 1.7])},
        ),
        initial={"x": 0.0, "y": 10.0, "v": 0.0},
        final={"x": DX, "y": 10.0 - DY},
        control_bounds={"theta": (0.0, np.pi)},
        state_bounds={"v": (0.0, 100.0)},
        intervals=intervals,
    )
    return Problem((phase,), minimize_time("descent"))


def test_brachistochrone_hermite_simpson_closed_form():
    res = solve(problem(40), SolverOptions("hermite-simpson"))
    assert res.success, res.message
    assert res.phase("descent").duration == pytest.approx(closed_form_time(), rel=1e-4)


def test_brachistochrone_trapezoid_closed_form():
    res = solve(problem(80), SolverOptions("trapezoid"))
    assert res.success, res.message
    assert res.phase("descent").duration == pytest.approx(closed_form_time(), rel=1e-3)


def test_brachistochrone_radau_closed_form():
    # Legendre–Gauss–Radau, 3 points per interval (order 5): 10 intervals land within 1e-6
    res = solve(problem(10), SolverOptions("radau"))
    assert res.success, res.message
    assert res.phase("descent").duration == pytest.approx(closed_form_time(), rel=1e-6)


@pytest.mark.parametrize(
    ("method", "start", "tol"),
    [("trapezoid", 8, 1e-6), ("hermite-simpson", 6, 1e-8), ("radau", 4, 1e-8)],
)
def test_brachistochrone_mesh_refinement(method, start, tol):
    """From a coarse mesh, intervals whose re-integration misses by more than the tolerance are split
    until none does; the refined optimum meets the closed form to 1e-4 (trapezoid) / 1e-6."""
    from reentry.mdo.collocation.refine import interval_errors, refine

    coarse = solve(problem(start), SolverOptions(method))
    coarse_error = interval_errors(problem(start).phases[0], coarse.phase("descent"), {}, method).max()
    ref = refine(problem(start), SolverOptions(method), tolerance=tol)
    assert ref.converged, ref.passes
    assert coarse_error > tol  # the coarse mesh did need refining
    assert ref.errors["descent"].max() <= tol
    assert len(ref.passes) >= 2 and ref.passes[-1][0][0] > start
    rel = 1e-4 if method == "trapezoid" else 1e-6
    assert ref.result.phase("descent").duration == pytest.approx(closed_form_time(), rel=rel)
    # the coarse optimum was worse than the refined one
    t_star = closed_form_time()
    assert abs(coarse.phase("descent").duration - t_star) > abs(ref.result.phase("descent").duration - t_star)


def test_brachistochrone_unexpanded_nlp_gives_the_expanded_solution():
    """``SolverOptions(expand=False)`` keeps the per-node dynamics as one mapped function (the memory-lean
    form for large dynamics); the NLP is the same, so IPOPT reaches the same optimum as with the
    expanded SX graph, to the solver's tolerance, and both meet the closed form."""
    expanded = solve(problem(20), SolverOptions("hermite-simpson"))
    mapped = solve(problem(20), SolverOptions("hermite-simpson", expand=False))
    assert expanded.success and mapped.success, (expanded.message, mapped.message)
    assert mapped.phase("descent").duration == pytest.approx(expanded.phase("descent").duration, rel=1e-9)
    assert mapped.phase("descent").duration == pytest.approx(closed_form_time(), rel=1e-4)
    for name in ("x", "y", "v"):
        assert np.allclose(mapped.phase("descent").states[name], expanded.phase("descent").states[name],
                           atol=1e-7)  # fmt: skip


def test_refinement_from_a_solution_already_found_solves_one_time_less(monkeypatch):
    """``refine(..., first=)`` takes the solution of the problem on its own mesh as its first pass: the
    same passes and optimum as refining from scratch, one IPOPT solve fewer."""
    import importlib

    refine_module = importlib.import_module("reentry.mdo.collocation.refine")
    calls = []

    def counted(problem, options):
        calls.append(1)
        return solve(problem, options)

    monkeypatch.setattr(refine_module, "solve", counted)
    opts = SolverOptions("hermite-simpson")
    scratch = refine_module.refine(problem(6), opts, tolerance=1e-8)
    n_scratch = len(calls)
    first = solve(problem(6), opts)
    calls.clear()
    again = refine_module.refine(problem(6), opts, tolerance=1e-8, first=first)
    assert len(calls) == n_scratch - 1 >= 1
    assert [c for c, _ in again.passes] == [c for c, _ in scratch.passes]
    assert again.result.phase("descent").duration == pytest.approx(
        scratch.result.phase("descent").duration, rel=1e-10
    )
