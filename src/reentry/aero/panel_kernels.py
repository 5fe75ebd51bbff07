"""Kernels of the potential-flow panel method (:mod:`.potential`): exact influence integrals of flat
panels of constant-strength sources and doublets, compiled with numba, and the sparse operators on the
mesh (neighbours, slivers, surface gradient); the dense linear algebra of the systems is
:mod:`.dense_solve`.

Doublet: the solid angle by Van Oosterom & Strackee (1983, *IEEE Trans. Biomed. Eng.* 30); source: the
edge-log formula of Newman (1986, *J. Eng. Math.* 20), ∫ dS/r = Σ_k δ_k ln((r_k + r_k+1 + l_k) /
(r_k + r_k+1 − l_k)) − |z| Ω. Beyond ``far`` panel diameters both use their point approximations.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from numba import njit, prange
from numpy.typing import NDArray

from reentry.arrays import kernel_arrays
from reentry.geometry.mesh import Mesh

FloatArray = NDArray[np.float64]
FOUR_PI = 4.0 * math.pi


# ---------------------------------------------------------------------------------------------- kernels


@njit(cache=True, error_model="numpy")
def _solid_angle_triangle(px, py, pz, a, b, c):
    """Signed solid angle of triangle (a, b, c) seen from P (Van Oosterom & Strackee); negative when P is
    on the side the right-handed normal (b − a) × (c − a) points to."""
    r1x, r1y, r1z = a[0] - px, a[1] - py, a[2] - pz
    r2x, r2y, r2z = b[0] - px, b[1] - py, b[2] - pz
    r3x, r3y, r3z = c[0] - px, c[1] - py, c[2] - pz
    l1 = math.sqrt(r1x * r1x + r1y * r1y + r1z * r1z)
    l2 = math.sqrt(r2x * r2x + r2y * r2y + r2z * r2z)
    l3 = math.sqrt(r3x * r3x + r3y * r3y + r3z * r3z)
    return _solid_angle_from(px, py, pz, a, b, c, l1, l2, l3)


@njit(cache=True, error_model="numpy")
def _solid_angle_from(px, py, pz, a, b, c, l1, l2, l3):
    """:func:`_solid_angle_triangle` with the distances l1, l2, l3 from P to the corners given."""
    r1x, r1y, r1z = a[0] - px, a[1] - py, a[2] - pz
    r2x, r2y, r2z = b[0] - px, b[1] - py, b[2] - pz
    r3x, r3y, r3z = c[0] - px, c[1] - py, c[2] - pz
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


@njit(cache=True, error_model="numpy")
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
def _influence_kernel(points, corners, nverts, normals, centroids, areas, diameters, far, self_index):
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
def _reduced_influence_kernel(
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


def _influence(*args):
    """:func:`_influence_kernel` of the same arguments (:func:`reentry.arrays.kernel_arrays`: a mesh's
    read-only arrays would compile the kernel again)."""
    return _influence_kernel(*kernel_arrays(*args))


def _reduced_influence(*args):
    """:func:`_reduced_influence_kernel` of the same arguments, through
    :func:`reentry.arrays.kernel_arrays`."""
    return _reduced_influence_kernel(*kernel_arrays(*args))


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


# ---------------------------------------------------------------------------------------- sparse operators


def _vertex_neighbours(mesh: Mesh) -> sp.csr_matrix:
    """Panels sharing at least one vertex (sparse adjacency, the diagonal included)."""
    n_pan = mesh.n_panels
    rows = np.repeat(np.arange(n_pan), 4)
    inc = sp.csr_matrix((np.ones(rows.size), (mesh.panels.reshape(-1), rows)), shape=(mesh.n_vertices, n_pan))
    return (inc.T @ inc).tocsr()


def _pairs_of(adj: sp.csr_matrix, rows: NDArray[np.intp]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """For each of ``rows`` its neighbours in the CSR adjacency ``adj``: (position in rows, neighbour)."""
    counts = np.diff(adj.indptr)[rows]
    at = np.repeat(np.arange(rows.size), counts)
    first = np.repeat(adj.indptr[rows] - np.cumsum(counts) + counts, counts)
    return at, adj.indices[first + np.arange(at.size)]


def _crosses_wake(
    p: FloatArray, q: FloatArray, te_start: FloatArray, te_end: FloatArray
) -> NDArray[np.bool_]:
    """Whether each segment p → q (n, 3) crosses one of the flat wake strips shed along +x from the
    trailing-edge edges te_start → te_end (k, 3), each strip widened on both sides by the segment's
    length and forward by four: a segment that passes within its own length of the line where a
    strip's side edge meets the body (the wake's attachment on a fuselage behind a wing root), or just
    ahead of its start between a wing's thin trailing-edge region and the fuselage, crosses the cut of
    the potential there. End points within 1e-9 segment lengths of a strip's plane
    are on neither side."""
    out = np.zeros(p.shape[0], bool)
    seg = np.linalg.norm(q - p, axis=1)
    tol = 1e-9 * seg
    x_hat = np.array([1.0, 0.0, 0.0])
    for a, b in zip(te_start, te_end, strict=True):
        e = b - a
        n = np.cross(e, x_hat)
        size = float(np.linalg.norm(n))
        if size < 1e-12 * float(np.linalg.norm(e)) or size == 0.0:
            continue  # a streamwise edge: no strip
        n /= size
        dp = (p - a) @ n
        dq = (q - a) @ n
        cross = ((dp > tol) & (dq < -tol)) | ((dp < -tol) & (dq > tol))
        if not cross.any():
            continue
        k = np.nonzero(cross)[0]
        t = dp[k] / (dp[k] - dq[k])
        r = p[k] + t[:, None] * (q[k] - p[k]) - a
        # r = s e + u x̂ in the strip's plane: s along the edge (0 to 1), u downstream of it
        ee, ex = float(e @ e), float(e[0])
        det = ee - ex * ex
        re, rx = r @ e, r[:, 0]
        s = (re - ex * rx) / det
        u = (rx * ee - ex * re) / det
        reach = seg[k] / math.sqrt(ee)
        out[k] |= (s >= -reach) & (s <= 1.0 + reach) & (u >= -4.0 * seg[k])
    return out


def _pierces_surface(
    mesh: Mesh,
    flat: tuple[FloatArray, NDArray[np.int64], FloatArray, FloatArray],
    adj: sp.csr_matrix,
    i: NDArray[np.intp],
    j: NDArray[np.intp],
) -> NDArray[np.bool_]:
    """Whether the segment between the centroids of panels i and j passes through another flat panel
    (``flat``: :func:`_flat_panels`) that shares a vertex with i or j: the two lie on either side of a
    thin part of the body (a wing near its trailing edge, a fin, a union's seam), not across the fluid.
    Its end points must lie on either side of that panel's plane by 5 % of the segment's length (not a
    segment along a coplanar or gently curved neighbour), and the crossing point inside its polygon or
    on its boundary (to 1e-9 of the segment: a mirror-image segment gives the same answer)."""
    corners, nverts, _, cen = flat
    nrm = mesh.normals
    out = np.zeros(i.size, bool)
    chunk = 20000
    for lo in range(0, i.size, chunk):
        sel = np.arange(lo, min(lo + chunk, i.size))
        at_i, k_i = _pairs_of(adj, i[sel])
        at_j, k_j = _pairs_of(adj, j[sel])
        at = np.concatenate([at_i, at_j])
        k = np.concatenate([k_i, k_j])
        other = (k != i[sel][at]) & (k != j[sel][at])
        at, k = at[other], k[other]
        p = cen[i[sel][at]]
        d = cen[j[sel][at]] - p
        seg = np.linalg.norm(d, axis=1)
        hp = np.einsum("ij,ij->i", p - cen[k], nrm[k])
        hq = hp + np.einsum("ij,ij->i", d, nrm[k])
        tol = 0.05 * seg
        sides = ((hp > tol) & (hq < -tol)) | ((hp < -tol) & (hq > tol))
        at, k, p, d, seg, hp, hq = at[sides], k[sides], p[sides], d[sides], seg[sides], hp[sides], hq[sides]
        x = p + (hp / (hp - hq))[:, None] * d  # the crossing point in the panel's plane
        inside = np.ones(k.size, bool)
        for e in range(4):
            a = corners[k, e]
            b = corners[k, (e + 1) % 4]
            b = np.where((nverts[k] == 3)[:, None] & (e == 2), corners[k, 0], b)
            edge = b - a
            # the signed distance of the crossing point inside the edge (n × t points inwards)
            inward = np.cross(nrm[k], edge)
            size = np.linalg.norm(inward, axis=1)
            dist = np.einsum("ij,ij->i", x - a, inward) / np.where(size > 0.0, size, 1.0)
            use = (size > 0.0) & ~((nverts[k] == 3) & (e == 3))
            inside &= ~use | (dist >= -1e-9 * seg)
        pierced = np.zeros(sel.size, bool)
        np.logical_or.at(pierced, at, inside)
        out[sel] = pierced
    return out


def _cut_pairs(
    mesh: Mesh,
    flat: tuple[FloatArray, NDArray[np.int64], FloatArray, FloatArray],
    te_start: FloatArray,
    te_end: FloatArray,
) -> sp.csr_matrix:
    """The pairs of vertex neighbours (panels i ≠ j whose normals are less than 90° apart: those the
    surface gradient and the sliver equations would use) that lie on either side of a jump of μ,
    symmetric (P, P), boolean.

    μ is the outer perturbation potential: it jumps by the wake's strength across a trailing edge and
    across the line where a wake meets the body (a wing root's wake along the fuselage side), and
    changes by about as much across a body's thin parts near a trailing edge. On a union mesh the panels
    on either side of such a jump can share a vertex a few millimetres apart (the fragments of a
    fuselage panel cut by a wing root, the wing's upper and lower surfaces where they meet it), and a
    least-squares gradient or a sliver's mean across them has μ change by the wake's strength over
    millimetres (C_p of −1e2 to −1e4 on the hypersonic_xv fuselage behind the wing root). A pair is cut
    when the segment between its centroids crosses a wake strip (widened by the segment's length,
    :func:`_crosses_wake`) or passes through another panel (:func:`_pierces_surface`); ``flat``: the
    flat panels (:func:`_flat_panels`), ``te_start``, ``te_end``: the trailing-edge edges' ends (k, 3)."""
    n_pan = mesh.n_panels
    cen = flat[3]
    adj = _vertex_neighbours(mesh)
    tri = sp.triu(adj, k=1).tocoo()
    i, j = tri.row.astype(np.intp), tri.col.astype(np.intp)
    nrm = mesh.normals
    same = np.einsum("ij,ij->i", nrm[i], nrm[j]) > 1e-9
    i, j = i[same], j[same]
    p, q = cen[i], cen[j]
    cut = _pierces_surface(mesh, flat, adj, i, j)
    if te_start.shape[0]:
        cut |= _crosses_wake(p, q, te_start, te_end)
    i, j = i[cut], j[cut]
    ones = np.ones(2 * i.size, bool)
    return sp.csr_matrix((ones, (np.r_[i, j], np.r_[j, i])), shape=(n_pan, n_pan))


def _slivers(mesh: Mesh, corners: FloatArray, max_aspect: float) -> NDArray[np.bool_]:
    """Panels whose longest edge squared over area exceeds ``max_aspect`` (an equilateral triangle: 2.3,
    a 10:1 rectangle: 10)."""
    edges = np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2).max(axis=1)
    return edges**2 > max_aspect * mesh.areas


def _gradient_operator(
    mesh: Mesh,
    upper: NDArray[np.intp],
    lower: NDArray[np.intp],
    cen: FloatArray,
    cut: sp.csr_matrix | None = None,
) -> sp.csr_matrix:
    """Sparse (3P, P) matrix giving the tangential surface gradient of a per-panel field (rows 3i..3i+2).

    Least squares of a linear field in each panel's tangent plane over the panels sharing a vertex with
    it, weighted by 1/d², leaving out neighbours across trailing edges and those whose normal differs by
    more than 90° (the field is not smooth there), and the pairs of ``cut`` (:func:`_cut_pairs`: across
    a wake's attachment on the body or a thin part of it); a panel whose neighbours lie nearly in a line
    (condition number above about 1e4) has none. Vectorized over all (panel, neighbour) pairs: the 2×2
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
    if cut is not None and cut.nnz:  # neighbours across a jump of μ (:func:`_cut_pairs`)
        keep &= np.asarray(cut[i, j]).ravel() == 0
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
    # a well-posed fit: neighbours spread in angle, the normal equations' condition number below about
    # 1e4 (det / trace² = κ / (1 + κ)²; 0.25 for an even spread whatever the panels' aspect ratio, as
    # the weights 1/d² leave only directions), else no gradient: the tiny end faces and fragments of a
    # union's seams, whose neighbours lie nearly in a line, had C_p of −1e4 to −2e7 from it
    sound = (count >= 2) & (np.abs(det) >= 1e-4 * (mxx + myy) ** 2)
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
    cut: sp.csr_matrix | None = None,
    folded: NDArray[np.bool_] | None = None,
) -> None:
    """In place: each sliver's equation becomes μ_i = the area-weighted mean μ of its sound neighbours
    (not those across a jump of μ: the pairs of ``cut``, :func:`_cut_pairs`; of a ``folded`` panel, those
    facing the other way, its surroundings). ``rows``: the panels whose
    equations ``d`` and ``rhs`` hold, in order (default: all); with ``column`` and ``signs`` (see
    :func:`_reduced_influence`) ``d`` is (n_char, rows, n_red), the equations in mirror-reduced
    unknowns."""
    adj = _vertex_neighbours(mesh)
    rows = np.arange(mesh.n_panels) if rows is None else np.asarray(rows)
    for r in np.nonzero(slivers[rows])[0]:
        i = rows[r]
        nb = adj.indices[adj.indptr[i] : adj.indptr[i + 1]]
        facing = -mesh.normals[i] if folded is not None and folded[i] else mesh.normals[i]
        ok = (nb != i) & ~slivers[nb] & (mesh.normals[nb] @ facing > 0.0)
        if cut is not None and cut.nnz:
            same_side = ok & ~np.isin(nb, cut.indices[cut.indptr[i] : cut.indptr[i + 1]])
            ok = same_side if same_side.any() else ok  # none left on its side: all, as without a cut
        nb = nb[ok]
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
