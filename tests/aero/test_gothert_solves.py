"""Göthert's rule solves its four compressed bodies with one factorization (the others by GMRES
preconditioned with it) and keeps the solved bodies per process: both must leave the coefficients as the
four factorizations gave them."""

from __future__ import annotations

import numpy as np

import reentry.aero.gothert as gothert
from reentry.aero import FlightConditions
from reentry.aero.options import PotentialOptions
from reentry.geometry import build_family

CONDITIONS = FlightConditions.grid(
    [0.3, 0.6, 0.85], np.radians([0.0, 6.0, 12.0]), np.radians([0.0, 4.0]), np.nan
)


def test_preconditioned_bodies_match_the_factorized_ones(monkeypatch):
    mesh = build_family("glider", {"panel_size_m": 0.4})
    options = PotentialOptions(compressibility="gothert")
    gothert.clear_solver_cache()
    calls = []
    from reentry.aero import mirror  # the even/odd solves of the mirror-reduced systems

    solve = mirror.solve_preconditioned

    def counted(*args, **kwargs):
        calls.append(args[0].shape)
        return solve(*args, **kwargs)

    monkeypatch.setattr(mirror, "solve_preconditioned", counted)
    fast = gothert.GothertModel(mesh, options).coefficients_sums(CONDITIONS, mesh.reference)
    assert len(calls) == 3 * 2  # three bodies after the first, even and odd parts each
    gothert.clear_solver_cache()
    factorized = lambda d, rhs, lu, **_: mirror.solve_dense(d, rhs)  # noqa: E731
    monkeypatch.setattr(mirror, "solve_preconditioned", factorized)
    plain = gothert.GothertModel(mesh, options).coefficients_sums(CONDITIONS, mesh.reference)
    assert np.abs(fast - plain).max() < 1e-9 * np.abs(plain).max()
    gothert.clear_solver_cache()


def test_a_mesh_built_again_reuses_its_solved_bodies():
    gothert.clear_solver_cache()
    options = PotentialOptions(compressibility="gothert")
    first = gothert.GothertModel(build_family("wedge", {}), options)
    a = first.coefficients_sums(CONDITIONS, first.mesh.reference)
    assert gothert.cached_solvers() == 4
    again = gothert.GothertModel(build_family("wedge", {}), options)  # equal, not the same object
    b = again.coefficients_sums(CONDITIONS, again.mesh.reference)
    assert all(again.solver(x) is first.solver(x) for x in again.nodes)
    assert np.array_equal(a, b) and gothert.cached_solvers() == 4
    other = gothert.GothertModel(build_family("wedge", {"length_m": 1.5}), options)
    other.coefficients_sums(CONDITIONS, other.mesh.reference)
    assert gothert.cached_solvers() == 8 and other.solver(1.0) is not first.solver(1.0)
    gothert.clear_solver_cache()
