"""Seed 001's tank constraint (Tsuchiya, Takenaka, Taguchi, §II.A): the LH2 tank is at most 50 % of the
fuselage volume, and the limit is active at all four optima of Tables 3 and 4.

001's data imply its fuselage volume: with the LH2 density its tank masses imply (70.8 kg/m³, see
test_hasa_cr182226_hypersonic_xv_mass.py), the fuselage holds twice the propellant volume, 13.6, 15.8,
16.8 and 17.8 m³, i.e. 1.755, 1.745, 1.742 and 1.772 × l_f w_f h_f — one ratio to ±1 %, so 001's h_f
is not the full depth of a fuselage of ordinary fullness. The family's hull holds 0.678 l_f w_f h_f
(5.26, 6.13, 6.56, 6.83 m³): the tank would be 130 % of it. The open miss is kept as a strict xfail
until the fuselage definition is reconciled (a change to the family's depth that moves the mass and
aerodynamic validations with it).
"""

import csv
from pathlib import Path

import pytest

from reentry.geometry.families.hypersonic_xv import TANK_VOLUME_SHARE, HypersonicXVParameters, fuselage_volume

DATA = Path(__file__).parent / "data" / "hasa_cr182226" / "tables_3_4.csv"
LH2_DENSITY = 70.8  # kg/m³, from 001's tank/propellant ratio (see the mass validation)


def _columns():
    lines = [ln for ln in DATA.read_text().splitlines() if not ln.startswith("#")]
    rows = list(csv.DictReader(lines))
    return {c: {r["quantity"]: float(r[c]) for r in rows} for c in rows[0] if c != "quantity"}


def _volumes(col):
    p = HypersonicXVParameters(
        fuselage_length_m=col["fuselage_length_m"],
        fuselage_width_m=col["fuselage_width_m"],
        fuselage_height_m=col["fuselage_height_m"],
        wing_root_chord_m=col["wing_root_chord_m"],
        wing_sweep_deg=col["wing_sweep_deg"],
        engine_count=int(col["engine_count"]),
        engine_intake_area_m2=col["engine_intake_area_m2"],
    )
    box = col["fuselage_length_m"] * col["fuselage_width_m"] * col["fuselage_height_m"]
    return fuselage_volume(p), col["propellant"] / LH2_DENSITY, box


@pytest.mark.parametrize("name", ["t3_2", "t3_4", "t4_2", "t4_4"])
def test_001_implies_one_fuselage_fullness_and_ours_is_reported(name):
    hull, tank, box = _volumes(_columns()[name])
    print(
        f"\n001 {name}: fuselage {hull:.2f} m³ ({hull / box:.3f} lwh), tank {tank:.2f} m³ ({tank / hull:.0%})"
    )
    assert tank / TANK_VOLUME_SHARE / box == pytest.approx(1.75, rel=0.015)
    assert hull / box == pytest.approx(0.678, abs=0.005)


@pytest.mark.xfail(strict=True, reason="issue 17: the family's fuselage holds 0.68 l w h, 001's 1.75 l w h")
@pytest.mark.parametrize("name", ["t3_2", "t3_4", "t4_2", "t4_4"])
def test_the_tank_fits_in_half_the_fuselage(name):
    hull, tank, _ = _volumes(_columns()[name])
    assert tank <= TANK_VOLUME_SHARE * hull
