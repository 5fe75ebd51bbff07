"""Subsonic aerodynamics: a 3D potential-flow panel method of constant-strength sources and doublets
(Morino's formulation with the internal Dirichlet condition), a trailing wake with the Kutta condition,
and Prandtl–Glauert or Kármán–Tsien compressibility.

Formulation (e.g. Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., §12.3, §12.5). Outside a closed body
the perturbation potential φ is represented by sources σ and normal doublets μ on its panels (plus
doublets on wake panels) such that the perturbation potential inside the body is zero. Then μ is the
outer perturbation potential on the surface and σ = −n · V∞ (n outward). The zero-potential condition at
each panel's centroid, approached from inside, gives one equation per panel:

    Σ_j D_ij μ_j + Σ_w W_iw μ_w = −Σ_j S_ij σ_j ,
    D_ij = (1/4π) ∫_j n_j · (P_i − q) / |P_i − q|³ dS   (D_ii = −1/2),
    S_ij = −(1/4π) ∫_j dS / |P_i − q| ,

with the Kutta condition μ_w = μ_upper − μ_lower for the wake panel shed from each trailing-edge edge.
The wake is fixed: flat strips from each trailing-edge edge along +x (the body axis) to
``wake_length`` reference lengths, so that the matrix does not depend on α or β: it is factorized once
and every flight condition is one more right-hand side.

Mirror symmetry: a mesh that is its own mirror image about y = 0 (and z = 0), as every shipped vehicle
is, is solved by the even and odd parts of the flow: one dense system of the panels of one side (a
quarter) per part, built directly in the reduced unknowns, so that the influence rows cost 1/2 (1/4) and
the factorization 1/4 (3/64) of the full system's, and the solution at zero sideslip is exactly
symmetric (C_Y, C_l, C_n of round-off). The odd part about y = 0 is excited by sideslip alone: it is
built and solved on first use (:class:`PotentialSolver`), so that a run without sideslip pays for the
even part only (one of the two LUs, half the GMRES solves). Göthert's rule factorizes its first body
only (single-precision LU, refined to the double-precision solution) and solves the others, the same
panels compressed, by GMRES preconditioned with that factorization: mixed precision (the
preconditioner in single, the Krylov products in double precision, to a residual of 1e-10), every
freestream axis of a character in lockstep (one pass over the matrix per step), the preconditioner
corrected by a low-rank update where the compressed body has other sliver rows, the start the
least-residual mix of the solved bodies' doublets (see :mod:`reentry.aero.dense_solve`); solved
bodies are kept per process by mesh digest. Göthert's model and that cache are :mod:`reentry.aero.gothert`.

Panel integrals are exact for flat polygons (each panel is projected onto its mean plane): the doublet
is the solid angle by Van Oosterom & Strackee (1983, *IEEE Trans. Biomed. Eng.* 30), the source the
edge-log formula of Newman (1986, *J. Eng. Math.* 20), ∫ dS/r = Σ_k δ_k ln((r_k + r_k+1 + l_k) /
(r_k + r_k+1 − l_k)) − |z| Ω. Beyond ``far_field`` panel diameters both use their point approximations.

Surface velocity: V = V∞ − (V∞ · n) n + ∇_s μ, the surface gradient by least squares over the panels that
share a vertex with the panel (not across trailing edges or edges sharper than 60°). Incompressible
C_p = 1 − |V|²/V∞²; compressible by Prandtl–Glauert C_p / β or Kármán–Tsien C_p / (β + M² C_p / (2 (1 + β)))
with β = √(1 − M²) (valid to about Mach 0.8). Forces by pressure integration over the closed mesh;
induced drag also in the Trefftz plane from the wake's doublet strengths (a cross-check).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.aero.coefficients import AeroCoefficients, FlightConditions, body_axes
from reentry.aero.dense_solve import lu_single
from reentry.aero.mirror import (
    MirrorGroup,
    _character_matrix,
    _reduction,
    _representatives,
    _sideslip_characters,
    _solve_symmetric,
    _symmetrized_gradient,
    mirror_group,
)
from reentry.aero.options import MAX_DENSE_PANELS, PotentialOptions
from reentry.aero.panel_kernels import (
    _cut_pairs,
    _flat_panels,
    _gradient_operator,
    _influence,
    _reduced_influence,
    _sliver_rows,
    _slivers,
)
from reentry.aero.pressure import base_cp
from reentry.aero.wake import TrailingEdges, _wake_panels, folded_panels, trailing_edges
from reentry.errors import InputError
from reentry.geometry.mesh import Mesh, MeshError, Reference
from reentry.geometry.remesh import coarsened, nearest_panels

FloatArray = NDArray[np.float64]


def solve_mesh(mesh: Mesh, options: PotentialOptions) -> Mesh:
    """The mesh the panel method solves: ``mesh`` itself, or above ``options.solve_panels`` panels its
    coarsened copy (the same surface, tags and reference quantities; 0, the default: never coarsen)."""
    target = options.solve_panels
    if target and mesh.n_panels > target:
        return coarsened(mesh, target)
    return mesh


def dense_unknowns(mesh: Mesh, options: PotentialOptions | None = None) -> int:
    """The unknowns of the largest dense system the panel method solves for ``mesh`` (its panels, half
    or a quarter of them for a mirror-symmetric mesh, the coarsened copy's above ``solve_panels``): the
    size the :data:`MAX_DENSE_PANELS` limit applies to."""
    options = options or PotentialOptions()
    solved = solve_mesh(mesh, options)
    if not options.symmetry:
        return solved.n_panels
    return int(_representatives(mirror_group(solved, options)).size)


def _check_size(unknowns: int, mesh: Mesh) -> None:
    """Refuse a dense system of more than :data:`MAX_DENSE_PANELS` unknowns (a mirror-symmetric mesh
    solves systems of half or a quarter of its panels)."""
    if unknowns <= MAX_DENSE_PANELS:
        return
    # the mesh does not know its family, so the hint names every family's resolution parameters
    raise InputError(
        "mesh",
        f"the panel method's dense matrix for {mesh.n_panels} panels ({unknowns} unknowns after its "
        f"mirror symmetries) is too large (limit {MAX_DENSE_PANELS}); use a coarser mesh (the family's "
        "resolution parameter: a larger panel_size_m, or a smaller n_theta / fin_resolution / "
        "wing_resolution, whichever it has), or set solve_panels to solve on a coarsened copy "
        "(experimental: coefficients change by several percent)",
    )


def _collocation_system(
    mesh: Mesh,
    edges: TrailingEdges,
    flat,
    options: PotentialOptions,
    rows: NDArray[np.intp] | None = None,
    column: NDArray[np.intp] | None = None,
    signs: FloatArray | None = None,
):
    """The doublet matrices with the wake's Kutta terms, (n_char, R, n_red), and the right-hand sides of
    the three unit freestream directions (R, 3) at the collocation points of the panels ``rows``
    (default: all, R = P), in the mirror-reduced unknowns ``column``/``signs`` of
    :func:`_reduction` (default: none, one (P, P) matrix); the source matrix is applied to the normals
    as it is computed, never stored."""
    corners, nverts, diam, cen = flat
    nrm = np.ascontiguousarray(mesh.normals)
    own = np.arange(mesh.n_panels, dtype=np.int64) if rows is None else np.asarray(rows, np.int64)
    if column is None or signs is None:
        column, signs = np.arange(mesh.n_panels), np.ones((1, mesh.n_panels))
    column = np.ascontiguousarray(column, dtype=np.int64)
    signs = np.ascontiguousarray(signs, dtype=np.float64)
    points = np.ascontiguousarray(cen[own])
    d, rhs = _reduced_influence(
        points, corners, nverts, nrm, cen, mesh.areas, diam, options.far_field, own, column, signs
    )
    ref_length = mesh.reference.length if mesh.reference is not None else mesh.length
    if edges.count:
        wc, wn, wcen, wa, wd = _wake_panels(mesh, edges, options.wake_length * ref_length)
        wnv = np.full(edges.count, 4, np.int64)
        none = np.full(own.size, -1, np.int64)
        w, _ = _influence(points, wc, wnv, wn, wcen, wa, wd, options.far_field, none)
        # μ_w = μ_upper − μ_lower: the wake columns go to the (reduced) columns of the edges' panels (a
        # panel can border several trailing-edge edges), through a small dense incidence of those only
        ends = np.concatenate([edges.upper, edges.lower])
        cols, at = np.unique(column[ends], return_inverse=True)
        k = np.r_[np.arange(edges.count), np.arange(edges.count)]
        sign = np.r_[np.ones(edges.count), -np.ones(edges.count)]
        for c in range(signs.shape[0]):
            incidence = np.zeros((edges.count, cols.size))
            np.add.at(incidence, (k, at), sign * signs[c, ends])
            d[c][:, cols] += w @ incidence
    return d, rhs


# ---------------------------------------------------------------------------------------------- symmetry


@dataclass(frozen=True)
class Relatives:
    """Solved bodies of the same panels (Göthert's rule at other β) for a new solver: ``factored``,
    those whose LU factors were kept when it was built, farthest first (for each character the nearest
    one that factorized it preconditions GMRES); ``started``, every one, in the order solved (GMRES
    starts from the least-residual combination of their doublets)."""

    factored: tuple = ()
    started: tuple = ()


@dataclass(frozen=True)
class PotentialSolution:
    """Incompressible solution for k freestream directions (unit V∞): doublets μ [m] per unit speed
    (P, k), surface velocity / V∞ (k, P, 3), C_p (k, P), wake strengths (n_te, k)."""

    directions: FloatArray
    doublets: FloatArray
    velocity: FloatArray
    cp: FloatArray
    wake: FloatArray


class PotentialSolver:
    """Panel method for one closed mesh. Construction builds the influence matrices, factorizes the
    doublet matrix and solves for the unit freestream directions; :meth:`solve` for any α, β is
    then a (P, 3) product plus the surface gradient. A mesh of more than ``options.solve_panels`` panels
    is solved on a coarsened copy of about that many (:func:`reentry.geometry.remesh.coarsened`, same
    surface and tags): then ``mesh`` is that copy, ``source_mesh`` the mesh given, and
    :meth:`on_source` carries per-panel results back to it. ``matrix_bytes``: memory of the dense
    matrices during construction (freed afterwards); ``collocation``: the flat panels' centroids (P, 3).
    ``mirrors``: the mesh's :func:`mirror_group` where the caller has it (e.g. for a body scaled in y and
    z, whose mirror images are those of the unscaled one); ``mirrors`` after construction: the group
    used (the identity alone with ``options.symmetry`` off). ``relatives``: solvers of the same panels
    on nearby bodies (Göthert's rule at other β), as :class:`Relatives`: their LU factors precondition
    GMRES in place of new factorizations, GMRES starts from the least-residual combination of their
    unit doublets; ``keep_factors``: keep this solver's LU factors (``factors``, by character of the
    mirror group) for that use, until :meth:`free_factors`.

    The odd part about y = 0 (the character only the freestream's y axis excites, see
    :func:`reentry.aero.mirror._sideslip_characters`) is solved on first use, when a direction with
    sideslip reaches :meth:`solve` (or ``unit_doublets`` is read), unless ``sideslip`` asks for it at
    construction: a run without sideslip builds, factorizes and solves the even part only (half the
    influence gathers, one LU of two). Nothing of the odd part is kept meanwhile (its matrix would be
    as large as the even one's: 0.58 GB per Starship body); it is built again on demand, the same
    influence rows for its character alone, and solved with the same preconditioner and start as at
    construction (``relatives`` as they were then), so that the doublets are those of a construction
    with ``sideslip`` on, whichever part is asked for first.

    ``jump_cut`` (default: the options' ``jump_cut``, on): neither the
    surface gradient nor a sliver's mean spans two panels on either side of a jump of μ — across the
    line where a wake meets the body behind a wing root, or through a thin part of the body
    (:func:`reentry.aero.panel_kernels._cut_pairs`). On the hypersonic_xv union meshes the fuselage
    fragments behind the wing root otherwise difference μ across the wake's strength over millimetres
    (C_p of −1e2 to −2e3 there; L/q at α = 8° of −0.8 to 4.7 m² over 12 sampled vehicles, 1.8 to 5.1
    with it). The Mach 0.3 neutral points of tests/validation/test_tsuchiya_hypersonic_xv_stability.py:
    61.1 % with the base wake, 50 % without it before the cut; 63.7 % and 54.4 % with it (a fuselage
    fragment behind the wing-root trailing edge had carried C_p = −417 at α = 8°)."""

    def __init__(
        self,
        mesh: Mesh,
        options: PotentialOptions | None = None,
        mirrors: MirrorGroup | None = None,
        relatives: Relatives | None = None,
        keep_factors: bool = False,
        sideslip: bool = False,
        jump_cut: bool | None = None,
    ) -> None:
        self.options = options or PotentialOptions()
        if jump_cut is None:
            jump_cut = self.options.jump_cut
        self.jump_cut = jump_cut
        if np.any(mesh.areas <= 0.0):
            raise MeshError(f"{int(np.sum(mesh.areas <= 0.0))} panels have zero area; repair the mesh first")
        self.source_mesh = mesh
        mesh = solve_mesh(mesh, self.options)
        self.mesh = mesh
        self.edges = trailing_edges(mesh, self.options)
        if not self.options.symmetry:
            mirrors = MirrorGroup.identity(mesh.n_panels)
        elif mirrors is None or mesh is not self.source_mesh:
            mirrors = mirror_group(mesh, self.options)
        self.mirrors = mirrors
        flat = _flat_panels(mesh)
        corners, _, _, cen = flat
        # the collocation equations of one panel of each mirror orbit (all panels without symmetry)
        self._reps = _representatives(self.mirrors)
        _check_size(self._reps.size, mesh)
        _, _, self._characters, _ = _reduction(self.mirrors, self._reps)
        # sliver panels (e.g. from mesh unions) make ill-posed collocation equations: theirs are replaced
        # by μ_i = the area-weighted mean of the μ of their sound vertex neighbours
        # a panel folded over within the surface (a union's seam) takes its surroundings' μ as a sliver
        # does: the fold's three layers then cancel to one (see :func:`reentry.aero.wake.folded_panels`)
        self._folded = folded_panels(mesh)
        self._sliver_mask = _slivers(mesh, corners, self.options.max_aspect_ratio) | self._folded
        self.slivers = int(self._sliver_mask.sum())
        # neighbours across a jump of μ (a wake's attachment on the body, a thin part of it): neither
        # the surface gradient nor a sliver's mean spans them (with ``jump_cut``)
        self._cut = None
        if jump_cut:
            ends = mesh.vertices[self.edges.vertices] if self.edges.count else np.zeros((0, 2, 3))
            self._cut = _cut_pairs(mesh, flat, ends[:, 0], ends[:, 1])
        self.relatives = relatives or Relatives()
        self._keeps = keep_factors
        self.factors: dict = {}
        self._factored: set = set()  # the characters solved by a factorization (not by GMRES)
        self._doublets = np.zeros((mesh.n_panels, 3))
        lazy = [] if sideslip else _sideslip_characters(self.mirrors)
        self._pending = [c for c in lazy]  # characters not solved yet, by index
        eager = [c for c in range(len(self._characters)) if c not in lazy]
        self.matrix_bytes = self._solve_characters(eager, {})
        self.collocation = cen
        gradient = _gradient_operator(mesh, self.edges.upper, self.edges.lower, cen, self._cut)
        self.gradient = _symmetrized_gradient(gradient, self.mirrors)
        self._source_map: NDArray[np.intp] | None = None

    def _system(self, which: list[int]) -> tuple[FloatArray, FloatArray]:
        """The reduced collocation matrices of the characters ``which`` (len, R, n_red), sliver rows
        replaced, and the right-hand sides (R, 3): the same numbers for a character whichever others
        are built with it (each row's integrals are the same; a character's gather its own)."""
        mesh = self.mesh
        column, signs, _, _ = _reduction(self.mirrors, self._reps)
        signs = signs[which]
        d, rhs = _collocation_system(
            mesh, self.edges, _flat_panels(mesh), self.options, self._reps, column, signs
        )
        if self.slivers:
            _sliver_rows(mesh, self._sliver_mask, d, rhs, self._reps, column, signs, self._cut, self._folded)
        return d, rhs

    def _solve_characters(self, which: list[int], memo: dict) -> int:
        """Build and solve the characters ``which`` into the unit doublets, each preconditioned and
        started from ``relatives`` as at construction (their parts of these characters solved first);
        returns the dense matrices' bytes. ``memo``: factors of this completion by (solver, character),
        for the other solvers of the same pass."""
        if not which:
            return 0
        keys = [self._characters[c][0] for c in which]
        for c in which:
            for other in (*self.relatives.factored, *self.relatives.started):
                other._complete([c], memo)
        pre = {}
        for other in self.relatives.factored:  # nearest last: its factors win
            for c, key in zip(which, keys, strict=True):
                if key in other._factored:
                    pre[key] = other._factor(c, memo)
        guess = None
        if self.relatives.started:
            guess = np.stack([other._doublets for other in self.relatives.started])
        d, rhs = self._system(which)
        _, factors = _solve_symmetric(
            d, rhs, self._reps, self.mirrors, pre, guess, self._sliver_mask[self._reps], which, self._doublets
        )
        size = int(d.nbytes)
        del d
        self._factored.update(factors)
        for key, lu in factors.items():
            memo[(self, key)] = lu
            if self._keeps:
                self.factors[key] = lu
        self._pending = [c for c in self._pending if c not in which]
        if not self._pending:
            self.relatives = Relatives()  # nothing left to solve from them (their factors are theirs)
        return size

    def _complete(self, which, memo: dict | None = None) -> None:
        """Solve those of the characters ``which`` (indices) that are still pending."""
        todo = [c for c in which if c in self._pending]
        if todo:
            self._solve_characters(todo, {} if memo is None else memo)

    def _factor(self, c: int, memo: dict):
        """This solver's LU factors of character ``c`` (which it solved by a factorization): kept, of
        this completion, or factorized again from its matrix built again (the same factors)."""
        key = self._characters[c][0]
        lu = self.factors.get(key, memo.get((self, key)))
        if lu is None:
            d, _ = self._system([c])
            keep = _reduction(self.mirrors, self._reps)[3][c]
            a, rows = _character_matrix(d[0], keep, self._sliver_mask[self._reps])
            lu = memo[(self, key)] = lu_single(a, rows)
        return lu

    def free_factors(self) -> None:
        """Drop the kept LU factors (and keep none solved later)."""
        self.factors = {}
        self._keeps = False

    def needs(self, directions: ArrayLike) -> list[int]:
        """The pending characters (indices) that freestream directions (k, 3) excite."""
        d = np.atleast_2d(np.asarray(directions, float))
        excited = np.any(d != 0.0, axis=0)
        return [c for c in self._pending if excited[self._characters[c][1]].any()]

    def prepare(self, directions: ArrayLike, memo: dict | None = None) -> None:
        """Solve the pending parts that ``directions`` (k, 3) excite (:meth:`solve` does it itself)."""
        self._complete(self.needs(directions), memo)

    @property
    def unit_doublets(self) -> FloatArray:
        """Doublets (P, 3) per unit freestream along x, y and z (every part solved)."""
        self._complete(list(self._pending))
        return self._doublets

    def on_source(self, values: ArrayLike) -> FloatArray:
        """Per-panel values (..., P) of the solved mesh on the panels of ``source_mesh`` (..., P_source):
        each source panel takes the value of the nearest solved panel of its tag."""
        v = np.asarray(values, float)
        if self.mesh is self.source_mesh:
            return v
        if self._source_map is None:
            self._source_map = nearest_panels(self.source_mesh, self.mesh)
        return v[..., self._source_map]

    def solve(self, directions: ArrayLike) -> PotentialSolution:
        """Incompressible flow for unit freestream directions (k, 3) (geometry frame)."""
        d = np.atleast_2d(np.asarray(directions, float))
        self.prepare(d)
        nrm = self.mesh.normals
        # (P, k), per unit speed; an axis no direction excites multiplies its column (zeros where that
        # part is not solved) by zeros
        mu = self._doublets @ d.T
        grad = (self.gradient @ mu).reshape(self.mesh.n_panels, 3, -1).transpose(2, 0, 1)  # (k, P, 3)
        vn = d @ nrm.T  # (k, P)
        vel = d[:, None, :] - vn[:, :, None] * nrm[None] + grad
        cp = 1.0 - np.einsum("kpj,kpj->kp", vel, vel)
        wake = mu[self.edges.upper] - mu[self.edges.lower]
        return PotentialSolution(d, mu, vel, cp, wake)

    def trefftz(
        self, solution: PotentialSolution, reference_area: float, terms: int = 15
    ) -> tuple[FloatArray, FloatArray]:
        """(C_L, C_Di) per direction from the wake's circulation in the Trefftz plane.

        Γ(y) = μ_upper − μ_lower at the trailing edge (per unit V∞) is fitted by least squares with the
        lifting-line series Γ = 2 b V∞ Σ A_n sin nθ, y = −(b/2) cos θ over the wake's span b (trailing-edge
        edges more vertical than horizontal, e.g. of fins, are left out: a planar wake); then
        C_L = π b² A_1 / S and C_Di = π b² Σ n A_n² / S (a planar wake, small α). The series gives a much
        better induced drag than summing the discrete trailing vortices. NaN where the wake has fewer than
        six span stations or a gap wider than a fifth of its span (callers keep the pressure drag)."""
        k = solution.directions.shape[0]
        if not self.edges.count:
            return np.zeros(k), np.zeros(k)  # no wake: no circulation, no induced drag
        ends = self.mesh.vertices[self.edges.vertices]  # (n_te, 2, 3)
        span_dir = np.abs(ends[:, 1, 1] - ends[:, 0, 1])
        flat = span_dir > np.abs(ends[:, 1, 2] - ends[:, 0, 2])  # the planar part; vertical fin edges out
        stations = np.unique(np.round(ends[flat][:, :, 1].mean(axis=1), 9))
        if stations.size < 6 or np.diff(stations).max() > 0.2 * (stations[-1] - stations[0]):
            # too few span stations, or a gap in the wake (e.g. across a fuselage without a base wake)
            return np.full(k, np.nan), np.full(k, np.nan)
        y_edges = ends[flat][:, :, 1]
        lo, hi = float(y_edges.min()), float(y_edges.max())
        b = hi - lo
        y = y_edges.mean(axis=1)
        theta = np.arccos(np.clip(-(2.0 * (y - lo) / b - 1.0), -1.0, 1.0))
        n = np.arange(1, min(terms, max(1, int(flat.sum()) // 2)) + 1)
        coef = np.linalg.lstsq(np.sin(np.outer(theta, n)), solution.wake[flat] / (2.0 * b), rcond=None)[0]
        cl = np.pi * b**2 * coef[0] / reference_area
        cdi = np.pi * b**2 * (n[:, None] * coef**2).sum(axis=0) / reference_area
        return cl, cdi


def _set_drag(sums: FloatArray, directions: FloatArray, drag_area: FloatArray) -> None:
    """Replace, in place, the component of the force sums (n, 6) along each freestream direction by
    ``drag_area`` [m²] (C_D S) where it is finite, keeping the force normal to the flow and the moments."""
    drag = np.einsum("ij,ij->i", sums[:, :3], directions)
    change = np.where(np.isfinite(drag_area), drag_area - drag, 0.0)
    sums[:, :3] += change[:, None] * directions


def compressible_cp(
    cp_incompressible: ArrayLike, mach: ArrayLike, method: str = "prandtl_glauert"
) -> FloatArray:
    """Subsonic compressibility correction of an incompressible C_p (β = √(1 − M²))."""
    cp0 = np.asarray(cp_incompressible, float)
    m = np.asarray(mach, float)
    beta = np.sqrt(1.0 - m**2)
    if method == "none":
        return cp0 * np.ones_like(beta)
    if method == "prandtl_glauert":
        return cp0 / beta
    if method == "karman_tsien":
        return cp0 / (beta + m**2 / (1.0 + beta) * cp0 / 2.0)
    if method == "gothert":
        raise InputError("", "Göthert's rule transforms the body, not C_p: use GothertModel")
    raise InputError("", f"unknown compressibility correction {method!r}")


def potential_coefficients(
    solver: PotentialSolver,
    conditions: FlightConditions,
    reference: Reference | None = None,
    base_tags: tuple[str, ...] = (),
    induced_drag: str = "pressure",
) -> AeroCoefficients:
    """Pressure force and moment coefficients (body axes) for every condition: incompressible solution
    per (α, β), compressibility per Mach. Panels tagged ``base_tags`` take the empirical base pressure
    of 001 eq. (1) (separated flow) instead of the potential-flow value. ``induced_drag="trefftz"``
    replaces the drag of the pressure integration over the other panels (whose leading-edge suction a
    panel method resolves poorly) by the Trefftz-plane induced drag times 1/β; the forces normal to the
    freestream and the moments of the pressure integration are kept."""
    if induced_drag not in ("pressure", "trefftz"):
        raise InputError("", f"induced_drag must be pressure or trefftz, got {induced_drag!r}")
    mesh = solver.mesh
    ref = reference or mesh.reference
    if ref is None:
        raise MeshError("the mesh has no reference quantities; pass reference=Reference(...)")
    lim = solver.options.mach_limit
    if np.any(conditions.mach >= lim):
        raise InputError(
            "",
            "the potential-flow method is subsonic: Mach must be below "
            f"{lim}, got {float(conditions.mach.max())}",
        )
    pairs = np.stack([conditions.alpha, conditions.beta], axis=1)
    uniq, inverse = np.unique(pairs, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    ab = FlightConditions(np.full(uniq.shape[0], 0.5), uniq[:, 0], uniq[:, 1], np.nan)
    sol = solver.solve(ab.flow_directions())
    cp = compressible_cp(sol.cp[inverse], conditions.mach[:, None], solver.options.compressibility)
    base = np.isin(mesh.tags, list(base_tags)) if base_tags else np.zeros(mesh.n_panels, bool)
    na = mesh.area_vectors
    r = solver.collocation - np.asarray(ref.moment_point)
    basis = np.concatenate([na, np.cross(r, na)], axis=1)
    if base.any():
        cp[:, base] = 0.0
    out = -(cp @ basis)
    if induced_drag == "trefftz":
        d = conditions.flow_directions()
        _, cdi = solver.trefftz(sol, ref.area)
        # induced drag scales as the loading: the Prandtl–Glauert 1/β (also under Kármán–Tsien)
        none = solver.options.compressibility == "none"
        factor = np.ones_like(conditions.mach) if none else 1.0 / np.sqrt(1.0 - conditions.mach**2)
        _set_drag(out, d, cdi[inverse] * factor * ref.area)
    if base.any():
        out += -base_cp(conditions.mach)[:, None] * basis[base].sum(axis=0)[None, :]
    return AeroCoefficients.from_body(conditions, body_axes(out, ref), ref)
