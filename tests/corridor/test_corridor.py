"""Corridor boundaries (003 §3) against their closed forms, the reference drag and infeasibility."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.constants import CP_AIR, G0, STEFAN_BOLTZMANN
from reentry.corridor import corridor
from reentry.corridor.boundaries import GLIDE, Boundary, TemperatureLimit
from reentry.corridor.setup import conducted_along_boundary
from reentry.thermal.design import TPSOptions, tps_stack
from reentry.thermal.heating import stagnation_heat_flux
from reentry.thermal.materials import material

MU, RE = 3.986004418e14, 6_378_137.0
V = np.linspace(2000.0, 7500.0, 50)

LOAD_11 = Boundary("load_factor", 1.1, "g")
STAG_1800 = Boundary("temperature", 1800.0, "K", "stagnation")


def _coef(v):
    return np.full_like(v, 0.5), np.full_like(v, 0.6)


def _stag(t_max, rn=0.35):
    return TemperatureLimit("stagnation", t_max, 0.9, lambda v: stagnation_heat_flux(1.0, v, rn))


def test_boundaries_match_closed_forms():
    c = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, 1.1, 2e4, (_stag(1800.0),))
    s_m = 20.0 / 7000.0
    r = RE + 60e3
    rho_glide = 2 * (MU / r**2 - V**2 / r) / (0.5 * s_m * V**2)
    assert c.drag[GLIDE] == pytest.approx(0.5 * rho_glide * V**2 * 0.6 * s_m)
    # load factor: the aerodynamic acceleration is 1.1 g exactly
    assert c.drag[LOAD_11] * np.hypot(0.5, 0.6) / 0.6 == pytest.approx(1.1 * G0)
    rho_t = (STEFAN_BOLTZMANN * 0.9 * 1800.0**4 / stagnation_heat_flux(1.0, V, 0.35)) ** 2
    assert c.drag[STAG_1800] == pytest.approx(0.5 * rho_t * V**2 * 0.6 * s_m)
    # altitudes: the atmosphere's density there is the boundary density
    h = c.altitude[STAG_1800]
    ok = (h > 1e3) & (h < 150e3)
    assert US76_ATMOSPHERE(h[ok]).density == pytest.approx(rho_t[ok], rel=2e-3)


def test_eastward_glide_boundary_on_a_rotating_earth():
    # the glide drag is g_eff · C_D/C_L with the Coriolis and centrifugal relief of the heading flown
    from reentry.planet import EARTH, glide_gravity

    kw = {"rotation_rate": EARTH.rotation_rate, "latitude": 0.2}
    east = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, heading=np.pi / 2, **kw)
    west = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, heading=-np.pi / 2, **kw)
    g_east = glide_gravity(MU, RE + 60e3, V, 0.2, np.pi / 2, EARTH.rotation_rate)
    ok = g_east > 1e-6
    assert east.drag[GLIDE][ok] == pytest.approx(g_east[ok] * 0.6 / 0.5, rel=1e-12)
    assert np.all(east.drag[GLIDE] < west.drag[GLIDE])
    # near orbital speed an eastward glide needs no lift at all: the boundary drops to zero drag
    assert east.drag[GLIDE][-1] < 1e-5
    with pytest.raises(ValueError, match="rotation_rate"):
        corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, rotation_rate=np.nan)


def test_reference_drag_lies_inside_the_band():
    c = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, 1.1, None, (_stag(2200.0),))
    ref = c.reference_drag(0.8)
    ok = c.feasible
    assert ok.any()
    assert np.all(ref[ok] > c.lower_drag[ok]) and np.all(ref[ok] < c.upper_drag[ok])
    assert np.all(np.isnan(ref[~ok]))
    # what the guidance flies where it is closed: the glide drag
    flown = c.reference_drag(0.8, closed="glide")
    assert np.array_equal(flown[ok], ref[ok]) and np.array_equal(flown[~ok], c.lower_drag[~ok])
    with pytest.raises(ValueError, match="fraction"):
        c.reference_drag(1.5)
    with pytest.raises(ValueError, match="closed"):
        c.reference_drag(0.8, closed="zero")


def test_too_low_temperature_limit_closes_the_corridor():
    c = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (_stag(1000.0),))
    assert not c.feasible.any() and c.infeasible_speeds.size == V.size
    # a heavier vehicle (higher wing loading) closes a corridor a lighter one keeps open
    light = corridor(V, 3000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (_stag(1800.0),))
    heavy = corridor(V, 12000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (_stag(1800.0),))
    assert light.feasible.sum() > heavy.feasible.sum()


def test_bad_speed_grid():
    with pytest.raises(ValueError, match="speeds"):
        corridor(np.array([-1.0, 2.0]), 7000.0, 20.0, _coef, US76_ATMOSPHERE)


def test_boundaries_use_the_coefficients_at_their_own_altitude():
    """With Mach-dependent coefficients C_L = 0.3 + 5/M, C_D = 0.6 (Mach from the boundary altitude's
    sound speed) the iterated glide boundary satisfies L = m (g − V²/r) at its own altitude and Mach
    within 0.5 %, and the load-factor boundary n = 1.1 g likewise; with the nominal V/300 sound speed it
    would be off by several percent."""

    def at(v, h):
        mach = v / US76_ATMOSPHERE(h).speed_of_sound
        return 0.3 + 5.0 / mach, np.full_like(v, 0.6)

    def nominal(v):
        return 0.3 + 5.0 / (v / 300.0), np.full_like(v, 0.6)

    c = corridor(V, 7000.0, 20.0, nominal, US76_ATMOSPHERE, MU, RE, 1.1, None, (), at)
    s_m = 20.0 / 7000.0
    for name, target in ((GLIDE, None), (LOAD_11, 1.1 * G0)):
        h = c.altitude[name]
        rho = US76_ATMOSPHERE(h).density
        cl, cd = at(V, h)
        if target is None:
            r = RE + h
            lift = 0.5 * rho * V**2 * cl * s_m
            np.testing.assert_allclose(lift, MU / r**2 - V**2 / r, rtol=5e-3)
        else:
            np.testing.assert_allclose(0.5 * rho * V**2 * s_m * np.hypot(cl, cd), target, rtol=5e-3)
    plain = corridor(V, 7000.0, 20.0, nominal, US76_ATMOSPHERE, MU, RE, 1.1)
    h = plain.altitude[GLIDE]
    lift = 0.5 * US76_ATMOSPHERE(h).density * V**2 * at(V, h)[0] * s_m
    assert np.abs(lift / (MU / (RE + h) ** 2 - V**2 / (RE + h)) - 1.0).max() > 0.02


def test_hot_wall_and_conducted_flux_raise_the_temperature_boundary():
    """003 eq. (4.3) with 1 − h_w/h_0 at the limit temperature: the boundary density is the cold-wall one
    over (1 − c_p T_max / h_0)² (N = 1/2), h_0 from T∞ at the boundary's own altitude; a conducted flux
    q_c adds to what the wall may re-radiate: density × ((σεT⁴ + q_c)/σεT⁴)²."""
    cold = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (_stag(1800.0),))
    hot_lim = TemperatureLimit(
        "stagnation", 1800.0, 0.9, lambda v: stagnation_heat_flux(1.0, v, 0.35), hot_wall=1.0
    )
    hot = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (hot_lim,))
    key = STAG_1800
    h0 = CP_AIR * US76_ATMOSPHERE(hot.altitude[key]).temperature + 0.5 * V**2
    factor = 1.0 - CP_AIR * 1800.0 / h0
    assert hot.drag[key] == pytest.approx(cold.drag[key] / factor**2, rel=2e-3)
    q_rad = STEFAN_BOLTZMANN * 0.9 * 1800.0**4
    cond = TemperatureLimit(
        "stagnation",
        1800.0,
        0.9,
        lambda v: stagnation_heat_flux(1.0, v, 0.35),
        conducted=lambda v: 0.2 * q_rad,
    )
    wide = corridor(V, 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (cond,))
    assert wide.drag[key] == pytest.approx(cold.drag[key] * 1.2**2)
    # where the wall at the limit is hotter than the recovery enthalpy the limit cannot bind
    slow = corridor(
        np.array([1200.0, 6000.0]), 7000.0, 20.0, _coef, US76_ATMOSPHERE, MU, RE, None, None, (hot_lim,)
    )
    assert np.isinf(slow.drag[key][0]) and np.isfinite(slow.drag[key][1])


def test_conducted_flux_along_the_boundary_is_the_step_response():
    """A wall held at T_max from the top of the speed grid: at constant drag a the time along the boundary
    is (V_max − V)/a and the conducted flux is the semi-infinite step response k ΔT / sqrt(π α t)
    (Carslaw & Jaeger §2.5) while the heat has not reached the back of a thick RCC layer; within 2 %."""
    rcc = material("RCC")
    options = TPSOptions(
        rcc, material("HRSI"), material("aluminium_2024"), cells_per_layer=200, structure=False
    )
    stack = tps_stack(options, rcc, 0.2)
    assert len(stack.layers) == 1
    v = np.linspace(5000.0, 7000.0, 41)
    a = 5.0
    q = conducted_along_boundary(v, np.full_like(v, a), stack, 1800.0, 300.0)
    t = (v[-1] - v) / a
    alpha = rcc.conductivity(300.0) / (rcc.density * rcc.specific_heat(300.0))
    ok = t > 20.0  # past the first steps of the march
    exact = rcc.conductivity(300.0) * 1500.0 / np.sqrt(np.pi * alpha * t[ok])
    np.testing.assert_allclose(q[ok], exact, rtol=0.02)
    assert np.all(np.diff(q[::-1]) < 0)  # decays along the boundary
