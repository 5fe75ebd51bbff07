"""The panel method's fast linear algebra and influence rows (issue 14, the subsonic row) must leave the
answer as the direct double-precision solve gives it: the block products and triangular solves against
NumPy, the restructured influence rows against the unreduced kernel, the low-rank preconditioner
correction against the inverse it stands for, and Göthert's rule on a coarse XV (whose compressed bodies
change their sliver rows) against a double-precision LU of every body to 1e-6 in C_L, C_D and C_m."""

from __future__ import annotations

import numpy as np
import scipy.linalg

import reentry.aero.dense_solve as dense
import reentry.aero.gothert as gothert
import reentry.aero.panel_kernels as kernels
import reentry.aero.potential as potential
from reentry.aero import FlightConditions
from reentry.aero.coefficients import AeroCoefficients, body_axes
from reentry.aero.options import PotentialOptions
from reentry.geometry import build_family


def _matrix(n: int, seed: int = 0) -> np.ndarray:
    """A dense second-kind matrix like the panel equations': −½ I plus a smaller smooth part."""
    rng = np.random.default_rng(seed)
    return -0.5 * np.eye(n) + 0.3 * rng.standard_normal((n, n)) / np.sqrt(n)


def test_block_products_and_triangular_solves_match_numpy():
    a = _matrix(301)
    v = np.random.default_rng(1).standard_normal((3, 301))
    assert np.allclose(dense._products(a, v), v @ a.T, rtol=0.0, atol=1e-13)
    assert np.allclose(dense._products(a.astype(np.float32), v), v @ a.astype(np.float32).T.astype(float))
    lu = dense.lu_single(a)
    exact = np.linalg.solve(a, v.T).T
    assert np.abs(lu.solve(v) - exact).max() < 1e-5 * np.abs(exact).max()  # single-precision factors
    x = dense.solve_dense(a, v.T)  # refined to the double-precision solution
    assert np.abs(x - exact.T).max() < 1e-12 * np.abs(exact).max()
    assert np.abs(a @ x - v.T).max() < 1e-13 * np.abs(v).max()


def test_corrected_preconditioner_inverts_the_matrix_with_the_replaced_rows():
    factorized = _matrix(200, seed=2)
    a = factorized + 0.01 * _matrix(200, seed=3)
    slivers_f = np.zeros(200, bool)
    slivers_f[[3, 50]] = True
    slivers_a = slivers_f.copy()
    slivers_a[[3, 7, 120, 121]] = [False, True, True, True]  # one sliver row gone, three new
    pre = dense._Preconditioner(a, dense.lu_single(factorized, slivers_f), slivers_a)
    assert sorted(pre.rows) == [3, 7, 120, 121]
    m = factorized.copy()
    m[pre.rows] = a[pre.rows]
    v = np.random.default_rng(4).standard_normal((2, 200))
    assert np.abs(pre(v) @ m.T - v).max() < 1e-4 * np.abs(v).max()
    plain = dense._Preconditioner(a, dense.lu_single(factorized), None)  # no rows known: F⁻¹
    assert plain.rows.size == 0
    assert np.abs(plain(v) @ factorized.T - v).max() < 1e-4 * np.abs(v).max()
    # GMRES with it reaches the double-precision solution, from one guess or the best mix of several
    b = np.random.default_rng(5).standard_normal((200, 2))
    exact = np.linalg.solve(a, b)
    for guess in (None, 0.9 * exact, np.stack([0.5 * exact, np.ones_like(exact)])):
        x = dense.solve_preconditioned(
            a, b, dense.lu_single(factorized, slivers_f), guess=guess, slivers=slivers_a, fallback=False
        )
        assert x is not None and np.abs(a @ x - b).max() <= 1e-9 * np.abs(b).max()


def test_reduced_influence_rows_match_the_unreduced_kernel():
    """Without a reduction (every panel its own unknown) the restructured rows (point approximations
    first, then the exact integrals of the near panels with their edges precomputed) give the doublet
    matrix of :func:`_influence` and the source matrix applied to the normals."""
    mesh = build_family("glider", {"panel_size_m": 0.6})
    corners, nverts, diam, cen = kernels._flat_panels(mesh)
    own = np.arange(mesh.n_panels, dtype=np.int64)
    nrm = np.ascontiguousarray(mesh.normals)
    d, s = kernels._influence(cen, corners, nverts, nrm, cen, mesh.areas, diam, 6.0, own)
    a, rhs = kernels._reduced_influence(
        cen, corners, nverts, nrm, cen, mesh.areas, diam, 6.0, own, own, np.ones((1, mesh.n_panels))
    )
    assert np.abs(a[0] - d).max() < 1e-14 * np.abs(d).max()
    assert np.abs(rhs - s @ nrm).max() < 1e-13 * np.abs(s @ nrm).max()


def _lift_drag_moment(sums, conditions, reference):
    """(C_L, C_D, C_m) of the Göthert sums (n, 6), as the panel-method coefficients are formed."""
    coeffs = AeroCoefficients.from_body(conditions, body_axes(sums, reference), reference)
    return coeffs.CL, coeffs.CD, coeffs.Cm


def test_gothert_coefficients_match_double_precision_solves(monkeypatch):
    """A coarse XV (1,890 panels; 5, 22 and 37 corrected sliver rows in the three compressed bodies, measured;
    0.5 m panels, 2,760, cost 1.2x more for the same check): the fast path (single-precision LU of
    the first body, mixed-precision block GMRES with the corrected preconditioner for the others) against
    a double-precision LU solve of every body's reduced systems."""
    mesh = build_family("hypersonic_xv", {"panel_size_m": 1.0, "wing_resolution": 4})
    options = PotentialOptions(compressibility="gothert", base_tags=("base",))
    conditions = FlightConditions.grid(
        [0.3, 0.5, 0.85], np.radians([0.0, 6.0, 12.0]), np.radians([0.0, 3.0]), np.nan
    )
    from reentry.aero import mirror

    corrected = []
    build = dense._Preconditioner

    def counted(a, lu, slivers):
        p = build(a, lu, slivers)
        corrected.append(p.rows.size)
        return p

    gothert.clear_solver_cache()
    monkeypatch.setattr(dense, "_Preconditioner", counted)
    fast = gothert.GothertModel(mesh, options)
    fast_sums = fast.coefficients_sums(conditions, mesh.reference, "trefftz", options.base_tags)
    assert len(corrected) == 6 and min(corrected) > 0  # three bodies × even and odd, all corrected
    gothert.clear_solver_cache()

    def direct(d, rhs, *_, **__):
        return scipy.linalg.solve(d, rhs)

    monkeypatch.setattr(mirror, "solve_dense", direct)
    monkeypatch.setattr(mirror, "solve_preconditioned", direct)
    slow = gothert.GothertModel(mesh, options)
    slow_sums = slow.coefficients_sums(conditions, mesh.reference, "trefftz", options.base_tags)
    gothert.clear_solver_cache()
    assert np.abs(fast_sums - slow_sums).max() < 1e-8 * np.abs(slow_sums).max()
    for f, s in zip(
        _lift_drag_moment(fast_sums, conditions, mesh.reference),
        _lift_drag_moment(slow_sums, conditions, mesh.reference),
        strict=True,
    ):
        assert np.all(np.abs(f - s) <= 1e-6 * np.abs(s) + 1e-10)


# ------------------------------------------------------------------- the odd part solved on first use

ZERO_SIDESLIP = FlightConditions.grid([0.3, 0.6], np.radians([0.0, 8.0]), 0.0, np.nan)
SIDESLIP = FlightConditions.grid([0.3, 0.6], np.radians([0.0, 8.0]), np.radians([0.0, 4.0]), np.nan)


def _counting(monkeypatch):
    """Record the shape of every matrix the mirror solve factorizes and every GMRES system."""
    from reentry.aero import mirror

    lus, gmres = [], []
    lu, pre = mirror.lu_single, mirror.solve_preconditioned

    def counted_lu(a, *args, **kwargs):
        lus.append(a.shape)
        return lu(a, *args, **kwargs)

    def counted_gmres(a, *args, **kwargs):
        gmres.append(a.shape)
        return pre(a, *args, **kwargs)

    monkeypatch.setattr(mirror, "lu_single", counted_lu)
    monkeypatch.setattr(mirror, "solve_preconditioned", counted_gmres)
    return lus, gmres


def _sums(model, conditions, mesh):
    return model.coefficients_sums(conditions, mesh.reference, "trefftz", ("base",))


def test_zero_sideslip_never_factorizes_the_odd_part(monkeypatch):
    """At β = 0 Göthert's rule factorizes the even part of its first body only and solves the even parts
    of the three others by GMRES; sideslip then adds the odd part's one LU and three GMRES solves."""
    mesh = build_family("glider", {"panel_size_m": 0.4})
    options = PotentialOptions(compressibility="gothert", base_tags=("base",))
    gothert.clear_solver_cache()
    lus, gmres = _counting(monkeypatch)
    model = gothert.GothertModel(mesh, options)
    _sums(model, ZERO_SIDESLIP, mesh)
    even = model.solver(1.0)._characters[0][1]
    assert even == [0, 2] and len(lus) == 1 and len(gmres) == 3
    assert all(model.solver(b)._pending == [1] for b in model.nodes)
    model.surface_cp(0.5, 0.1, 0.0)  # no sideslip: still nothing of the odd part
    assert len(lus) == 1 and len(gmres) == 3
    _sums(model, SIDESLIP, mesh)
    assert len(lus) == 2 and len(gmres) == 6  # the odd part's
    assert all(not model.solver(b)._pending for b in model.nodes)
    plain = potential.PotentialSolver(mesh, PotentialOptions())  # one solver: the same
    assert len(lus) == 3 and plain._pending == [1]
    plain.solve(np.array([[np.cos(0.1), 0.0, np.sin(0.1)]]))
    assert len(lus) == 3
    plain.solve(np.array([[np.cos(0.1), np.sin(0.1), 0.0]]))
    assert len(lus) == 4 and not plain._pending
    gothert.clear_solver_cache()


def _close(a, b, rtol=1e-12):
    return np.abs(a - b).max() <= rtol * np.abs(b).max()


NODES = (1.0, 0.8, 0.6)  # β of the bodies: Mach 0, 0.6 and 0.8 (the conditions go to Mach 0.6)


def test_sideslip_asked_later_gives_the_solve_with_both_parts_at_once():
    """Every order of requests (β = 0 first, sideslip first, the solvers built before any condition as
    the progress bar's factorizations do, a cached body asked again) gives the coefficients of the
    construction that solves both parts at once, to 1e-12: the odd part is built again with the same
    preconditioner and start. On the coarse XV, whose compressed bodies change their sliver rows; three
    Göthert bodies of the default four (the factorized one, a GMRES one started from it, one started from
    the mix of two: each way a body is solved; 3/4 of the CPU)."""
    mesh = build_family("hypersonic_xv", {"panel_size_m": 1.0, "wing_resolution": 4})
    options = PotentialOptions(compressibility="gothert", base_tags=("base",))
    gothert.clear_solver_cache()
    reference = gothert.GothertModel(mesh, options, NODES)
    for beta in reference.nodes:
        reference.solver(beta, sideslip=True)  # both parts at construction
    full = _sums(reference, SIDESLIP, mesh)
    full_zero = _sums(reference, ZERO_SIDESLIP, mesh)
    gothert.clear_solver_cache()
    later = gothert.GothertModel(mesh, options, NODES)
    zero = _sums(later, ZERO_SIDESLIP, mesh)
    assert all(later.solver(b)._pending for b in later.nodes)
    assert _close(zero, full_zero) and _close(_sums(later, SIDESLIP, mesh), full)
    gothert.clear_solver_cache()
    first = gothert.GothertModel(mesh, options, NODES)
    assert _close(_sums(first, SIDESLIP, mesh), full) and _close(_sums(first, ZERO_SIDESLIP, mesh), full_zero)
    gothert.clear_solver_cache()
    built = gothert.GothertModel(mesh, options, NODES)
    for beta in built.nodes:
        built.solver(beta)  # before the conditions are known
    again = gothert.GothertModel(mesh, options, NODES)  # another model of the same mesh: the cached bodies
    assert _close(_sums(again, SIDESLIP, mesh), full) and _close(_sums(built, ZERO_SIDESLIP, mesh), full_zero)
    assert np.any(np.abs(full[:, 1]) > 1e-3 * np.abs(full).max())  # sideslip's side force is there
    gothert.clear_solver_cache()


def test_unit_doublets_of_a_solver_are_complete():
    """Reading a solver's unit doublets solves its odd part: the same as a solver built with it."""
    mesh = build_family("glider", {"panel_size_m": 0.5})
    lazy = potential.PotentialSolver(mesh)
    both = potential.PotentialSolver(mesh, sideslip=True)
    assert lazy._pending == [1] and not both._pending
    assert np.abs(lazy._doublets[:, 1]).max() == 0.0
    assert _close(lazy.unit_doublets, both.unit_doublets) and not lazy._pending
    assert np.abs(both.unit_doublets[:, 1]).max() > 0.0


def test_the_progress_path_builds_both_parts_when_sideslip_is_asked(monkeypatch):
    """``cases.progress.panel_coefficients`` factorizes the Göthert bodies before the coefficients: with
    sideslip among the conditions it builds both mirror parts at once (the odd part built later would be
    rebuilt from its influence rows), without sideslip the even part only; the coefficients are the same
    as the model's own either way."""
    from reentry.aero.options import RegimeOptions
    from reentry.aero.regimes import MultiRegimeModel
    from reentry.cases.progress import panel_coefficients

    mesh = build_family("glider", {"panel_size_m": 0.4})
    options = RegimeOptions(potential=PotentialOptions(compressibility="gothert", base_tags=("base",)))
    builds = []
    rows = potential._reduced_influence

    def counted_rows(*args, **kwargs):
        builds.append(1)
        return rows(*args, **kwargs)

    monkeypatch.setattr(potential, "_reduced_influence", counted_rows)
    for conditions, pending in ((ZERO_SIDESLIP, [1]), (SIDESLIP, [])):
        gothert.clear_solver_cache()
        lus, _ = _counting(monkeypatch)
        builds.clear()
        model = MultiRegimeModel(mesh, options=options)
        panel_coefficients(model, conditions)
        assert all(model.solver.solver(b)._pending == pending for b in model.solver.nodes)
        assert len(lus) == (1 if pending else 2)
        # one influence build per Göthert body: the odd part was not rebuilt afterwards
        assert len(builds) == len(model.solver.nodes)
    gothert.clear_solver_cache()
