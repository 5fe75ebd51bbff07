"""The fused inclination kernel against a straightforward reference: impact angle by arcsin of the dot
product, C_p per panel from ``panel_cp`` (or the empirical base pressure), force and moment sums as
a matrix product. Every compression/expansion pair, random meshes and random conditions; equal to 1e-12
(round-off of sums over a few hundred panels)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from panel_reference import REF, random_mesh, reference_sums

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.coefficients import body_axes
from reentry.aero.inclination import pressure_sums
from reentry.aero.pressure import COMPRESSION, EXPANSION

PAIRS = list(itertools.product(COMPRESSION, EXPANSION))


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
