from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.guidance import ConstantAttitude
from reentry.planet import EARTH
from reentry.thermal import SuttonGraves
from reentry.trajectory import (
    ConstantAero,
    Controls,
    EntryState,
    Propulsion,
    SimulationOptions,
    StopConditions,
    TableAero,
    VehicleModel,
    simulate,
)
from reentry.trajectory.montecarlo import Dispersions, monte_carlo

VEH = VehicleModel(7000.0, 20.0, ConstantAero(0.5, 0.6))
INIT = EntryState(120e3, 7500.0, math.radians(-1.5), math.radians(45.0), 0.0, 0.0)
LAW = ConstantAttitude(math.radians(40.0), math.radians(60.0))


def test_rk4_and_dop853_agree_and_report_the_stop():
    stop = StopConditions(mach_min=2.0)
    a = simulate(VEH, INIT, LAW, stop=stop)
    b = simulate(VEH, INIT, LAW, stop=stop, options=SimulationOptions(method="RK4", step=0.5))
    assert a.stop_reason == b.stop_reason == "Mach threshold"
    assert a.mach[-1] == pytest.approx(2.0, abs=1e-6)
    assert b.summary()["peak_load_factor_g"] == pytest.approx(a.summary()["peak_load_factor_g"], rel=1e-4)
    assert b.downrange[-1] == pytest.approx(a.downrange[-1], rel=1e-4)
    assert a.crossrange[-1] < 0  # bank right: crossrange to the right is negative (positive is left)


def test_rotation_changes_the_trajectory():
    stop = StopConditions(mach_min=2.0)
    spin = simulate(VEH, INIT, LAW, stop=stop)
    still = simulate(VEH, INIT, LAW, stop=stop, options=SimulationOptions(rotation=False))
    assert abs(spin.downrange[-1] - still.downrange[-1]) > 10e3


@pytest.mark.parametrize(
    ("stop", "init", "reason"),
    [
        (StopConditions(speed_min=5000.0), INIT, "speed threshold"),
        (StopConditions(altitude_min=60e3), INIT, "altitude floor"),
        (StopConditions(time_max=100.0), INIT, "time limit"),
        (StopConditions(), EntryState(120e3, 7500.0, math.radians(0.5), 0.0, 0.0, 0.0), "skip-out"),
        (
            StopConditions(user=(("below 80 km", lambda t, y: y[0] - EARTH.radius - 80e3),)),
            INIT,
            "below 80 km",
        ),
    ],
)
def test_stop_reasons(stop, init, reason):
    law = ConstantAttitude(math.radians(40.0), 0.0 if reason == "skip-out" else math.radians(60.0))
    tr = simulate(VEH, init, law, stop=stop)
    assert tr.stop_reason == reason


def test_heating_and_derived_quantities(tmp_path):
    tr = simulate(VEH, INIT, LAW, stop=StopConditions(mach_min=3.0), heating=SuttonGraves(0.35))
    q = SuttonGraves(0.35).k * np.sqrt(tr.density / 0.35) * tr.speed**3
    np.testing.assert_allclose(tr.heat_flux, q, rtol=1e-12)
    np.testing.assert_allclose(tr.dynamic_pressure, 0.5 * tr.density * tr.speed**2, rtol=1e-12)
    np.testing.assert_allclose(tr.lift_to_drag, 0.5 / 0.6, rtol=1e-9)
    n_total = np.hypot(tr.load_factor_normal, tr.load_factor_axial)
    np.testing.assert_allclose(n_total, tr.load_factor, rtol=1e-9)
    s = tr.summary()
    for key in (
        "stop_reason",
        "flight_time_s",
        "peak_load_factor_g",
        "peak_dynamic_pressure_Pa",
        "peak_heat_flux_W_m2",
        "downrange_m",
        "crossrange_m",
        "final_altitude_m",
        "final_speed_m_s",
    ):
        assert key in s
    nc = tr.to_netcdf(tmp_path / "t.nc")
    import xarray as xr

    with xr.open_dataset(nc, engine="scipy") as ds:
        np.testing.assert_allclose(ds["altitude"].values, tr.altitude)
        assert ds.attrs["stop_reason"] == "Mach threshold"
    csv = tr.to_csv(tmp_path / "t.csv")
    assert csv.read_text().splitlines()[0].startswith("time_s,radius_m,longitude_rad")


def test_table_aero_and_thrust_burn_mass():
    aero = TableAero(
        np.array([2.0, 10.0]),
        np.radians([0.0, 40.0]),
        np.array([[0.0, 0.6], [0.0, 0.5]]),
        np.array([[0.05, 0.5], [0.05, 0.4]]),
    )
    cl, cd, _ = aero(np.array([6.0]), np.array([math.radians(20.0)]), {})
    assert cl[0] == pytest.approx(0.5 * (0.3 + 0.25)) and cd[0] == pytest.approx(0.5 * (0.275 + 0.225))
    prop = Propulsion(
        np.array([0.0, 10.0]), np.array([0.0, 100e3]), np.full((2, 2), 50e3), np.full((2, 2), 300.0)
    )
    veh = VehicleModel(5000.0, 10.0, ConstantAero(0.0, 0.0), prop)
    tr = simulate(
        veh,
        EntryState(10e3, 300.0, math.radians(30.0), 0.0, 0.0, 0.0),
        lambda s: Controls(0.0, 0.0, 1.0),
        stop=StopConditions(time_max=20.0, skip_out_altitude=1e6),
    )
    assert tr.mass[-1] == pytest.approx(5000.0 - 20.0 * 50e3 / (9.80665 * 300.0), rel=1e-6)
    assert tr.speed[-1] > 300.0


def test_planar_mode_is_two_dimensional():
    tr = simulate(
        VEH,
        INIT,
        ConstantAttitude(math.radians(40.0)),
        EARTH.non_rotating(),
        stop=StopConditions(mach_min=3.0),
        options=SimulationOptions(planar=True, rotation=False),
    )
    assert np.all(tr.crossrange == 0.0) and tr.downrange[-1] > 1e6


def test_bad_inputs():
    with pytest.raises(ValueError, match="DOP853 or RK4"):
        simulate(VEH, INIT, LAW, options=SimulationOptions(method="Euler"))
    with pytest.raises(ValueError, match="mass must be positive"):
        VehicleModel(-1.0, 1.0, ConstantAero(0.1, 0.1))


def test_monte_carlo_reproduces_the_single_run_and_is_seeded():
    stop = StopConditions(mach_min=2.0)
    nominal = simulate(VEH, INIT, LAW, stop=stop)
    zero = monte_carlo(VEH, INIT, LAW, 3, Dispersions(), seed=1, stop=stop)
    np.testing.assert_allclose(zero.peak_load_factor, nominal.summary()["peak_load_factor_g"], rtol=1e-4)
    np.testing.assert_allclose(zero.downrange, nominal.downrange[-1], rtol=1e-4)
    disp = Dispersions(speed=5.0, flight_path_angle=math.radians(0.05), mass=0.02, drag=0.05, density=0.1)
    a = monte_carlo(VEH, INIT, LAW, 200, disp, seed=7, stop=stop, heating=SuttonGraves(0.5))
    b = monte_carlo(VEH, INIT, LAW, 200, disp, seed=7, stop=stop, heating=SuttonGraves(0.5))
    np.testing.assert_array_equal(a.downrange, b.downrange)
    stats = a.statistics()
    assert stats["downrange_m"]["std"] > 1e3 and stats["stop_reasons"] == {"Mach threshold": 200}
    assert stats["peak_heat_flux_W_m2"]["p01"] < stats["peak_heat_flux_W_m2"]["p99"]
    with pytest.raises(ValueError, match="at least 1"):
        monte_carlo(VEH, INIT, LAW, 0, disp)


def test_us76_atmosphere_is_the_default():
    tr = simulate(VEH, INIT, LAW, stop=StopConditions(time_max=10.0))
    np.testing.assert_allclose(tr.density, US76_ATMOSPHERE(tr.altitude).density, rtol=1e-9)
