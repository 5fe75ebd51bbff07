"""Betts's Space Shuttle maximum-crossrange entry (Betts, *Practical Methods for Optimal Control and
Estimation Using Nonlinear Programming*, 2nd ed., SIAM 2010, §6.1 "Shuttle Re-entry", pp. 247–256),
through the project's own 3DoF equations (:class:`SphericalRotating` with Ω = 0, point-mass gravity) and
the collocation machinery.

Betts's model (US units, converted exactly to SI here; the optimum is unit-free in degrees and seconds):
R_e = 20,902,900 ft, μ = 0.14076539e17 ft^3/s^2, m = 203,000 lb / 32.174 ft/s^2, S = 2,690 ft^2;
ρ = 0.002378 exp(−h/23,800 ft) slug/ft^3; C_L = −0.20704 + 0.029244 α̂, C_D = 0.07854 − 0.61592e-2 α̂ +
0.621408e-3 α̂² (α̂ in degrees). Entry h = 260,000 ft, V = 25,600 ft/s, γ = −1°, ψ = 90°, φ = θ = 0;
terminal h = 80,000 ft, V = 2,500 ft/s, γ = −5°; −90° ≤ α ≤ 90°, −89° ≤ β ≤ 1°; maximize the final
latitude. Betts's optimum (unconstrained heating): θ_f = 34.1412°, t_f = 2008.59 s; with the wing
leading-edge heating q ≤ 70 BTU/ft²/s: θ_f = 30.6255°, t_f = 2198.67 s (the values the dymos test
suite asserts from the same source).

Ours (Hermite–Simpson, IPOPT 3.14 through CasADi 3.8, exact Hessian):

=========================  ==============  ===========  ==============  ===========
case                       Betts θ_f [°]   ours θ_f     Betts t_f [s]   ours t_f
=========================  ==============  ===========  ==============  ===========
unconstrained, 40 int.     34.1412         34.141195    2008.59         2008.574
unconstrained, 100 int.    34.1412         34.141184    2008.59         2008.588
q ≤ 70, 100 int.           30.6255         30.625526    2198.67         2198.592
unconstrained, Radau 60    34.1412         34.141183    2008.59         2008.590
=========================  ==============  ===========  ==============  ===========

(Radau: Legendre–Gauss–Radau, 3 points per interval, so 180 collocation points.)

Tolerances: θ_f to Betts's four decimals (5e-5°) at 100 intervals and 1e-4° at 40; t_f to his two
decimals (0.005 s) unconstrained; with the heating limit 0.1 s (the constrained arc's time is more
mesh-sensitive: 2197.90 s at 40 intervals, 2198.59 s at 100, Betts's refined mesh 2198.67 s). Every
optimum is re-integrated by the simulator (DOP853) with the optimal controls interpolated linearly;
the final-position miss is within 0.1 % of the range flown (0.018 % at 40 intervals, 0.003 % / 0.04 %
at 100).
"""

import casadi as ca
import numpy as np
import pytest

from reentry.atmosphere import ExponentialAtmosphere
from reentry.mdo.collocation import Guess, Phase, Problem, SolverOptions, maximize_final, solve
from reentry.mdo.collocation.models import EntryModel, entry_ode
from reentry.mdo.collocation.reintegrate import reintegrate
from reentry.planet import Planet
from reentry.trajectory import SphericalRotating, VehicleModel
from reentry.trajectory.eom import STATE_NAMES

FT, SLUG = 0.3048, 14.59390294
RE, MU = 20_902_900.0 * FT, 0.14076539e17 * FT**3
MASS, AREA = 203_000.0 / 32.174 * SLUG, 2690.0 * FT**2
RHO0, HR = 0.002378 * SLUG / FT**3, 23_800.0 * FT
DEG = np.pi / 180
BETTS = {"unconstrained": (34.1412, 2008.59), "constrained": (30.6255, 2198.67)}
DYN = SphericalRotating(MU, RE, 0.0, 0.0)


def betts_aero(mach, alpha):
    a = alpha / DEG
    return -0.20704 + 0.029244 * a, 0.07854 - 0.61592e-2 * a + 0.621408e-3 * a * a


def betts_heating(x, u, out):
    """Wing leading-edge heating [BTU/ft^2/s] of Betts eq. (6.9)–(6.10), in his units."""
    a = u["alpha"] / DEG
    rho = RHO0 * ca.exp(-out["altitude"] / HR) / (SLUG / FT**3)
    qr = 17_700.0 * ca.sqrt(rho) * (1e-4 * x["speed"] / FT) ** 3.07
    return {"leading_edge_heating": qr * (1.0672181 - 0.19213774e-1 * a + 0.21286289e-3 * a**2
                                          - 0.10117249e-5 * a**3)}  # fmt: skip


MODEL = EntryModel(DYN, AREA, betts_aero, lambda h: RHO0 * ca.exp(-h / HR))


def problem(intervals: int, constrained: bool) -> Problem:
    t = np.array([0.0, 2000.0])
    guess = Guess(
        t,
        {"radius": RE + np.array([260_000.0, 80_000.0]) * FT, "speed": np.array([25_600.0, 2_500.0]) * FT,
         "flight_path_angle": np.array([-1.0, -5.0]) * DEG, "heading": np.array([90.0, 10.0]) * DEG,
         "latitude": np.array([0.0, 25.0]) * DEG, "longitude": np.array([0.0, 75.0]) * DEG},
        {"alpha": np.array([17.4, 17.4]) * DEG, "bank": np.array([-75.0, 0.0]) * DEG},
    )  # fmt: skip
    phase = Phase(
        name="entry",
        states=STATE_NAMES,
        controls=("alpha", "bank"),
        ode=entry_ode(MODEL, betts_heating),
        duration=(500.0, 4000.0),
        guess=guess,
        initial={"radius": RE + 260_000.0 * FT, "longitude": 0.0, "latitude": 0.0, "speed": 25_600.0 * FT,
                 "flight_path_angle": -1.0 * DEG, "heading": 90.0 * DEG, "mass": MASS},
        final={"radius": RE + 80_000.0 * FT, "speed": 2_500.0 * FT, "flight_path_angle": -5.0 * DEG},
        state_bounds={"radius": (RE, RE + 300_000.0 * FT), "latitude": (-89 * DEG, 89 * DEG),
                      "flight_path_angle": (-89 * DEG, 89 * DEG), "speed": (100.0, 10_000.0)},
        control_bounds={"alpha": (-90 * DEG, 90 * DEG), "bank": (-89 * DEG, 1 * DEG)},
        path={"leading_edge_heating": (-np.inf, 70.0)} if constrained else {},
        scales={"mass": MASS, "longitude": 1.0, "latitude": 1.0, "heading": 1.0},
        intervals=intervals,
    )  # fmt: skip
    return Problem((phase,), maximize_final("entry", "latitude"))


def check(
    intervals: int, constrained: bool, lat_tol: float, time_tol: float, method: str = "hermite-simpson"
):
    res = solve(problem(intervals, constrained), SolverOptions(method))
    assert res.success, res.message
    ph = res.phase("entry")
    lat_ref, tf_ref = BETTS["constrained" if constrained else "unconstrained"]
    assert ph.final("latitude") / DEG == pytest.approx(lat_ref, abs=lat_tol)
    assert ph.duration == pytest.approx(tf_ref, abs=time_tol)
    planet = Planet("betts-earth", MU, RE, 0.0, 0.0)
    vehicle = VehicleModel(MASS, AREA, lambda m, a, c: (*betts_aero(m, a), 0.0 * a))
    rei = reintegrate(ph, DYN, vehicle, planet, ExponentialAtmosphere(RHO0, HR), method=method)
    # the controls flown as the transcription represents them (Hermite–Simpson: the quadratic through
    # each interval's points): 54 m / 6.2e-6 of the range at 40 intervals, 3.5 m at 100; linearly
    # between the points 1,586 m (1.8e-4) and 266 m (measured)
    assert rei.relative_defect < (1e-4 if method == "hermite-simpson" else 1e-3)
    return res, rei


def test_betts_shuttle_max_crossrange_coarse():
    check(40, False, lat_tol=1e-4, time_tol=0.1)


@pytest.mark.slow
def test_betts_shuttle_max_crossrange_published_digits():
    check(100, False, lat_tol=5e-5, time_tol=0.005)


@pytest.mark.slow
def test_betts_shuttle_max_crossrange_heating_limit():
    check(100, True, lat_tol=5e-5, time_tol=0.1)


def test_betts_shuttle_max_crossrange_radau_published_digits():
    check(60, False, lat_tol=5e-5, time_tol=0.005, method="radau")
