"""Trajectory integration against closed forms.

- Two-body orbit in vacuum for one period: energy and angular momentum to 1e-9, period 2π sqrt(a³/μ).
- Ballistic entry, exponential atmosphere, straight line (Allen & Eggers, NACA Report 1381, 1958):
  a_max = V_E² sin γ_E / (2 e H) at h* = H ln(ρ0 H / (β sin γ_E)), β = m / (C_D S); within 1 %.
- Equilibrium glide at constant L/D (e.g. Vinh et al. 1980 §7; Regan & Anandakrishnan eq. 6.37):
  s = (r/2) (L/D) ln[(1 − V_f²/(g r)) / (1 − V_0²/(g r))]; within 2 %.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.atmosphere import ExponentialAtmosphere
from reentry.planet import EARTH, Planet
from reentry.trajectory import (
    ConstantAero,
    Controls,
    EntryState,
    SimulationOptions,
    StopConditions,
    VehicleModel,
    simulate,
)

NON_ROTATING = EARTH.non_rotating()


def _ballistic(_s):
    return Controls(0.0)


@pytest.mark.parametrize("method", ["DOP853", "RK4"])
def test_two_body_orbit_one_period(method):
    r0 = EARTH.radius + 500e3
    v0 = 1.05 * math.sqrt(EARTH.mu / r0)
    a = 1.0 / (2.0 / r0 - v0**2 / EARTH.mu)
    period = 2.0 * math.pi * math.sqrt(a**3 / EARTH.mu)
    init = EntryState(500e3, v0, 0.0, math.radians(60.0), 0.0, 0.0)
    opt = SimulationOptions(method=method, rtol=1e-12, atol=1e-6, rotation=False, step=2.0)
    tr = simulate(
        VehicleModel(1000.0, 1.0, ConstantAero(0.0, 0.0)),
        init,
        _ballistic,
        NON_ROTATING,
        stop=StopConditions(time_max=period, altitude_min=100e3, skip_out_altitude=1e9),
        options=opt,
    )
    energy = tr.speed**2 / 2 - EARTH.mu / tr.radius
    h = tr.radius * tr.speed * np.cos(tr.flight_path_angle)
    tol = 1e-9 if method == "DOP853" else 1e-7  # RK4 at 2 s steps
    assert np.abs(energy / energy[0] - 1).max() < tol
    assert np.abs(h / h[0] - 1).max() < tol
    assert tr.stop_reason == "time limit"
    # back at the start after one period: same radius, same place (1 m on the ground)
    assert tr.radius[-1] == pytest.approx(r0, abs=2.0 if method == "RK4" else 1e-3)
    assert abs(math.remainder(tr.longitude[-1], 2 * math.pi)) * EARTH.radius < 5.0


def test_allen_eggers_ballistic_entry():
    flat = Planet("flat", mu=1e-30, radius=1e12, j2=0.0, rotation_rate=0.0)  # no gravity, no curvature
    h_scale = 7000.0
    atm = ExponentialAtmosphere(1.225, h_scale, altitude_range=(-5e3, 2e6))
    m, s, cd, ve, ge = 1000.0, 1.0, 1.0, 7000.0, math.radians(-30.0)
    init = EntryState(150e3, ve, ge, math.radians(90.0), 0.0, 0.0)
    tr = simulate(
        VehicleModel(m, s, ConstantAero(0.0, cd)),
        init,
        _ballistic,
        flat,
        atm,
        StopConditions(speed_min=100.0),
        SimulationOptions(rotation=False, output_step=0.05, rtol=1e-10),
    )
    beta = m / (cd * s)
    a_max = ve**2 * math.sin(-ge) / (2.0 * math.e * h_scale)
    h_star = h_scale * math.log(1.225 * h_scale / (beta * math.sin(-ge)))
    i = int(np.argmax(tr.drag_acceleration))
    assert tr.drag_acceleration[i] == pytest.approx(a_max, rel=0.01)
    assert tr.altitude[i] == pytest.approx(h_star, rel=0.01)
    assert tr.load_factor.max() == pytest.approx(a_max / 9.80665, rel=0.01)


def test_equilibrium_glide_range():
    h_scale = 7200.0
    atm = ExponentialAtmosphere(1.225, h_scale, altitude_range=(-5e3, 2e6))
    m, s, cl, cd, v0, vf = 1000.0, 1.0, 0.9, 0.3, 7000.0, 2500.0
    r = EARTH.radius + 60e3
    rho = 2 * m * (EARTH.mu / r**2 - v0**2 / r) / (cl * s * v0**2)  # lift balances gravity - centrifugal
    h0 = -h_scale * math.log(rho / 1.225)
    init = EntryState(h0, v0, 0.0, math.radians(90.0), 0.0, 0.0)
    tr = simulate(
        VehicleModel(m, s, ConstantAero(cl, cd)),
        init,
        _ballistic,
        NON_ROTATING,
        atm,
        StopConditions(speed_min=vf, skip_out_altitude=h0 + 30e3),
        SimulationOptions(rotation=False),
    )
    rr = EARTH.radius + h0
    gr = EARTH.mu / rr
    s_exact = rr / 2 * cl / cd * math.log((1 - vf**2 / gr) / (1 - v0**2 / gr))
    assert tr.stop_reason == "speed threshold"
    assert tr.downrange[-1] == pytest.approx(s_exact, rel=0.02)
    assert np.nanmedian(tr.lift_to_drag) == pytest.approx(3.0)
