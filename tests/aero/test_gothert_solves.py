"""Göthert's rule solves its four compressed bodies with one factorization (the others by GMRES
preconditioned with it) and keeps the solved bodies per process: both must leave the coefficients as the
four factorizations gave them."""

from __future__ import annotations

import numpy as np
import pytest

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


def test_a_point_query_solves_goethert_at_exactly_the_asked_mach_numbers():
    """``point_query``: a few Mach numbers in the potential regime are solved at their own β (one
    factorization for one Mach number); a Mach number in the blend, as many as the nodes, or a model
    flown through Mach keeps the interpolation nodes. At a node's Mach number both give the same body;
    between nodes they differ by the cubic interpolation's error (measured ≤ 1.3e-3 on the glider)."""
    from reentry.aero.model import PressureModel
    from reentry.aero.options import GOTHERT_BETA_NODES
    from reentry.aero.regimes import MultiRegimeModel, RegimeOptions, point_query
    from reentry.cases.progress import factorizations

    o = RegimeOptions()
    assert point_query([0.5], o).gothert_nodes == pytest.approx((np.sqrt(0.75),), abs=1e-15)
    nodes = point_query([0.5, 0.3, 0.5, 3.0], o).gothert_nodes
    assert nodes == pytest.approx((np.sqrt(0.75), np.sqrt(0.91)), abs=1e-15)
    assert point_query([0.5, 0.85], o) is o  # the blend takes the Mach derivative at M1
    assert point_query([0.1, 0.2, 0.3, 0.4], o) is o  # as many as the nodes
    assert point_query([2.0, 5.0], o) is o
    assert point_query([0.5], RegimeOptions(potential=PotentialOptions())).gothert_nodes is None
    mesh = build_family("glider", {"panel_size_m": 0.4})
    alpha = np.radians([0.0, 5.0, 10.0])
    for mach, tol in ((0.6, 1e-9), (0.5, 2e-3)):
        cond = FlightConditions.grid([mach], alpha, 0.0, np.nan)
        nodes = MultiRegimeModel(mesh, PressureModel(), None, o)
        exact = MultiRegimeModel(mesh, PressureModel(), None, point_query([mach], o))
        assert factorizations(nodes, [mach]) == len(GOTHERT_BETA_NODES)
        assert factorizations(exact, [mach]) == 1
        a, b = nodes.coefficients(cond), exact.coefficients(cond)
        assert exact.solver.nodes == (pytest.approx(np.sqrt(1.0 - mach**2), abs=1e-15),)
        for k in ("CL", "CD", "Cm"):
            x, y = getattr(a, k), getattr(b, k)
            assert np.abs(x - y).max() <= tol * np.abs(x).max(), (mach, k)
    # off the nodes (Mach 0.5, the loop's last) the two differ: the tolerance above is not vacuous
    assert np.abs(a.Cm - b.Cm).max() > 1e-5 * np.abs(a.Cm).max()
    gothert.clear_solver_cache()


def test_bad_goethert_nodes_are_refused():
    from reentry.aero.regimes import RegimeOptions
    from reentry.errors import InputError

    for nodes in ((), (0.8, 0.8), (0.0,), (1.2, 0.5)):
        with pytest.raises(InputError, match="Göthert nodes"):
            RegimeOptions(gothert_nodes=nodes)
