"""Symmetric vehicles at β = 0 have C_Y, C_l, C_n zero to round-off; the glider's C_L and C_D change by
less than 0.5 % from about 7k to 28k panels (the issue's mesh-convergence criterion, 000 §3.3 uses 6282)."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.aero import FlightConditions, inclination_coefficients, sim_preset
from reentry.geometry import build_family

ALPHA = np.radians([-5.0, 10.0, 20.0, 30.0, 40.0, 50.0])


@pytest.mark.parametrize(
    ("name", "params"),
    [
        ("glider", {}),
        ("starship", {"front_fin_deg": -45.0, "rear_fin_deg": -36.0}),
        ("space_rescue", {}),
        ("hypersonic_xv", {"elevon_deg": 5.0}),
        ("launcher", {"fin_roll_deg": 45.0}),
        ("capsule", {}),
    ],
)
def test_lateral_coefficients_vanish_at_zero_sideslip(name, params):
    mesh = build_family(name, params)
    c = inclination_coefficients(mesh, FlightConditions.grid([2.0, 10.0], ALPHA), sim_preset("SIM-I"))
    scale = max(np.abs(c.CN).max(), np.abs(c.CA).max())
    for v in (c.CY, c.Cl, c.Cn):
        assert np.abs(v).max() < 1e-12 * max(scale, 1.0)


def test_sideslip_gives_side_force():
    mesh = build_family("starship")
    c = inclination_coefficients(mesh, FlightConditions.grid(10.0, np.radians(40.0), np.radians(5.0)))
    assert abs(c.CY[0]) > 1e-3


def test_glider_coefficients_converge_with_refinement():
    cond = FlightConditions.grid([23.0, 10.0, 2.0], ALPHA)  # 000 §4: Mach 23, 10, 2
    coarse = inclination_coefficients(
        build_family("glider", {"panel_size_m": 0.12}), cond, sim_preset("SIM-I")
    )
    fine = inclination_coefficients(build_family("glider", {"panel_size_m": 0.06}), cond, sim_preset("SIM-I"))
    assert np.abs(coarse.CL / fine.CL - 1).max() < 5e-3
    assert np.abs(coarse.CD / fine.CD - 1).max() < 5e-3
