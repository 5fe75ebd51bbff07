"""Seed 001's simultaneous vehicle-and-trajectory design from a case file's ``[codesign]`` table
(``reentry trajopt``): fit (or load) the response surfaces, build
:func:`reentry.mdo.collocation.xv.xv_problem`, solve it (a coarse mesh first, then the case's), report
the vehicle found with its mass breakdown beside the numeric mass model of the family's mesh, and
re-integrate both phases by the simulator with the optimal controls."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from reentry.cases import build
from reentry.cases.trajopt import TRANSCRIPTIONS
from reentry.config import CaseFile, CaseFileError
from reentry.mdo.collocation import CollocationResult, SolverOptions, xv
from reentry.mdo.collocation.models import SmoothAtmosphere
from reentry.mdo.collocation.reintegrate import Reintegration, reintegrate
from reentry.mdo.collocation.xv_solve import Refining, StepRecord, solve_xv
from reentry.trajectory.dynamics import SphericalRotating


@dataclass(frozen=True)
class CodesignRun:
    """The optimum, the vehicle found (family parameters), its mass rows from the NLP and from the
    numeric mass model on the family's mesh, and the re-integration of each phase."""

    result: CollocationResult
    study: xv.XVStudy
    geometry: dict
    masses: dict
    mesh_masses: dict
    reintegration: tuple[Reintegration, ...]
    steps: tuple[tuple[str, bool, int], ...]
    converged: CollocationResult | None = None
    """the last step that converged, when a later one did not (its design and flight, re-integrated in
    ``converged_reintegration``); None when the whole sequence converged or its first step failed"""
    converged_reintegration: tuple[Reintegration, ...] = ()
    trim: dict | None = None
    """:func:`reentry.mdo.collocation.xv_trim.trim_summary` of the flight reported (the optimum, or the
    last converged step's when a later one failed), with ``flight`` naming it; None when the study asks
    for neither trim nor stability or no step converged"""


def study_of(case: CaseFile) -> xv.XVStudy:
    """The ``[codesign]`` table in SI."""
    s = case.codesign
    d = math.radians
    return xv.XVStudy(
        engine_count=s.engine_count,
        case=s.case,
        takeoff_run_max=s.takeoff_run_max_m,
        propellant_margin=s.propellant_margin,
        tank_share=s.tank_share,
        alpha=(0.0, d(s.alpha_max_deg)),
        elevon=(-d(s.elevon_max_deg), d(s.elevon_max_deg)),
        bank_max=d(s.bank_max_deg),
        dynamic_pressure_max=s.max_dynamic_pressure_Pa,
        final_mach=s.final_mach,
        heading=d(s.heading_deg),
        approach=(s.approach_altitude_max_m, s.approach_speed_max_m_s),
        approach_floor=s.approach_altitude_min_m,
        length=(s.length_min_m, s.length_max_m),
        intervals=(s.intervals, s.intervals),
        fixed=family_fixed(s),
    )


#: the ``[codesign]`` entries that are family parameters held fixed in the sampled vehicles and the mass
#: model (001 gives none of them; see their descriptions in :class:`reentry.config.trajopt_spec.CodesignSpec`)
FAMILY_FIXED = ("engine_station", "fuselage_depth_ratio", "wing_station", "wing_taper")


def family_fixed(spec) -> dict:
    """The family parameters the ``[codesign]`` table ``spec`` holds fixed (:data:`FAMILY_FIXED`)."""
    return {k: getattr(spec, k) for k in FAMILY_FIXED}


#: mesh of the sampled vehicles: the family's default (0.1 m panels, 12 per wing chord). On 0.2 m panels
#: and 8 per chord the panel method's solve breaks down on about half of the sampled shapes (L/q of 10⁶ to
#: 10¹¹ m² at Mach 0.3–1.1, measured on the study's 30 samples), in about the same time per vehicle.
SURFACE_MESH: dict = {}


def _surface_inputs(spec):
    """The Latin-hypercube shapes the surfaces are fitted on (XV_INPUTS order, l_f = 10 m)."""
    from reentry.mdo.surrogates import latin_hypercube

    return latin_hypercube(spec.surface_samples, xv.SAMPLE_LOWER, xv.SAMPLE_UPPER, seed=spec.surface_seed)


def _fixed(spec) -> dict:
    """Family parameters held fixed in the sampled vehicles: the mesh, the engine count, and the engine
    boxes sized for 001's intake area per engine at l_f = 10 m (Table 3's two-engine 0.393 m² total
    at 11.97 m, scaled by similarity: the surfaces do not take A_PCTJ, as 001's do not)."""
    per_engine = 0.393 * (10.0 / 11.97) ** 2 / spec.engine_count
    return {**SURFACE_MESH, "engine_count": spec.engine_count, "engine_intake_area_m2": per_engine,
            **family_fixed(spec)}  # fmt: skip


#: the highest altitude the study's flight may reach [m] (the NLP's bound is 40 km); the atmosphere must
#: reach it (a table that ends below is refused)
FLIGHT_CEILING = 60_000.0


def _atmosphere(case: CaseFile, base_dir: str | Path, source: str):
    """The case's atmosphere up to :data:`FLIGHT_CEILING` (a ``[codesign]`` file has no entry state)."""
    with build.case_key(source, "atmosphere"):
        return build.atmosphere(case.atmosphere, base_dir, FLIGHT_CEILING)


def models_of(case: CaseFile, base_dir: str | Path, source: str, progress=None) -> xv.XVModels:
    """The NLP's models: the aerodynamic and geometry surfaces (loaded from ``surfaces_file`` when it
    holds surfaces of the same samples, seed and engine count, else fitted and saved there), the
    default precooled-turbojet table, the case's atmosphere."""
    from reentry.mdo.collocation.propulsion import SmoothPropulsion
    from reentry.trajectory.propulsion import precooled_turbojet

    spec = case.codesign
    path = Path(base_dir) / spec.surfaces_file
    key = _surfaces_key(spec)
    samples = xv.load_samples(path, key)
    if samples is None:
        samples = xv.sample_surfaces(_surface_inputs(spec), spec.engine_count, _fixed(spec), progress)
        xv.save_surfaces(path, key, samples)
    aero, geometry = xv.fit_surfaces(samples)
    atmosphere = SmoothAtmosphere.of(_atmosphere(case, base_dir, source), (-2000.0, FLIGHT_CEILING))
    return xv.XVModels(aero, geometry, SmoothPropulsion.of(precooled_turbojet()), atmosphere)


def _surfaces_key(spec) -> dict:
    """What the sampled vehicles of the response surfaces depend on (a surfaces file of another key is
    sampled anew)."""
    key = {"samples": spec.surface_samples, "seed": spec.surface_seed, "engines": spec.engine_count,
           "mesh": SURFACE_MESH, "version": xv.SURFACES_VERSION, **family_fixed(spec)}  # fmt: skip
    key["depth_ratio"] = key.pop("fuselage_depth_ratio")  # the name files written before carry
    return key


def mesh_masses(study: xv.XVStudy, parameters: dict) -> dict:
    """The numeric mass model of the family (:mod:`reentry.mass.hypersonic`, on the family's mesh of the
    vehicle found, not the geometry surfaces) at the optimum's gross mass: the rows to set beside the
    NLP's."""
    from reentry.geometry.families import vehicle_geometry
    from reentry.geometry.vehicle import vehicle_from_mesh
    from reentry.mass.hypersonic import HypersonicInputs, hypersonic_components

    geom = xv.geometry_of(parameters)
    params = {**study.fixed, **geom, "engine_count": study.engine_count,
              "engine_intake_area_m2": parameters["intake_area"] / study.engine_count}  # fmt: skip
    mesh, quantities = vehicle_geometry("hypersonic_xv", params)
    vehicle = vehicle_from_mesh("xv", "hypersonic_xv", params, mesh, quantities)
    x = HypersonicInputs(
        propellant_mass=parameters["propellant_mass"],
        engine_mass=float(xv.engine_mass(parameters["intake_area"], study.engine_count)),
        max_thrust=parameters["max_thrust"],
        ultimate_load_factor=1.5 * parameters["max_load_factor"],
        max_dynamic_pressure=study.dynamic_pressure_max,
        tps_unit_mass=study.tps_unit_mass,
    )
    rows = hypersonic_components(vehicle, x, parameters["gross_mass"], ())
    return {c.item.name: float(c.item.mass) for c in rows}


def reintegration_engines(models: xv.XVModels, intake_area: float, grid=(601, 801)):
    """The NLP's propulsion (B-splines of thrust per intake area and I_sp) as the simulator's table over
    Mach 0-6 and 0-40 km, on a grid fine enough that its bilinear interpolation is not the
    re-integration's miss: on 001's refined design step (77/103 intervals) a 0.05 Mach x 250 m grid
    re-integrated the acceleration 2.95 km (0.75 % of its path) off, this 0.01 x 50 m grid 266 m
    (0.068 %); the return was unchanged."""
    from reentry.trajectory.vehicle import Propulsion

    mach = np.linspace(0.0, 6.0, grid[0])
    alt = np.linspace(0.0, 40_000.0, grid[1])
    mm, hh = np.meshgrid(mach, alt, indexing="ij")
    fa, isp = models.propulsion.numpy(mm, hh)
    return Propulsion(mach, alt, fa * intake_area, isp)


def _reintegrate(result, study, models, planet, atmosphere, method) -> tuple[Reintegration, ...]:
    """Both phases flown by the simulator (DOP853) with the optimal α, bank, throttle and elevon as the
    transcription ``method`` represents them, the aerodynamics and propulsion of the optimum's vehicle
    (the NLP's surfaces, as numbers)."""
    from reentry.trajectory import VehicleModel

    p = dict(result.parameters)
    geom = xv.geometry_of(p)

    def aero(mach, alpha, controls):
        elevon = np.asarray(controls.get("elevon", 0.0), float)
        lq, dq, _ = models.aero.forces(geom, np.asarray(mach, float), np.asarray(alpha, float), elevon, np)
        return lq, dq, np.zeros_like(np.asarray(lq, float))

    engines = reintegration_engines(models, p["intake_area"])
    out = []
    dyn = SphericalRotating.of(planet, "point_mass", rotation=True)
    for ph in result.phases:
        model = VehicleModel(float(ph.states["mass"][0]), 1.0, aero, engines, name="xv")
        out.append(
            reintegrate(
                ph, dyn, model, planet, atmosphere, "point_mass", True, 1e-9, ("elevon",), True, method
            )
        )
    return tuple(out)


def run_codesign(
    case: CaseFile,
    base_dir: str | Path,
    source: str = "<case>",
    intervals: int | None = None,
    transcription: str | None = None,
    print_level: int = 0,
    progress=None,
    record_dir: str | Path | None = None,
    resume: bool = False,
) -> CodesignRun:
    """Solve the case's ``[codesign]`` problem in :func:`reentry.mdo.collocation.xv_solve.solve_xv`'s steps
    (design, tank, trim and stability on a coarse mesh, then the case's mesh); the vehicle's mass rows by
    the NLP and by the numeric model on its mesh; both phases re-integrated when it converges, else the
    last converged step's (kept beside the failed step's violations). ``record_dir``: each converged step
    is written there as it finishes; with ``resume`` the steps found there (of the same case, surfaces
    and options) are read back instead of solved again, otherwise they are solved anew."""
    if case.codesign is None:
        raise CaseFileError(source, "codesign", "needs a [codesign] table")
    study = study_of(case)
    if intervals is not None:
        study = replace(study, intervals=(intervals, intervals))
    models = models_of(case, base_dir, source, progress)
    planet, _ = build.planet(case.planet)
    atmosphere = _atmosphere(case, base_dir, source)
    method = TRANSCRIPTIONS[transcription or "hs"]
    acceptable = {"acceptable_tol": case.codesign.acceptable_tolerance, "acceptable_iter": 10}
    opts = SolverOptions(
        method, max_iterations=case.codesign.max_iterations, print_level=print_level, ipopt=acceptable
    )
    record = None
    if record_dir is not None:
        key = repr((_surfaces_key(case.codesign), xv.FIT_VERSION, case.planet, case.atmosphere))
        record = StepRecord(Path(record_dir), key)
        if not resume:
            record.clear()
    spec = case.codesign
    refining = None
    if spec.refine_tolerance is not None:
        refining = Refining(spec.refine_tolerance, spec.refine_passes, spec.refine_max_intervals)
    result, steps, converged = solve_xv(
        study, models, planet, opts, record=record, refinement=refining, initial=spec.initial_guess
    )
    p = dict(result.parameters)
    numeric = {k: float(v) for k, v in xv.masses(study, models, p, np)[0].items()}
    rei = _reintegrate(result, study, models, planet, atmosphere, method) if result.success else ()
    trim = _trim(study, models, result if result.success else converged, steps)
    if result.success or converged is None:
        converged, earlier = None, ()
    else:
        earlier = _reintegrate(converged, study, models, planet, atmosphere, method)
    return CodesignRun(result, study, xv.geometry_of(p), numeric, mesh_masses(study, p), rei, tuple(steps),
                       converged, earlier, trim)  # fmt: skip


def last_converged(steps) -> str:
    """The name of the last step of ``steps`` ((name, success, iterations) rows) that converged."""
    return next(n for n, ok, _ in reversed(steps) if ok)


def _trim(study: xv.XVStudy, models: xv.XVModels, flown, steps) -> dict | None:
    """Whether trim and stability can hold along ``flown`` (the optimum or the last converged step)."""
    if flown is None or not (study.trim or study.stability):
        return None
    from reentry.mdo.collocation.xv_trim import trim_check, trim_summary

    return {"flight": last_converged(steps), **trim_summary(trim_check(flown, study, models), study)}
