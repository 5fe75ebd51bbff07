"""The subsonic panel method against Lamb's closed forms (Hydrodynamics §92, §105): the sphere's C_p
and d'Alembert's zero drag, and the surface speed on a 6:1 prolate spheroid."""

import math

import numpy as np
import pytest

from reentry.aero import FlightConditions
from reentry.aero.potential import PotentialSolver, potential_coefficients
from reentry.geometry.primitives import ellipsoid, sphere


def _sphere_cp_error(n_theta):
    m = sphere(1.0, n_theta)
    sol = PotentialSolver(m).solve([[1.0, 0.0, 0.0]])
    c = m.centroids - np.array([1.0, 0.0, 0.0])
    cos = -c[:, 0] / np.linalg.norm(c, axis=1)
    exact = 1.0 - 2.25 * (1.0 - cos**2)  # Lamb: C_p = 1 − (9/4) sin²θ
    return np.abs(sol.cp[0] - exact).max(), m


def test_sphere_cp_lamb_closed_form_and_dalembert():
    """Sphere in incompressible flow: C_p = 1 − (9/4) sin²θ (Lamb, Hydrodynamics §92). At 48 panels around
    the worst panel is within 2 % of the C_p range's largest magnitude (1.25); the error falls at least
    3× per doubling (second order); the drag is zero (d'Alembert)."""
    e24, _ = _sphere_cp_error(24)
    e48, m = _sphere_cp_error(48)
    assert e48 < 0.02 * 1.25
    assert e48 < e24 / 3.0
    s = PotentialSolver(m)
    c = potential_coefficients(s, FlightConditions.grid(0.01, np.radians([0.0, 10.0])))
    assert np.all(np.abs(c.CD) < 1e-8) and np.all(np.abs(c.CL) < 1e-8)


def test_prolate_spheroid_6to1_surface_speed_lamb():
    """Prolate spheroid, axes 6:1, at α = 0 and 10°: on an ellipsoid the surface velocity is the tangential
    part of the uniform vector (U_x/(1 − α₀/2), U_y,z/(1 − β₀/2)) with Lamb's constants (Hydrodynamics
    §115; α₀ + 2β₀ = 2). Away from the two pole caps (|x − a| < 0.9 a) the speed is within 0.5 % of V∞."""
    a, b = 3.0, 0.5
    e = math.sqrt(1.0 - (b / a) ** 2)
    log = math.log((1.0 + e) / (1.0 - e))
    a0 = 2.0 * (1.0 - e**2) / e**3 * (0.5 * log - e)
    b0 = 1.0 / e**2 - (1.0 - e**2) / (2.0 * e**3) * log
    assert a0 + 2.0 * b0 == pytest.approx(2.0, abs=1e-12)
    m = ellipsoid((a, b, b), 32)
    s = PotentialSolver(m)
    c = m.centroids - np.array([a, 0.0, 0.0])
    nrm = c / np.array([a**2, b**2, b**2])
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    body = np.abs(c[:, 0]) < 0.9 * a
    for alpha in (0.0, 10.0):
        d = FlightConditions.grid(0.5, math.radians(alpha)).flow_directions()
        u = d[0] * np.array([1 / (1 - a0 / 2), 1 / (1 - b0 / 2), 1 / (1 - b0 / 2)])
        exact = np.linalg.norm(u - (nrm @ u)[:, None] * nrm, axis=1)
        got = np.linalg.norm(s.solve(d).velocity[0], axis=1)
        assert np.abs(got - exact)[body].max() < 0.005
