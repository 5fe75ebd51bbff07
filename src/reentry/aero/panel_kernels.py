"""Kernels of the potential-flow panel method (:mod:`.potential`): exact influence integrals of flat
panels of constant-strength sources and doublets, compiled with numba, and the dense linear algebra of
its systems (single-precision LU with refinement, mixed-precision block GMRES for the Göthert bodies).

Doublet: the solid angle by Van Oosterom & Strackee (1983, *IEEE Trans. Biomed. Eng.* 30); source: the
edge-log formula of Newman (1986, *J. Eng. Math.* 20), ∫ dS/r = Σ_k δ_k ln((r_k + r_k+1 + l_k) /
(r_k + r_k+1 − l_k)) − |z| Ω. Beyond ``far`` panel diameters both use their point approximations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse as sp
from numba import njit, prange
from numpy.typing import NDArray

from reentry.geometry.mesh import Mesh

FloatArray = NDArray[np.float64]
FOUR_PI = 4.0 * math.pi


# ---------------------------------------------------------------------------------------------- kernels


@njit(cache=True, inline="always")
def _solid_angle_triangle(px, py, pz, a, b, c):
    """Signed solid angle of triangle (a, b, c) seen from P (Van Oosterom & Strackee); negative when P is
    on the side the right-handed normal (b − a) × (c − a) points to."""
    r1x, r1y, r1z = a[0] - px, a[1] - py, a[2] - pz
    r2x, r2y, r2z = b[0] - px, b[1] - py, b[2] - pz
    r3x, r3y, r3z = c[0] - px, c[1] - py, c[2] - pz
    l1 = math.sqrt(r1x * r1x + r1y * r1y + r1z * r1z)
    l2 = math.sqrt(r2x * r2x + r2y * r2y + r2z * r2z)
    l3 = math.sqrt(r3x * r3x + r3y * r3y + r3z * r3z)
    num = r1x * (r2y * r3z - r2z * r3y) + r1y * (r2z * r3x - r2x * r3z) + r1z * (r2x * r3y - r2y * r3x)
    d12 = r1x * r2x + r1y * r2y + r1z * r2z
    d13 = r1x * r3x + r1y * r3y + r1z * r3z
    d23 = r2x * r3x + r2y * r3y + r2z * r3z
    den = l1 * l2 * l3 + d12 * l3 + d13 * l2 + d23 * l1
    return 2.0 * math.atan2(num, den)


@njit(cache=True)
def _panel_integrals(px, py, pz, corners, nv, normal, centroid, self_panel):
    """(∫ n·(P−q)/r³ dS, ∫ dS/r) of one flat panel with ``nv`` corners (CCW about ``normal``)."""
    z = (px - centroid[0]) * normal[0] + (py - centroid[1]) * normal[1] + (pz - centroid[2]) * normal[2]
    if self_panel:
        omega = 0.0  # the in-plane limit is taken by the caller (±2π)
    else:
        omega = _solid_angle_triangle(px, py, pz, corners[0], corners[1], corners[2])
        if nv == 4:
            omega += _solid_angle_triangle(px, py, pz, corners[0], corners[2], corners[3])
    src = 0.0
    for k in range(nv):
        a = corners[k]
        b = corners[(k + 1) % nv]
        tx, ty, tz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
        length = math.sqrt(tx * tx + ty * ty + tz * tz)
        if length < 1e-300:
            continue
        tx, ty, tz = tx / length, ty / length, tz / length
        # in-plane inward normal n × t and the signed distance of P's projection from the edge line
        ix = normal[1] * tz - normal[2] * ty
        iy = normal[2] * tx - normal[0] * tz
        iz = normal[0] * ty - normal[1] * tx
        delta = (px - a[0]) * ix + (py - a[1]) * iy + (pz - a[2]) * iz
        ra = math.sqrt((px - a[0]) ** 2 + (py - a[1]) ** 2 + (pz - a[2]) ** 2)
        rb = math.sqrt((px - b[0]) ** 2 + (py - b[1]) ** 2 + (pz - b[2]) ** 2)
        s = ra + rb
        lower = max(s - length, 1e-14 * max(s, 1e-300))
        src += delta * math.log((s + length) / lower)
    src += z * omega  # Van Oosterom's sign: z Ω ≤ 0, the −|z| Ω term of Newman
    return -omega, src


@njit(cache=True)
def _edge_frames(corners, nverts, normals):
    """Per panel and edge k (from corner k to k + 1) its length and in-plane inward normal n × t (zero
    for a degenerate edge): the geometry of the source integral that does not depend on the point,
    computed once for every row of :func:`_reduced_influence`."""
    n_pan = corners.shape[0]
    length = np.zeros((n_pan, 4))
    inward = np.zeros((n_pan, 4, 3))
    for p in range(n_pan):
        nv = nverts[p]
        normal = normals[p]
        for k in range(nv):
            a = corners[p, k]
            b = corners[p, (k + 1) % nv]
            tx, ty, tz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
            edge = math.sqrt(tx * tx + ty * ty + tz * tz)
            length[p, k] = edge
            if edge < 1e-300:
                continue
            tx, ty, tz = tx / edge, ty / edge, tz / edge
            inward[p, k, 0] = normal[1] * tz - normal[2] * ty
            inward[p, k, 1] = normal[2] * tx - normal[0] * tz
            inward[p, k, 2] = normal[0] * ty - normal[1] * tx
    return length, inward


@njit(cache=True, inline="always", error_model="numpy")
def _solid_angle_from(px, py, pz, a, b, c, l1, l2, l3):
    """:func:`_solid_angle_triangle` with the distances from P to the corners given."""
    r1x, r1y, r1z = a[0] - px, a[1] - py, a[2] - pz
    r2x, r2y, r2z = b[0] - px, b[1] - py, b[2] - pz
    r3x, r3y, r3z = c[0] - px, c[1] - py, c[2] - pz
    num = r1x * (r2y * r3z - r2z * r3y) + r1y * (r2z * r3x - r2x * r3z) + r1z * (r2x * r3y - r2y * r3x)
    d12 = r1x * r2x + r1y * r2y + r1z * r2z
    d13 = r1x * r3x + r1y * r3y + r1z * r3z
    d23 = r2x * r3x + r2y * r3y + r2z * r3z
    den = l1 * l2 * l3 + d12 * l3 + d13 * l2 + d23 * l1
    return 2.0 * math.atan2(num, den)


@njit(cache=True, inline="always", error_model="numpy")
def _edge_log(px, py, pz, a, edge, inward, ra, rb):
    """One edge's term δ ln((r_a + r_b + l) / (r_a + r_b − l)) of Newman's source integral."""
    if edge < 1e-300:
        return 0.0
    delta = (px - a[0]) * inward[0] + (py - a[1]) * inward[1] + (pz - a[2]) * inward[2]
    s = ra + rb
    lower = max(s - edge, 1e-14 * max(s, 1e-300))
    return delta * math.log((s + edge) / lower)


@njit(cache=True, error_model="numpy")
def _near_integrals(px, py, pz, corners, nv, normal, centroid, length, inward, self_panel):
    """:func:`_panel_integrals` with the edges' lengths and inward normals precomputed
    (:func:`_edge_frames`) and each corner's distance computed once for the solid angles and the edge
    terms (4 square roots instead of 14): the same formulas."""
    z = (px - centroid[0]) * normal[0] + (py - centroid[1]) * normal[1] + (pz - centroid[2]) * normal[2]
    c0, c1, c2, c3 = corners[0], corners[1], corners[2], corners[3]
    r0 = math.sqrt((px - c0[0]) ** 2 + (py - c0[1]) ** 2 + (pz - c0[2]) ** 2)
    r1 = math.sqrt((px - c1[0]) ** 2 + (py - c1[1]) ** 2 + (pz - c1[2]) ** 2)
    r2 = math.sqrt((px - c2[0]) ** 2 + (py - c2[1]) ** 2 + (pz - c2[2]) ** 2)
    omega = 0.0  # on the panel itself the in-plane limit is taken by the caller (±2π)
    if not self_panel:
        omega = _solid_angle_from(px, py, pz, c0, c1, c2, r0, r1, r2)
    src = _edge_log(px, py, pz, c0, length[0], inward[0], r0, r1)
    src += _edge_log(px, py, pz, c1, length[1], inward[1], r1, r2)
    if nv == 4:
        r3 = math.sqrt((px - c3[0]) ** 2 + (py - c3[1]) ** 2 + (pz - c3[2]) ** 2)
        if not self_panel:
            omega += _solid_angle_from(px, py, pz, c0, c2, c3, r0, r2, r3)
        src += _edge_log(px, py, pz, c2, length[2], inward[2], r2, r3)
        src += _edge_log(px, py, pz, c3, length[3], inward[3], r3, r0)
    else:
        src += _edge_log(px, py, pz, c2, length[2], inward[2], r2, r0)
    src += z * omega  # Van Oosterom's sign: z Ω ≤ 0, the −|z| Ω term of Newman
    return -omega, src


@njit(cache=True, parallel=True)
def _influence(points, corners, nverts, normals, centroids, areas, diameters, far, self_index):
    """Doublet D (1/4π ∫ n·(P−q)/r³) and source S (−1/4π ∫ 1/r) influence of every panel on every point.

    ``self_index[i]`` is the panel on which point i lies (−1: none); its doublet term is −1/2 (the point
    approached from inside)."""
    n_pts = points.shape[0]
    n_pan = corners.shape[0]
    dmat = np.empty((n_pts, n_pan))
    smat = np.empty((n_pts, n_pan))
    for i in prange(n_pts):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for j in range(n_pan):
            dx = px - centroids[j, 0]
            dy = py - centroids[j, 1]
            dz = pz - centroids[j, 2]
            r2 = dx * dx + dy * dy + dz * dz
            if r2 > (far * diameters[j]) ** 2:
                r = math.sqrt(r2)
                dmat[i, j] = (
                    areas[j]
                    * (dx * normals[j, 0] + dy * normals[j, 1] + dz * normals[j, 2])
                    / (FOUR_PI * r2 * r)
                )
                smat[i, j] = -areas[j] / (FOUR_PI * r)
            else:
                own = self_index[i] == j
                dbl, src = _panel_integrals(px, py, pz, corners[j], nverts[j], normals[j], centroids[j], own)
                dmat[i, j] = -0.5 if own else dbl / FOUR_PI
                smat[i, j] = -src / FOUR_PI
    return dmat, smat


#: the reassociation that lets dot products vectorize (round-off of 1e-16, nothing else)
_FAST = {"reassoc", "contract", "nsz"}


@njit(cache=True, fastmath=_FAST)
def _dot(a, b):
    s = 0.0
    for j in range(a.size):
        s += a[j] * b[j]
    return s


@njit(cache=True)
def _orbits(column, signs):
    """The panels of each mirror-reduced column, (n_red, width) in increasing order (padded with panel 0),
    and their signs per character, (n_char, n_red, width) (0 in the padding)."""
    n_red = column.max() + 1
    count = np.zeros(n_red, np.int64)
    for j in range(column.size):
        count[column[j]] += 1
    members = np.zeros((n_red, count.max()), np.int64)
    weight = np.zeros((signs.shape[0], n_red, count.max()))
    fill = np.zeros(n_red, np.int64)
    for j in range(column.size):
        col = column[j]
        members[col, fill[col]] = j
        for c in range(signs.shape[0]):
            weight[c, col, fill[col]] = signs[c, j]
        fill[col] += 1
    return members, weight


@njit(cache=True, error_model="numpy")
def _point_row(px, py, pz, cx, cy, cz, nx, ny, nz, scaled, drow, srow):
    """The point-doublet and point-source influence (times 4π / area: ``scaled``) of every panel on P,
    into ``drow`` and ``srow``: a loop without branches (NumPy's error model: no zero-division checks),
    which vectorizes; the panels near P are overwritten by their exact integrals afterwards."""
    for j in range(cx.size):
        dx = px - cx[j]
        dy = py - cy[j]
        dz = pz - cz[j]
        inv = 1.0 / math.sqrt(dx * dx + dy * dy + dz * dz)
        srow[j] = -scaled[j] * inv
        drow[j] = scaled[j] * (dx * nx[j] + dy * ny[j] + dz * nz[j]) * (inv * inv * inv)


@njit(cache=True, parallel=True, error_model="numpy")
def _reduced_influence(
    points, corners, nverts, normals, centroids, areas, diameters, far, self_index, column, signs
):
    """The doublet influence summed into mirror-reduced columns, and the source influence applied to
    the panel normals, as they are computed (neither (n_pts, n_pan) matrix is stored).

    Returns A (n_char, n_pts, n_red) with A[c, i, column[j]] = Σ_j signs[c, j] D_ij, and
    Σ_j S_ij n_j (n_pts, 3), the right-hand sides of the three unit freestream directions. ``column[j]``
    is the reduced unknown of panel j (its mirror orbit), ``signs[c, j]`` the sign of panel j's doublet
    in that unknown's mode c (0: the orbit has none). Without symmetry: one mode, ``column`` the panel
    and ``signs`` one, A the doublet matrix. Per row, the point approximations of every panel first (a
    loop without branches, which vectorizes), then the exact integrals of the panels within ``far``
    diameters over them, then the orbits' sums (a gather) and the source products."""
    n_pts = points.shape[0]
    n_pan = corners.shape[0]
    n_chr = signs.shape[0]
    members, weight = _orbits(column, signs)
    n_red, width = members.shape
    length, inward = _edge_frames(corners, nverts, normals)
    cx = centroids[:, 0].copy()
    cy = centroids[:, 1].copy()
    cz = centroids[:, 2].copy()
    nx = normals[:, 0].copy()
    ny = normals[:, 1].copy()
    nz = normals[:, 2].copy()
    reach = np.empty(n_pan)
    scaled = np.empty(n_pan)
    for j in range(n_pan):
        reach[j] = (far * diameters[j]) ** 2
        scaled[j] = areas[j] / FOUR_PI
    amat = np.empty((n_chr, n_pts, n_red))
    rhs = np.empty((n_pts, 3))
    chunk = 32  # rows per task: one pair of row buffers each (not one allocation per row)
    for t in prange((n_pts + chunk - 1) // chunk):
        drow = np.empty(n_pan)
        srow = np.empty(n_pan)
        for i in range(t * chunk, min((t + 1) * chunk, n_pts)):
            px, py, pz = points[i, 0], points[i, 1], points[i, 2]
            _point_row(px, py, pz, cx, cy, cz, nx, ny, nz, scaled, drow, srow)
            for j in range(n_pan):
                dx = px - cx[j]
                dy = py - cy[j]
                dz = pz - cz[j]
                if not dx * dx + dy * dy + dz * dz > reach[j]:
                    own = self_index[i] == j
                    dbl, src = _near_integrals(
                        px, py, pz, corners[j], nverts[j], normals[j], centroids[j], length[j], inward[j], own
                    )
                    drow[j] = -0.5 if own else dbl / FOUR_PI
                    srow[j] = -src / FOUR_PI
            for c in range(n_chr):
                for col in range(n_red):
                    acc = 0.0
                    for m in range(width):
                        acc += weight[c, col, m] * drow[members[col, m]]
                    amat[c, i, col] = acc
            rhs[i, 0] = _dot(srow, nx)
            rhs[i, 1] = _dot(srow, ny)
            rhs[i, 2] = _dot(srow, nz)
    return amat, rhs


def _flat_panels(mesh: Mesh) -> tuple[FloatArray, NDArray[np.int64], FloatArray, FloatArray]:
    """Corners projected onto each panel's mean plane (P, 4, 3), corner counts, panel diameters, and the
    area centroids of the flat panels (the collocation points). The plane passes through the corners'
    mean and the centroid is that of the flat polygon, so a mirror-image panel (its corners in another
    order) gives the mirror-image point — a symmetric mesh stays exactly symmetric."""
    p = mesh.panels
    corners = mesh.vertices[p]
    n = mesh.normals
    tri = mesh.is_triangle
    base = np.where(tri[:, None], corners[:, :3].mean(axis=1), corners.mean(axis=1))
    corners = corners - np.einsum("pkj,pj->pk", corners - base[:, None, :], n)[:, :, None] * n[:, None, :]
    a1 = 0.5 * np.einsum(
        "pj,pj->p", np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), n
    )
    a2 = 0.5 * np.einsum(
        "pj,pj->p", np.cross(corners[:, 2] - corners[:, 0], corners[:, 3] - corners[:, 0]), n
    )
    c1 = (corners[:, 0] + corners[:, 1] + corners[:, 2]) / 3.0
    c2 = (corners[:, 0] + corners[:, 2] + corners[:, 3]) / 3.0
    total = np.where(np.abs(a1 + a2) > 0.0, a1 + a2, 1.0)
    cen = (a1[:, None] * c1 + a2[:, None] * c2) / total[:, None]
    nverts = np.where(tri, 3, 4).astype(np.int64)
    diam = np.linalg.norm(corners - cen[:, None, :], axis=2).max(axis=1) * 2.0
    return np.ascontiguousarray(corners), nverts, diam, np.ascontiguousarray(cen)


# ------------------------------------------------------------------------------------ dense linear algebra


@njit(cache=True, parallel=True, fastmath=_FAST)
def _products(a, v):
    """``v @ a.T`` for k vectors ``v`` (k, m) and a dense (n, m) matrix of float32 or float64 entries,
    summed in float64: (k, n). The matrix is read once for all k vectors (memory-bound like one product,
    where BLAS's GEMM of two or three columns costs two to four times its GEMV)."""
    n = a.shape[0]
    m = a.shape[1]
    k = v.shape[0]
    out = np.empty((k, n))
    for i in prange(n):
        row = a[i]
        for c in range(k):
            vc = v[c]
            s = 0.0
            for j in range(m):
                s += row[j] * vc[j]
            out[c, i] = s
    return out


@njit(cache=True, fastmath=_FAST)
def _transposed_lu_solve(t, piv, b):
    """x with A x = b for k right-hand sides ``b`` (k, n), from LAPACK's LU of Aᵀ = P L U stored
    transposed, ``t = lu.T`` (C order, so that both sweeps read rows): A = Uᵀ Lᵀ Pᵀ, so Uᵀ y = b
    (forward, the lower triangle of ``t`` with its diagonal), Lᵀ z = y (backward, unit diagonal, the
    strict upper triangle), x = P z (the interchanges ``piv`` undone in reverse order). The (float32)
    factors are read once for all k, the sums in float64: memory-bound, about one product's time,
    where LAPACK's getrs of a few columns costs four times its one-column solve."""
    k, n = b.shape
    y = b.copy()
    for i in range(n):
        row = t[i, :i]
        for c in range(k):
            yc = y[c, :i]
            acc = 0.0
            for j in range(i):
                acc += row[j] * yc[j]
            y[c, i] = (y[c, i] - acc) / t[i, i]
    for i in range(n - 1, -1, -1):
        row = t[i, i + 1 :]
        for c in range(k):
            yc = y[c, i + 1 :]
            acc = 0.0
            for j in range(n - i - 1):
                acc += row[j] * yc[j]
            y[c, i] -= acc
    for i in range(n - 1, -1, -1):
        p = piv[i]
        if p != i:
            for c in range(k):
                tmp = y[c, i]
                y[c, i] = y[c, p]
                y[c, p] = tmp
    return y


@dataclass(frozen=True)
class SingleLU:
    """The single-precision LU factors of a dense matrix A (n, n): LAPACK's of Aᵀ, ``lu`` (Fortran
    order) and ``piv``, for :func:`_transposed_lu_solve` on ``lu.T``; ``slivers``: the rows of A that
    are sliver equations (see :func:`_sliver_rows`; None: not known), for the low-rank correction of
    :func:`solve_preconditioned` on a matrix whose sliver rows differ."""

    lu: NDArray[np.float32]
    piv: NDArray[np.int32]
    slivers: NDArray[np.bool_] | None = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.lu.shape

    def solve(self, b: FloatArray) -> FloatArray:
        """A⁻¹ b for k vectors b (k, n) (rows), float64."""
        return _transposed_lu_solve(self.lu.T, self.piv.astype(np.int64), np.ascontiguousarray(b, np.float64))


def lu_single(d: FloatArray, slivers: NDArray[np.bool_] | None = None) -> SingleLU:
    """The single-precision LU factorization of a dense matrix (for :func:`solve_dense` and
    :func:`solve_preconditioned`): of its float32 copy's transpose, in place (no further copy)."""
    single = np.array(d, dtype=np.float32, order="C")
    lu, piv = scipy.linalg.lu_factor(single.T, overwrite_a=True, check_finite=False)
    return SingleLU(lu, piv, None if slivers is None else np.asarray(slivers, bool))


def _rows(a: FloatArray) -> FloatArray:
    """Columns (n, k) as C-ordered rows (k, n) for the kernels."""
    return np.ascontiguousarray(a.T, dtype=np.float64)


def solve_dense(
    d: FloatArray, rhs: FloatArray, rtol: float = 1e-13, max_refinements: int = 8, lu=None
) -> FloatArray:
    """D⁻¹ rhs for the dense collocation matrix: LU in single precision (half the memory traffic and
    about three times faster than double) and iterative refinement of the residual in double precision
    until ‖rhs − D x‖ ≤ ``rtol`` ‖rhs‖ per column — the double-precision solution, the refinement
    converging by a factor ~ cond(D) × 6e-8 per pass (a few passes for the well-conditioned
    second-kind panel equations). Where it does not converge, GMRES preconditioned with the same
    factors (:func:`solve_preconditioned`, residual ≤ 1e-10), and failing that a double-precision LU.
    ``lu``: the :func:`lu_single` factors of ``d`` where the caller has them."""
    lu = lu_single(d) if lu is None else lu
    b = _rows(rhs)
    x = lu.solve(b)
    scale = np.maximum(np.abs(b).max(axis=1), 1e-300)
    for _ in range(max_refinements):
        r = b - _products(d, x)
        if np.all(np.abs(r).max(axis=1) <= rtol * scale):
            return x.T.copy()
        x += lu.solve(r)
    # refinement diverges where cond(D) × 6e-8 ≳ 1 (e.g. many sliver rows): GMRES preconditioned with the
    # same factors still converges, else the double-precision LU
    y = solve_preconditioned(d, rhs, lu, rtol=rtol * 100.0, guess=x.T, fallback=False)
    if y is not None:
        return y
    return scipy.linalg.lu_solve(scipy.linalg.lu_factor(d, check_finite=False), rhs, check_finite=False)


class _Preconditioner:
    """M⁻¹ for k vectors (rows): the LU of a nearby matrix, corrected where the sliver rows differ.

    Where the matrix A solved has other sliver rows S than the factorized F (a Göthert body compressed
    to another β turns some panels into slivers or back), M is F with the rows S replaced by A's: a
    rank-|S| change, applied by the Sherman–Morrison–Woodbury formula (e.g. Golub & Van Loan, *Matrix
    Computations*, 4th ed., §2.1.4) without F's rows: with W = F⁻¹ E_S and u = F⁻¹ v,
    M⁻¹ v = u − W (A_S W)⁻¹ (A_S u − v_S), since F_S F⁻¹ = E_Sᵀ. Those few rows are most of the
    difference between the two matrices (on the XV at β = 0.4, GMRES needs 110 iterations without the
    correction, 31 with it)."""

    def __init__(self, a: FloatArray, lu: SingleLU, slivers: NDArray[np.bool_] | None) -> None:
        self.lu = lu
        self.rows = np.zeros(0, np.intp)
        if slivers is not None and lu.slivers is not None and lu.slivers.shape == slivers.shape:
            self.rows = np.nonzero(np.asarray(slivers, bool) != lu.slivers)[0]
        if self.rows.size:
            n = a.shape[0]
            unit = np.zeros((n, self.rows.size), np.float32)
            unit[self.rows, np.arange(self.rows.size)] = 1.0
            # F⁻¹ E_S by LAPACK's triangular solves of many columns (BLAS 3), trans=1: the factors are Fᵀ's
            w = scipy.linalg.lu_solve((lu.lu, lu.piv), unit, trans=1, check_finite=False)
            self.w = np.ascontiguousarray(w, dtype=np.float64)  # (n, |S|)
            self.a_rows = np.ascontiguousarray(a[self.rows])  # (|S|, n)
            # the small dense products of each application by the numba kernel, not BLAS (whose threads
            # cost more than the work at these sizes on a loaded machine)
            self.capacitance_inverse = np.ascontiguousarray(np.linalg.inv(self.a_rows @ self.w))

    def __call__(self, v: FloatArray) -> FloatArray:
        u = self.lu.solve(v)
        if self.rows.size:
            y = _products(self.capacitance_inverse, _products(self.a_rows, u) - v[:, self.rows])
            u -= _products(self.w, y)
        return u


def _gmres_rows(matvec, precond, r: FloatArray, tol: FloatArray, max_iterations: int):
    """Right-preconditioned GMRES (Saad & Schultz 1986) for k systems A δ = r (rows of ``r``, (k, n))
    in lockstep, so that each step applies ``precond`` and ``matvec`` to all unconverged vectors at once
    (one pass over each matrix); column q stops when its residual estimate is below ``tol[q]`` ‖r_q‖.
    Arnoldi by classical Gram–Schmidt with one re-orthogonalization, Givens rotations for the residual.
    Returns δ (k, n) and the steps taken."""
    k, n = r.shape
    m = max_iterations
    norm = np.linalg.norm(r, axis=1)
    v = np.zeros((k, m + 1, n))
    z = np.zeros((k, m, n))
    h = np.zeros((k, m + 1, m))
    cs = np.zeros((k, m))
    sn = np.zeros((k, m))
    g = np.zeros((k, m + 1))
    g[:, 0] = norm
    steps = np.zeros(k, np.intp)
    active = np.nonzero(norm > 0.0)[0]
    v[active, 0] = r[active] / norm[active, None]
    j = 0
    while active.size and j < m:
        zj = precond(v[active, j])
        w = matvec(zj)
        still = []
        for a, q in enumerate(active):
            z[q, j] = zj[a]
            basis = v[q, : j + 1]
            col = basis @ w[a]
            wq = w[a] - col @ basis
            again = basis @ wq
            wq -= again @ basis
            col = np.r_[col + again, np.linalg.norm(wq)]
            for i in range(j):
                c0 = cs[q, i] * col[i] + sn[q, i] * col[i + 1]
                col[i + 1] = -sn[q, i] * col[i] + cs[q, i] * col[i + 1]
                col[i] = c0
            rr = math.hypot(col[j], col[j + 1])
            cs[q, j], sn[q, j] = col[j] / rr, col[j + 1] / rr
            g[q, j + 1] = -sn[q, j] * g[q, j]
            g[q, j] *= cs[q, j]
            lucky = col[j + 1] <= 1e-14 * norm[q]  # an invariant subspace: exact
            col[j], col[j + 1] = rr, 0.0
            h[q, : j + 2, j] = col
            steps[q] = j + 1
            if abs(g[q, j + 1]) > tol[q] * norm[q] and not lucky:
                v[q, j + 1] = wq / np.linalg.norm(wq)
                still.append(q)
        active = np.array(still, np.intp)
        j += 1
    out = np.zeros((k, n))
    for q in range(k):
        s = steps[q]
        if s:
            y = scipy.linalg.solve_triangular(h[q, :s, :s], g[q, :s], check_finite=False)
            out[q] = y @ z[q, :s]
    return out, j


def _minimal_residual_start(d: FloatArray, b: FloatArray, guesses: FloatArray):
    """The combination of the candidate solutions ``guesses`` (g, k, n) (rows) that minimizes each
    column's residual ‖b − D x‖₂ (zero included): the solutions of nearby β scaled and mixed (the
    nearest alone can be a worse start than zero). Returns x (k, n) and its residual b − D x (from the
    guesses' images: no further product)."""
    n_guess, k, n = guesses.shape
    images = _products(d, guesses.reshape(n_guess * k, n)).reshape(n_guess, k, n)
    x = np.zeros((k, n))
    r = b.copy()
    for q in range(k):
        coef = np.linalg.lstsq(images[:, q].T, b[q], rcond=None)[0]
        x[q] = coef @ guesses[:, q]
        r[q] -= coef @ images[:, q]
    return x, r


def solve_preconditioned(
    d: FloatArray,
    rhs: FloatArray,
    lu: SingleLU,
    rtol: float = 1e-10,
    max_iterations: int = 150,
    guess: FloatArray | None = None,
    fallback: bool = True,
    slivers: NDArray[np.bool_] | None = None,
) -> FloatArray | None:
    """D⁻¹ rhs by GMRES preconditioned with the single-precision LU ``lu`` of a nearby matrix (the same
    panels on a body compressed by Göthert's rule to another β): 10–30 iterations of two O(P²) passes
    instead of an O(P³) factorization. Mixed precision: the preconditioner in single precision, the
    Krylov products with D in double, one pass to the tolerance (Krylov passes on a float32 copy of D,
    refined in double, halve a product's traffic but restart the Krylov space: measured no faster on the
    Starship and the XV, and a copy more in memory), all
    columns in lockstep (:func:`_gmres_rows`); ``slivers``: D's sliver rows, where they differ from
    ``lu``'s the preconditioner is corrected (:class:`_Preconditioner`). Each column stops where
    ‖rhs − D x‖₂ ≤ ``rtol`` ‖rhs‖∞ (so ‖·‖∞ too) and is accepted where the recomputed residual has
    ‖rhs − D x‖∞ ≤ 10 ``rtol`` ‖rhs‖∞; otherwise it falls back to :func:`solve_dense` (with ``fallback``
    off: returns None). ``guess``: a starting solution (rhs's shape) or several (g, *rhs.shape), e.g.
    those of the nearby βs: the start is their combination of least residual
    (:func:`_minimal_residual_start`)."""
    b = _rows(rhs)
    scale = np.maximum(np.abs(b).max(axis=1), 1e-300)
    x, r = np.zeros_like(b), b.copy()
    if guess is not None:
        g = np.asarray(guess, dtype=np.float64)
        g = g[None] if g.ndim == 2 else g
        x, r = _minimal_residual_start(d, b, np.ascontiguousarray(g.transpose(0, 2, 1)))
    precond = _Preconditioner(d, lu, slivers)
    used = 0
    while True:
        err = np.abs(r).max(axis=1)
        open_ = np.nonzero(err > rtol * scale)[0]
        if not open_.size or used >= max_iterations:
            break
        tol = rtol * scale[open_] / np.linalg.norm(r[open_], axis=1)
        step, taken = _gmres_rows(
            lambda v: _products(d, v), precond, r[open_], tol, min(100, max_iterations - used)
        )
        x[open_] += step
        used += taken
        r = b - _products(d, x)  # the true residual (GMRES's estimate is of the rotated system)
    if np.any(err > 10.0 * rtol * scale):
        return solve_dense(d, rhs) if fallback else None
    return x.T.copy()


# ---------------------------------------------------------------------------------------- sparse operators


def _vertex_neighbours(mesh: Mesh) -> sp.csr_matrix:
    """Panels sharing at least one vertex (sparse adjacency, the diagonal included)."""
    n_pan = mesh.n_panels
    rows = np.repeat(np.arange(n_pan), 4)
    inc = sp.csr_matrix((np.ones(rows.size), (mesh.panels.reshape(-1), rows)), shape=(mesh.n_vertices, n_pan))
    return (inc.T @ inc).tocsr()


def _slivers(mesh: Mesh, corners: FloatArray, max_aspect: float) -> NDArray[np.bool_]:
    """Panels whose longest edge squared over area exceeds ``max_aspect`` (an equilateral triangle: 2.3,
    a 10:1 rectangle: 10)."""
    edges = np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2).max(axis=1)
    return edges**2 > max_aspect * mesh.areas


def _gradient_operator(
    mesh: Mesh, upper: NDArray[np.intp], lower: NDArray[np.intp], cen: FloatArray
) -> sp.csr_matrix:
    """Sparse (3P, P) matrix giving the tangential surface gradient of a per-panel field (rows 3i..3i+2).

    Least squares of a linear field in each panel's tangent plane over the panels sharing a vertex with
    it, weighted by 1/d², leaving out neighbours across trailing edges and those whose normal differs by
    more than 90° (the field is not smooth there). Vectorized over all (panel, neighbour) pairs: the 2×2
    normal equations of every panel are summed with ``bincount`` and inverted in closed form."""
    n_pan = mesh.n_panels
    nrm = mesh.normals
    adj = _vertex_neighbours(mesh).tocoo()
    i, j = adj.row.astype(np.intp), adj.col.astype(np.intp)
    # neighbours at right angles or beyond are left out (1e-9: not by the sign of a round-off)
    keep = (i != j) & (np.einsum("ij,ij->i", nrm[i], nrm[j]) > 1e-9)
    if upper.size:  # the two panels of each trailing-edge edge (``upper``, ``lower``)
        blocked = np.concatenate([upper * n_pan + lower, lower * n_pan + upper])
        keep &= ~np.isin(i * n_pan + j, blocked)
    i, j = i[keep], j[keep]
    # a tangent basis per panel: e1 = n × (x̂, or ŷ where n is near x̂), e2 = n × e1
    axis = np.where(np.abs(nrm[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    e1 = np.cross(nrm, axis)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(nrm, e1)
    d = cen[j] - cen[i]
    x = np.einsum("ij,ij->i", d, e1[i])
    y = np.einsum("ij,ij->i", d, e2[i])
    w = 1.0 / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    mxx = np.bincount(i, x * x * w, n_pan)
    mxy = np.bincount(i, x * y * w, n_pan)
    myy = np.bincount(i, y * y * w, n_pan)
    det = mxx * myy - mxy * mxy
    count = np.bincount(i, minlength=n_pan)
    sound = (count >= 2) & (np.abs(det) >= 1e-12 * (mxx + myy) ** 2)
    pick = sound[i]
    i, j, x, y, w = i[pick], j[pick], x[pick], y[pick], w[pick]
    det = det[i]
    # coefficients of (μ_j − μ_i) in the gradient's two tangent components: M⁻¹ (x w, y w)
    c1 = (myy[i] * x - mxy[i] * y) * w / det
    c2 = (mxx[i] * y - mxy[i] * x) * w / det
    g3 = e1[i] * c1[:, None] + e2[i] * c2[:, None]  # (pairs, 3)
    diag = np.zeros((n_pan, 3))
    np.add.at(diag, i, -g3)
    rows = np.concatenate(
        [
            (3 * i[:, None] + np.arange(3)).reshape(-1),
            3 * np.arange(n_pan).repeat(3) + np.tile(np.arange(3), n_pan),
        ]
    )
    cols = np.concatenate([np.repeat(j, 3), np.repeat(np.arange(n_pan), 3)])
    vals = np.concatenate([g3.reshape(-1), diag.reshape(-1)])
    keep = np.concatenate([np.ones(3 * i.size, bool), np.repeat(sound, 3)])
    return sp.csr_matrix((vals[keep], (rows[keep], cols[keep])), shape=(3 * n_pan, n_pan))


def _sliver_rows(
    mesh: Mesh,
    slivers: NDArray[np.bool_],
    d: FloatArray,
    rhs: FloatArray,
    rows: NDArray[np.intp] | None = None,
    column: NDArray[np.intp] | None = None,
    signs: FloatArray | None = None,
) -> None:
    """In place: each sliver's equation becomes μ_i = the area-weighted mean μ of its sound neighbours.
    ``rows``: the panels whose equations ``d`` and ``rhs`` hold, in order (default: all); with
    ``column`` and ``signs`` (see :func:`_reduced_influence`) ``d`` is (n_char, rows, n_red), the
    equations in mirror-reduced unknowns."""
    adj = _vertex_neighbours(mesh)
    rows = np.arange(mesh.n_panels) if rows is None else np.asarray(rows)
    for r in np.nonzero(slivers[rows])[0]:
        i = rows[r]
        nb = adj.indices[adj.indptr[i] : adj.indptr[i + 1]]
        nb = nb[(nb != i) & ~slivers[nb] & (mesh.normals[nb] @ mesh.normals[i] > 0.0)]
        rhs[r] = 0.0
        w = -mesh.areas[nb] / mesh.areas[nb].sum() if nb.size else np.zeros(0)
        if column is None:
            d[r, :] = 0.0
            d[r, i] = 1.0
            d[r, nb] = w
            continue
        d[:, r, :] = 0.0
        for c in range(d.shape[0]):
            np.add.at(d[c, r], column[np.r_[i, nb]], signs[c, np.r_[i, nb]] * np.r_[1.0, w])
