"""Trajectory optimization from a case file (``reentry trajopt``): the case's vehicle, entry state,
planet and atmosphere, its own guided flight as the initial guess, and the ``[trajopt]`` table's
objective and limits turned into an :func:`reentry.mdo.collocation.entry.entry_problem`.

The stagnation temperature limit becomes a heat-flux limit by radiative equilibrium at the nose,
q_max = σ ε T_max⁴ with ε the nose material's emissivity (RCC: 0.9, so 1,800 K gives 535.7 kW/m²);
the flux itself is Sutton–Graves on the vehicle's nose radius.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from reentry.cases.flight import flight_setup
from reentry.config import CaseFile, CaseFileError
from reentry.constants import STEFAN_BOLTZMANN
from reentry.mdo.collocation import CollocationResult, SolverOptions, solve
from reentry.mdo.collocation.entry import EntryLimits, entry_problem
from reentry.mdo.collocation.reintegrate import Reintegration, reintegrate
from reentry.planet import downrange_crossrange
from reentry.thermal.materials import material
from reentry.trajectory import VehicleModel, simulate
from reentry.trajectory.result import Trajectory

TRANSCRIPTIONS = {"hs": "hermite-simpson", "trapezoid": "trapezoid"}


@dataclass(frozen=True)
class TrajoptRun:
    """The optimum, its re-integration by the simulator, the guided flight (the guess) and the
    comparison figures (crossrange [m] of both at the terminal speed)."""

    result: CollocationResult
    reintegration: Reintegration | None
    guided: Trajectory
    guided_crossrange: float
    optimal_crossrange: float
    heat_flux_limit: float | None


def heat_flux_limit(temperature: float, emissivity: float) -> float:
    """Radiative-equilibrium flux σ ε T⁴ [W/m^2] of a wall at ``temperature`` [K]."""
    return STEFAN_BOLTZMANN * emissivity * temperature**4


def limits_of(case: CaseFile) -> tuple[EntryLimits, float | None]:
    spec, th = case.trajopt, case.thermal
    t_max = spec.stagnation_temperature_limit_K or (th.stagnation_temperature_limit_K if th else None)
    n_max = spec.max_load_factor_g or (th.max_load_factor_g if th else None)
    q_max = None
    if t_max is not None:
        q_max = heat_flux_limit(t_max, material(th.nose_material if th else "RCC").emissivity)
    d = np.radians
    lim = EntryLimits(
        heat_flux_max=q_max,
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


def run_trajopt(
    case: CaseFile,
    base_dir: str | Path,
    source: str = "<case>",
    intervals: int | None = None,
    transcription: str | None = None,
    print_level: int = 0,
) -> TrajoptRun:
    """Solve the case's ``[trajopt]`` problem and re-integrate the optimum (when one is found)."""
    if case.trajopt is None:
        raise CaseFileError(source, "trajopt", "reentry trajopt needs a [trajopt] table")
    spec = case.trajopt
    vehicle, _, fi = flight_setup(case, base_dir, source)
    if vehicle.nose_radius is None:
        raise CaseFileError(source, "vehicle", "the heat-flux limit needs the vehicle's nose radius")
    guided = simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, fi.options)
    lim, q_max = limits_of(case)
    problem, model = entry_problem(
        fi.model,
        fi.initial,
        fi.planet,
        fi.atmosphere,
        vehicle.nose_radius,
        lim,
        guided,
        spec.objective,
        intervals or spec.intervals,
        fi.options.gravity,
        fi.options.rotation,
    )
    method = TRANSCRIPTIONS[transcription or spec.transcription]
    opts = SolverOptions(method, max_iterations=spec.max_iterations, print_level=print_level)
    result = solve(problem, opts)
    ph = result.phase("entry")
    e = fi.initial
    rei = None
    if result.success:
        smooth = VehicleModel(fi.model.mass, fi.model.reference_area, model.aero.numpy, name=fi.model.name)
        rei = reintegrate(
            ph, model.dynamics, smooth, fi.planet, fi.atmosphere, fi.options.gravity, fi.options.rotation
        )
    i = int(np.argmax(guided.speed <= lim.final_speed)) if np.any(guided.speed <= lim.final_speed) else -1
    _, cr = downrange_crossrange(
        e.longitude,
        e.latitude,
        e.heading,
        ph.states["longitude"][-1],
        ph.states["latitude"][-1],
        fi.planet.radius,
    )
    return TrajoptRun(result, rei, guided, float(guided.crossrange[i]), float(cr), q_max)
