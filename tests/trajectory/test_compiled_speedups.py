"""The reworked hot loops of the compiled path (issue 14): the RK4 flight equals, bit for bit, a plain
loop over the shared RK4 step with the original equations (thrust terms, gravity's own sin/cos,
unhinted table lookups, air data found afresh); the borrowed views write through to their arrays; the
node-limited DOP853 steps cut the rejected steps of the guided entry and end where a table node lies."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from numba import njit
from test_one_integrator import INIT, LAWS, STOP, VEH

from reentry.guidance import Schedule
from reentry.planet import EARTH
from reentry.trajectory import StopConditions, TableAero, VehicleModel
from reentry.trajectory import kernels as kn
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.events import stop_values as _stop_values_py
from reentry.trajectory.fast import _fly_one, _tableau, compiled_inputs
from reentry.trajectory.integrate import rk4_step_for

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"


@njit(cache=False)
def _write_through(a):
    b = kn.borrowed(a)
    b[1] = 5.0
    return b.sum(), b.shape[0]


def test_borrowed_view_is_the_array():
    a = np.arange(4.0)
    total, n = _write_through(a)
    assert a[1] == 5.0 and total == 0.0 + 5.0 + 2.0 + 3.0 and n == 4


@njit(cache=False, error_model="numpy")
def _plain_stage(t, y, args, out):
    """the RK4 stage as written before the rework: fresh air data and lookups, the powered equations"""
    d, _w, fac, alpha, bank = args
    r, _, lat, v, _, _, m, h, _, _ = kn.air_data(y, d, fac)
    rho, a = kn.air(h, d)
    rho, mach = rho * fac[0], v / a
    qs_m = 0.5 * rho * v * v * d[kn.S_REF] / m
    cl, cd = kn.bilinear2(mach, alpha, d, int(d[kn.AERO_AT]), int(d[kn.AERO_NM]), int(d[kn.AERO_NA]))
    g_r, g_n = kn.gravity(r, lat, d[kn.MU], d[kn.RADIUS], d[kn.J2])
    lift, drag, side = fac[1] * cl * qs_m, fac[2] * cd * qs_m, d[kn.CS] * qs_m
    kn.spherical_eom(y, lift, drag, side, 0.0, 0.0, alpha, bank, g_r, g_n, d[kn.OMEGA], out)


stop_values = njit(cache=False, error_model="numpy")(_stop_values_py)
_plain_step = njit(cache=False, error_model="numpy")(rk4_step_for(_plain_stage))


@njit(cache=False, error_model="numpy")
def _plain_flight(y0, dt, t_max, d, limits, fac):
    """end time, state and stop code of the RK4 flight (law once per step at its start, held)"""
    n = y0.size
    y, y_new = y0.copy(), np.empty(n)
    k = (np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n))
    w = kn.law_state(d)
    t, code = 0.0, 0
    while t < t_max - 1e-12:
        h = min(dt, t_max - t)
        r, lon, lat, v, gam, psi, m, alt, rho, mach = kn.air_data(y, d, fac)
        alpha, bank = kn.law_command(d, w, r, lon, lat, v, gam, psi, m, alt, rho, mach)
        w[0], w[1], w[2] = w[3], w[4], w[5]
        _plain_stage(t, y, (d, w, fac, alpha, bank), k[0])
        _plain_step(t, y, h, (d, w, fac, alpha, bank), k, y_new)
        _, _, _, v0, _, _, _, h0, _, m0 = kn.air_data(y, d, fac)
        _, _, _, v1, _, _, _, h1, _, m1 = kn.air_data(y_new, d, fac)
        g_old = stop_values(h0, v0, m0, limits[0], limits[1], limits[2], limits[3])
        g_new = stop_values(h1, v1, m1, limits[0], limits[1], limits[2], limits[3])
        for j in range(4):
            if g_old[j] > 0.0 and g_new[j] <= 0.0:
                frac = g_old[j] / (g_old[j] - g_new[j])
                y = y + frac * (y_new - y)
                t, code = t + frac * h, j + 1
                break
        if code:
            break
        t += h
        y[:] = y_new
    return t, y, code


@pytest.mark.parametrize("name", ["schedule", "drag_tracking"])
def test_rk4_flight_is_bit_identical_to_the_plain_loop(name):
    dyn = SphericalRotating.of(EARTH, "j2", rotation=True)
    y0, d, limits = compiled_inputs(VEH, INIT, LAWS[name], EARTH, _us76(), STOP, dyn)
    fac = (1.1, 0.95, 1.05)
    t, y, code = _plain_flight(y0, 1.0, STOP.time_max, d, limits, fac)
    *_, t_fast, y_fast, code_fast, _, _, _ = _fly_one(
        y0, 1.0, STOP.time_max, 1.0, d, limits, fac, 0.0, -1.0, False
    )
    assert code_fast == code != 0
    assert t_fast == t
    np.testing.assert_array_equal(y_fast, y)


def _us76():
    from reentry.atmosphere import US76_ATMOSPHERE

    return US76_ATMOSPHERE


def _schedule_pack():
    aero = TableAero(
        np.array([2.0, 10.0, 30.0]),
        np.radians([0.0, 20.0, 45.0]),
        np.array([[0.0, 0.4, 0.7], [0.0, 0.35, 0.6], [0.0, 0.3, 0.55]]),
        np.array([[0.08, 0.2, 0.6], [0.07, 0.18, 0.55], [0.06, 0.17, 0.5]]),
    )
    law = Schedule("speed", (1000.0, 3000.0, 5000.0, 8000.0), tuple(np.radians([15.0, 25.0, 40.0, 40.0])))
    dyn = SphericalRotating.of(EARTH, "point_mass", rotation=False)
    veh = VehicleModel(7000.0, 20.0, aero)
    return compiled_inputs(veh, INIT, law, EARTH, _us76(), StopConditions(), dyn)[1]


def test_node_time_is_the_extrapolated_time_to_the_next_node():
    """speed schedule nodes (1, 3, 5, 8 km/s), Mach nodes (2, 10, 30), α nodes (0, 20, 45 deg)"""
    d = _schedule_pack()
    r = EARTH.radius + 60e3
    a = kn.air(60e3, d)[1]
    y = np.array([r, 0.0, 0.0, 5500.0, 0.0, 0.5, 7000.0])
    f = np.zeros(7)
    f[3] = -10.0  # level flight, decelerating: the 5 km/s node in 50 s (Mach 10 lies further off)
    assert 5500.0 / a > 10.0 + 500.0 / a
    assert kn.node_time(y, f, d, (1.0, 1.0, 1.0)) == pytest.approx(50.0, rel=1e-12)
    # accelerating: Mach 30 lies beyond 8 km/s (near 27 at 60 km), so the 8 km/s node in 250 s
    f[3] = 10.0
    assert kn.node_time(y, f, d, (1.0, 1.0, 1.0)) == pytest.approx(250.0, rel=1e-12)
    # between 3 and 5 km/s α_ref runs from 25 to 40 deg: at 3.5 km/s it crosses 20 deg? no, it rises to
    # 40 deg; decelerating it falls toward 25 deg and reaches the 3 km/s node first (α node 20 deg lies
    # below 25 deg), unless Mach 10 comes first: at 60 km a ~ 315 m/s, Mach 10 at ~3.15 km/s
    y[3], f[3] = 3500.0, -10.0
    v10 = 10.0 * a
    assert kn.node_time(y, f, d, (1.0, 1.0, 1.0)) == pytest.approx((3500.0 - v10) / 10.0, rel=1e-9)
    f[3] = 0.0
    assert kn.node_time(y, f, d, (1.0, 1.0, 1.0)) == math.inf


def _guided_entry():
    from reentry.cases.flight import flight_setup
    from reentry.config import load_case

    name = "entry_003_guided.toml"
    _, _, fi = flight_setup(load_case(CASES / name), CASES, name)
    dyn = SphericalRotating.of(fi.planet, fi.options.gravity, fi.options.rotation)
    y0, d, limits = compiled_inputs(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, dyn)
    return fi, y0, d, limits


def test_guided_entry_steps_end_on_the_drag_reference_nodes():
    """003 guided entry at rtol 1e-9: before the node-limited steps 656 accepted + 583 rejected (430 of
    them across a node of the 120-node drag reference), 16,676 RHS calls; now ~620 + ~140"""
    fi, y0, d, limits = _guided_entry()
    o = fi.options
    from reentry.trajectory.adaptive import step_profile

    acc, rej, speeds = step_profile(y0, d, limits, fi.stop.time_max, o.rtol, o.atol)
    assert rej < 0.3 * acc
    lo = int(d[kn.LAW_AT])
    n, nr = int(d[lo + kn.L_NP]), int(d[lo + kn.L_NR])
    ref = lo + kn.L_DATA + 3 * n
    nodes = d[ref : ref + nr]
    inside = nodes[(nodes > speeds.min()) & (nodes < speeds.max())]
    near = np.min(np.abs(speeds[:, None] - inside[None, :]), axis=0)
    # a step ends near most reference nodes crossed (their spacing is 51 m/s, a step's ΔV up to ~50 m/s;
    # measured: median 0.013 m/s, 93 % within 0.5 m/s; the extrapolation from the step's start is linear)
    assert np.median(near) < 0.05 and np.mean(near < 0.5) > 0.85
    from reentry.trajectory.adaptive import fly

    run = fly(y0, fi.stop.time_max, o.output_step, o.rtol, o.atol, d, (1.0, 1.0, 1.0), limits, _tableau())
    assert run[3] == 1 and run[4] < 12_000
