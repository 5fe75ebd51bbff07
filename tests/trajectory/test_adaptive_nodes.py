"""Where the compiled DOP853 path ends its steps (issue 14): the US76 layer boundaries found in the
tabulated atmosphere, the node times extrapolated with the rates' acceleration, the guided entry's
step count, and a NaN state that stays inside the tables (it read ~half a megabyte beyond the pack: a
segmentation fault of the NaN-reference test when run after the other flight tests)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit
from test_compiled_speedups import _guided_entry, _schedule_pack
from test_one_integrator import INIT, LAWS, STOP, VEH

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.planet import EARTH
from reentry.trajectory import kernels as kn
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.fast import _tableau, atmosphere_table, compiled_inputs
from reentry.trajectory.packing import atmosphere_kinks

#: US76 (NOAA/NASA/USAF 1976, Table 4) layer bases [m geopotential] with a change of the temperature
#: gradient, 11 to 84.852 km; geometric z = r0 H / (r0 - H), r0 = 6 356 766 m (its eq. 18)
US76_BASES_GEOPOTENTIAL = (11e3, 20e3, 32e3, 47e3, 51e3, 71e3, 84852.0)
R0 = 6356766.0


def test_atmosphere_kinks_are_the_us76_layer_boundaries():
    """every gradient change of US76 below 86 km, each found on the two 5 m nodes around it, none else"""
    h0, dh, log_rho, sound = atmosphere_table(US76_ATMOSPHERE, 95e3, low=-5e3)
    kinks = atmosphere_kinks(h0, dh, log_rho, sound)
    bases = np.array([R0 * h / (R0 - h) for h in US76_BASES_GEOPOTENTIAL])
    low = kinks[kinks < 90e3]
    near = np.min(np.abs(low[:, None] - bases[None, :]), axis=1)
    assert np.all(near <= dh)  # within a grid step of a base: the nodes either side of it
    assert all(np.sum(np.abs(low - b) <= dh) >= 1 for b in bases)
    assert atmosphere_kinks(h0, dh, log_rho, sound) is kinks  # cached for the same table


def test_a_smooth_table_has_no_kinks():
    h = np.arange(0.0, 50e3 + 1.0, 5.0)
    kinks = atmosphere_kinks(0.0, 5.0, -h / 7000.0 + 1e-9 * h**2, 340.0 - 1e-3 * h + 1e-9 * h**2)
    assert kinks.size == 0


def test_node_time_uses_the_acceleration_since_the_last_call():
    """decelerating from 5500 m/s toward the 5 km/s schedule node: at 10 m/s² the linear time is 50 s;
    a second call 1 s later at 12 m/s² has the acceleration -2 m/s³: 490 = 12 τ + τ², τ ≈ 16.93 s"""
    d = _schedule_pack()
    w = kn.law_state(d)
    y = np.array([EARTH.radius + 60e3, 0.0, 0.0, 5500.0, 0.0, 0.5, 7000.0])
    f = np.zeros(7)
    f[3] = -10.0
    assert kn.node_time_near(0.0, y, f, d, (1.0, 1.0, 1.0), w, 0.0) == pytest.approx(50.0, rel=1e-12)
    y[3], f[3] = 5490.0, -12.0
    w_far = w.copy()
    tau = kn.node_time_near(1.0, y, f, d, (1.0, 1.0, 1.0), w, 0.0)
    assert tau == pytest.approx((-12.0 + math.sqrt(144.0 + 4.0 * 490.0)) / 2.0, rel=1e-12)
    assert w[kn.W_NODE_SKIP] == math.inf
    # with a lead of 45 s (linearly 540 m/s) the 5 km/s node is passed over and the next one counts; the
    # time of the one passed over is kept (for a short step onto it)
    far = kn.node_time_near(1.0, y, f, d, (1.0, 1.0, 1.0), w_far, 45.0)
    assert far > tau and w_far[kn.W_NODE_SKIP] == pytest.approx(tau, rel=1e-12)


def test_a_nan_state_stays_inside_the_tables():
    """int(NaN) is the most negative integer: the atmosphere's index must not be taken from it"""
    dyn = SphericalRotating.of(EARTH, "j2", rotation=True)
    _, d, _ = compiled_inputs(VEH, INIT, LAWS["drag_tracking"], EARTH, US76_ATMOSPHERE, STOP, dyn)
    air = njit(boundscheck=True, error_model="numpy")(kn.air.py_func)
    rho, a = air(math.nan, d)
    assert math.isnan(rho) and math.isnan(a)
    node_time = njit(boundscheck=True, error_model="numpy")(kn.node_time_near.py_func)
    y = np.full(7, math.nan)
    node_time(0.0, y, np.ones(7), d, (1.0, 1.0, 1.0), kn.law_state(d), 0.0)  # no IndexError


def test_guided_entry_steps_and_rejections():
    """003 guided entry at rtol 1e-9: 529 accepted + 120 rejected steps, 9,258 RHS calls before the
    nodes passed over, the quadratic node times, the atmosphere's kinks and the end of tracking were
    handled; measured 387 + 32, 6,066"""
    fi, y0, d, limits = _guided_entry()
    o = fi.options
    from reentry.trajectory.adaptive import fly, step_profile

    acc, rej, _ = step_profile(y0, d, limits, fi.stop.time_max, o.rtol, o.atol)
    assert acc < 450 and rej < 0.15 * acc
    run = fly(y0, fi.stop.time_max, o.output_step, o.rtol, o.atol, d, (1.0, 1.0, 1.0), limits, _tableau())
    assert run[3] == 1 and run[4] < 7000
