"""Seed 001's simultaneous design of the vehicle and its trajectory (Tsuchiya, Takenaka, Taguchi, §II–III):
the hypersonic experimental vehicle's geometry, gross mass, maximum thrust and maximum normal load factor
optimized together with the discretized states and controls of a two-phase flight — take-off and
acceleration to Mach 5, then the return to the take-off point — for minimum gross mass, by direct
collocation and IPOPT (001: SQP).

What the NLP holds (001 §II, Table 1):
- **design parameters** shared by the phases: l_f, and the shape at l_f = 10 m (w_f, h_f, c_w scaled by
  10/l_f; θ_f, Λ) inside the box the response surfaces were sampled on; the total intake area A_PCTJ;
  the gross mass; the maximum thrust T_max; the maximum normal load factor n_max; the loaded propellant;
- **aerodynamics**: 001 §II.D's response surfaces (:mod:`reentry.mdo.surrogates`), L/q, D/q, M/q of the
  geometry at 001's Mach numbers, quadratic in α and linear in δ_e, smooth over Mach; the shape enters
  by geometric similarity from l_f = 10 m;
- **geometry for the mass model**: Gaussian RBF surfaces (the same eq. 2) of the family's fuselage wetted
  area / l_f², fuselage volume / l_f³ and component centroids / l_f, fitted on meshes of the family
  (``hypersonic_xv``) at the same samples — 001's "vehicle definition" computing component sizes;
- **mass**: the HASA relations of :mod:`reentry.mass.hasa` written into the NLP (the same functions the
  numeric model :mod:`reentry.mass.hypersonic` calls), subsystems 10 % of gross, the tank 23.6 kg per m³
  of LH2, the ultimate load factor 1.5 n_max, and the PCTJ mass of the engine relation below; the
  gross-mass closure is an equality constraint of the NLP, as in 001 §II.B;
- **propulsion**: full-throttle thrust per intake area and I_sp over Mach and altitude
  (:mod:`reentry.trajectory.propulsion`), throttle a control, thrust ≤ T_max;
- **trim and stability** (001 §III): the pitching moment about the c.g. is zero with the elevon (a control
  bounded to ±10°), and dC_m/dα about the c.g. is negative; the c.g. moves as the propellant burns (tank
  centroid), dry components at their centroids;
- **take-off** (001: take-off run < 2,000 m): a ground roll at full thrust from rest to the lift-off speed
  at α 10° (lift = weight at Mach 0.3's coefficients), its length from the mean acceleration at 0.7 V_lo
  with a rolling friction of 0.03 (Raymer, *Aircraft Design*, §17.8); the flight starts at lift-off;
- **path limits**: 0 ≤ α ≤ 10°, −10° ≤ δ_e ≤ 10°, q ≤ 50 kPa, n ≤ n_max, thrust ≤ T_max, altitude ≥ 0;
- **ends**: Mach 5 at the end of the acceleration phase; the return ends over the take-off point at an
  approach altitude and speed, its heading the initial one turned by 360° (case 1, "final azimuth equal
  to the initial") or 180° (case 2, with zero bank in the acceleration phase); 5 % propellant margin;
  the tank at most 50 % of the fuselage volume.

The PCTJ engine mass: 001 estimates it by a "simplified design calculation" it does not publish; its four
optimal vehicles (Tables 3–4) fit m = a A_PCTJ + b n_engines with a = 3,290 kg/m², b = 232 kg to ±1 %
(least squares on the four rows, A_PCTJ read as the total intake area: read as per engine, the two- and
four-engine rows need masses per area 1.8× apart), the relation used here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from reentry.errors import InputError
from reentry.mass import hasa
from reentry.mass.hypersonic import LH2_DENSITY, TANK_UNIT_MASS_001
from reentry.mdo.collocation.models import SmoothAtmosphere
from reentry.mdo.collocation.problem import Constraint, Guess, Linkage, Objective, Parameter, Phase, Problem
from reentry.mdo.collocation.xv_guess import (
    TABLE3_TWO_ENGINE,
    clustered_mesh,
    initial_guess,
    parameters,
)
from reentry.mdo.collocation.xv_surfaces import (
    FIT_VERSION,
    GEOMETRY_OUTPUTS,
    SAMPLE_LOWER,
    SAMPLE_MARGIN,
    SAMPLE_UPPER,
    SHAPE_LOWER,
    SHAPE_PARAMETERS,
    SHAPE_UPPER,
    SMOOTHED_UP_TO_MACH,
    STUDY_MACH,
    SURFACES_VERSION,
    GeometryModel,
    SurfaceSamples,
    fit_surfaces,
    geometry_samples,
    load_samples,
    sample_surfaces,
    save_surfaces,
)
from reentry.planet import Planet
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.eom import STATE_NAMES, Forces

#: the study's names, and the surfaces' (re-exported: the study is used through this module)
__all__ = [
    "ENGINE_MASS_PER_AREA",
    "ENGINE_MASS_PER_ENGINE",
    "FIT_VERSION",
    "GEOMETRY_OUTPUTS",
    "SAMPLE_LOWER",
    "SAMPLE_MARGIN",
    "SAMPLE_UPPER",
    "SHAPE_LOWER",
    "SHAPE_PARAMETERS",
    "SHAPE_UPPER",
    "SMOOTHED_UP_TO_MACH",
    "STUDY_MACH",
    "SURFACES_VERSION",
    "TABLE3_TWO_ENGINE",
    "GeometryModel",
    "SurfaceSamples",
    "XVModels",
    "XVStudy",
    "derived",
    "engine_mass",
    "fit_surfaces",
    "geometry_of",
    "geometry_samples",
    "geometry_values",
    "initial_guess",
    "load_samples",
    "masses",
    "parameters",
    "sample_surfaces",
    "save_surfaces",
    "shape_of",
    "takeoff",
    "xv_ode",
    "xv_problem",
]

DEG = math.pi / 180.0
#: PCTJ mass relation m = a A + b n fitted to 001 Tables 3–4 (module docstring)
ENGINE_MASS_PER_AREA = 3290.0
ENGINE_MASS_PER_ENGINE = 232.0
ROLLING_FRICTION = 0.03
TAKEOFF_ALPHA = 10.0 * DEG
#: the return phase's duration bounds [s]
RETURN_DURATION = (60.0, 5000.0)


def engine_mass(intake_area, engine_count: int):
    """PCTJ engines [kg] of total intake area [m²] (fit to 001 Tables 3–4, module docstring)."""
    return ENGINE_MASS_PER_AREA * intake_area + ENGINE_MASS_PER_ENGINE * engine_count


# ---------------------------------------------------------------------------------------------------
# the study


@dataclass(frozen=True)
class XVStudy:
    """001's problem (SI, radians): engine count, case (1: final azimuth equal to the initial, the return
    turning 360° in all; 2: +180° and zero bank in the acceleration phase), limits and bounds.

    ``heading``: initial azimuth [rad]; ``approach``: (max altitude [m], max speed [m/s]) over the
    take-off point at the end; ``intervals``: Hermite–Simpson intervals per phase."""

    engine_count: int = 2
    case: int = 1
    takeoff_run_max: float = 2000.0
    propellant_margin: float = 0.05
    tank_share: float = 0.5
    alpha: tuple[float, float] = (0.0, 10.0 * DEG)
    elevon: tuple[float, float] = (-10.0 * DEG, 10.0 * DEG)
    bank_max: float = 70.0 * DEG
    dynamic_pressure_max: float = 50e3
    final_mach: float = 5.0
    heading: float = 90.0 * DEG
    approach: tuple[float, float] = (1000.0, 150.0)
    approach_floor: float = 0.0
    """the return phase's lowest altitude [m] (and the approach gate's lower end)"""
    length: tuple[float, float] = (9.0, 16.0)
    intervals: tuple[int, int] = (30, 30)
    stability_margin: float = 0.0
    trim: bool = True
    stability: bool = True
    tank: bool = True
    stability_mach: float = 0.0
    """the static stability is constrained above this Mach number only (0: at every one, as 001 does)"""
    tps_unit_mass: float = hasa.HASA_TPS_UNIT_MASS
    fixed: Mapping = field(default_factory=dict)
    acceleration_duration: tuple[float, float] = (60.0, 3000.0)
    coarse_duration_max: float = 1200.0
    """the acceleration phase's longest duration [s] on the coarse meshes of :func:`.xv_solve.solve_xv`:
    there a long phase's long intervals step over the transonic thrust deficit (at 16 intervals the
    optimum flew 2,747 s on a 0.19 m² intake and its re-integration missed by 53–60 %); on the study's
    mesh the bound is ``acceleration_duration``'s again"""

    def __post_init__(self) -> None:
        if self.case not in (1, 2):
            raise InputError("case", f"must be 1 or 2, got {self.case}")
        if self.engine_count < 1:
            raise InputError("engine_count", f"needs at least one engine, got {self.engine_count}")
        if not (0.0 <= self.approach_floor < self.approach[0]):
            raise InputError(
                "approach_floor",
                f"must be in [0, {self.approach[0]}) m (the gate's top), got {self.approach_floor}",
            )

    @property
    def heading_change(self) -> float:
        return 2.0 * math.pi if self.case == 1 else math.pi


@dataclass(frozen=True)
class XVModels:
    """What the NLP evaluates: aerodynamic surfaces (``forces(geometry, mach, α, δ_e, xp)`` → L/q,
    D/q, M/q), geometry surfaces, smooth propulsion (thrust per area, I_sp), smooth atmosphere."""

    aero: object
    geometry: GeometryModel
    propulsion: object
    atmosphere: SmoothAtmosphere


def shape_of(p: Mapping) -> list:
    """The shape inputs (XV_INPUTS order, at l_f = 10 m, degrees as the surfaces take them) of the
    parameters ``p`` (radians for ramp and sweep)."""
    return [p["width"], p["height"], p["ramp"] / DEG, p["chord"], p["sweep"] / DEG]


def geometry_of(p: Mapping) -> dict:
    """The vehicle's hypersonic_xv geometry parameters (absolute) from the NLP parameters."""
    k = p["length"] / 10.0
    return {
        "fuselage_length_m": p["length"],
        "fuselage_width_m": p["width"] * k,
        "fuselage_height_m": p["height"] * k,
        "ramp_angle_deg": p["ramp"] / DEG,
        "wing_root_chord_m": p["chord"] * k,
        "wing_sweep_deg": p["sweep"] / DEG,
    }


def _wing(p: Mapping, family, xp):
    """The family's trapezoidal wing (taper and semispan ratio fixed at the family's values) as HASA needs
    it: exposed area, aspect ratio, mid-chord sweep, theoretical (centre-line) area."""
    k = p["length"] / 10.0
    cr = p["chord"] * k
    ct = family.wing_taper * cr
    b = family.wing_semispan_ratio * cr
    area = b * (cr + ct)
    span = 2.0 * b
    mid = xp.atan(xp.tan(p["sweep"]) + (ct - cr) / (2.0 * b))
    half_body = 0.5 * p["width"] * k
    c0 = cr + half_body * (cr - ct) / b
    return area, span * span / area, mid, area + half_body * (cr + c0)


def _aux_names(models: XVModels) -> tuple[list[str], list[str]]:
    """Names of the auxiliary NLP parameters: the aerodynamic coefficients [output][Mach][power] and the
    geometry values."""
    k = len(models.aero.mach)
    aero = [f"aero_{o}_{j}_{i}" for o in range(3) for j in range(k) for i in range(4)]
    return aero, [f"geo_{n}" for n in GEOMETRY_OUTPUTS]


def derived(models: XVModels, p: Mapping, xp=ca) -> tuple[list, dict]:
    """The aerodynamic coefficients (nested [output][Mach][power], :meth:`XVAeroModel.coefficients`) and
    the geometry values of the parameters ``p``: read from the auxiliary parameters when ``p`` has them
    (inside the NLP, where equality constraints tie them to the surfaces once, so that each collocation
    point evaluates three quadratics instead of 96 surfaces), else evaluated from the surfaces."""
    if "geo_body_area" in p:
        k = len(models.aero.mach)
        coef = [[[p[f"aero_{o}_{j}_{i}"] for i in range(4)] for j in range(k)] for o in range(3)]
        return coef, geometry_values(models, p, xp)
    return models.aero.coefficients(geometry_of(p), xp), geometry_values(models, p, xp)


def geometry_values(models: XVModels, p: Mapping, xp=ca) -> dict:
    """The geometry values of the parameters ``p`` (auxiliary parameters in the NLP, else the surfaces)."""
    if "geo_body_area" in p:
        return {n: p[f"geo_{n}"] for n in GEOMETRY_OUTPUTS}
    return models.geometry.values(shape_of(p), p["length"], xp)


def masses(study: XVStudy, models: XVModels, p: Mapping, xp=ca) -> tuple[dict, dict]:
    """001's component masses [kg] and their x positions [m] at the parameters ``p`` (symbols or
    floats): the rows of 001 Tables 3–4, in the NLP (the gross mass is the parameter ``gross_mass``)."""
    from reentry.geometry.families import get_family

    family = get_family("hypersonic_xv").parse({**study.fixed, "engine_count": study.engine_count})
    geo = geometry_values(models, p, xp)
    lf, m0, mp = p["length"], p["gross_mass"], p["propellant_mass"]
    k = lf / 10.0
    n_ult = 1.5 * p["max_load_factor"]
    q_max = study.dynamic_pressure_max
    depth = family.fuselage_depth_ratio * p["height"]  # the hull's full depth (1: h_f)
    d_be = xp.sqrt(4.0 * p["width"] * depth * k * k / math.pi)
    wing_area, aspect, mid, theoretical = _wing(p, family, xp)
    m = {
        "fuselage": hasa.body_mass(lf, d_be, geo["body_area"], n_ult, q_max),
        "wing": hasa.wing_mass(
            m0 - mp, n_ult, wing_area, aspect, family.wing_taper, family.thickness_ratio, mid, xp=xp
        ),
        "vertical tail": 2.0 * hasa.vertical_tail_mass(0.5 * family.tail_area_ratio * theoretical),
        "PCTJ engines": engine_mass(p["intake_area"], study.engine_count),
        "thrust structure": hasa.thrust_structure_mass(airbreathing_thrust=p["max_thrust"]),
        "tank": hasa.tank_mass(mp / LH2_DENSITY, TANK_UNIT_MASS_001),
        "thermal protection system": study.tps_unit_mass * hasa.tps_area(geo["body_area"], wing_area),
        "landing gear": hasa.landing_gear_mass(m0),
        "subsystems": 0.1 * m0,
        "propellant": mp,
    }
    x_engine = (family.engine_station + 0.5 * family.engine_length_m / 10.0) * lf
    x = {
        "fuselage": geo["x_body"],
        "wing": geo["x_wing"],
        "vertical tail": geo["x_tail"],
        "PCTJ engines": x_engine,
        "thrust structure": x_engine,
        "tank": geo["x_tank"],
        "thermal protection system": geo["x_tps"],
        "landing gear": 0.6 * lf,
        "propellant": geo["x_tank"],
    }
    dry = [n for n in x if n != "propellant"]
    x["subsystems"] = sum(m[n] * x[n] for n in dry) / sum(m[n] for n in dry)
    return m, x


#: the scale of the stability path constraint, dC_m/dα as M/(q l_f³) per rad
STABILITY_SCALE = 1e-3


def centre_of_gravity(study: XVStudy, models: XVModels, p: Mapping, mass, xp=ca):
    """x of the c.g. [m] with ``mass`` [kg] on board: the dry components at their centroids
    (:func:`masses`), the propellant left at the tank's."""
    m, xs = masses(study, models, p, xp)
    dry_mass = p["gross_mass"] - p["propellant_mass"]
    dry_moment = sum(m[n] * xs[n] for n in m if n != "propellant")
    return (dry_moment + (mass - dry_mass) * xs["propellant"]) / mass


def pitching_moment(lq, dq, mq, alpha, x_cg, length, xp=ca):
    """The pitching moment about the c.g. ``x_cg`` [m] as M/(q l_f³) (nose up positive) from the
    surfaces' L/q, D/q [m²] and M/q [m³] about the family's moment point, 0.6 l_f."""
    normal = lq * xp.cos(alpha) + dq * xp.sin(alpha)
    return (mq + (x_cg - 0.6 * length) * normal) / length**3


def takeoff(study: XVStudy, models: XVModels, p: Mapping, xp=ca) -> dict:
    """Lift-off speed [m/s], ground-roll length [m] and the thrust at the start of the roll [N]
    (module docstring)."""
    air = models.atmosphere
    rho0 = xp.exp(air.log_density(0.0))
    coef, _ = derived(models, p, xp)
    lq, _, _ = models.aero.forces_from(coef, 0.3, TAKEOFF_ALPHA, 0.0, xp)
    m0, g0 = p["gross_mass"], 9.80665
    v_lo = xp.sqrt(2.0 * m0 * g0 / (rho0 * lq))
    thrust = models.propulsion.thrust_per_area(0.0, 0.0) * p["intake_area"]
    v7 = 0.7 * v_lo
    a7 = v7 / air.speed_of_sound(0.0)
    l7, d7, _ = models.aero.forces_from(coef, a7, 0.0, 0.0, xp)
    q7 = 0.5 * rho0 * v7 * v7
    accel = (thrust - q7 * d7 - ROLLING_FRICTION * (m0 * g0 - q7 * l7)) / m0
    return {"speed": v_lo, "run": v_lo * v_lo / (2.0 * accel), "thrust": thrust}


def xv_ode(study: XVStudy, models: XVModels, dynamics: SphericalRotating):
    """Phase dynamics: controls α, bank, throttle, elevon; outputs altitude, Mach, dynamic pressure,
    thrust, load factor (lift over weight at g0), the margins to T_max and n_max, C_m about the c.g.
    (as M/(q l_f³)) and its α derivative."""
    air = models.atmosphere

    def ode(x, u, p):
        y = [x[n] for n in dynamics.state_names]
        alpha, bank, throttle, elevon = u["alpha"], u["bank"], u["throttle"], u["elevon"]
        h, v, mass = dynamics.altitude(y), dynamics.speed(y), x["mass"]
        rho = air.density(h)
        mach = v / air.speed_of_sound(h)
        coef, _ = derived(models, p, ca)
        lq, dq, mq = models.aero.forces_from(coef, mach, alpha, elevon, ca)
        q = 0.5 * rho * v * v
        thrust = throttle * models.propulsion.thrust_per_area(mach, h) * p["intake_area"]
        mdot = thrust / (9.80665 * models.propulsion.specific_impulse(mach, h))
        forces = Forces(q * lq / mass, q * dq / mass, 0.0 * v, thrust / mass, mdot)
        deriv = dynamics.derivatives(y, forces, alpha, bank, ca)
        moment = pitching_moment(lq, dq, mq, alpha, centre_of_gravity(study, models, p, mass), p["length"])
        out = {
            "altitude": h,
            "mach": mach,
            "dynamic_pressure": q,
            "thrust": thrust,
            "thrust_margin": thrust - p["max_thrust"],
            "load_factor": q * lq / (mass * 9.80665),
            "load_margin": q * lq / (mass * 9.80665) - p["max_load_factor"],
            "pitching_moment": moment,
            "stability": _gated(ca.jacobian(moment, alpha), mach, study.stability_mach),
        }
        return deriv, out

    return ode


def _gated(slope, mach, mach_min: float):
    """The stability output: dC_m/dα everywhere (001: "the vehicle always satisfies ... the longitudinal
    static stability condition"), or only above ``mach_min`` > 0, smoothly gated over ±0.05. The gate was
    1.2 while the panel method put the subsonic neutral point at 42 % of l_f, ahead of any c.g. the
    engines allow (issue 17, fixed by the base wake: 63.7 % at Mach 0.3, behind 001's 57 % c.g.)."""
    if mach_min <= 0.0:
        return slope
    return slope * 0.5 * (1.0 + ca.tanh((mach - mach_min) / 0.05))


def xv_problem(
    study: XVStudy,
    models: XVModels,
    planet: Planet,
    guess: Mapping | None = None,
    phase_guesses: tuple[Guess, Guess] | None = None,
    fixed_vehicle: bool = False,
) -> Problem:
    """001's two-phase problem (module docstring) for minimum gross mass; ``fixed_vehicle``: the airframe
    of ``guess`` held (l_f and the shape; the engines, masses, T_max and n_max free; no tank constraint:
    Table 3's hull, h_f as its depth, holds 185 kg of LH2 in half its volume) — the optional first step
    of :func:`.xv_solve.solve_xv`. (The whole of 001 Table 3's vehicle cannot be held: with this
    project's models its excess thrust is negative from Mach 1 to 1.6 in level flight at any altitude
    under the 50 kPa limit, −0.02 to −0.09 of its weight; a larger intake does.)"""
    design = parameters(study, guess)
    if fixed_vehicle:
        held = ("length", *SHAPE_PARAMETERS)
        design = tuple(
            Parameter(q.name, (q.guess, q.guess), q.guess, q.scale) if q.name in held else q for q in design
        )
    p0 = {q.name: q.guess for q in design}
    g1, g2 = phase_guesses or initial_guess(study, planet, p0)
    coef0, geo0 = derived(models, p0, np)
    aero_names, geo_names = _aux_names(models)
    aux0 = [float(c) for per in coef0 for cs in per for c in cs] + [float(geo0[n]) for n in GEOMETRY_OUTPUTS]
    aux_scale = [max(abs(v), 1e-3) for v in aux0]
    aux = tuple(
        Parameter(n, (-np.inf, np.inf), v, sc)
        for n, v, sc in zip(aero_names + geo_names, aux0, aux_scale, strict=True)
    )
    pars = design + aux
    dyn = SphericalRotating.of(planet, "point_mass", rotation=True)
    ode = xv_ode(study, models, dyn)
    r0 = planet.radius
    path = {
        "dynamic_pressure": (-np.inf, study.dynamic_pressure_max),
        "thrust_margin": (-np.inf, 0.0),
        "load_margin": (-np.inf, 0.0),
    }
    if study.trim:
        path["pitching_moment"] = (0.0, 0.0)
    if study.stability:
        path["stability"] = (-np.inf, -study.stability_margin)
    scales = {
        "mass": p0["gross_mass"], "longitude": 0.01, "latitude": 0.01, "heading": 1.0,
        "flight_path_angle": 0.1, "thrust_margin": 1e4, "load_margin": 1.0, "pitching_moment": 1e-3,
        "stability": STABILITY_SCALE, "throttle": 1.0, "elevon": 0.1, "alpha": 0.1, "bank": 1.0,
    }  # fmt: skip
    states = {
        "radius": (r0, r0 + 40_000.0),
        "speed": (20.0, 2500.0),
        "flight_path_angle": (-0.6, 0.6),
        "latitude": (-0.2, 0.2),
        "longitude": (-0.2, 0.2),
        "mass": (500.0, 20000.0),
    }
    bank1 = (0.0, 0.0) if study.case == 2 else (-study.bank_max, study.bank_max)
    controls = {"alpha": study.alpha, "elevon": study.elevon, "throttle": (0.0, 1.0)}
    rates = {"alpha": 2.0 * DEG, "bank": 10.0 * DEG, "elevon": 5.0 * DEG}
    ctl = ("alpha", "bank", "throttle", "elevon")
    acc = Phase(
        "acceleration", STATE_NAMES, ctl, ode, study.acceleration_duration, g1,
        initial={"radius": r0, "longitude": 0.0, "latitude": 0.0, "flight_path_angle": (0.0, 0.2),
                 "heading": study.heading},
        state_bounds=states, control_bounds={**controls, "bank": bank1},
        rate_limits={k: r for k, r in rates.items() if not (k == "bank" and study.case == 2)},
        path=path, scales=scales, intervals=study.intervals[0],
        mesh=clustered_mesh(study.intervals[0], start=True),
    )  # fmt: skip
    ret = Phase(
        "return", STATE_NAMES, ctl, ode, RETURN_DURATION, g2,
        final={"radius": (r0 + study.approach_floor, r0 + study.approach[0]),
               "speed": (20.0, study.approach[1]), "longitude": 0.0, "latitude": 0.0,
               "heading": study.heading + study.heading_change},
        state_bounds={**states, "radius": (r0 + study.approach_floor, states["radius"][1])},
        control_bounds={**controls, "bank": (-study.bank_max, study.bank_max)},
        rate_limits=rates, path=path, scales=scales, intervals=study.intervals[1],
        mesh=clustered_mesh(study.intervals[1], start=False),
        initial_time=(study.acceleration_duration[0], study.acceleration_duration[1]),
    )  # fmt: skip
    air = models.atmosphere

    def closure(e):
        p = {q.name: e.parameter(q.name) for q in pars}
        m, _ = masses(study, models, p)
        return p["gross_mass"] - sum(m.values())

    def to(key):
        def f(e):
            p = {q.name: e.parameter(q.name) for q in pars}
            return takeoff(study, models, p)[key]

        return f

    def mach_end(e):
        h = e.final("acceleration", "radius") - r0
        return e.final("acceleration", "speed") - study.final_mach * air.speed_of_sound(h)

    def tank(e):
        p = {q.name: e.parameter(q.name) for q in pars}
        geo = geometry_values(models, p, ca)
        return p["propellant_mass"] / LH2_DENSITY - study.tank_share * geo["fuselage_volume"]

    # the 103 surfaces as one SX function of the design parameters, called once in the NLP (a plain MX
    # expression of them expands to a graph whose Hessian costs ~100 times more)
    sym = ca.SX.sym("design", len(design))
    coef, geo = derived(models, {q.name: sym[i] for i, q in enumerate(design)}, ca)
    values = ca.vertcat(*[c for per in coef for cs in per for c in cs], *[geo[n] for n in GEOMETRY_OUTPUTS])
    surface_fn = ca.Function("surfaces", [sym], [values])
    aux_scale_dm = ca.DM(aux_scale)

    def surfaces(e):
        v = surface_fn(ca.vertcat(*[e.parameter(q.name) for q in design]))
        return (ca.vertcat(*[e.parameter(q.name) for q in aux]) - v) / aux_scale_dm

    constraints = (
        Constraint("surfaces", surfaces, 0.0, 0.0, 1.0),
        Constraint("mass_closure", closure, 0.0, 0.0, 100.0),
        Constraint(
            "initial_mass",
            lambda e: e.initial("acceleration", "mass") - e.parameter("gross_mass"),
            0.0,
            0.0,
            100.0,
        ),
        Constraint(
            "lift_off_speed", lambda e: e.initial("acceleration", "speed") - to("speed")(e), 0, 0, 10.0
        ),
        Constraint("takeoff_run", to("run"), -np.inf, study.takeoff_run_max, 100.0),
        Constraint(
            "takeoff_thrust", lambda e: to("thrust")(e) - e.parameter("max_thrust"), -np.inf, 0.0, 1e4
        ),
        Constraint("final_mach", mach_end, 0.0, np.inf, 100.0),
        Constraint(
            "propellant_margin",
            lambda e: (
                (e.parameter("gross_mass") - e.final("return", "mass")) * (1 + study.propellant_margin)
                - e.parameter("propellant_mass")
            ),
            -np.inf,
            0.0,
            10.0,
        ),
        Constraint("tank_volume", tank, -np.inf, 0.0, 1.0),
    )
    if fixed_vehicle or not study.tank:  # the held airframe's hull cannot hold the propellant (issue 17)
        constraints = tuple(c for c in constraints if c.name != "tank_volume")
    objective = Objective(lambda e: e.parameter("gross_mass"))
    return Problem(
        (acc, ret),
        objective,
        pars,
        (Linkage("acceleration", "return"),),
        constraints,
    )
