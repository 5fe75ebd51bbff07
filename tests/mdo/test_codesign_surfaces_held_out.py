"""The co-design's own response surfaces against 001 §II.D's criterion (Fig. 3: normalized mean-square
error below 1e-2 on inputs the surfaces were not fitted on), on the study file's samples: its 30
Latin-hypercube vehicles sampled and fitted as ``reentry trajopt`` does (reentry.cases.codesign), then 20
random vehicles of the design box analysed the same way at 001's eight Mach numbers (Table 2: the 96
surfaces; up to Mach 1.1 the panel method's regime, where the surfaces take a ridge chosen by
leave-one-out: xv_surfaces.SMOOTHED_UP_TO_MACH).

Measured when the study moved to 30 samples and the ridge: 20 of the 24 surfaces (L/q, D/q, M/q at 001's
four (α, δ_e) points, two Mach numbers) within 1e-2, median 5.2e-3. The previous configurations, on the same
held-out vehicles: 25 samples interpolating 16 (median 8.8e-3), 25 with the ridge 17, 30 interpolating
14. The test asserts the median below 1e-2 and at least 18 of the 24, more than any of those reached.

At all eight Mach numbers (measured on the same vehicles): 86 of the 96 within 1e-2, median 3.5e-3,
worst 3.9e-2 (D/q, Mach 0.9, α 8°). Every one of the inclination methods' 48 (Mach 3-6) is within it
(worst 9.8e-3, L/q at Mach 6, α 0); the ten misses are at Mach 0.7-1.1: M/q at α 4° and 8° (1.9-3.2e-2),
D/q at α 8° (0.7 and 0.9), L/q and M/q at (0°, −8°) at 0.9-1.1. The test asserts at least 84 of the 96
and 47 of the 48 supersonic ones.
Slow: about 5 minutes (30 vehicles at the study's 12 Mach numbers, 20 at eight).
"""

from pathlib import Path

import numpy as np
import pytest

from reentry.cases import codesign
from reentry.cli.common import load
from reentry.mdo.collocation import xv
from reentry.mdo.surrogates import nmse
from reentry.mdo.xv_aero import XV_MACH, XV_OUTPUTS, xv_engine_depth, xv_forces

STUDY = Path(__file__).resolve().parents[2] / "examples" / "studies" / "hypersonic_xv.toml"


@pytest.mark.slow
def test_the_studys_subsonic_surfaces_on_held_out_vehicles(tmp_path):
    case = load(STUDY)
    spec = case.codesign
    assert spec.surface_samples == 30
    # the study's own models, its surfaces file written under tmp_path (as trajopt writes it beside the case)
    aero = codesign.models_of(case, tmp_path, str(STUDY)).aero
    assert (tmp_path / spec.surfaces_file).is_file()
    test = np.random.default_rng(4).uniform(xv.SHAPE_LOWER, xv.SHAPE_UPPER, (20, 5))
    held = xv_forces(test, XV_MACH, fixed=codesign._fixed(spec))
    six = np.column_stack([test, xv_engine_depth(test[:, 1], test[:, 2])])
    errors = np.array([[[
        nmse(aero.surfaces[i][aero.mach.index(mach)][j](six), held[key][:, k, j]) for j in range(4)]
        for k, mach in enumerate(XV_MACH)] for i, key in enumerate(XV_OUTPUTS)
    ])  # fmt: skip
    assert errors.shape == (3, 8, 4) and np.all(np.isfinite(errors))
    two = errors[:, [XV_MACH.index(0.3), XV_MACH.index(0.9)]]
    assert np.median(two) < 1e-2
    assert (two < 1e-2).sum() >= 18
    assert np.median(errors) < 1e-2
    assert (errors < 1e-2).sum() >= 84
    supersonic = errors[:, [k for k, m in enumerate(XV_MACH) if m >= 3.0]]
    assert supersonic.size == 48 and (supersonic < 1e-2).sum() >= 47
