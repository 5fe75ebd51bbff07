"""The design parameters of seed 001's simultaneous design (bounds, 001 Table 3's optimum as the default
guess), the analytic initial guess of its two phases, and their clustered meshes
(:mod:`reentry.mdo.collocation.xv` builds the problem from them)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from reentry.mdo.collocation.problem import Guess, Parameter
from reentry.mdo.collocation.xv_surfaces import SHAPE_LOWER, SHAPE_PARAMETERS, SHAPE_UPPER
from reentry.planet import Planet

if TYPE_CHECKING:
    from reentry.mdo.collocation.xv import XVStudy

DEG = math.pi / 180.0


#: 001 Table 3's two-engine optimum, the default initial guess of the parameters (shape at l_f = 10 m)
TABLE3_TWO_ENGINE = {
    "length": 11.97,
    "width": 1.80 * 10 / 11.97,
    "height": 0.36 * 10 / 11.97,
    "ramp": 3.0 * DEG,
    "chord": 2.99 * 10 / 11.97,
    "sweep": 53.3 * DEG,
    "intake_area": 0.393,
    "gross_mass": 3744.0,
    "max_thrust": 40e3,
    "max_load_factor": 4.0,
    "propellant_mass": 482.0,
}


#: the starting point of :func:`reentry.mdo.collocation.xv_solve.solve_xv`: Table 3's airframe with a larger
#: intake and more propellant. With this project's PCTJ table and aerodynamics, Table 3's 0.393 m² has
#: no excess thrust from Mach 1 to 1.6 in level flight at any altitude under 50 kPa (−0.02 to −0.09 of
#: the weight; measured on the study's surfaces), and 482 kg does not reach Mach 5; from Table 3's own
#: numbers IPOPT ended in a local infeasibility.
START = {**TABLE3_TWO_ENGINE, "intake_area": 0.5, "gross_mass": 4700.0, "max_thrust": 30e3,
         "propellant_mass": 600.0}  # fmt: skip


def parameters(study: XVStudy, guess: Mapping | None = None) -> tuple[Parameter, ...]:
    """The design parameters with their bounds (shape box of the surfaces; l_f from the study)."""
    g = {**TABLE3_TWO_ENGINE, **(guess or {})}
    box = dict(zip(SHAPE_PARAMETERS, zip(SHAPE_LOWER, SHAPE_UPPER, strict=True), strict=True))
    box["ramp"] = (box["ramp"][0] * DEG, box["ramp"][1] * DEG)
    box["sweep"] = (box["sweep"][0] * DEG, box["sweep"][1] * DEG)
    bounds = {
        "length": study.length,
        **box,
        "intake_area": (0.1, 3.0),
        "gross_mass": (1000.0, 20000.0),
        "max_thrust": (1e3, 5e5),
        "max_load_factor": (1.5, 9.0),
        "propellant_mass": (50.0, 5000.0),
    }
    out = []
    for name, (lo, hi) in bounds.items():
        v = float(np.clip(g[name], lo, hi))
        out.append(Parameter(name, (lo, hi), v, abs(v)))
    return tuple(out)


def _profile(t, t0, t1, a, b):
    """A smooth step from a (at t0) to b (at t1)."""
    s = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return a + (b - a) * (3 * s * s - 2 * s**3)


def initial_guess(
    study: XVStudy, planet: Planet, p: Mapping, durations=(1200.0, 1200.0)
) -> tuple[Guess, Guess]:
    """A guess for both phases: the acceleration from lift-off to Mach 5 at full throttle along a line of
    constant dynamic pressure (0.8 of the limit; an exponential atmosphere, scale height 7.2 km), then a
    glide back at zero throttle with the dynamic pressure falling to the approach's, the heading turning
    uniformly over the flight, the ground track integrated from these (not closed: IPOPT closes it)."""
    t1, t2 = durations
    n = 200
    t = np.linspace(0.0, t1 + t2, 2 * n)
    v = np.where(t <= t1, _profile(t, 0.0, t1, 130.0, 1500.0), _profile(t, t1, t1 + t2, 1500.0, 130.0))
    q_hi = 0.8 * study.dynamic_pressure_max
    q = np.where(t <= t1, q_hi, _profile(t, t1, t1 + t2, q_hi, 0.5 * 1.225 * 130.0**2))
    h = np.clip(-7200.0 * np.log(2.0 * q / (1.225 * v * v)), 0.0, 35_000.0)
    h[0] = 0.0
    psi = study.heading + study.heading_change * t / (t1 + t2)
    if study.case == 2:
        psi = np.where(t <= t1, study.heading, study.heading + study.heading_change * (t - t1) / t2)
    gam = np.arcsin(np.clip(np.gradient(h, t) / v, -0.5, 0.5))
    ds = v * np.cos(gam) * np.gradient(t)
    lat = np.cumsum(ds * np.cos(psi)) / planet.radius
    lon = np.cumsum(ds * np.sin(psi)) / planet.radius
    lat, lon = lat - lat[0], lon - lon[0]
    mp, m0 = p["propellant_mass"], p["gross_mass"]
    mass = np.where(t <= t1, m0 - 0.8 * mp * t / t1, m0 - 0.8 * mp)
    states = {"radius": planet.radius + h, "longitude": lon, "latitude": lat, "speed": v,
              "flight_path_angle": gam, "heading": psi, "mass": mass}  # fmt: skip
    bank = 0.0 if study.case == 2 else 20.0 * DEG
    out = []
    for sel, ctl in (
        (t <= t1, {"alpha": 4.0 * DEG, "bank": bank, "throttle": 1.0, "elevon": 0.0}),
        (t >= t1, {"alpha": 7.0 * DEG, "bank": 20.0 * DEG, "throttle": 0.0, "elevon": 0.0}),
    ):
        tt = t[sel]
        out.append(Guess(tt, {k: s[sel] for k, s in states.items()},
                         {k: np.full(tt.size, c) for k, c in ctl.items()}))  # fmt: skip
    return out[0], out[1]


def clustered_mesh(n: int, start: bool, power: float = 2.0) -> tuple[float, ...]:
    """Mesh points in τ ∈ [0, 1], dense at the phase's start (the lift-off and climb, whose flight-path
    dynamics are fast at low speed) or at its end (the approach): τ = s^p or 1 − (1 − s)^p."""
    s = np.linspace(0.0, 1.0, n + 1)
    tau = s**power if start else 1.0 - (1.0 - s) ** power
    tau[0], tau[-1] = 0.0, 1.0
    return tuple(float(t) for t in tau)
