"""The subsonic panel method on wings against Helmbold's lifting-surface formula and the DATCOM lift
slopes (rectangular, elliptic and slender delta planforms; Prandtl–Glauert and Göthert compressibility).
Sources and tolerances are stated in each test."""

import math

import numpy as np
import pytest

from reentry.aero import FlightConditions
from reentry.aero.potential import PotentialSolver, compressible_cp, potential_coefficients
from reentry.geometry.primitives import wing


@pytest.fixture(scope="module")
def rectangular():
    m = wing(6.0, 1.0, "rectangular", 0.06, 24, 40)
    return m, PotentialSolver(m)


def test_rectangular_wing_ar6_lift_slope_helmbold(rectangular):
    """Rectangular wing, AR 6, NACA 0006: lift slope against Helmbold's lifting-surface formula
    a = 2πA / (2 + √(A² + 4)) = 4.53 /rad (Helmbold 1942; DATCOM 4.1.3.2 for an unswept wing) within 5 %;
    the Trefftz-plane lift agrees with the pressure integration within 3 %; the span efficiency is that
    of a rectangular wing (Glauert: δ ≈ 0.02–0.05, e between 0.94 and 0.99)."""
    m, s = rectangular
    alpha = np.radians([0.0, 3.0])
    c = potential_coefficients(s, FlightConditions.grid(0.01, alpha))
    slope = (c.CL[1] - c.CL[0]) / alpha[1]
    helmbold = 2.0 * math.pi * 6.0 / (2.0 + math.sqrt(40.0))
    assert slope == pytest.approx(helmbold, rel=0.05)
    sol = s.solve(FlightConditions.grid(0.5, alpha).flow_directions())
    cl_t, cdi = s.trefftz(sol, m.reference.area)
    assert cl_t[1] == pytest.approx(c.CL[1], rel=0.03)
    e = cl_t[1] ** 2 / (math.pi * 6.0 * cdi[1])
    assert 0.94 < e < 0.99
    assert abs(c.CL[0]) < 1e-9  # symmetric section at zero incidence


def test_elliptic_wing_induced_drag_factor_near_one():
    """Elliptic planform (AR 8): elliptic loading, so C_Di = C_L² / (π A) — span efficiency within 3 % of 1
    (Prandtl lifting-line theory)."""
    m = wing(8.0 * math.pi / 4.0, 1.0, "elliptic", 0.06, 16, 30)
    s = PotentialSolver(m)
    sol = s.solve(FlightConditions.grid(0.5, np.radians([4.0])).flow_directions())
    cl, cdi = s.trefftz(sol, m.reference.area)
    aspect = m.reference.span**2 / m.reference.area
    assert cl[0] ** 2 / (math.pi * aspect * cdi[0]) == pytest.approx(1.0, abs=0.03)


def test_delta_wing_ar1_lift_slope_datcom():
    """Slender delta wing of aspect ratio about 1 (the 003 planform): lift slope against the DATCOM
    lifting-surface formula (USAF DATCOM 4.1.3.2, Polhamus' form) C_Lα = 2πA / (2 + √(A² (1 + tan²Λ_c/2)
    + 4)) within 10 % (the formula is a fit to lifting-surface results; a vortex-lattice check of ours gave
    1.31–1.33 /rad at A = 1), and below R. T. Jones' slender-wing limit πA/2 (NACA Report 835)."""
    m = wing(0.5, 1.0, "delta", 0.04, 20, 30)
    s = PotentialSolver(m)
    alpha = np.radians([0.0, 3.0])
    c = potential_coefficients(s, FlightConditions.grid(0.01, alpha))
    slope = (c.CL[1] - c.CL[0]) / alpha[1]
    aspect = m.reference.span**2 / m.reference.area
    tan_half = 4.0 / aspect - 2.0 / aspect  # tan Λ_LE − (4/n)(1 − λ)/(A(1 + λ)) at n = 2, λ = 0
    datcom = 2.0 * math.pi * aspect / (2.0 + math.sqrt(aspect**2 * (1.0 + tan_half**2) + 4.0))
    assert slope == pytest.approx(datcom, rel=0.10)
    assert slope < math.pi * aspect / 2.0


def test_prandtl_glauert_scales_the_incompressible_loads(rectangular):
    """Prandtl–Glauert: every C_p, hence C_L and C_m, scales by 1/√(1 − M²) exactly; Kármán–Tsien gives
    more suction on the low-pressure side than Prandtl–Glauert (closed forms)."""
    _, s = rectangular
    c = potential_coefficients(s, FlightConditions(np.array([1e-6, 0.6]), np.radians([4.0] * 2), 0.0, np.nan))
    assert c.CL[1] / c.CL[0] == pytest.approx(1.0 / math.sqrt(1.0 - 0.36), rel=1e-9)
    assert c.Cm[1] / c.Cm[0] == pytest.approx(1.0 / math.sqrt(1.0 - 0.36), rel=1e-9)
    kt = compressible_cp(-0.5, 0.6, "karman_tsien")
    assert kt < compressible_cp(-0.5, 0.6) < -0.5
    with pytest.raises(ValueError, match="subsonic"):
        potential_coefficients(s, FlightConditions.grid(0.97, 0.0))


def _lift(model, mach, alpha_deg=3.0):
    from reentry.aero.coefficients import body_axes

    a = np.radians([alpha_deg, 0.0])
    cond = FlightConditions(np.full(2, mach), a, 0.0, np.nan)
    b = body_axes(model.coefficients_sums(cond, model.mesh.reference, "pressure"), model.mesh.reference)
    cl = b[:, 2] * np.cos(a) - b[:, 0] * np.sin(a)
    return cl[0] - cl[1]


@pytest.mark.parametrize(
    ("planform", "span", "thickness"), [("rectangular", 6.0, 0.06), ("delta", 0.5, 0.04)]
)
def test_gothert_lift_slope_compressibility_datcom(planform, span, thickness):
    """Göthert's rule: the rise of the lift slope from Mach 0 to 0.6 against the DATCOM/Helmbold
    lifting-surface formula C_Lα = 2πA / (2 + √(A²(β² + tan²Λ_c/2) + 4)) (USAF DATCOM 4.1.3.2) within 3 %:
    +16 % for the AR-6 rectangular wing, +1 % for the AR-1 delta, where Prandtl–Glauert on C_p would give
    +25 % for both. The interpolation in β between the solved nodes matches a direct solve at Mach 0.7
    within 0.5 %."""
    from reentry.aero.gothert import GothertModel

    m = wing(span, 1.0, planform, thickness, 16, 24)
    aspect = m.reference.span**2 / m.reference.area
    tan_half = 0.0 if planform == "rectangular" else 4.0 / aspect - 2.0 / aspect

    def datcom(beta):
        return 2.0 * math.pi * aspect / (2.0 + math.sqrt(aspect**2 * (beta**2 + tan_half**2) + 4.0))

    model = GothertModel(m)
    ratio = _lift(model, 0.6) / _lift(model, 1e-4)
    assert ratio == pytest.approx(datcom(0.8) / datcom(1.0), rel=0.03)
    assert ratio < 1.25 - 0.05
    direct = GothertModel(m, nodes=(math.sqrt(1.0 - 0.49),))
    assert _lift(model, 0.7) == pytest.approx(_lift(direct, 0.7), rel=5e-3)
