"""Starship-like vehicle, 002 §4.2-§6.1 (Figs. 6-8): pitch equilibria with modified Newtonian theory on
every panel, nothing on shadowed ones, S_ref 64 m², l_ref 9 m, moments about 25 m aft of the nose.

Published values (002 text; Figs. 7-8 read where the text quotes them):

| statement | paper | ours |
|---|---|---|
| Fig. 6, CoM 27.5 m, fins 0/0, Mach 5-30 | 32.5° ± 0.5 | 32.1° |
| Fig. 6, CoM 27.5 m, fins −90/−60, Mach 5-30 | 70° ± 0.5 | 70.2° |
| Fig. 7 (Mach 15), front −90 / rear 0, CoM 30 m | ≈ 50° | 47.1° |
| Fig. 7, same fins, CoM 32 m | ≈ 80° | 87.1° |
| Fig. 7, front 0 / rear −60 at CoM 27 m | ≈ 90° | 87.4° |
| Fig. 8 (Mach 15), α 90°, CoM 30 m, front −90 → rear | −41° | −39.0° |
| Fig. 8, same, front 0 → rear | −27° | −24.8° |
| §6.1, α 90°, front −45 → rear (CoM 30 m) | −36° | −34.3° |
| §6.1, α 50°, front −75 → rear (CoM 30 m) | −8° | −7.6° |

The family's ``nose_fullness`` default (0.8, between the tangent ogive and the half ellipse) was chosen
from the two Fig. 6 rows only; every other row is an independent check at ± 2° (± 3° for Fig. 8, read
from a plot). With the exact tangent ogive (fullness 0) the same rows were 29.7°, 59.5°, 41.9°, 73.6°,
73.0°, −45.7°, −31.7°, −40.8° and −18.4°.

Fig. 7's three rows are not met by any single nose: the lowest trim α of front −90 / rear 0 rises
from 50° at CoM 30 m to 80° at 32 m in the paper (15°/m), ours 20°/m (47.1° → 87.1°); a uniform shift
of our centre of pressure that puts the CoM 30 m trim at 50° puts the CoM 32 m trim above 90°. The
fullness that meets Fig. 6 misses those three by 2.6-7.1°; they are marked as expected failures
(strict, so that a fix shows) rather than asserted at a wider tolerance.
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
REAR = np.arange(-60.0, 0.1, 2.0)  # fins-up rear settings searched for Fig. 8 / §6.1 trims [deg]


def _cm(front: float, rear: float, mach: float, alpha: np.ndarray, x_cg: float) -> np.ndarray:
    mesh = build_family("starship", {"front_fin_deg": front, "rear_fin_deg": rear}).with_reference(REF)
    c = inclination_coefficients(mesh, FlightConditions.grid(mach, alpha), MODEL)
    return np.ravel(cm_about(c.Cm, c.CN, c.CA, 25.0, x_cg, 9.0))


def _stable(front: float, rear: float, mach: float, x_cg: float) -> list[float]:
    """Stable equilibria α [deg] over 0-180°."""
    cm = _cm(front, rear, mach, ALPHA, x_cg)
    return [float(np.degrees(e.alpha)) for e in equilibria(ALPHA, cm) if e.stable]


def _rear_trim(front: float, alpha_deg: float, x_cg: float = 30.0, mach: float = 15.0) -> float:
    """The fins-up rear setting [deg] that trims at α (002 Fig. 8)."""
    cm = np.array([_cm(front, r, mach, np.radians([alpha_deg]), x_cg)[0] for r in REAR])
    (root,) = equilibria(REAR, cm)
    return root.alpha


@pytest.fixture(scope="module")
def fig6():
    fins = ((0.0, 0.0), (-90.0, -60.0))
    return {(f, r, m): _stable(f, r, m, 27.5) for f, r in fins for m in (5.0, 15.0, 30.0)}


@pytest.mark.parametrize(("fins", "paper"), [((0.0, 0.0), 32.5), ((-90.0, -60.0), 70.0)])
def test_fig6_trim_at_com_27_5(fig6, fins, paper):
    for m in (5.0, 15.0, 30.0):
        (a,) = [a for a in fig6[(*fins, m)] if a < 90.0]
        assert a == pytest.approx(paper, abs=2.0)


def test_fig6_trim_alpha_nearly_independent_of_mach(fig6):
    for fins in ((0.0, 0.0), (-90.0, -60.0)):
        vals = [min(fig6[(*fins, m)]) for m in (5.0, 15.0, 30.0)]
        assert max(vals) - min(vals) < 1.0


FIG7_MISS = pytest.mark.xfail(
    strict=True, reason="002 Fig. 7's 15°/m slope of trim α with CoM is not met (see module docstring)"
)


@pytest.mark.parametrize(
    ("front", "rear", "x_cg", "paper"),
    [
        pytest.param(-90.0, 0.0, 30.0, 50.0, marks=FIG7_MISS, id="front-90-rear0-com30"),
        pytest.param(-90.0, 0.0, 32.0, 80.0, marks=FIG7_MISS, id="front-90-rear0-com32"),
        pytest.param(0.0, -60.0, 27.0, 90.0, marks=FIG7_MISS, id="front0-rear-60-com27"),
    ],
)
def test_fig7_stable_trim(front, rear, x_cg, paper):
    lowest = min(_stable(front, rear, 15.0, x_cg))
    assert lowest == pytest.approx(paper, abs=2.0)


@pytest.mark.parametrize(("front", "paper"), [(-90.0, -41.0), (0.0, -27.0)])
def test_fig8_rear_fin_trimming_at_alpha_90(front, paper):
    assert _rear_trim(front, 90.0) == pytest.approx(paper, abs=3.0)


@pytest.mark.parametrize(("alpha_deg", "front", "paper"), [(90.0, -45.0, -36.0), (50.0, -75.0, -8.0)])
def test_section_6_1_fin_pairs(alpha_deg, front, paper):
    assert _rear_trim(front, alpha_deg) == pytest.approx(paper, abs=2.0)
