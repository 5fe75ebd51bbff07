"""The edge state of the transition Reynolds number (:func:`reentry.thermal.heating.transition_length`):
003 §4(a)'s oblique-shock state and the blunt-body (normal-shock entropy) state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.aero import gas
from reentry.atmosphere import US76_ATMOSPHERE
from reentry.atmosphere.base import sutherland_viscosity
from reentry.constants import AIR_GAS_CONSTANT
from reentry.errors import ParameterError
from reentry.thermal.heating import transition_length

NSE = "normal_shock_entropy"
G = 1.4


def _air(altitude):
    s = US76_ATMOSPHERE(np.array([altitude]))
    return float(s.density[0]), float(s.temperature[0])


def test_normal_shock_entropy_edge_against_the_total_pressure_ratio_form():
    """At a state of the 003 lower surface (1976 m/s, 37.6 km, 20°): the edge from the normal shock's
    total-pressure ratio p0'/p0 (the textbook form, not the Rayleigh pitot formula the code uses) times
    the isentropic p0/p∞, expanded to the oblique shock's surface pressure."""
    rho, t = _air(37.6e3)
    v, phi = 1976.0, math.radians(20.0)
    m = v / math.sqrt(G * AIR_GAS_CONSTANT * t)
    beta = float(gas.oblique_shock_angle(m, phi, G))
    p_surface = 1.0 + 2.0 * G / (G + 1.0) * (m**2 * math.sin(beta) ** 2 - 1.0)  # / p∞
    loss = ((G + 1.0) * m**2 / ((G - 1.0) * m**2 + 2.0)) ** (G / (G - 1.0)) * (
        (G + 1.0) / (2.0 * G * m**2 - (G - 1.0))
    ) ** (1.0 / (G - 1.0))
    p0 = (1.0 + 0.5 * (G - 1.0) * m**2) ** (G / (G - 1.0))  # / p∞
    cp = G / (G - 1.0) * AIR_GAS_CONSTANT
    total = t + 0.5 * v**2 / cp
    te = total * (p_surface / (loss * p0)) ** ((G - 1.0) / G)
    ve = math.sqrt(2.0 * cp * (total - te))
    rho_e = rho * p_surface * t / te
    expected = 1e6 * float(sutherland_viscosity(te)) / (rho_e * ve)
    assert transition_length(rho, v, t, phi, edge=NSE) == pytest.approx(expected, rel=1e-9)
    # hotter (1368 K against 640 K), slower, thinner: a unit Reynolds number 4-5 times lower
    ratio = transition_length(rho, v, t, phi, edge=NSE) / transition_length(rho, v, t, phi)
    assert 4.0 < ratio < 5.5


def test_the_two_edges_agree_behind_a_normal_shock():
    """Where the shock stands normal (detached, 90°) the normal shock's own state is the isentropic
    expansion of its total pressure to its static pressure: the two edges are one state."""
    for altitude, v in ((40e3, 2000.0), (60e3, 5000.0), (75e3, 7000.0)):
        rho, t = _air(altitude)
        nse = transition_length(rho, v, t, 0.5 * math.pi, edge=NSE)
        assert nse == pytest.approx(transition_length(rho, v, t, 0.5 * math.pi), rel=1e-9)


def test_normal_shock_entropy_delays_transition_on_attached_surfaces():
    """The edge behind the normal shock has more entropy than the oblique shock's at the same pressure:
    a lower unit Reynolds number, a longer laminar run, at every attached inclination and Mach number."""
    rho, t = _air(50e3)
    speed = np.linspace(1500.0, 7500.0, 13)[:, None]
    angle = np.radians(np.linspace(5.0, 35.0, 7))[None, :]
    ratio = transition_length(rho, speed, t, angle, edge=NSE) / transition_length(rho, speed, t, angle)
    assert np.all(ratio > 1.0)
    # Re_tr scales both linearly
    assert transition_length(rho, 3000.0, t, 0.4, 2e6, edge=NSE) == pytest.approx(
        2.0 * transition_length(rho, 3000.0, t, 0.4, 1e6, edge=NSE)
    )


def test_an_unknown_edge_is_refused_by_name():
    with pytest.raises(ParameterError, match="transition_edge"):
        transition_length(1e-3, 3000.0, 250.0, 0.4, edge="wall")
