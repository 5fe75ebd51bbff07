"""A vehicle flying one equation set through an atmosphere: air data at a state, the specific forces of
held controls, and the right-hand side the integrators step. Batch-vectorized: states have shape (k, n)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reentry.trajectory.dynamics import Dynamics, rhs
from reentry.trajectory.eom import Forces
from reentry.trajectory.state import Controls, FlightState
from reentry.trajectory.vehicle import VehicleModel

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class FlightSystem:
    """``dynamics`` flown by ``vehicle`` in ``atmosphere``; per-trajectory multipliers on density and on
    C_L, C_D (Monte Carlo dispersions; 1 for a nominal flight)."""

    dynamics: Dynamics
    vehicle: VehicleModel
    atmosphere: object
    density_factor: float | FloatArray = 1.0
    lift_factor: float | FloatArray = 1.0
    drag_factor: float | FloatArray = 1.0

    def air(self, altitude):
        """The atmosphere's state at the altitudes (clamped to its range)."""
        return self.atmosphere(altitude, clamp=True)

    def flight_state(self, t: float, y: FloatArray, air=None) -> FlightState:
        """What guidance sees at time t [s] in the states y (k, n)."""
        r, lon, lat, v, gam, psi, m = self.dynamics.spherical(y)
        h = self.dynamics.altitude(y)
        air = self.air(h) if air is None else air
        rho = air.density * self.density_factor
        return FlightState(t, r, lon, lat, v, gam, psi, m, h, rho, v / air.speed_of_sound, 0.5 * rho * v**2)

    def forces(self, s: FlightState, c: Controls) -> tuple[Forces, tuple]:
        """Specific forces of the controls ``c`` (arrays of the batch's shape) and (C_L, C_D, C_S)."""
        veh = self.vehicle
        cl, cd, cs = veh.aero(s.mach, c.alpha, c.deflections)
        qs_m = s.dynamic_pressure * veh.reference_area / s.mass
        if veh.propulsion is None:
            thrust = mdot = np.zeros_like(qs_m)
        else:
            t_max, isp = veh.propulsion(s.mach, s.altitude)
            thrust = c.throttle * t_max / s.mass
            mdot = veh.propulsion.mass_flow(t_max, isp, c.throttle)
        lift = self.lift_factor * cl * qs_m
        drag = self.drag_factor * cd * qs_m
        return Forces(lift, drag, cs * qs_m, thrust, mdot), (cl, cd, cs)

    def derivative(self, s: FlightState, y: FloatArray, c: Controls) -> tuple[FloatArray, Forces]:
        """dy/dt at a state whose flight state is known, and the forces."""
        f, _ = self.forces(s, c)
        return rhs(self.dynamics, y, f, c.alpha, c.bank), f

    def stage(self, t: float, y: FloatArray, c: Controls) -> FloatArray:
        """dy/dt with the controls held (an RK4 stage)."""
        return self.derivative(self.flight_state(t, y), y, c)[0]

    def stage_into(self, t: float, y: FloatArray, c: Controls, out: FloatArray) -> None:
        """:meth:`stage` written into ``out``."""
        out[...] = self.stage(t, y, c)


def hold(c: Controls, shape: tuple[int, ...]) -> Controls:
    """The controls as float arrays of the batch's shape (what the integrator holds over a step)."""

    def arr(x):
        x = np.asarray(x, float)
        return x if x.shape == shape else np.array(np.broadcast_to(x, shape))

    return Controls(arr(c.alpha), arr(c.bank), arr(c.throttle), {k: arr(v) for k, v in c.deflections.items()})
