"""The one definition of each equation set: the Dynamics protocol, the namespace style, and the compiled
copy of the right-hand side checked against it on random states and controls."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.planet import EARTH, gravity_spherical
from reentry.trajectory import Dynamics, Forces, Planar, SphericalRotating, dynamics_for
from reentry.trajectory.dynamics import rhs
from reentry.trajectory.fast import _eom, _gravity


def _random_states(n, seed=3):
    rng = np.random.default_rng(seed)
    y = np.stack(
        [
            EARTH.radius + rng.uniform(0.0, 150e3, n),
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-1.3, 1.3, n),
            rng.uniform(200.0, 8000.0, n),
            rng.uniform(-0.5, 0.5, n),
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(1e3, 1e5, n),
        ]
    )
    forces = Forces(*(rng.uniform(-30.0, 30.0, n) for _ in range(4)), rng.uniform(0.0, 50.0, n))
    return y, forces, rng.uniform(-0.5, 1.6, n), rng.uniform(-3.0, 3.0, n)


@pytest.mark.parametrize("gravity", ["point_mass", "j2"])
def test_compiled_rhs_equals_the_one_definition(gravity):
    """fast._eom/_gravity (numba) against SphericalRotating.derivatives on 500 random states, forces,
    α and σ: measured agreement ~1e-16 relative (asserted 1e-10)."""
    dyn = SphericalRotating.of(EARTH, gravity, rotation=True)
    y, f, alpha, bank = _random_states(500)
    ref = rhs(dyn, y, f, alpha, bank)
    got = np.empty_like(ref)
    for i in range(y.shape[1]):
        g_r, g_n = _gravity(y[0, i], y[2, i], dyn.mu, dyn.radius, dyn.j2)
        _eom(
            y[:, i].copy(),
            f.lift[i],
            f.drag[i],
            f.side[i],
            f.thrust[i],
            f.mass_flow[i],
            alpha[i],
            bank[i],
            g_r,
            g_n,
            dyn.omega,
            got[:, i],
        )
    scale = np.maximum(np.abs(ref), 1e-300)
    assert np.max(np.abs(got - ref) / scale) < 1e-10


def test_gravity_of_the_dynamics_is_the_planets():
    y, *_ = _random_states(50)
    for model in ("point_mass", "j2"):
        g_r, g_n = SphericalRotating.of(EARTH, model).gravity(y[0], y[2])
        ref_r, ref_n = gravity_spherical(EARTH, y[0], y[2], model)
        np.testing.assert_allclose(g_r, -ref_r, rtol=1e-14)
        np.testing.assert_allclose(g_n, ref_n, rtol=1e-12, atol=1e-18)


@pytest.mark.parametrize("planar", [False, True])
def test_namespace_style_gives_the_same_on_scalars_with_math(planar):
    """The right-hand side uses only arithmetic and xp.sin/cos/tan: with xp = math on plain floats (as a
    symbolic namespace would be used) it equals the numpy evaluation."""
    dyn = dynamics_for(EARTH, "j2", True, planar)
    assert isinstance(dyn, Dynamics)
    y, f, alpha, bank = _random_states(20, seed=5)
    if planar:
        y = np.stack([y[1] * 1e5, y[0] - EARTH.radius, y[3], y[4], y[6]])
    ref = rhs(dyn, y, f, alpha, bank)
    for i in range(y.shape[1]):
        yi = [float(v) for v in y[:, i]]
        fi = Forces(*(float(getattr(f, k)[i]) for k in ("lift", "drag", "side", "thrust", "mass_flow")))
        got = dyn.derivatives(yi, fi, float(alpha[i]), float(bank[i]), math)
        np.testing.assert_allclose(got, ref[:, i], rtol=1e-13, atol=1e-300)
    assert len(dyn.state_names) == y.shape[0]


def test_accessors():
    sph = SphericalRotating.of(EARTH)
    y = np.array([EARTH.radius + 50e3, 0.1, 0.2, 7000.0, -0.01, 0.5, 1e3])
    assert sph.altitude(y) == pytest.approx(50e3) and sph.speed(y) == 7000.0
    pl = Planar.of(EARTH)
    yp = np.array([1e5, 40e3, 6000.0, -0.02, 900.0])
    assert pl.altitude(yp) == 40e3 and pl.speed(yp) == 6000.0
    r, lon, *_ = pl.spherical(yp)
    assert r == pytest.approx(EARTH.radius + 40e3) and lon == pytest.approx(1e5 / EARTH.radius)
    with pytest.raises(ValueError, match="gravity model"):
        SphericalRotating.of(EARTH, "j4")
