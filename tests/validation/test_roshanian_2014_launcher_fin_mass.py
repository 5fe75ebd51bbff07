"""Seed 004 (Roshanian, Ebrahimi et al. 2014) Table 5: stabilizer-fin masses (eq. 3) and vernier masses
(eq. 4) on the ``launcher`` family.

Eq. 3, m = 5 S^1.05 with S the planform area of the four fins, states no units. Per-fin planform: trapezoid
of root chord C_r, wetted semi-span b and tip chord C_r − b tan Λ (004 Fig. 2, Table 4). Table 5:

  case  S (4 fins) [m²]  Table 5 [kg]  eq. 3 in SI [kg]  eq. 3 in lb, ft² [kg]  implied k [kg/m^2.1]
  2     9.017            331.8         50.3              276.7 (−16.6 %)        32.95
  3     2.545             83.56        13.3               73.3 (−12.3 %)        31.33
  4     2.554             75.59        13.4               73.6 (−2.7 %)         28.25

Read in SI the relation is 6–7 times too light; read in pounds and square feet (5 lb ft^-2.1 =
27.5 kg m^-2.1) it is 3–17 % light. Cases 3 and 4 have the same area within 0.4 % but masses 10.5 % apart,
so Table 5 is not a function of the planform area alone and no k fits all three better than ±5 %. The
model uses the log-mean k = 30.78 kg/m^2.1 that the table implies: within 10 % of every case.

Eq. 4, vernier propellant 4 T_c t_b1 / (I_sp g0), gives no I_sp. Table 5's two thrust levels, 21,500 N →
2,085.4 kg and 20,125 N → 1,957.12 kg (propellant and nozzles), fix the slope 0.09329 kg/N = 4 t_b1 /
(I_sp g0), i.e. I_sp = 278.9 s with t_b1 = 63.8 s (Table 1), and 79.6 kg of hardware (19.89 kg per motor).
Two numbers fix two parameters: this test checks that the model carries them, not an independent
prediction. Table 5's total mass is gross + fins + verniers + 56.6–57.0 kg in all four cases (a constant
004 does not explain; reported, not modeled).
"""

import csv
import math
from pathlib import Path

import pytest

from reentry.constants import G0
from reentry.geometry.families import vehicle_geometry
from reentry.geometry.vehicle import vehicle_from_mesh
from reentry.mass import vehicle_mass
from reentry.mass.launcher import (
    FIN_COEFFICIENT_SI,
    FIN_COEFFICIENT_TABLE5,
    FIN_COEFFICIENT_US,
    VERNIER_HARDWARE_TABLE5,
    VERNIER_ISP_TABLE5,
    fin_planform_area,
)

DATA = Path(__file__).parent / "data" / "roshanian_2014" / "table5.csv"
BURN_TIME = 63.8  # s, 004 Table 1 first-stage burn time


def _cases() -> list[dict[str, float]]:
    lines = [ln for ln in DATA.read_text().splitlines() if not ln.startswith("#")]
    return [{k: float(v) if v else math.nan for k, v in r.items()} for r in csv.DictReader(lines)]


def _fin_area(c) -> float:
    return 4.0 * fin_planform_area(c["root_chord_m"], c["span_m"], math.radians(c["sweep_deg"]))


def test_eq3_units_and_the_coefficient_table5_implies():
    finned = [c for c in _cases() if c["stabilizer_kg"] > 0]
    ks = [c["stabilizer_kg"] / _fin_area(c) ** 1.05 for c in finned]
    print("\n004 eq. 3: case, S [m²], Table 5 [kg], SI reading [kg], US reading [kg], implied k")
    for c, k in zip(finned, ks, strict=True):
        s = _fin_area(c)
        print(f"  {c['case']:.0f} {s:7.3f} {c['stabilizer_kg']:8.2f} {FIN_COEFFICIENT_SI * s**1.05:7.1f} "
              f"{FIN_COEFFICIENT_US * s**1.05:7.1f} {k:6.2f}")  # fmt: skip
        # in SI the relation is far too light; in lb and ft² within 17 %
        assert FIN_COEFFICIENT_SI * s**1.05 < 0.2 * c["stabilizer_kg"]
        assert abs(FIN_COEFFICIENT_US * s**1.05 / c["stabilizer_kg"] - 1.0) < 0.17
    assert FIN_COEFFICIENT_US == pytest.approx(27.5, abs=0.05)
    log_mean = math.exp(sum(math.log(k) for k in ks) / len(ks))
    assert FIN_COEFFICIENT_TABLE5 == pytest.approx(log_mean, abs=0.01)


@pytest.mark.parametrize("case", [2, 3, 4])
def test_table5_stabilizer_and_vernier_masses_on_the_family(case):
    c = next(r for r in _cases() if r["case"] == case)
    p = {"fin_root_chord_m": c["root_chord_m"], "fin_span_m": c["span_m"], "fin_sweep_deg": c["sweep_deg"]}
    mesh, q = vehicle_geometry("launcher", p)
    b = vehicle_mass(vehicle_from_mesh("004", "launcher", p, mesh, q), vernier_thrust=c["vernier_thrust_n"])
    fins, verniers = b["stabilizer fins"].mass, b["vernier motors"].mass
    print(f"\n004 case {case}: fins {fins:.2f} kg (Table 5 {c['stabilizer_kg']}), "
          f"verniers {verniers:.2f} kg (Table 5 {c['vernier_kg']})")  # fmt: skip
    assert fins == pytest.approx(c["stabilizer_kg"], rel=0.10)
    assert verniers == pytest.approx(c["vernier_kg"], rel=0.002)
    # eq. 2: gross + fins + verniers; Table 5's total carries 56.6-57.0 kg more in every case
    assert b.total == pytest.approx(c["gross_kg"] + fins + verniers)
    assert 56.5 < c["total_kg"] - (c["gross_kg"] + c["stabilizer_kg"] + c["vernier_kg"]) < 57.1
    assert 0.0 < b.cg[0] < mesh.length


def test_eq4_isp_and_hardware_from_the_two_thrust_levels():
    rows = _cases()
    hi = next(r for r in rows if r["case"] == 1)
    lo = next(r for r in rows if r["case"] == 4)
    slope = (hi["vernier_kg"] - lo["vernier_kg"]) / (hi["vernier_thrust_n"] - lo["vernier_thrust_n"])
    isp = 4.0 * BURN_TIME / (slope * G0)
    hardware = (hi["vernier_kg"] - slope * hi["vernier_thrust_n"]) / 4.0
    assert VERNIER_ISP_TABLE5 == pytest.approx(isp, abs=0.05)
    assert VERNIER_HARDWARE_TABLE5 == pytest.approx(hardware, abs=0.01)
