"""Integrate a guided point-mass entry: adaptive DOP853 or fixed-step RK4, with stop events.

``simulate(vehicle, initial, guidance, ...)`` flies one trajectory. The guidance is a
:class:`~reentry.trajectory.law.GuidanceLaw` (``initial_law_state``, ``command``; the integrator carries
its law state) or any callable ``guidance(state: FlightState) -> Controls``, so the integrator knows
nothing of particular guidance laws (they live one layer up, in ``reentry.guidance``). The controls in
the result are those the integrator flew, recorded as it flew them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.planet import EARTH, Planet
from reentry.trajectory.dynamics import dynamics_for
from reentry.trajectory.events import STOP_REASONS, StopConditions
from reentry.trajectory.fast import compiled_simulate
from reentry.trajectory.integrate import fly_adaptive, fly_rk4
from reentry.trajectory.law import GuidanceLaw, as_law
from reentry.trajectory.result import Trajectory, build_trajectory, stack_controls
from reentry.trajectory.state import Controls, EntryState, FlightState
from reentry.trajectory.system import FlightSystem
from reentry.trajectory.vehicle import VehicleModel

FloatArray = NDArray[np.float64]
Guidance = GuidanceLaw | Callable[[FlightState], Controls]

__all__ = [
    "Controls",
    "FlightState",
    "Guidance",
    "SimulationOptions",
    "StopConditions",
    "initial_vector",
    "simulate",
]


@dataclass(frozen=True)
class SimulationOptions:
    """Integrator settings. ``method``: DOP853 (adaptive) or RK4 (fixed step ``step`` [s]);
    ``output_step`` [s]: spacing of the recorded time history (RK4: every step whose start is the first
    at or after a multiple of it); ``gravity``: point_mass or j2; ``rotation``: include the planet's
    rotation; ``planar``: 002's vertical-plane equations."""

    method: str = "DOP853"
    rtol: float = 1e-9
    atol: float = 1e-9
    step: float = 0.5
    output_step: float = 1.0
    gravity: str = "point_mass"
    rotation: bool = True
    planar: bool = False


def initial_vector(initial: EntryState, mass: float, planet: Planet) -> FloatArray:
    """The spherical state vector (r, λ, φ, V, γ, ψ, m) at the entry interface."""
    return dynamics_for(planet).initial(initial, mass)


def simulate(
    vehicle: VehicleModel,
    initial: EntryState,
    guidance: Guidance,
    planet: Planet = EARTH,
    atmosphere=US76_ATMOSPHERE,
    stop: StopConditions | None = None,
    options: SimulationOptions | None = None,
    heating: Callable[[FlightState], FloatArray] | None = None,
    compiled: bool | None = None,
) -> Trajectory:
    """Fly one trajectory and return a :class:`~reentry.trajectory.result.Trajectory`.

    ``compiled``: None (default) flies the compiled path (:func:`.fast.compiled_simulate`: the same
    equations, integrator, stops and law, in numba) where the inputs allow it — table or constant
    aerodynamics, an unpowered vehicle, a law with a compiled form (constant, schedule, 000 waypoints,
    drag tracking), no user stop events, an atmosphere that its 5 m table reproduces to
    :data:`.fast.TABLE_TOLERANCE` — and the reference path otherwise (TrimmedGuidance, database
    aerodynamics, thrust, plain callables); True requires the compiled path (TypeError saying why not);
    False flies the reference path (numpy and SciPy), kept for checking."""
    stop = stop or StopConditions()
    opt = options or SimulationOptions()
    if opt.method not in ("DOP853", "RK4"):
        raise ValueError(f"integration method must be DOP853 or RK4, got {opt.method!r}")
    if not (initial.speed > 0.0):
        raise ValueError("initial speed must be positive")
    law = as_law(guidance)
    dyn = dynamics_for(planet, opt.gravity, opt.rotation, opt.planar)
    system = FlightSystem(dyn, vehicle, atmosphere)
    y0 = dyn.initial(initial, vehicle.mass)
    limits = stop.limits(initial.altitude)
    names = STOP_REASONS + tuple(name for name, _ in stop.user)
    if compiled is not False:
        try:
            return compiled_simulate(vehicle, initial, law, planet, atmosphere, stop, opt, dyn, heating)
        except TypeError:
            if compiled:
                raise
    if opt.method == "DOP853":
        run = fly_adaptive(
            system, law, y0, stop.time_max, limits, stop.user, opt.output_step, opt.rtol, opt.atol
        )
        times, ys, controls, code = run.time, run.state, stack_controls(run.controls), run.code
    else:
        times, ys, controls, code = _fly_recorded(system, law, y0, stop, opt, limits)
    return build_trajectory(times, ys, controls, names[code], system, planet, initial, heating)


def _fly_recorded(system, law, y0, stop, opt, limits):
    """RK4 recording every step's start (thinned to the output spacing) and the end point, with the
    controls held over each step."""
    rec_t, rec_y, rec_c = [], [], []
    last = [-1]

    def record(t, y, s, held, f, active):
        slot = int(np.floor(t / opt.output_step + 1e-9))
        if slot > last[0]:
            last[0] = slot
            rec_t.append(t)
            rec_y.append(y[:, 0].copy())
            rec_c.append(held)

    end = fly_rk4(system, law, y0[:, None], stop.time_max, opt.step, limits, stop.user, record)
    t_end = float(end.time[0])
    if not rec_t or t_end > rec_t[-1]:
        rec_t.append(t_end)
        rec_y.append(end.state[:, 0].copy())
        rec_c.append(end.controls)
    return np.array(rec_t), np.stack(rec_y, axis=1), stack_controls(rec_c), int(end.code[0])
