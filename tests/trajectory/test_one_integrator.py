"""One RK4, one stop definition, guidance laws with explicit law state: Monte Carlo without dispersions
is the simulation (to 1e-9 for every law), a batch of one is the single run, and the recorded controls
are those flown (re-flying them reproduces the trajectory)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.guidance import ConstantAttitude, DragTracking, LateralLogic, Schedule, waypoints_000
from reentry.planet import EARTH
from reentry.trajectory import (
    Controls,
    EntryState,
    SimulationOptions,
    StopConditions,
    TableAero,
    VehicleModel,
    simulate,
)
from reentry.trajectory.fast import fast_simulate
from reentry.trajectory.montecarlo import Dispersions, monte_carlo

AERO = TableAero(
    np.array([2.0, 10.0, 30.0]),
    np.radians([0.0, 20.0, 45.0]),
    np.array([[0.0, 0.4, 0.7], [0.0, 0.35, 0.6], [0.0, 0.3, 0.55]]),
    np.array([[0.08, 0.2, 0.6], [0.07, 0.18, 0.55], [0.06, 0.17, 0.5]]),
)
VEH = VehicleModel(7000.0, 20.0, AERO)
INIT = EntryState(120e3, 7500.0, math.radians(-1.5), math.radians(51.6), 0.1, 0.2)
STOP = StopConditions(mach_min=6.0, time_max=1500.0)
STEP = 1.0
#: the step of the identity checks on the reference (Python) path: the same in the two runs compared, so
#: any step checks the identity; 2 s flies the ~1,200 s entry in 600 RK4 steps (0.5 s took 7.4 s a test)
REFERENCE_STEP = 2.0


def _drag_tracking():
    ref_v = np.array([1500.0, 4000.0, 6000.0, 7000.0, 7600.0])
    ref_a = np.array([9.0, 8.0, 6.0, 4.0, 2.0])
    lateral = LateralLogic(INIT.longitude, INIT.latitude, INIT.heading, EARTH.radius, deadband=5e3)
    alpha = Schedule("speed", (3000.0, 8000.0), tuple(np.radians([25.0, 40.0])))
    return DragTracking(VEH, ref_v, ref_a, alpha, lateral, rotation_rate=EARTH.rotation_rate)


LAWS = {
    "constant": ConstantAttitude(math.radians(40.0), math.radians(50.0)),
    "schedule": Schedule(
        "speed",
        (3000.0, 5000.0, 8000.0),
        tuple(np.radians([25.0, 40.0, 40.0])),
        tuple(np.radians([50.0, 60.0, 60.0])),
    ),
    "waypoints_000": waypoints_000(40.0, 45.0),
    "drag_tracking": _drag_tracking(),
}


def _rel(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b)) / np.maximum(np.abs(b), 1e-300)))


@pytest.mark.parametrize("name", list(LAWS))
def test_monte_carlo_without_dispersions_is_the_simulation(name):
    law = LAWS[name]
    step = REFERENCE_STEP
    opt = SimulationOptions(method="RK4", step=step, output_step=step, gravity="j2")
    tr = simulate(VEH, INIT, law, stop=STOP, options=opt, compiled=False)
    mc = monte_carlo(VEH, INIT, law, 3, Dispersions(), stop=STOP, step=step, gravity="j2", compiled=False)
    assert mc.stop_reason == [tr.stop_reason] * 3
    for got, ref in (
        (mc.downrange, tr.downrange[-1]),
        (mc.crossrange, tr.crossrange[-1]),
        (mc.final_time, tr.time[-1]),
        (mc.final_speed, tr.speed[-1]),
        (mc.final_altitude, tr.altitude[-1]),
        (mc.final_latitude, tr.latitude[-1]),
        (mc.final_longitude, tr.longitude[-1]),
    ):
        assert _rel(got, np.full(3, ref)) < 1e-9
    if name == "drag_tracking":
        assert np.ptp(np.sign(tr.bank[tr.bank != 0.0])) == 2.0  # the lateral logic reversed the roll


def test_batch_of_one_is_the_single_simulation():
    law = LAWS["drag_tracking"]
    opt = SimulationOptions(method="RK4", step=REFERENCE_STEP, output_step=REFERENCE_STEP)
    tr = simulate(VEH, INIT, law, stop=STOP, options=opt, compiled=False)
    one = monte_carlo(VEH, INIT, law, 1, Dispersions(), stop=STOP, step=REFERENCE_STEP, compiled=False)
    assert one.stop_reason == [tr.stop_reason]
    assert _rel(one.downrange, [tr.downrange[-1]]) < 1e-9
    assert _rel(one.peak_load_factor, [tr.load_factor[:-1].max()]) < 1e-9


@pytest.mark.parametrize("name", ["constant", "schedule"])
def test_compiled_batch_is_the_compiled_single_run(name):
    law = LAWS[name]
    tr = fast_simulate(VEH, INIT, law, stop=STOP, step=STEP)
    mc = monte_carlo(VEH, INIT, law, 2, Dispersions(), stop=STOP, step=STEP)
    assert mc.stop_reason == [tr.stop_reason] * 2
    assert _rel(mc.downrange, np.full(2, tr.downrange[-1])) < 1e-9
    assert _rel(mc.final_time, np.full(2, tr.time[-1])) < 1e-9


def test_reflying_the_recorded_controls_reproduces_the_trajectory():
    """The bank and α in the result are the ones the integrator held over each step: a law that only
    replays them by time flies the same trajectory (to round-off)."""
    law = LAWS["drag_tracking"]
    opt = SimulationOptions(method="RK4", step=REFERENCE_STEP, output_step=REFERENCE_STEP)
    tr = simulate(VEH, INIT, law, stop=STOP, options=opt, compiled=False)

    def replay(s):
        i = np.searchsorted(tr.time, s.time - 1e-9)
        return Controls(tr.alpha[i], tr.bank[i], tr.throttle[i])

    again = simulate(VEH, INIT, replay, stop=STOP, options=opt)
    assert again.time.size == tr.time.size and again.stop_reason == tr.stop_reason
    for k in ("radius", "longitude", "latitude", "speed", "flight_path_angle", "heading"):
        assert _rel(getattr(again, k), getattr(tr, k)) < 1e-12, k
    np.testing.assert_array_equal(again.bank, tr.bank)
    assert np.any(tr.bank != 0.0)


def test_adaptive_law_state_is_not_advanced_on_trial_stages():
    """DOP853 and RK4 at 0.5 s fly the stateful drag-tracking law to the same place: its latch and roll
    side advance only on accepted steps."""
    law = LAWS["drag_tracking"]
    a = simulate(VEH, INIT, law, stop=STOP)
    b = simulate(VEH, INIT, law, stop=STOP, options=SimulationOptions(method="RK4", step=0.5))
    assert a.stop_reason == b.stop_reason
    assert a.downrange[-1] == pytest.approx(b.downrange[-1], rel=2e-3)


def test_trajectory_records_the_case_atmosphere(tmp_path):
    tr = simulate(VEH, INIT, LAWS["constant"], stop=STOP)
    air = US76_ATMOSPHERE(tr.altitude, clamp=True)
    for name in ("temperature", "pressure", "speed_of_sound", "viscosity", "density"):
        np.testing.assert_allclose(getattr(tr, name), getattr(air, name), rtol=1e-12)
    header = tr.to_csv(tmp_path / "t.csv").read_text().splitlines()[0].split(",")
    assert {"temperature_K", "pressure_Pa", "speed_of_sound_m_s", "viscosity_Pa_s"} <= set(header)
    import xarray as xr

    with xr.open_dataset(tr.to_netcdf(tmp_path / "t.nc"), engine="scipy") as ds:
        np.testing.assert_allclose(ds["viscosity"].values, tr.viscosity)
