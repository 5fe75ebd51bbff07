"""The panel method's trailing wake: the trailing-edge edges of a mesh (by the angle between the panels
that meet there, and the rims of base faces that shed a wake) and the fixed flat wake strips shed from them
along +x (see :mod:`reentry.aero.potential` for the formulation)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reentry.aero.options import PotentialOptions
from reentry.geometry.mesh import Mesh, MeshError


@dataclass(frozen=True)
class TrailingEdges:
    """Trailing-edge edges: vertex pairs (k, 2), upper and lower panel of each (k,)."""

    vertices: NDArray[np.intp]
    upper: NDArray[np.intp]
    lower: NDArray[np.intp]

    @property
    def count(self) -> int:
        return int(self.upper.size)


# ---------------------------------------------------------------------------------------------- geometry


def _edge_panels(mesh: Mesh) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp]]:
    """Interior edges of a closed mesh: sorted vertex pairs (E, 2) and the two panels of each (E,), (E,)."""
    p = mesh.panels
    a = p.reshape(-1)
    b = np.roll(p, -1, axis=1).reshape(-1)
    owner = np.repeat(np.arange(mesh.n_panels), 4)
    keep = a != b
    a, b, owner = a[keep], b[keep], owner[keep]
    key = np.minimum(a, b) * mesh.n_vertices + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    key, owner, a, b = key[order], owner[order], a[order], b[order]
    first = np.nonzero(np.r_[True, key[1:] != key[:-1]])[0]
    counts = np.diff(np.r_[first, key.size])
    if np.any(counts != 2):
        raise MeshError(
            "the potential-flow panel method needs a closed mesh (every edge shared by two panels); "
            f"{int(np.sum(counts == 1))} open and {int(np.sum(counts > 2))} non-manifold edges"
        )
    pairs = np.stack([np.minimum(a[first], b[first]), np.maximum(a[first], b[first])], axis=1)
    return pairs, owner[first], owner[first + 1]


def folded_panels(mesh: Mesh, edges=None) -> NDArray[np.bool_]:
    """Panels turned over within a surface (P,): their normal is within 26° of opposite to those of
    the panels across two or more of their edges, and across each other edge the neighbour is such a
    panel too (a fold of one or several triangles). A mesh union can leave such folds where coplanar
    parts overlap (the hypersonic_xv wing strips and elevons: triangles of 2e-5 to 3e-4 m² lying
    inverted in the lower surface over an elevon panel, their edges as sharp as a trailing edge, the
    coincident opposite panels a near null space of the doublet system: μ of ±1.6 and L/q of −8e4 m²
    on one vehicle); a trailing edge's panel is opposed across one edge only, its partner's.
    ``edges``: :func:`_edge_panels` of the mesh, if at hand."""
    _, p1, p2 = edges if edges is not None else _edge_panels(mesh)
    n = mesh.normals
    against = np.einsum("ij,ij->i", n[p1], n[p2]) < -0.9
    opposed = np.bincount(p1[against], minlength=mesh.n_panels) + np.bincount(
        p2[against], minlength=mesh.n_panels
    )
    # opposed across two edges or more, and across the others a panel that is so too (a fold of
    # several triangles); a trailing edge's panel is opposed across one edge, its partner's
    candidate = opposed >= 2
    loose = ~against & (~candidate[p1] | ~candidate[p2])
    unfolded = np.bincount(p1[loose], minlength=mesh.n_panels) + np.bincount(
        p2[loose], minlength=mesh.n_panels
    )
    return candidate & (unfolded == 0)


def trailing_edges(mesh: Mesh, options: PotentialOptions | None = None) -> TrailingEdges:
    """Sharp trailing edges: edges whose two panels' normals differ by more than
    ``trailing_edge_angle`` (dihedral angle) where the two surfaces end towards the back (the mean
    direction from their centroids to the edge has an aft component), the fold is convex and the edge
    is not within 25° of streamwise (no side edges, no fin-root junctions), neither panel faces aft
    within 45° (no base rims), and neither panel is folded over (:func:`folded_panels`). The upper
    panel is the one whose normal points up (+z)."""
    options = options or PotentialOptions()
    pairs, p1, p2 = _edge_panels(mesh)
    n = mesh.normals
    c = mesh.centroids
    v = mesh.vertices
    mid = 0.5 * (v[pairs[:, 0]] + v[pairs[:, 1]])
    direction = v[pairs[:, 1]] - v[pairs[:, 0]]
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    cos_limit = math.cos(options.trailing_edge_angle)
    # dihedral angle: the normals' components across the edge (a tapering tip tilts both spanwise)
    n1 = n[p1] - np.einsum("ij,ij->i", n[p1], direction)[:, None] * direction
    n2 = n[p2] - np.einsum("ij,ij->i", n[p2], direction)[:, None] * direction
    n1 /= np.maximum(np.linalg.norm(n1, axis=1, keepdims=True), 1e-300)
    n2 /= np.maximum(np.linalg.norm(n2, axis=1, keepdims=True), 1e-300)
    sharp = np.einsum("ij,ij->i", n1, n2) < cos_limit
    # the surfaces end towards the back: the mean direction from the two centroids to the edge points aft
    out = (mid - c[p1]) + (mid - c[p2])
    behind = out[:, 0] > 0.1 * np.linalg.norm(out, axis=1)
    # a convex fold (each panel's neighbour lies behind its plane), not a concave junction such as a fin
    # root, and not an edge that runs within 25° of streamwise
    convex = np.einsum("ij,ij->i", n[p1], c[p2] - c[p1]) < 0.0
    crossflow = np.abs(direction[:, 0]) < 0.9
    # a fold between two surfaces, not the rim of an aft-facing base (a cone's base meets its side at
    # more than 100°, but the flow leaves there by separation, not by a Kutta condition)
    not_base = (n[p1, 0] < 0.7) & (n[p2, 0] < 0.7)
    # not the edge of a panel turned over within a surface (a union's seam), as sharp as a trailing edge
    folded = folded_panels(mesh, (pairs, p1, p2))
    pick = sharp & behind & convex & crossflow & not_base & ~folded[p1] & ~folded[p2]
    if options.wake_tags:
        tagged = np.isin(mesh.tags, list(options.wake_tags))
        pick &= tagged[p1] & tagged[p2]
    idx = np.nonzero(pick)[0]
    up_first = (n[p1[idx]] - n[p2[idx]])[:, 2] >= 0.0
    upper = np.where(up_first, p1[idx], p2[idx])
    lower = np.where(up_first, p2[idx], p1[idx])
    te = TrailingEdges(pairs[idx], upper, lower)
    return _with_base_rims(mesh, te, pairs, p1, p2, direction, options) if options.base_tags else te


def _with_base_rims(mesh, te, pairs, p1, p2, direction, options) -> TrailingEdges:
    """A blunt base sheds its wake as a thick trailing edge: from each spanwise edge of its lower rim,
    with the Kutta condition between the lower-rim panel and the upper-rim panel at the nearest span
    station on the same side (the base panels' own potential does not enter)."""
    base = np.isin(mesh.tags, list(options.base_tags))
    if not base.any():
        return te
    n = mesh.normals
    c = mesh.centroids
    rim = base[p1] != base[p2]
    spanwise = np.abs(direction[:, 1]) > np.maximum(np.abs(direction[:, 2]), 2.0 * np.abs(direction[:, 0]))
    body = np.where(base[p1], p2, p1)
    low = rim & spanwise & (n[body, 2] < -0.3)
    up = rim & spanwise & (n[body, 2] > 0.3)
    if not low.any() or not up.any():
        return te
    lo_edges = np.nonzero(low)[0]
    up_panels = body[up]
    y_up = c[up_panels, 1]
    y_lo = c[body[lo_edges], 1]
    same_side = np.sign(y_up)[None, :] == np.sign(y_lo)[:, None]
    gap = np.where(same_side | (np.abs(y_lo)[:, None] < 1e-9), np.abs(y_lo[:, None] - y_up[None, :]), np.inf)
    partner = up_panels[np.argmin(gap, axis=1)]
    return TrailingEdges(
        np.concatenate([te.vertices, pairs[lo_edges]]),
        np.concatenate([te.upper, partner]),
        np.concatenate([te.lower, body[lo_edges]]),
    )


def _wake_panels(mesh: Mesh, te: TrailingEdges, length: float):
    """Flat wake strips from each trailing-edge edge along +x, oriented with their normal towards the
    upper panel's side, as (corners (k, 4, 3), normals, centroids, areas, diameters)."""
    v = mesh.vertices
    a = v[te.vertices[:, 0]]
    b = v[te.vertices[:, 1]]
    far = np.array([length, 0.0, 0.0])
    corners = np.stack([a, b, b + far, a + far], axis=1)
    nrm = np.cross(corners[:, 2] - corners[:, 0], corners[:, 3] - corners[:, 1])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    up = mesh.normals[te.upper] - mesh.normals[te.lower]
    flip = np.einsum("ij,ij->i", nrm, up) < 0.0
    corners[flip] = corners[flip][:, ::-1]
    nrm[flip] = -nrm[flip]
    cen = corners.mean(axis=1)
    areas = np.linalg.norm(b - a, axis=1) * length
    diam = np.linalg.norm(corners - cen[:, None, :], axis=2).max(axis=1) * 2.0
    return np.ascontiguousarray(corners), nrm, cen, areas, diam
