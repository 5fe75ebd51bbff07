"""The fused inclination kernel against a straightforward reference: impact angle by arcsin of the dot
product, C_p per panel from ``panel_cp`` (or the empirical base pressure), force and moment sums as
a matrix product. Every compression/expansion pair, random meshes and random conditions; equal to 1e-12
(round-off of sums over a few hundred panels)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.coefficients import body_axes
from reentry.aero.inclination import pressure_sums
from reentry.aero.pressure import COMPRESSION, EXPANSION, base_cp, panel_cp
from reentry.geometry import Reference
from reentry.geometry.mesh import Mesh

PAIRS = list(itertools.product(COMPRESSION, EXPANSION))
REF = Reference(2.0, 1.5, (0.3, 0.0, 0.1), 2.5)


def random_mesh(seed: int) -> Mesh:
    """A closed convex polyhedron through random points, panels tagged at random (nose, body, base)."""
    from scipy.spatial import ConvexHull

    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(120, 3)) * np.array([2.0, 1.0, 0.7])
    hull = ConvexHull(pts)
    tris = hull.simplices.copy()
    # outward orientation: the normal points away from the centroid
    p = pts[tris]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    inward = np.einsum("ij,ij->i", n, p.mean(axis=1) - pts.mean(axis=0)) < 0.0
    tris[inward] = tris[inward][:, ::-1]
    tags = rng.integers(0, 3, tris.shape[0])
    return Mesh(pts, tris, tags, ("nose", "body", "base"), REF)


def random_conditions(seed: int) -> FlightConditions:
    """Random Mach (subsonic to hypersonic, some repeated) and angles, half of them on shared (α, β)."""
    rng = np.random.default_rng(seed)
    free = FlightConditions(
        rng.uniform(0.3, 35.0, 40), rng.uniform(-np.pi, np.pi, 40), rng.uniform(-0.6, 0.6, 40), np.nan
    )
    grid = FlightConditions.grid(
        np.array([0.8, 1.02, 2.5, 2.5 + 1e-9, 7.0, 64.0]),
        rng.uniform(-0.5, 3.0, 5),
        rng.uniform(-0.3, 0.3, 2),
    )
    return FlightConditions(
        np.concatenate([free.mach, grid.mach]),
        np.concatenate([free.alpha, grid.alpha]),
        np.concatenate([free.beta, grid.beta]),
        np.nan,
    )


def reference_sums(mesh: Mesh, cond: FlightConditions, model: PressureModel) -> np.ndarray:
    """Σ −C_p (n A, r × n A) the straightforward way, (n_cond, 6)."""
    d = cond.flow_directions()
    delta = np.arcsin(np.clip(-(d @ mesh.normals.T), -1.0, 1.0))
    cp = np.empty_like(delta)
    for k, tag in enumerate(mesh.tags):
        if tag in model.base_tags:
            cp[:, k] = base_cp(cond.mach)
        else:
            m = model.methods_for(str(tag))
            cp[:, k] = panel_cp(m.compression, m.expansion, cond.mach, delta[:, k : k + 1])[:, 0]
    na = mesh.area_vectors
    basis = np.concatenate([na, np.cross(mesh.centroids - np.asarray(REF.moment_point), na)], axis=1)
    return -(cp @ basis)


@pytest.mark.parametrize(("compression", "expansion"), PAIRS)
def test_fused_kernel_equals_reference_for_every_method_pair(compression, expansion):
    mesh = random_mesh(PAIRS.index((compression, expansion)))
    cond = random_conditions(7)
    model = PressureModel(SurfaceMethods(compression, expansion), base_tags=())
    np.testing.assert_allclose(
        pressure_sums(mesh, cond, model, REF), reference_sums(mesh, cond, model), rtol=0, atol=1e-12
    )


def test_mixed_groups_and_base_panels_equal_reference():
    mesh = random_mesh(99)
    cond = random_conditions(3)
    model = PressureModel(
        SurfaceMethods("tangent_cone", "prandtl_meyer"),
        {"nose": SurfaceMethods("modified_newtonian", "vacuum")},
        base_tags=("base",),
    )
    got = inclination_coefficients(mesh, cond, model)
    want = body_axes(reference_sums(mesh, cond, model), REF)
    for k, name in enumerate(("CA", "CY", "CN", "Cl", "Cm", "Cn")):
        np.testing.assert_allclose(getattr(got, name), want[:, k], rtol=0, atol=1e-12)


def test_many_distinct_mach_numbers_in_chunks():
    """More distinct Mach numbers than one kernel call takes (the C_p tables are stacked per chunk)."""
    mesh = random_mesh(5)
    rng = np.random.default_rng(11)
    cond = FlightConditions.grid(rng.uniform(1.2, 20.0, 70), rng.uniform(0.0, 1.5, 2))
    model = PressureModel(SurfaceMethods("tangent_wedge", "prandtl_meyer"), base_tags=())
    np.testing.assert_allclose(
        pressure_sums(mesh, cond, model, REF), reference_sums(mesh, cond, model), rtol=0, atol=1e-12
    )


def test_no_conditions_gives_empty_sums():
    mesh = random_mesh(1)
    empty = FlightConditions(np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0))
    assert pressure_sums(mesh, empty, PressureModel(), REF).shape == (0, 6)
