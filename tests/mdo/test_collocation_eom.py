"""The collocation dynamics are the simulator's: the equations of :mod:`reentry.trajectory.eom` evaluated
symbolically (``xp=casadi``) equal their numpy evaluation to 1e-10 on random states and controls."""

import casadi as ca
import numpy as np
import pytest

from reentry.planet import EARTH
from reentry.trajectory.dynamics import Planar, SphericalRotating, rhs
from reentry.trajectory.eom import Forces


def random_states(rng, n, planar):
    if planar:
        return np.array([rng.uniform(0, 2e6, n), rng.uniform(1e4, 1.2e5, n), rng.uniform(200, 8000, n),
                         rng.uniform(-0.3, 0.1, n), rng.uniform(500, 9000, n)])  # fmt: skip
    return np.array([
        EARTH.radius + rng.uniform(1e4, 1.2e5, n), rng.uniform(-3, 3, n), rng.uniform(-1.2, 1.2, n),
        rng.uniform(200, 8000, n), rng.uniform(-0.3, 0.1, n), rng.uniform(-3, 3, n), rng.uniform(500, 9e3, n),
    ])  # fmt: skip


@pytest.mark.parametrize(
    "dynamics",
    [
        SphericalRotating.of(EARTH, "j2", True),
        SphericalRotating.of(EARTH, "point_mass", False),
        Planar.of(EARTH),
    ],
    ids=["spherical-j2-rotating", "spherical-point-mass", "planar"],
)
def test_casadi_derivatives_equal_numpy(dynamics):
    rng = np.random.default_rng(19)
    n, k = 200, len(dynamics.state_names)
    y = random_states(rng, n, isinstance(dynamics, Planar))
    f = rng.uniform(0, 30, (5, n)) * np.array([[1], [1], [0.1], [1], [0.01]])
    alpha, bank = rng.uniform(-0.2, 0.8, n), rng.uniform(-1.5, 1.5, n)
    ys, fs, us = ca.SX.sym("y", k), ca.SX.sym("f", 5), ca.SX.sym("u", 2)
    sym = dynamics.derivatives(
        [ys[i] for i in range(k)], Forces(*(fs[i] for i in range(5))), us[0], us[1], ca
    )
    fun = ca.Function("rhs", [ys, fs, us], [ca.vertcat(*sym)])
    got = np.asarray(fun.map(n)(y, f, np.array([alpha, bank])))
    want = rhs(dynamics, y, Forces(*f), alpha, bank)
    # relative to each derivative's magnitude over the sample (a row of zeros: absolute)
    scale = np.maximum(np.abs(want).max(axis=1, keepdims=True), 1e-300)
    np.testing.assert_allclose(got / scale, want / scale, rtol=0.0, atol=1e-10)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10 * float(scale.min()))
