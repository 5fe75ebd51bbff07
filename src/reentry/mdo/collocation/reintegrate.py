"""Re-integration of an optimum by the simulator: the optimal controls, as the transcription represents
them between its collocation points, flown by
:func:`reentry.trajectory.simulate` from the optimum's initial state to its final time, and the miss of
the final position reported against the range flown (the check that the NLP's discrete solution is a
trajectory of the equations the simulator integrates)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reentry.mdo.collocation.result import PhaseSolution
from reentry.planet import Planet, spherical_to_ecef
from reentry.trajectory import Controls, SimulationOptions, StopConditions, simulate
from reentry.trajectory.dynamics import Dynamics
from reentry.trajectory.result import Trajectory
from reentry.trajectory.state import EntryState
from reentry.trajectory.vehicle import VehicleModel


@dataclass(frozen=True)
class Reintegration:
    """``trajectory``: the simulator's flight; ``position_defect`` [m]: distance between its final
    position and the optimum's; ``range`` [m]: great-circle distance flown by the optimum (initial to
    final point), or the length of its ground track (``path_length``: a flight that returns to its start);
    ``relative_defect`` = position_defect / range; ``speed_defect`` [m/s]."""

    trajectory: Trajectory
    position_defect: float
    range: float
    relative_defect: float
    speed_defect: float


def _hermite_simpson(time: np.ndarray, values: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Hermite–Simpson's control: in each mesh interval the quadratic through its node, midpoint and next
    node (the points at even indices of ``time`` are the mesh nodes)."""
    nodes = time[0::2]
    k = np.clip(np.searchsorted(nodes, t, side="right") - 1, 0, nodes.size - 2)
    s = (t - nodes[k]) / (nodes[k + 1] - nodes[k])
    v0, vm, v1 = values[2 * k], values[2 * k + 1], values[2 * k + 2]
    return 2.0 * (s - 0.5) * (s - 1.0) * v0 - 4.0 * s * (s - 1.0) * vm + 2.0 * s * (s - 0.5) * v1


class InterpolatedControls:
    """Guidance flying α(t), σ(t) — and the throttle and control deflections when the phase has them
    (``deflections``: the phase's control names passed to the aerodynamics by name) — between the
    collocation points as the transcription represents them (``method`` "hermite-simpson": the
    quadratic through each interval's three points; else linearly: the trapezoid's own, and for Radau a
    second-order stand-in for its degree-K polynomial) (a callable ``FlightState -> Controls`` for
    :func:`simulate`)."""

    def __init__(
        self, phase: PhaseSolution, deflections: tuple[str, ...] = (), method: str = "linear"
    ) -> None:
        # the simulator flies from t = 0: a later phase's collocation times are taken from its start
        self.time = np.asarray(phase.time, float) - float(phase.time[0])
        self.quadratic = method == "hermite-simpson"
        if self.quadratic and (self.time.size < 3 or self.time.size % 2 == 0):
            raise ValueError(f"a Hermite–Simpson phase has 2N + 1 collocation points, not {self.time.size}")
        self.alpha = np.asarray(phase.controls["alpha"], float)
        self.bank = np.asarray(phase.controls["bank"], float)
        throttle = phase.controls.get("throttle")
        self.throttle = None if throttle is None else np.asarray(throttle, float)
        self.deflections = {k: np.asarray(phase.controls[k], float) for k in deflections}

    def at(self, t, values: np.ndarray) -> np.ndarray:
        """``values`` (at the collocation points) at the times ``t``."""
        t = np.asarray(t, float)
        if self.quadratic:
            return _hermite_simpson(self.time, values, t)
        return np.interp(t, self.time, values)

    def __call__(self, s) -> Controls:
        shape = np.shape(s.radius)

        def at(values):
            return np.broadcast_to(self.at(s.time, values), shape).copy()

        throttle = 0.0 if self.throttle is None else at(self.throttle)
        deflections = {k: at(v) for k, v in self.deflections.items()}
        return Controls(at(self.alpha), at(self.bank), throttle, deflections)


def reintegrate(
    phase: PhaseSolution,
    dynamics: Dynamics,
    vehicle: VehicleModel,
    planet: Planet,
    atmosphere,
    gravity: str = "point_mass",
    rotation: bool = False,
    rtol: float = 1e-10,
    deflections: tuple[str, ...] = (),
    path_length: bool = False,
    method: str = "linear",
) -> Reintegration:
    """Fly the optimal controls of a spherical-state phase (states named as
    :data:`~reentry.trajectory.eom.STATE_NAMES`) with the reference (DOP853) integrator; ``vehicle``'s
    propulsion (if any) flies the phase's throttle, ``deflections`` name the controls its aerodynamics
    takes; ``path_length``: the defect relative to the ground track's length (a loop back to its start);
    ``method``: the transcription, whose control representation is flown (:class:`InterpolatedControls`)."""
    x = {k: np.asarray(v, float) for k, v in phase.states.items()}
    entry = EntryState(
        float(x["radius"][0] - planet.radius), float(x["speed"][0]), float(x["flight_path_angle"][0]),
        float(x["heading"][0]), float(x["latitude"][0]), float(x["longitude"][0]),
    )  # fmt: skip
    model = VehicleModel(
        float(x["mass"][0]), vehicle.reference_area, vehicle.aero, vehicle.propulsion, name=vehicle.name
    )
    stop = StopConditions(altitude_min=-1e4, skip_out_altitude=1e7, time_max=phase.duration)
    opts = SimulationOptions(rtol=rtol, atol=1e-8, gravity=gravity, rotation=rotation)
    guidance = InterpolatedControls(phase, deflections, method)
    tr = simulate(model, entry, guidance, planet, atmosphere, stop, opts, compiled=False)
    end_sim = spherical_to_ecef(tr.radius[-1], tr.longitude[-1], tr.latitude[-1])
    end_opt = spherical_to_ecef(x["radius"][-1], x["longitude"][-1], x["latitude"][-1])
    start = spherical_to_ecef(1.0, x["longitude"][0], x["latitude"][0])
    arc = float(np.arccos(np.clip(np.dot(start, end_opt / np.linalg.norm(end_opt)), -1.0, 1.0)))
    defect = float(np.linalg.norm(np.asarray(end_sim) - np.asarray(end_opt)))
    rng = arc * planet.radius
    if path_length:
        ground = np.asarray(x["speed"]) * np.cos(np.asarray(x["flight_path_angle"])) * planet.radius
        rng = float(np.trapezoid(ground / np.asarray(x["radius"]), np.asarray(phase.time, float)))
    return Reintegration(tr, defect, rng, defect / rng, float(abs(tr.speed[-1] - x["speed"][-1])))
