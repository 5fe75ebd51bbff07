"""Starship-like vehicle, 002 §4.2-§6.1 (Figs. 6-8): pitch equilibria with modified Newtonian theory on
every panel, nothing on shadowed ones, S_ref 64 m², l_ref 9 m, moments about 25 m aft of the nose.

Published values (002 text; Figs. 7-8 read where the text quotes them):

| statement | paper | ours |
|---|---|---|
| Fig. 6, CoM 27.5 m, fins 0/0, Mach 5-30 | 32.5° ± 0.5 | 32.1° |
| Fig. 6, CoM 27.5 m, fins −90/−60, Mach 5-30 | 70° ± 0.5 | 70.2° |
| Fig. 7 (Mach 15), front −90 / rear 0, CoM 30 m | ≤ 50° ("ensured") | 47.1° |
| Fig. 7, same fins, CoM 32 m | ≈ 80° | 87.1° (expected failure) |
| Fig. 7, front 0 / rear −60 at CoM 27 m | ≥ 90° ("ensured") | 87.4° (expected failure) |
| Fig. 7, CoM trimming those two at 50° / 90° | 30 m / 27 m | 30.21 m / 27.09 m |
| Fig. 8 (Mach 15), α 90°, CoM 30 m, front −90 → rear | −41° | −39.0° |
| Fig. 8, same, front 0 → rear | −27° | −24.8° |
| §6.1, α 90°, front −45 → rear (CoM 30 m) | −36° | −34.3° |
| §6.1, α 50°, front −75 → rear (CoM 30 m) | −8° | −7.75° |

The family's ``nose_fullness`` default (0.8, between the tangent ogive and the half ellipse) was chosen
from the two Fig. 6 rows only; every other row is an independent check at ± 2° (± 3° for Fig. 8, read
from a plot). With the exact tangent ogive (fullness 0) the same rows were 29.7°, 59.5°, 41.9°, 73.6°,
73.0°, −45.7°, −31.7°, −40.8° and −18.4°.

Fig. 7 (issue 17). 002 quotes no Fig. 7 number but two sentences: "if the CoM is 32 m behind the
nose, the minimum feasible AoA is about 80°", and "a minimum AoA domain between 50° and 90° ... is
ensured for a CoM location between −27 m and −30 m". The latter, read as α rows (front −90 / rear 0 at
CoM 30 m ≈ 50°, front 0 / rear −60 at CoM 27 m ≈ 90°), asks more than 002's own data allow:

* CoM 30 m, front −90 / rear 0 "≈ 50°" contradicts §6.1: 002 trims α 50° at CoM 30 m with front −75 /
  rear −8 (Fig. 8's α-50 curve, middle of its front-fin range). Front −90 exposes the front fins less
  (less nose-up) and rear 0 exposes the rear fins more (more nose-down), so at a stable trim the
  lowest α of front −90 / rear 0 is below 50°, whatever the aerodynamic model: ours 50.1° for
  −75 / −8 (the §6.1 row, −7.75° vs −8°) and 47.1° for −90 / rear 0. What 002 states is the
  inequality "ensured": ≤ 50° at CoM 30 m (asserted), and the CoM where that trim reaches 50°,
  30.21 m against "30 m" (asserted to ± 0.25 m, half the rounding of a CoM quoted in whole metres).
* CoM 27 m, front 0 / rear −60 "≈ 90°": near 90° the centre of pressure moves only 0.035 m per degree
  of α, so ± 2° is ± 0.07 m of CoM, finer than "27 m" resolves. The CoM at which that trim reaches
  90° is 27.09 m (asserted to ± 0.25 m); at 27.00 m ours is 87.4° (strict expected failure: the
  "ensured" inequality ≥ 90° misses by 0.09 m of centre of pressure).
* CoM 32 m, front −90 / rear 0 "about 80°": ours 87.1° (strict expected failure). The CoM that trims
  α 80° is 31.73 m (0.27 m short; 0.04 m/degree near 80°). Of that, 0.18 m is the offset that Fig. 8
  also shows: front −90 trims α 90° at CoM 30 m with rear −39.0° here against 002's −41°, i.e. at
  rear −41 our centre of pressure is at 29.82 m, not 30 m. Between 002's two statements on the same
  front setting (rear 0 at α 80° trims at CoM 32 m; rear −41 at α 90° trims at CoM 30 m) the CoM
  difference is 2.0 m in 002 and 1.91 m here (asserted to ± 0.25 m).

Causes ruled out by measurement (a per-panel Newtonian recomputation with the parts weighted): the
rear-fin force (a stand-in for the fin area of 002's OpenVSP model) that meets each row alone is ×1.00
for Fig. 6 and §6.1 at α 50°, ×1.06 for Fig. 8 and §6.1 at α 90°, ×1.074 for "about 80°" and ×0.915
for "≈ 90° at 27 m": the two Fig. 7 misses pull the rear fins in opposite directions. A least-squares
fit of rear-fin, front-fin and nose forces together (three free scales, every row but the 50° reading)
still misses "about 80°" by +2.5° and §6.1's α-50° pair by −3.5° (−8° → −11.5°). Geometric shadowing
by a z-buffer along the flow moves the centre of pressure by ≤ 0.03 m at α 90° (the rear fins at −41°
lie below the body's silhouette; at −60° in the body's tangent plane); the rear-fin sweep 64° → 66°
(tips to 55 m, 002's overall length), rear fins 0.7 m aft, a thinner fin (NACA 0004) and a fuller nose
(superellipse exponent 3) each move some rows in and others further out (the superellipse all of them).
Thin rear fins with a slimmer nose meet every α-80-90° row (NACA 0004, fullness 0.6-0.7: 79.1-81.1° at
CoM 32 m, 89.8-91.9° at 27 m, Fig. 8 and §6.1 within 1.4°) and lose the low-α ones (Fig. 6 fins 0/0
29.5-29.7°, §6.1 α 50° −15° to −16°): at rear −60° the NACA 0010 fin carries 44 % more normal force
than a flat plate (30.9 against 21.5 m² of C_N S at α 90°), the NACA 0004 12 % more. The two rows are
kept as strict expected failures rather than asserted at a wider tolerance.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.optimize import brentq

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.trim import cm_about, equilibria
from reentry.geometry import Reference, build_family

MODEL = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=())
REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)  # 002 Table 1
ALPHA = np.radians(np.arange(0.0, 181.0, 1.0))
REAR = np.arange(-60.0, 0.1, 10.0)  # fins-up rear settings bracketing the Fig. 8 / §6.1 trims [deg]


@lru_cache(maxsize=8)
def _mesh(front: float, rear: float):
    """The vehicle with its fins at ``front``, ``rear`` [deg], built once for the rows that share it (Fig. 6
    at three Mach numbers, Fig. 7's front −90 / rear 0 at three CoM or α rows, the sweeps' end points)."""
    return build_family("starship", {"front_fin_deg": front, "rear_fin_deg": rear}).with_reference(REF)


def _cm(front: float, rear: float, mach: float, alpha: np.ndarray, x_cg: float) -> np.ndarray:
    c = inclination_coefficients(_mesh(front, rear), FlightConditions.grid(mach, alpha), MODEL)
    return np.ravel(cm_about(c.Cm, c.CN, c.CA, 25.0, x_cg, 9.0))


def _stable(front: float, rear: float, mach: float, x_cg: float) -> list[float]:
    """Stable equilibria α [deg] over 0-180°."""
    cm = _cm(front, rear, mach, ALPHA, x_cg)
    return [float(np.degrees(e.alpha)) for e in equilibria(ALPHA, cm) if e.stable]


def _rear_trim(front: float, alpha_deg: float, x_cg: float = 30.0, mach: float = 15.0) -> float:
    """The fins-up rear setting [deg] that trims at α (002 Fig. 8): the one sign change of C_m over
    ``REAR``, then the root to 0.01° (a mesh per setting, ~0.1 s each: 13 settings where the 2° grid
    and its linear interpolation took 31)."""

    def cm(rear: float) -> float:
        return float(_cm(front, float(rear), mach, np.radians([alpha_deg]), x_cg)[0])

    values = np.array([cm(r) for r in REAR])
    (bracket,) = equilibria(REAR, values)  # exactly one trim in the fins-up range
    i = int(np.searchsorted(REAR, bracket.alpha))
    return brentq(cm, REAR[i - 1], REAR[i], xtol=0.01)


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
    strict=True, reason="issue 17: 002 Fig. 7 read as α rows, 0.09-0.27 m of CoM (see module docstring)"
)


@pytest.mark.parametrize(
    ("front", "rear", "x_cg", "paper"),
    [
        pytest.param(-90.0, 0.0, 32.0, 80.0, marks=FIG7_MISS, id="front-90-rear0-com32"),
        pytest.param(0.0, -60.0, 27.0, 90.0, marks=FIG7_MISS, id="front0-rear-60-com27"),
    ],
)
def test_fig7_stable_trim(front, rear, x_cg, paper):
    lowest = min(_stable(front, rear, 15.0, x_cg))
    assert lowest == pytest.approx(paper, abs=2.0)


def _com_trimming(front: float, rear: float, alpha_deg: float, mach: float = 15.0) -> float:
    """The CoM x [m] at which α is an equilibrium: C_m,CoM = 0 (002 eq. 13)."""
    c = inclination_coefficients(
        _mesh(front, rear), FlightConditions.grid(mach, np.radians([alpha_deg])), MODEL
    )
    return 25.0 - 9.0 * float(np.ravel(c.Cm)[0]) / float(np.ravel(c.CN)[0])


def test_fig7_com30_lowest_trim_below_the_section_6_1_pair():
    """002 §6.1 trims α 50° at CoM 30 m with front −75 / rear −8; front −90 / rear 0 is more nose-down,
    so its lowest stable trim is below that and within 002's "ensured" ≤ 50°."""
    (pair,) = [a for a in _stable(-75.0, -8.0, 15.0, 30.0) if a < 90.0]
    lowest = min(_stable(-90.0, 0.0, 15.0, 30.0))
    assert pair == pytest.approx(50.0, abs=2.0)
    assert lowest < pair
    assert lowest <= 50.0


@pytest.mark.parametrize(
    ("front", "rear", "alpha_deg", "paper_com"),
    [(-90.0, 0.0, 50.0, 30.0), (0.0, -60.0, 90.0, 27.0)],
    ids=["lowest-50-at-com30", "highest-90-at-com27"],
)
def test_fig7_com_range_ensuring_50_to_90(front, rear, alpha_deg, paper_com):
    """002 §4.3: the domain 50°-90° "is ensured for a CoM location between −27 m and −30 m"."""
    assert _com_trimming(front, rear, alpha_deg) == pytest.approx(paper_com, abs=0.25)


def test_fig7_com32_and_fig8_front_minus_90_are_2_m_apart():
    """Front −90: rear 0 trims α 80° at CoM 32 m (§4.3), rear −41 trims α 90° at CoM 30 m (§5.1)."""
    gap = _com_trimming(-90.0, 0.0, 80.0) - _com_trimming(-90.0, -41.0, 90.0)
    assert gap == pytest.approx(2.0, abs=0.25)


@pytest.mark.parametrize(("front", "paper"), [(-90.0, -41.0), (0.0, -27.0)])
def test_fig8_rear_fin_trimming_at_alpha_90(front, paper):
    assert _rear_trim(front, 90.0) == pytest.approx(paper, abs=3.0)


@pytest.mark.parametrize(("alpha_deg", "front", "paper"), [(90.0, -45.0, -36.0), (50.0, -75.0, -8.0)])
def test_section_6_1_fin_pairs(alpha_deg, front, paper):
    assert _rear_trim(front, alpha_deg) == pytest.approx(paper, abs=2.0)
