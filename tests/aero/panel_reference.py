"""The straightforward references the inclination kernel is checked against: random closed convex meshes
and the panel-by-panel pressure sum (arcsin of the impact angle, ``panel_cp``, a matrix product)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

from reentry.aero import FlightConditions, PressureModel
from reentry.aero.pressure import base_cp, panel_cp
from reentry.geometry import Reference
from reentry.geometry.mesh import Mesh

REF = Reference(2.0, 1.5, (0.3, 0.0, 0.1), 2.5)


def random_mesh(seed: int, tags: tuple[str, ...] = ("nose", "body", "base")) -> Mesh:
    """A closed convex polyhedron through random points, outward, panels tagged at random by ``tags``."""
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(120, 3)) * np.array([2.0, 1.0, 0.7])
    tris = ConvexHull(pts).simplices.copy()
    p = pts[tris]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    inward = np.einsum("ij,ij->i", n, p.mean(axis=1) - pts.mean(axis=0)) < 0.0
    tris[inward] = tris[inward][:, ::-1]
    return Mesh(pts, tris, rng.integers(0, len(tags), tris.shape[0]), tags, REF)


def reference_sums(mesh: Mesh, cond: FlightConditions, model: PressureModel) -> np.ndarray:
    """Σ −C_p (n A, r × n A) panel by panel, (n_cond, 6); flow-through panels carry nothing."""
    delta = np.arcsin(np.clip(-(cond.flow_directions() @ mesh.normals.T), -1.0, 1.0))
    cp = np.zeros_like(delta)
    for k, tag in enumerate(mesh.tags):
        if tag in model.flow_through_tags:
            continue
        if tag in model.base_tags:
            cp[:, k] = base_cp(cond.mach)
        else:
            m = model.methods_for(str(tag))
            cp[:, k] = panel_cp(m.compression, m.expansion, cond.mach, delta[:, k : k + 1])[:, 0]
    na = mesh.area_vectors
    basis = np.concatenate([na, np.cross(mesh.centroids - np.asarray(REF.moment_point), na)], axis=1)
    return -(cp @ basis)
