"""Sutton–Graves stagnation heating against the Stardust capsule entry (NASA/TP-2006-213486, Tables 19–20,
the report's TRAJ case; data file ``data/nasa_tp2006_213486/stardust.toml`` with its provenance).

- At the report's peak-convective-heating point (57.8 km, 9,075 m/s, R_n 0.229 m) Sutton–Graves with the
  US 1976 density gives 5.48 MW/m² against 6.054 MW/m² (−9.5 %; issue 7 asks for 10 %); 003 eq. (4.3)'s
  constant 1.83e-4 cold wall gives 5.76 MW/m² (−4.9 %). The US 1976 density is the report's to 1 % (its
  peak dynamic pressure point), so the difference is the correlation's, not the atmosphere's.
- Flying the capsule ballistically from the Table 19 entry state (non-rotating Earth, atmosphere-relative
  state, constant β = 52.6 kg/m²): peak deceleration 339 m/s² at 55.3 km (report 315.7 at 55.6 km),
  Sutton–Graves heat load 192 MJ/m² (+5 % on the report's 182.9 convective), peak flux 6.66 MW/m² (+10 %),
  reached higher and faster (63 km, 10.8 km/s) than the report's — its convective method falls off more
  at the highest speeds. Tolerances: 10 % for the heating correlation (the issue's), 10 % on the peak
  deceleration and load (our constant C_D against the report's C_D(M)), 15 % on the flown peak flux.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.planet import EARTH
from reentry.thermal.heating import stagnation_heat_flux
from reentry.thermal.stagnation import SuttonGraves
from reentry.trajectory import (
    ConstantAero,
    Controls,
    EntryState,
    SimulationOptions,
    StopConditions,
    VehicleModel,
    simulate,
)

DATA = tomllib.loads((Path(__file__).parent / "data" / "nasa_tp2006_213486" / "stardust.toml").read_text())
T19, T20 = DATA["table19"], DATA["table20"]


class _Point:
    def __init__(self, altitude, speed):
        self.density = US76_ATMOSPHERE(altitude).density
        self.speed = speed


def test_sutton_graves_at_the_peak_heating_point_tp2006_213486_table_20():
    peak = T20["peak_convective_heat_flux"]
    point = _Point(peak["altitude_m"], peak["velocity_m_s"])
    q = float(SuttonGraves(T19["nose_radius_m"])(point))
    assert q == pytest.approx(peak["value_W_m2"], rel=0.10)
    q_003 = float(stagnation_heat_flux(point.density, point.speed, T19["nose_radius_m"]))
    assert q_003 == pytest.approx(peak["value_W_m2"], rel=0.06)
    # the density is the report's: its peak dynamic pressure point within 2 %
    qd = T20["peak_dynamic_pressure"]
    rho = US76_ATMOSPHERE(qd["altitude_m"]).density
    assert 0.5 * rho * qd["velocity_m_s"] ** 2 == pytest.approx(qd["value_Pa"], rel=0.02)


def test_flown_ballistic_entry_tp2006_213486_tables_19_20():
    m, s = T19["mass_kg"], T19["reference_area_m2"]
    cd = m / (T19["ballistic_coefficient_kg_m2"] * s)
    init = EntryState(
        T19["entry_altitude_m"],
        T19["relative_velocity_m_s"],
        math.radians(T19["relative_flight_path_angle_deg"]),
        math.radians(90.0),
        0.0,
        0.0,
    )
    tr = simulate(
        VehicleModel(m, s, ConstantAero(0.0, cd)),
        init,
        lambda _s: Controls(0.0),
        EARTH.non_rotating(),
        stop=StopConditions(speed_min=1000.0),
        options=SimulationOptions(rotation=False, output_step=0.1),
    )
    decel = T20["peak_deceleration"]
    j = int(np.argmax(tr.drag_acceleration))
    assert tr.drag_acceleration[j] == pytest.approx(decel["value_m_s2"], rel=0.10)
    assert tr.altitude[j] == pytest.approx(decel["altitude_m"], rel=0.02)
    q = SuttonGraves(T19["nose_radius_m"])(tr)
    assert np.trapezoid(q, tr.time) == pytest.approx(T20["convective_heat_load_J_m2"], rel=0.10)
    assert q.max() == pytest.approx(T20["peak_convective_heat_flux"]["value_W_m2"], rel=0.15)
