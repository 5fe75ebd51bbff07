"""Seed 000 (Multidisciplinary Design of Reusable Re-Entry Vehicles by Optimization and CFD): the
glider's subsonic L/D and touchdown speed at the landing waypoint, and the §3.5 entry flown to the ground
on one multi-regime aerodynamic table."""

import numpy as np

from reentry.aero import FlightConditions
from reentry.aero.lowspeed import touchdown_speed


def test_glider_landing_touchdown_speed_000():
    """000 glider (default configuration B, 12,105 kg): subsonic L/D at the landing waypoint (000 Table 1,
    waypoint 4: Mach 0.3, α = 10°) with friction, and the touchdown speed that lift at that α gives at
    sea level, against 000's constraint V_td ≤ 110 m/s."""
    from reentry.aero.regimes import MultiRegimeModel
    from reentry.config import load_case
    from reentry.geometry import vehicle_mesh

    case = load_case("examples/vehicles/glider.toml")
    mesh = vehicle_mesh(case.vehicle.family, {**case.vehicle.parameters, "panel_size_m": 0.2})
    c = MultiRegimeModel(mesh).coefficients(FlightConditions.grid(0.3, np.radians([0.0, 10.0]), 0.0, 0.0))
    v_td = float(touchdown_speed(case.vehicle.mass_kg, mesh.reference.area, c.CL[1]))
    assert 3.0 < c.L_over_D[1] < 10.0  # a lifting body of aspect ratio 1.6
    assert c.CL[1] > c.CL[0] > 0.0  # the flat bottom gives lift at zero incidence
    assert 70.0 < v_td < 110.0


def test_glider_entry_to_touchdown_000():
    """000 §3.5 entry flown to the ground on one multi-regime table (examples/cases/landing_000_glider.toml):
    the touchdown speed meets 000's V_td ≤ 110 m/s, dynamic pressure stays under its 14 kPa and the load
    factor under 2.5 g (000 §3.6 constraints, as flown here: γ = −1°, bank 30°), and the load factor
    passes the transonic blend without a jump (003 saw spikes from a discontinuous model)."""
    from pathlib import Path

    from reentry.cases.flight import run_simulation
    from reentry.config import load_case

    path = Path(__file__).resolve().parents[2] / "examples" / "cases" / "landing_000_glider.toml"
    tr = run_simulation(load_case(path), path.parent, str(path))
    assert tr.stop_reason == "altitude floor"
    assert 60.0 < tr.speed[-1] <= 110.0
    assert tr.dynamic_pressure.max() < 14e3 and tr.load_factor.max() < 2.5
    band = (tr.mach > 0.6) & (tr.mach < 1.5)
    assert band.sum() > 50
    rate = np.abs(np.diff(tr.load_factor[band]) / np.diff(tr.time[band]))
    assert rate.max() < 0.1  # g/s: a smooth passage, no step
