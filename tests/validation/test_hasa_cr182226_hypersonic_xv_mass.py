"""Seed 001's component weights (Tables 3 and 4) from the HASA relations (Harloff & Berkowitz, NASA
CR-182226, 1988) on the ``hypersonic_xv`` family built with 001's geometry.

Inputs taken from 001 (data/hasa_cr182226/tables_3_4.csv): l_f, w_f, h_f, θ_f, c_w, Λ, A_PCTJ, engine
count; the propellant mass (a trajectory result) and the PCTJ engine mass (001's unpublished "simplified
design calculation") are given, as 001 gives them. Everything else is computed and the gross mass closed.

Readings of 001 that the data support (numbers for Table 3's two-engine vehicle):
- wing: 001 defines it by c_w and Λ only; the family's trapezoid is given 001's implied delta area
  c_w²/tan Λ (6.66 m²) at the family's smallest taper 0.15;
- landing gear: HASA 0.00916 W^1.124 gives 104.9, 147.1, 126.4, 167.0 kg against 105, 147, 126, 167;
- tank: 001's tank / propellant = 0.334, 0.333, 0.334, 0.333, i.e. 23.6 kg per m³ of LH2 (70.8 kg/m³);
- TPS: 001's TPS / (S_b/2 + S_w) = 7.82, 7.93, 7.81, 7.95 kg/m² (HASA's area); the HASA reprint's
  1.5 lb/ft² = 7.32 kg/m² is used, so the TPS rows come out ~7 % low;
- thrust structure: HASA 0.00625 T + 69 lb needs the maximum thrust, a 001 design variable it does not
  report; the rows imply T = 46.6, 63.9, 57.6, 73.3 kN, i.e. engine thrust/weight 2.46–2.92; one value,
  2.7, is used for all four;
- ultimate load factor: also an unreported 001 design variable; N = 5.0 (the HASA reprint's default).
  The two-engine wing rows imply N ≈ 4.3 and 5.6, the four-engine ones 6.0 and 7.9, so the four-engine
  wings come out 16 % and 27 % light (reported, bounded at 30 %).
- vertical tails: HASA's 5.0 S^1.09 per tail with each tail 6.5 % of the theoretical (centre-line) wing
  area reproduces all four rows at +7–9 %; 13 % of the exposed area would give half.

Tolerance: 10 % per row and on the gross mass for the two-engine vehicles (the issue's bar); for the
four-engine ones 10 % on gross and on every row but the wing.
"""

import csv
import math
from pathlib import Path

import pytest

from reentry.constants import G0
from reentry.geometry.families import vehicle_geometry
from reentry.geometry.vehicle import vehicle_from_mesh
from reentry.mass import close_vehicle_mass

DATA = Path(__file__).parent / "data" / "hasa_cr182226" / "tables_3_4.csv"
GEOMETRY = (
    "fuselage_length_m", "fuselage_width_m", "fuselage_height_m", "ramp_angle_deg", "wing_root_chord_m",
    "wing_sweep_deg", "engine_intake_area_m2", "engine_count",
)  # fmt: skip
ROWS = (
    "fuselage", "wing", "vertical tail", "PCTJ engines", "thrust structure", "tank",
    "thermal protection system", "landing gear", "subsystems", "propellant",
)  # fmt: skip
ENGINE_THRUST_TO_WEIGHT = 2.7


def _table() -> dict[str, dict[str, float]]:
    lines = [ln for ln in DATA.read_text().splitlines() if not ln.startswith("#")]
    rows = list(csv.DictReader(lines))
    cols = [c for c in rows[0] if c != "quantity"]
    return {c: {r["quantity"]: float(r[c]) for r in rows} for c in cols}


def _closed(col: dict[str, float]):
    p = {k: col[k] for k in GEOMETRY}
    p["engine_count"] = int(p["engine_count"])
    tan_le = math.tan(math.radians(p["wing_sweep_deg"]))
    p |= {"wing_taper": 0.15, "wing_semispan_ratio": 1.0 / (1.15 * tan_le)}  # area c_w² / tan Λ
    mesh, q = vehicle_geometry("hypersonic_xv", p)
    vehicle = vehicle_from_mesh("001", "hypersonic_xv", p, mesh, q)
    engine = col["PCTJ engines"]
    return close_vehicle_mass(
        vehicle,
        propellant_mass=col["propellant"],
        engine_mass=engine,
        max_thrust=ENGINE_THRUST_TO_WEIGHT * engine * G0,
        guess=0.5 * col["gross"],
    )


def _report(name: str, col: dict[str, float], closure) -> dict[str, float]:
    b = closure.breakdown
    errors = {row: b[row].mass / col[row] - 1.0 for row in ROWS}
    errors["gross"] = closure.gross_mass / col["gross"] - 1.0
    print(f"\n001 {name}: row, model [kg], 001 [kg], difference")
    for row in ROWS:
        print(f"  {row:28s} {b[row].mass:8.1f} {col[row]:8.0f} {errors[row]:+7.1%}")
    print(f"  {'gross':28s} {closure.gross_mass:8.1f} {col['gross']:8.0f} {errors['gross']:+7.1%}")
    return errors


@pytest.mark.parametrize("name", ["t3_2", "t4_2"])
def test_two_engine_breakdowns_within_10_percent(name):
    col = _table()[name]
    closure = _closed(col)
    errors = _report(name, col, closure)
    assert abs(closure.residual) < 1e-9
    bad = {k: f"{v:+.1%}" for k, v in errors.items() if abs(v) > 0.10}
    assert not bad, bad


@pytest.mark.parametrize("name", ["t3_4", "t4_4"])
def test_four_engine_breakdowns(name):
    col = _table()[name]
    closure = _closed(col)
    errors = _report(name, col, closure)
    assert abs(errors.pop("gross")) < 0.10
    assert -0.30 < errors.pop("wing") < 0.0  # light: 001's four-engine wings imply N = 6.0 and 7.9
    bad = {k: f"{v:+.1%}" for k, v in errors.items() if abs(v) > 0.10}
    assert not bad, bad


def test_table3_two_engine_gross_is_3744_kg():
    col = _table()["t3_2"]
    assert col["gross"] == 3744.0
    closure = _closed(col)
    assert closure.gross_mass == pytest.approx(3744.0, rel=0.01)
    # 001 §II.B: subsystems are 10 % of the gross mass
    assert closure.breakdown["subsystems"].mass == pytest.approx(0.1 * closure.gross_mass)
