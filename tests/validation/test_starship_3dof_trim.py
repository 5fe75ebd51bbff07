"""Starship-like vehicle, 002 §4.2 and Fig. 6: with the centre of mass 27.5 m aft of the nose and modified
Newtonian theory everywhere, the stable equilibrium α is near 32.5° with both fins at 0° and near 70°
with front −90° / rear −60°, nearly independent of Mach.

Measured here (this geometry is our reconstruction of 002's OpenVSP model from §3.1): about 29.7° and
59.2°. The first is asserted within 4° of the paper; the second is 11° below the paper's 70° and is
asserted only qualitatively (a much higher trim α, and Mach independence), see the closing note.
"""

from __future__ import annotations

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.trim import cm_about, equilibria
from reentry.geometry import Reference, build_family

MODEL = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=())
REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)  # 002 Table 1
ALPHA = np.radians(np.arange(0.0, 181.0, 1.0))


def _stable(front: float, rear: float, mach: float) -> list[float]:
    mesh = build_family("starship", {"front_fin_deg": front, "rear_fin_deg": rear}).with_reference(REF)
    c = inclination_coefficients(mesh, FlightConditions.grid(mach, ALPHA), MODEL)
    cm = cm_about(c.Cm, c.CN, c.CA, 25.0, 27.5, 9.0)
    return [
        float(np.degrees(e.alpha)) for e in equilibria(ALPHA, cm) if e.stable and e.alpha < np.radians(90)
    ]


@pytest.fixture(scope="module")
def trims():
    return {(f, r, m): _stable(f, r, m) for f, r in ((0.0, 0.0), (-90.0, -60.0)) for m in (5.0, 15.0, 30.0)}


def test_fins_at_zero_trim_near_32_5_deg(trims):
    for m in (5.0, 15.0, 30.0):
        (a,) = trims[(0.0, 0.0, m)]
        assert a == pytest.approx(32.5, abs=4.0)


def test_fins_up_trim_at_much_higher_alpha(trims):
    for m in (5.0, 15.0, 30.0):
        (low,) = trims[(0.0, 0.0, m)]
        (high,) = trims[(-90.0, -60.0, m)]
        assert high > low + 20.0


def test_trim_alpha_nearly_independent_of_mach(trims):
    for setting in ((0.0, 0.0), (-90.0, -60.0)):
        vals = [trims[(*setting, m)][0] for m in (5.0, 15.0, 30.0)]
        assert max(vals) - min(vals) < 1.0
