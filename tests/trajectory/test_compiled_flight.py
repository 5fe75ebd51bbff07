"""The compiled path of simulate() and Monte Carlo against the reference path: every example case that
flies agrees to 1e-6 in final state (measured 7e-9 to 3e-7: the tabulated atmosphere); with the
reference flying the compiled path's own atmosphere table the two agree to round-off (RK4) or to the
integration tolerance (DOP853), controls as flown included; Monte Carlo on the compiled path for every
law equals the numpy lockstep and is the same whatever the thread count."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numba
import numpy as np
import pytest
from test_one_integrator import INIT, LAWS, STOP, VEH

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.planet import EARTH
from reentry.trajectory import Controls, SimulationOptions, simulate
from reentry.trajectory.dynamics import dynamics_for
from reentry.trajectory.fast import TABLE_TOLERANCE, atmosphere_table, compiled_simulate, table_error
from reentry.trajectory.montecarlo import Dispersions, monte_carlo

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"
STATE = ("radius", "longitude", "latitude", "speed", "flight_path_angle", "heading", "mass")
#: reference runs cut short where the full flight takes seconds on the reference path (the cut keeps the
#: pull-out, the capture latch and the tracking phase of the guided entry)
TIME_MAX = {"entry_003_guided.toml": 1200.0}


def _final_rel(a, b) -> float:
    return max(abs(getattr(a, k)[-1] - getattr(b, k)[-1]) / max(abs(getattr(b, k)[-1]), 1.0) for k in STATE)


def _flying_cases() -> list[str]:
    """The example cases with a vehicle, its mass and a mission (demo.toml is the profile job's: none)."""
    from reentry.config import load_case

    out = []
    for p in sorted(CASES.glob("*.toml")):
        c = load_case(p)
        if c.mission is not None and c.vehicle is not None and c.vehicle.mass_kg is not None:
            out.append(p.name)
    return out


def test_the_flying_cases_are_the_flight_examples():
    assert len(_flying_cases()) >= 7 and "entry_003_guided.toml" in _flying_cases()


@pytest.mark.parametrize("name", _flying_cases())
def test_every_example_case_flies_the_same_on_both_paths(name):
    from reentry.cases.flight import flight_setup
    from reentry.config import load_case

    case = load_case(CASES / name)
    _, _, fi = flight_setup(case, CASES, name)
    stop = fi.stop
    if name in TIME_MAX:
        stop = dataclasses.replace(stop, time_max=TIME_MAX[name])
    args = (fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, stop, fi.options, fi.heating)
    fast = simulate(*args, compiled=True)
    ref = simulate(*args, compiled=False)
    assert fast.stop_reason == ref.stop_reason
    assert fast.time[-1] == pytest.approx(ref.time[-1], rel=1e-6)
    assert _final_rel(fast, ref) < 1e-6


def test_us76_table_error_is_within_the_tolerance():
    """5 m grid: ~1e-8 between the layer boundaries, up to ~2e-5 within 5 m of one; exact above 86 km,
    where US76 itself interpolates on a 5 m grid that this one contains."""
    table = atmosphere_table(US76_ATMOSPHERE, 200e3, low=-5e3)
    rho_err, a_err = table_error(US76_ATMOSPHERE, table)
    assert rho_err < TABLE_TOLERANCE and a_err < TABLE_TOLERANCE
    h0, dh, log_rho, _ = table
    mid = h0 + dh * (np.arange(log_rho.size - 1) + 0.5)
    exact = US76_ATMOSPHERE(mid).density
    rel = np.abs(np.exp(0.5 * (log_rho[:-1] + log_rho[1:])) / exact - 1.0)
    assert np.median(rel) < 1e-7 and np.max(rel[mid > 86.1e3]) < 1e-12


@dataclasses.dataclass(frozen=True)
class _Tabled:
    """US76 with the density and speed of sound of the compiled path's table, interpolated as it does"""

    table: tuple
    altitude_range = (-5000.0, 1_000_000.0)

    def __call__(self, h, clamp=False):
        h0, dh, log_rho, sound = self.table
        x = np.clip((np.asarray(h, float) - h0) / dh, 0.0, log_rho.size - 1.0)
        i = np.minimum(x.astype(int), log_rho.size - 2)
        f = x - i
        rho = np.exp(log_rho[i] + f * (log_rho[i + 1] - log_rho[i]))
        a = sound[i] + f * (sound[i + 1] - sound[i])
        return dataclasses.replace(US76_ATMOSPHERE(h, clamp=True), density=rho, speed_of_sound=a)


@pytest.fixture(scope="module")
def tabled():
    return _Tabled(atmosphere_table(US76_ATMOSPHERE, INIT.altitude + 1.0 + 10e3, low=-5e3))


@pytest.mark.parametrize("method", ["RK4", "DOP853"])
def test_on_one_table_the_paths_agree(tabled, method):
    """drag tracking with roll reversals: states and the controls as flown, both integrators. RK4 to
    round-off (measured ~1e-11 after 1200 steps); DOP853 to 1e-5 (measured 8e-7 in longitude, 1e-8 in
    radius, with rtol 1e-9: the step sizes follow the error estimate, which round-off moves, and with
    them the step ends where the roll reversals latch)."""
    opt = SimulationOptions(method=method, step=1.0)
    dyn = dynamics_for(EARTH, opt.gravity, opt.rotation)
    law = LAWS["drag_tracking"]
    fast = compiled_simulate(VEH, INIT, law, EARTH, tabled, STOP, opt, dyn, tables=tabled.table)
    ref = simulate(VEH, INIT, law, atmosphere=tabled, stop=STOP, options=opt, compiled=False)
    assert fast.time.size == ref.time.size and fast.stop_reason == ref.stop_reason
    tol = 1e-9 if method == "RK4" else 1e-5
    for k in (*STATE, "alpha", "bank"):
        assert _rel(getattr(fast, k), getattr(ref, k)) < tol, k
    assert np.ptp(np.sign(fast.bank[fast.bank != 0.0])) == 2.0  # the roll was reversed


def test_recorded_controls_are_those_flown_on_the_compiled_path(tabled):
    """RK4: re-flying the compiled path's recorded (α, σ) by time reproduces its trajectory"""
    opt = SimulationOptions(method="RK4", step=1.0, output_step=1.0)
    dyn = dynamics_for(EARTH, opt.gravity, opt.rotation)
    tr = compiled_simulate(
        VEH, INIT, LAWS["drag_tracking"], EARTH, tabled, STOP, opt, dyn, tables=tabled.table
    )

    def replay(s):
        i = np.searchsorted(tr.time, s.time - 1e-9)
        return Controls(tr.alpha[i], tr.bank[i], tr.throttle[i])

    again = simulate(VEH, INIT, replay, atmosphere=tabled, stop=STOP, options=opt)
    assert again.time.size == tr.time.size
    for k in STATE[:6]:
        assert _rel(getattr(again, k), getattr(tr, k)) < 1e-11, k


def _rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1.0)))


DISP = Dispersions(
    speed=5.0, flight_path_angle=math.radians(0.05), mass=0.02, lift=0.05, drag=0.05, density=0.1
)


@pytest.mark.parametrize("name", list(LAWS))
def test_compiled_monte_carlo_of_every_law_equals_the_numpy_lockstep(name):
    kw = {"seed": 3, "stop": STOP, "step": 2.0}  # both paths at one step: any step checks the identity
    a = monte_carlo(VEH, INIT, LAWS[name], 24, DISP, **kw)
    b = monte_carlo(VEH, INIT, LAWS[name], 24, DISP, compiled=False, **kw)
    assert a.stop_reason == b.stop_reason
    for k in ("peak_load_factor", "peak_dynamic_pressure", "downrange", "crossrange", "final_time"):
        np.testing.assert_allclose(getattr(a, k), getattr(b, k), rtol=1e-5, err_msg=k)


def test_compiled_monte_carlo_is_the_same_whatever_the_thread_count():
    law = LAWS["drag_tracking"]
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = monte_carlo(VEH, INIT, law, 64, DISP, seed=11, stop=STOP)
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        two = monte_carlo(VEH, INIT, law, 64, DISP, seed=11, stop=STOP)
    finally:
        numba.set_num_threads(before)
    for k in ("peak_load_factor", "downrange", "crossrange", "final_time", "final_speed"):
        np.testing.assert_array_equal(getattr(one, k), getattr(two, k))
    assert one.stop_reason == two.stop_reason
