"""Trajectory optimization from a case file (``reentry trajopt``): the case's vehicle, entry state,
planet and atmosphere, its own guided flight as the initial guess, and the ``[trajopt]`` table's
objective and limits turned into an :func:`reentry.mdo.collocation.entry.entry_problem`.

The stagnation temperature limit becomes a heat-flux limit by radiative equilibrium at the nose,
q_max = σ ε T_max⁴ with ε the nose material's emissivity (RCC: 0.9, so 1,800 K gives 535.7 kW/m²);
the flux itself is Sutton–Graves on the vehicle's nose radius.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from reentry.cases import build
from reentry.cases.flight import flight_setup
from reentry.config import CaseFile, CaseFileError
from reentry.constants import STEFAN_BOLTZMANN, SUTTON_GRAVES_EARTH
from reentry.mdo.chain import corridor_of
from reentry.mdo.collocation import CollocationResult, SolverOptions, solve
from reentry.mdo.collocation.entry import EntryLimits, entry_problem
from reentry.mdo.collocation.models import guess_from_solution
from reentry.mdo.collocation.refine import refine
from reentry.mdo.collocation.reintegrate import Reintegration, reintegrate
from reentry.planet import downrange_crossrange
from reentry.thermal.materials import material
from reentry.trajectory import VehicleModel, simulate
from reentry.trajectory.result import Trajectory

TRANSCRIPTIONS = {"hs": "hermite-simpson", "trapezoid": "trapezoid", "radau": "radau"}


@dataclass(frozen=True)
class TrajoptRun:
    """The optimum, its re-integration by the simulator, the guided flight (the guess) and the
    comparison figures (crossrange [m] of both at the terminal speed); ``heat_flux_limit``: the
    radiative-equilibrium flux of the temperature limit; ``heat_flux_boundary``: the corridor's allowed
    flux over speed when that is the limit flown; ``continuation``: (factor, success, iterations) per
    solve; ``refinement``: (intervals, largest interval error) per solve of the last step's mesh
    refinement (empty without one)."""

    result: CollocationResult
    reintegration: Reintegration | None
    guided: Trajectory
    guided_crossrange: float
    optimal_crossrange: float
    heat_flux_limit: float | None
    heat_flux_boundary: tuple | None = None
    continuation: tuple[tuple[float, bool, int], ...] = ()
    refinement: tuple[tuple[int, float], ...] = ()


def heat_flux_limit(temperature: float, emissivity: float) -> float:
    """Radiative-equilibrium flux σ ε T⁴ [W/m^2] of a wall at ``temperature`` [K]."""
    return STEFAN_BOLTZMANN * emissivity * temperature**4


def limits_of(case: CaseFile, corridor=None) -> tuple[EntryLimits, float | None]:
    """The ``[trajopt]`` limits in SI; the stagnation temperature limit as ``stagnation_limit`` says:
    "corridor", the stagnation-temperature boundary of the case's corridor (``corridor``, the one its
    drag-tracking guidance flies: hot-wall factor and, with ``corridor_conduction``, the heat conducted
    into the nose stack), turned into the allowed Sutton–Graves flux at each speed; or
    "radiative_equilibrium", one flux σ ε T⁴. Returns the limits and the radiative-equilibrium flux."""
    spec, th = case.trajopt, case.thermal
    t_max = spec.stagnation_temperature_limit_K or (th.stagnation_temperature_limit_K if th else None)
    n_max = spec.max_load_factor_g or (th.max_load_factor_g if th else None)
    q_max = None
    if t_max is not None:
        q_max = heat_flux_limit(t_max, material(th.nose_material if th else "RCC").emissivity)
    boundary = None
    if spec.stagnation_limit == "corridor" and corridor is not None:
        boundary = corridor
        q_flat = None
    else:
        q_flat = q_max
    d = np.radians
    lim = EntryLimits(
        heat_flux_max=q_flat,
        heat_flux_boundary=boundary,
        load_factor_max=n_max,
        dynamic_pressure_max=spec.max_dynamic_pressure_Pa,
        alpha=(d(spec.alpha_min_deg), d(spec.alpha_max_deg)),
        bank=(-d(spec.bank_max_deg), d(spec.bank_max_deg)),
        alpha_rate=None if spec.alpha_rate_max_deg_s is None else d(spec.alpha_rate_max_deg_s),
        bank_rate=None if spec.bank_rate_max_deg_s is None else d(spec.bank_rate_max_deg_s),
        final_speed=spec.final_speed_m_s,
        final_altitude=(spec.final_altitude_min_m, spec.final_altitude_max_m),
    )
    return lim, q_max


def corridor_boundaries(case: CaseFile, source: str, vehicle, mission, fi, guided: Trajectory):
    """From the case's corridor (the one its drag-tracking guidance flies): the stagnation-temperature
    boundary as (speeds [m/s], allowed Sutton–Graves flux [W/m^2]), the flux at the boundary's altitude
    and speed (None without a stagnation limit); and the ceiling (speeds, altitudes [m], pull-out speed
    [m/s]): below the guided flight's pull-out (where its flight-path angle first reaches 0), the lower
    of the equilibrium-glide altitude and the pull-out altitude — no skip back up out of the corridor,
    nor a near-circular coast above it (which a free final time would otherwise find: at 7.45 km/s
    the glide boundary is above 100 km)."""
    opts = build.evaluation_options(case, source)
    c = corridor_of(fi.model, vehicle, mission, opts.corridor)
    speeds = tuple(map(float, c.speed))
    heat = None
    if opts.corridor.stagnation_temperature is not None:
        b = c.boundary("temperature", "stagnation")
        rho = np.asarray(fi.atmosphere(c.altitude[b], clamp=True).density, float)
        flux = SUTTON_GRAVES_EARTH * np.sqrt(rho / vehicle.nose_radius) * c.speed**3
        heat = (speeds, tuple(map(float, flux)))
    up = np.nonzero(np.asarray(guided.flight_path_angle) >= 0.0)[0]
    k = up[0] if up.size else 0
    ceiling = np.minimum(c.altitude[c.boundary("glide")], float(guided.altitude[k]))
    glide = (speeds, tuple(map(float, ceiling)), float(guided.speed[k]))
    return heat, glide


def run_trajopt(
    case: CaseFile,
    base_dir: str | Path,
    source: str = "<case>",
    intervals: int | None = None,
    transcription: str | None = None,
    print_level: int = 0,
) -> TrajoptRun:
    """Solve the case's ``[trajopt]`` problem, by continuation on its limits from its own guided flight,
    and re-integrate the optimum (when one is found)."""
    if case.trajopt is None:
        raise CaseFileError(source, "trajopt", "reentry trajopt needs a [trajopt] table")
    spec = case.trajopt
    vehicle, mission, fi = flight_setup(case, base_dir, source)
    if vehicle.nose_radius is None:
        raise CaseFileError(source, "vehicle", "the heat-flux limit needs the vehicle's nose radius")
    guided = simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, fi.options)
    boundary, glide = corridor_boundaries(case, source, vehicle, mission, fi, guided)
    if spec.stagnation_limit != "corridor":
        boundary = None
    lim, q_max = limits_of(case, boundary)
    if spec.stay_in_corridor:
        lim = replace(lim, glide_ceiling=glide)
    method = TRANSCRIPTIONS[transcription or spec.transcription]
    opts = SolverOptions(method, max_iterations=spec.max_iterations, print_level=print_level)
    guess, steps, passes = guided, [], ()
    n_final = intervals or spec.intervals
    n_relaxed = spec.continuation_intervals or max(n_final // 2, min(n_final, 20))
    for k, factor in enumerate(spec.continuation):
        n = n_final if k == len(spec.continuation) - 1 else n_relaxed
        problem, model = entry_problem(
            fi.model, fi.initial, fi.planet, fi.atmosphere, vehicle.nose_radius, lim.relaxed(factor), guess,
            spec.objective, n, fi.options.gravity, fi.options.rotation,
        )  # fmt: skip
        last = k == len(spec.continuation) - 1
        if last and spec.refine_tolerance is not None:
            ref = refine(problem, opts, spec.refine_tolerance, spec.refine_passes)
            # one phase: (its intervals, the largest interval error) per solve
            result, passes = ref.result, tuple((counts[0], worst) for counts, worst in ref.passes)
        else:
            result = solve(problem, opts)
        steps.append((factor, result.success, result.iterations))
        if result.success:
            guess = guess_from_solution(result.phase("entry"))
    ph = result.phase("entry")
    e = fi.initial
    rei = None
    if result.success:
        smooth = VehicleModel(fi.model.mass, fi.model.reference_area, model.aero.numpy, name=fi.model.name)
        rei = reintegrate(
            ph, model.dynamics, smooth, fi.planet, fi.atmosphere, fi.options.gravity, fi.options.rotation,
            method=opts.method,
        )  # fmt: skip
    i = int(np.argmax(guided.speed <= lim.final_speed)) if np.any(guided.speed <= lim.final_speed) else -1
    _, cr = downrange_crossrange(
        e.longitude, e.latitude, e.heading, ph.states["longitude"][-1], ph.states["latitude"][-1],
        fi.planet.radius,
    )  # fmt: skip
    return TrajoptRun(
        result, rei, guided, float(guided.crossrange[i]), float(cr), q_max, boundary, tuple(steps), passes
    )
