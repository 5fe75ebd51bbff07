"""Seed 001 (Tsuchiya, Takenaka, Taguchi) §II.D: the response-surface aerodynamics of its hypersonic
experimental vehicle, as shipped (:data:`reentry.mdo.surrogates.XV_MODEL_FILE`, fitted by
examples/trajopt/xv_response_surfaces.py: Gaussian RBF surfaces, 001's 96 and 24 more at Mach 1.5 and 2,
from 30 vehicles: 20 of a Latin hypercube and 10 placed by infill where the surfaces were least
determined, 001's "optimized" arrangement; the panel method's surfaces, Mach 0.3–1.1, with a ridge chosen
by leave-one-out).

What 001 states and is compared:

- §II.D, Fig. 3: the surfaces reproduce the analysis on random inputs to a normalized mean-square error
  below 1e-2 (Fig. 3 is L/q at Mach 0.3, (α, δ_e) = (0, 0)). Checked on random vehicles at Mach 0.3
  (the panel method; marked slow) and at Mach 4 (tangent cone / Prandtl–Meyer), against the same
  analysis the surfaces were fitted to.
- §III.A: "the lift-to-drag ratio at the supersonic cruise is about 4" for the Table 3 vehicles. The
  model's largest L/D over α in [0, 8°] (001 Table 2's α range; δ_e = 0) at Mach 3, 4 and 5 for the
  two-engine Table 3 vehicle (l_f 11.97 m, by the model's similarity scaling) is asserted in [3.5, 4.5]:
  001 gives one significant figure (the tolerance of tests/validation/test_tsuchiya_hypersonic_xv_aero.py,
  whose reference value this reads).
"""

import csv
from pathlib import Path

import numpy as np
import pytest

from reentry.mdo.surrogates import nmse
from reentry.mdo.xv_aero import (
    XV_INPUTS,
    XV_MACH,
    XV_MODEL_FILE,
    XV_OUTPUTS,
    XVAeroModel,
    xv_engine_depth,
    xv_forces,
)

DATA = Path(__file__).parent / "data" / "tsuchiya_hypersonic_xv" / "lift_to_drag.csv"
#: 001 Table 3, two-engine vehicle of case 1: l_f, w_f, h_f [m], θ_f [deg], c_w [m], Λ [deg]
TABLE3_TWO_ENGINE = {
    "fuselage_length_m": 11.97,
    "fuselage_width_m": 1.80,
    "fuselage_height_m": 0.36,
    "ramp_angle_deg": 3.0,
    "wing_root_chord_m": 2.99,
    "wing_sweep_deg": 53.3,
}


def _reference() -> dict[str, float]:
    lines = [ln for ln in DATA.read_text().splitlines() if not ln.startswith("#")]
    return {r["quantity"]: float(r["value"]) for r in csv.DictReader(lines)}


@pytest.fixture(scope="module")
def model():
    return XVAeroModel.load(XV_MODEL_FILE)


def _random_vehicles(model, n, seed):
    box = model.bounds()
    lo = np.array([box[k][0] for k in XV_INPUTS])
    hi = np.array([box[k][1] for k in XV_INPUTS])
    return np.random.default_rng(seed).uniform(lo, hi, (n, len(XV_INPUTS)))


def test_the_shipped_model_has_001s_96_surfaces(model):
    assert set(XV_MACH) <= set(model.mach)  # 001 Table 2 (the model adds Mach 1.5 and 2)
    table2 = [model.surfaces[o][model.mach.index(m)][j] for o in range(3) for m in XV_MACH for j in range(4)]
    assert len(table2) == 96
    assert all(15 <= rs.centres.shape[0] <= 30 for rs in table2)  # 001: 15 to 30 samples


@pytest.mark.parametrize("mach", [3.0, 4.0, 5.0])
def test_supersonic_cruise_lift_to_drag_is_about_4(model, mach):
    alpha = np.radians(np.linspace(0.0, 8.0, 81))
    lift, drag, _ = model.forces(TABLE3_TWO_ENGINE, mach, alpha, 0.0)
    ld = lift / drag
    print(f"\nMach {mach}: model max L/D {ld.max():.2f} at {np.degrees(alpha[np.argmax(ld)]):.1f} deg")
    assert abs(ld.max() - _reference()["lift_to_drag_supersonic_cruise"]) <= 0.5


def test_held_out_nmse_at_mach_4(model):
    """Twelve random vehicles in the model's box (as many as the example holds out: with six, the
    variance that normalizes the error is itself uncertain by ±60 %, and M/q at α = 0 read 1.2e-2 where
    twelve give 1.3e-3), the analysis at Mach 4 (inclination methods): every output at every (α, δ_e)
    point within 001's 1e-2 (measured: 2.6e-4 – 4.6e-3; 4.7e-5 – 2.9e-3 with the 30 Latin-hypercube
    vehicles before the infill)."""
    p = _random_vehicles(model, 12, seed=11)
    f = xv_forces(p, [4.0])
    k = model.mach.index(4.0)
    x = np.column_stack([p, xv_engine_depth(p[:, 1], p[:, 2])])
    for o, key in enumerate(XV_OUTPUTS):
        for j in range(4):
            e = nmse(model.surfaces[o][k][j](x), f[key][:, 0, j])
            assert e < 1e-2, (key, j, e)


@pytest.mark.slow
def test_fig3_lift_at_mach_0_3_held_out_nmse(model):
    """001 Fig. 3's surface: L/q at Mach 0.3, (α, δ_e) = (0, 0), on random vehicles (the panel method).

    Measured on this model: 3.8e-3 on these 6; on 48 of the same seed (these 6 first) 2.4e-3, on 48 of
    seed 13 3.3e-3, on 48 of the example's held-out seed 2.7e-3. With 30 Latin-hypercube vehicles and
    interpolating surfaces (the model before) it was 4.1e-2 on these 6, 1.01e-2, 5.0e-3 and 8.1e-3 on the
    three 48s, and this test was an expected failure; with the box's c_w up to 3.2 m before that, 1.75e-2
    on these 6."""
    p = _random_vehicles(model, 6, seed=12)
    f = xv_forces(p, [0.3], ((0.0, 0.0),))
    x = np.column_stack([p, xv_engine_depth(p[:, 1], p[:, 2])])
    assert nmse(model.surfaces[0][0][0](x), f["L/q"][:, 0, 0]) < 1e-2
