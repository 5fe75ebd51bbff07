"""TPS design on a mesh along a heating history: zones, sizing per heat-load zone, margins, mass."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.geometry.primitives import sphere
from reentry.mass import tps_mass
from reentry.thermal.design import TPSOptions, design_tps
from reentry.thermal.heating import PanelHeating
from reentry.thermal.materials import material


def _heating(mesh, n_t=121, peak=2.0e5, duration=600.0):
    """Windward panels heated as a half-sine pulse scaled by how directly they face the flow (+x)."""
    t = np.linspace(0.0, duration, n_t)
    facing = np.clip(-mesh.normals[:, 0], 0.0, 1.0)
    q = peak * np.sin(np.pi * t / duration)[:, None] * facing[None, :] ** 1.5
    windward = np.broadcast_to(facing > 0.0, q.shape)
    return PanelHeating(t, q, q.max(axis=1), windward, np.zeros_like(q), np.zeros(n_t), 300.0)


@pytest.fixture(scope="module")
def sized():
    mesh = sphere(1.0, 16)
    options = TPSOptions(
        material("RCC"), material("HRSI"), material("aluminium_2024"), nose_tags=("none",), size=True,
        zones=4, time_step_s=5.0, cells_per_layer=8, structure_limit_K=420.0,
    )  # fmt: skip
    return mesh, options, design_tps(mesh, _heating(mesh), options)


def test_sizing_keeps_every_zone_below_the_structure_limit(sized):
    mesh, options, d = sized
    assert d.sizing_feasible and d.sized_zones == 4 and len(d.zone_thickness) == 4
    # zones run from the lightest to the most heated: the thickness never falls along them
    assert np.all(np.diff(d.zone_thickness) >= -1e-9)
    assert d.zone_thickness[-1] > d.zone_thickness[0]
    # the design's marching used its own thicknesses: re-designing with them uniform at the thickest
    # zone keeps the structure below the limit everywhere
    thickest = TPSOptions(**{**vars(options), "size": False, "body_thickness_m": max(d.zone_thickness)})
    check = design_tps(mesh, _heating(mesh), thickest)
    assert check.structure_margin >= -0.5


def test_mass_margins_and_breakdown_rows(sized):
    mesh, options, d = sized
    body = ~d.nose
    assert d.mass == pytest.approx(
        tps_mass(mesh.areas[body], d.thickness[body], options.body_material.density)
    )
    rows = d.mass_items()
    assert sum(r.mass for r in rows) == pytest.approx(d.mass) and {r.group for r in rows} == {"tps"}
    hrsi = next(m for m in d.materials if m.material == "HRSI")
    assert hrsi.margin == pytest.approx(hrsi.limit - d.max_surface_temperature[body].max())
    s = d.summary()
    assert s["zone_thickness_m"] == list(d.zone_thickness) and s["structure_margin_K"] == d.structure_margin
