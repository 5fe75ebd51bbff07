"""The compiled law kernel (reentry.trajectory.kernels.law_command) against each law's ``command`` on
random flight states and law states: controls and new law state agree to 1e-12 (measured ~1e-16)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.guidance import ConstantAttitude, DragTracking, LateralLogic, Schedule, waypoints_000
from reentry.guidance.laws import DragTrackingState, LateralState
from reentry.planet import EARTH
from reentry.trajectory import ConstantAero, FlightState, TableAero, VehicleModel
from reentry.trajectory.kernels import command, law_state
from reentry.trajectory.packing import aero_pack, pack, system_pack

AERO = TableAero(
    np.array([2.0, 10.0, 30.0]),
    np.radians([0.0, 20.0, 45.0]),
    np.array([[0.0, 0.4, 0.7], [0.0, 0.35, 0.6], [0.0, 0.3, 0.55]]),
    np.array([[0.08, 0.2, 0.6], [0.07, 0.18, 0.55], [0.06, 0.17, 0.5]]),
)
VEH = VehicleModel(7000.0, 20.0, AERO)
N = 400


def _states(seed=5) -> FlightState:
    rng = np.random.default_rng(seed)
    v = rng.uniform(800.0, 8000.0, N)
    h = rng.uniform(20e3, 120e3, N)
    rho = 1.2 * np.exp(-h / 7200.0) * rng.uniform(0.5, 2.0, N)
    return FlightState(
        0.0, EARTH.radius + h, rng.uniform(-0.3, 0.3, N), rng.uniform(-0.3, 0.3, N), v,
        rng.uniform(-0.1, 0.05, N), rng.uniform(-np.pi, np.pi, N), rng.uniform(5e3, 9e3, N), h, rho,
        v / rng.uniform(250.0, 320.0, N), 0.5 * rho * v**2,
    )  # fmt: skip


def _drag_tracking(lateral, alpha_ref=None, vehicle=VEH):
    ref_v = np.array([1500.0, 4000.0, 6000.0, 7000.0, 7600.0])
    ref_a = np.array([9.0, 8.0, 6.0, 4.0, 2.0])
    alpha = alpha_ref or Schedule("speed", (3000.0, 8000.0), tuple(np.radians([25.0, 40.0])))
    return DragTracking(
        vehicle, ref_v, ref_a, alpha, lateral, k_alpha=0.01, rotation_rate=EARTH.rotation_rate
    )


def _lateral(**kw):
    return LateralLogic(0.1, 0.2, math.radians(51.6), EARTH.radius, deadband=20e3, **kw)


LAWS = {
    "constant": ConstantAttitude(0.6, -0.4),
    "schedule speed": Schedule("speed", (3000.0, 5000.0, 8000.0), (0.4, 0.7, 0.7), (0.5, 1.0, 1.0)),
    "schedule altitude": Schedule("altitude", (30e3, 60e3, 90e3), (0.3, 0.5, 0.7)),
    "waypoints_000": waypoints_000(40.0, 30.0),
    "drag tracking, dead-band": _drag_tracking(_lateral(target=10e3)),
    "drag tracking, one side": _drag_tracking(_lateral(max_crossrange=True, side=-1.0)),
    "drag tracking, no lateral": _drag_tracking(
        None, ConstantAttitude(0.7), VehicleModel(7e3, 20.0, ConstantAero(0.5, 0.6))
    ),
}


def _kernel(law, s, w0):
    d = pack(
        system_pack(EARTH.mu, EARTH.radius, 0.0, 0.0, 1.0, 0.0, False),
        (0.0, 1.0, np.zeros(2), np.ones(2)),
        aero_pack(ConstantAero(0.1, 0.1)),
        law.compiled_law(),
    )
    out = np.empty((2, N))
    new = np.empty((3, N))
    for i in range(N):
        w = law_state(d) if w0 is None else np.concatenate([w0[:, i], w0[:, i]])
        out[:, i] = command(
            d, w, s.radius[i], s.longitude[i], s.latitude[i], s.speed[i], s.flight_path_angle[i],
            s.heading[i], s.mass[i], s.altitude[i], s.density[i], s.mach[i],
        )  # fmt: skip
        new[:, i] = w[3:6]
    return out, new


def _rel(a, b):
    a, b = np.broadcast_arrays(np.asarray(a, float), np.asarray(b, float))
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1.0)))


@pytest.mark.parametrize("name", list(LAWS))
def test_compiled_law_is_the_law(name):
    law = LAWS[name]
    s = _states()
    rng = np.random.default_rng(9)
    if isinstance(law, DragTracking):
        tracking = rng.random(N) < 0.5
        side = np.where(rng.random(N) < 0.5, -1.0, 1.0)
        reversals = rng.integers(0, 4, N)
        lateral = LateralState(side, reversals) if law.lateral is not None else None
        state = DragTrackingState(tracking, lateral, ())
        w0 = np.stack([tracking.astype(float), side, reversals.astype(float)])
    else:
        state, w0 = law.initial_law_state(N), None
    c, new_state = law.command(s, state)
    (alpha, bank), new = _kernel(law, s, w0)
    assert _rel(alpha, c.alpha) < 1e-12 and _rel(bank, c.bank) < 1e-12
    if isinstance(law, DragTracking):
        np.testing.assert_array_equal(new[0], new_state.tracking.astype(float))
        assert 0 < new_state.tracking.sum() < N and np.any(np.asarray(c.bank) != 0.0)
        if law.lateral is not None:
            np.testing.assert_array_equal(new[1], new_state.lateral.side)
            np.testing.assert_array_equal(new[2], new_state.lateral.reversals)
        if law.lateral is not None and not law.lateral.max_crossrange:
            assert np.any(new_state.lateral.reversals != reversals)  # reversals are exercised


def test_laws_without_a_compiled_form_say_so():
    with pytest.raises(TypeError, match="deflections"):
        ConstantAttitude(0.5, deflections={"elevon_deg": 1.0}).compiled_law()
    with pytest.raises(TypeError, match="schedule or constant"):
        _drag_tracking(None, lambda s: ConstantAttitude(0.5)(s)).compiled_law()


def test_a_nan_reference_fails_the_compiled_flight_instead_of_hanging():
    """A drag reference of inf (a corridor with no upper limit) made every error estimate NaN, and the
    compiled step-size loop (NaN never compares) spun for ever (the reliability fuzz found it); the flight
    now ends with the step-size failure, as the reference path's does."""
    from reentry.trajectory import EntryState, StopConditions, simulate

    law = _drag_tracking(_lateral())
    import dataclasses

    bad = dataclasses.replace(law, reference_drag=np.full(law.reference_speed.size, np.inf))
    entry = EntryState(120e3, 7600.0, math.radians(-1.5), math.radians(51.6), 0.2, 0.1)
    with pytest.raises(RuntimeError, match="step size"):
        simulate(VEH, entry, bad, stop=StopConditions(time_max=60.0), compiled=True)
    good = simulate(VEH, entry, law, stop=StopConditions(time_max=60.0), compiled=True)
    assert np.isfinite(good.speed).all() and good.time[-1] == pytest.approx(60.0)
