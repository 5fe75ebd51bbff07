"""Newtonian and oblique-shock inclination methods against closed forms.

- Newtonian flat plate: C_N = 2 sin²α (exact).
- Sphere, modified Newtonian: C_D = C_p,max / 2 (Anderson, Hypersonic and High-Temperature Gas
  Dynamics, §3.3), C_p,max(γ=1.4, M→∞) = 1.8394; 0.5 % on a fine mesh, error falling with refinement.
- Tangent wedge equal to the exact oblique shock (θ–β–M relation solved independently) to 1e-6.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.gas import cp_max, cp_max_limit
from reentry.aero.pressure import panel_cp
from reentry.geometry.primitives import flat_plate, sphere, wedge

NO_BASE = ()


def test_newtonian_flat_plate_normal_force():
    plate = flat_plate(1.0, 1.0, 1e-7, 0.25)
    alpha = np.radians([2.0, 10.0, 30.0, 45.0, 60.0, 89.0])
    model = PressureModel(SurfaceMethods("newtonian", "zero"), base_tags=NO_BASE)
    c = inclination_coefficients(plate, FlightConditions.grid(10.0, alpha), model)
    # the 1e-7 m thick leading edge adds C_A ~ 2e-7, which enters C_L as C_A sin α
    np.testing.assert_allclose(c.CN, 2.0 * np.sin(alpha) ** 2, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(c.CL, 2.0 * np.sin(alpha) ** 2 * np.cos(alpha), rtol=1e-6, atol=3e-7)


def test_cp_max_limit_anderson():
    assert cp_max_limit(1.4) == pytest.approx(1.8394, abs=1e-4)
    assert cp_max(1e5, 1.4) == pytest.approx(cp_max_limit(1.4), rel=1e-8)
    # below Mach 1: isentropic stagnation pressure
    assert cp_max(0.5) == pytest.approx(((1 + 0.2 * 0.25) ** 3.5 - 1) / (0.7 * 0.25))


def test_sphere_modified_newtonian_drag_converges():
    model = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=NO_BASE)
    exact = cp_max(50.0) / 2.0
    errors = []
    for n in (16, 32, 64, 128):
        c = inclination_coefficients(sphere(1.0, n), FlightConditions.grid(50.0, 0.0), model)
        errors.append(abs(c.CD[0] / exact - 1.0))
    assert all(b < a for a, b in itertools.pairwise(errors)), errors
    assert errors[-1] < 5e-3


def _exact_wedge_cp(mach: float, theta: float, gamma: float = 1.4) -> float:
    def f(beta):
        return (
            math.atan(
                2
                / math.tan(beta)
                * (mach**2 * math.sin(beta) ** 2 - 1)
                / (mach**2 * (gamma + math.cos(2 * beta)) + 2)
            )
            - theta
        )

    mu = math.asin(1 / mach)
    betas = np.linspace(mu + 1e-9, math.pi / 2, 2000)
    vals = np.array([f(b) for b in betas])
    k = int(np.nonzero(vals > 0)[0][0])  # first crossing: the weak shock
    beta = brentq(f, betas[k - 1], betas[k], xtol=1e-15)
    return 4 / (gamma + 1) * (math.sin(beta) ** 2 - 1 / mach**2)


@pytest.mark.parametrize("mach", [1.8, 3.0, 6.0, 15.0])
@pytest.mark.parametrize("theta_deg", [2.0, 10.0, 18.0])
def test_tangent_wedge_equals_oblique_shock(mach, theta_deg):
    th = math.radians(theta_deg)
    cp = panel_cp("tangent_wedge", "zero", [mach], np.array([[th]]))[0, 0]
    assert cp == pytest.approx(_exact_wedge_cp(mach, th), abs=1e-6)


def test_wedge_mesh_surface_pressure_is_the_oblique_shock_value():
    w = wedge(1.0, 1.0, math.radians(10.0), 0.2)
    model = PressureModel(SurfaceMethods("tangent_wedge", "zero"), base_tags=NO_BASE)
    from reentry.aero import pressure_coefficients

    cp = pressure_coefficients(w, FlightConditions.grid(4.0, 0.0), model)[0]
    assert np.allclose(cp[w.tag_mask("upper")], _exact_wedge_cp(4.0, math.radians(10.0)), atol=1e-6)
