"""Seed 001's longitudinal stability trend (Tsuchiya, Takenaka, Taguchi, §III.A and Fig. 8): about the
c.g. at 57 % of l_f the two-engine Table 3 vehicle is stable, and "the aerodynamic center behind the c.g.
moves forward as the flight Mach number increases", so that the optimum sits "at the very limit of the
static stability" in the hypersonic region.

Cause of the former reversal (Mach 0.3: dC_m/dC_L = +0.59 at the reviewed mesh, neutral point 42 % of
l_f; +0.28, 50 % at this test's mesh): the panel method shed wakes only from the wings' and tails'
trailing edges. The flat-bottomed fuselage, about 3/4 of the planform, then carries no circulation, and
a closed body in potential flow without a wake has no lift but Munk's destabilizing couple (Munk, NACA
Report 184, 1924; Katz & Plotkin, *Low-Speed Aerodynamics*, §9.7). Its lift is set by the Kutta
condition at the sharp lower rim of its blunt base, as for the 003 lifting body: the case file's
``base_wake = ["base"]``. The engine boxes are not the cause: with the base wake they move the Mach 0.3
neutral point aft by about 1 % of l_f (59.9 % with ``engine_count = 0``, 61.1 % with two, at 0.25 m
panels); the panel method still closes their intake faces (it has no flow-through condition).

Measured (``panel_size_m`` 0.3, 4,646 panels; slope of C_m about 0.57 l_f against C_L over α = 0, 4, 8°):
neutral point 63.7 % at Mach 0.3, 63.8 % at 0.7 (panel method, with its jump cut; 61.1 and 61.3 % before
it), 60.0 % at 3, 58.2 % at 5 (inclination methods); without the base wake 54.4 % at Mach 0.3 (50 % before
the cut). 001 prints no number for the neutral point (Fig. 8 is
a curve of C_m), so the test asserts the statements: stable at every Mach number about the 57 % c.g.,
the neutral point moving forward from the subsonic to the hypersonic, and within 2 % of l_f of the c.g.
at Mach 5 ("the very limit").
"""

from pathlib import Path

import numpy as np
import pytest

from reentry.aero import FlightConditions
from reentry.aero.regimes import MultiRegimeModel
from reentry.aero.trim import cm_about
from reentry.cases.build import pressure_models, regime_options
from reentry.config import load_case
from reentry.geometry import vehicle_mesh

CASE = Path(__file__).resolve().parents[2] / "examples" / "vehicles" / "hypersonic_xv.toml"
X_CG = 0.57  # 001 §III.A: c.g. at 57 % of the fuselage length
ALPHA = np.radians([0.0, 4.0, 8.0])


def _neutral_points(spec, machs):
    v = load_case(CASE).vehicle
    mesh = vehicle_mesh(v.family, {**v.parameters, "panel_size_m": 0.3})
    model, _ = pressure_models(spec)
    aero = MultiRegimeModel(mesh, model, None, regime_options(spec))
    ref = mesh.reference
    lf = v.parameters["fuselage_length_m"]
    out = []
    for mach in machs:
        c = aero.coefficients(FlightConditions.grid(mach, ALPHA, 0.0, 0.0))
        cm = cm_about(c.Cm, c.CN, c.CA, ref.moment_point[0], X_CG * lf, ref.length)
        slope = np.polyfit(c.CL, cm, 1)[0]
        out.append(X_CG - slope * ref.length / lf)
    return np.array(out)


def test_aerodynamic_centre_behind_the_cg_moves_forward_with_mach():
    spec = load_case(CASE).vehicle.aero
    assert spec.base_wake == ["base"]
    x_np = _neutral_points(spec, (0.3, 0.7, 3.0, 5.0))
    print("\nneutral point / l_f at Mach 0.3, 0.7, 3, 5:", np.round(x_np, 3))
    assert np.all(x_np > X_CG)  # statically stable about 001's c.g.
    assert x_np[0] > x_np[2] > x_np[3] and x_np[1] > x_np[2]  # forward with Mach
    assert x_np[3] - X_CG < 0.02  # hypersonic: at the limit of stability


def test_without_the_base_wake_the_subsonic_neutral_point_is_ahead_of_the_cg():
    """The cause: the fuselage without its Kutta condition (Munk's couple). The base wake moves the Mach
    0.3 neutral point aft by 9 % of l_f, from ahead of the c.g. to behind it.

    Re-baselined with the panel method's jump cut (``PotentialOptions.jump_cut``, issues 17/19): before
    it, this neutral point was 50 %, set in part by an artefact: a fuselage fragment behind the wing-root
    trailing edge, where μ jumps by the root wake's strength between union fragments millimetres apart,
    carried C_p = −417 at α = 8° and a moment change of −0.98 m³ between α 4° and 8°. With the cut 54.4 %
    (the base wake's case: 61.1 → 63.7 %). The statement tested is unchanged: ahead of the 57 % c.g.
    without the base wake, behind it with."""
    aero = load_case(CASE).vehicle.aero
    spec = aero.model_copy(update={"base_wake": False})
    (x_np,) = _neutral_points(spec, (0.3,))
    (with_wake,) = _neutral_points(aero, (0.3,))
    assert x_np < X_CG - 0.015
    assert x_np == pytest.approx(0.544, abs=0.03)
    assert with_wake - x_np > 0.06
