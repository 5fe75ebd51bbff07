"""Trajectories: equation sets behind :class:`Dynamics` (3DoF spherical rotating, planar), one RK4 and
one stop definition shared by the integrators, guidance-law protocol with explicit law state, results."""

from reentry.trajectory.dynamics import Dynamics, Planar, SphericalRotating, dynamics_for
from reentry.trajectory.eom import Forces
from reentry.trajectory.events import STOP_REASONS, StopConditions
from reentry.trajectory.law import GuidanceLaw, StatelessLaw, as_law
from reentry.trajectory.result import Trajectory
from reentry.trajectory.simulate import SimulationOptions, simulate
from reentry.trajectory.state import Controls, EntryState, FlightState
from reentry.trajectory.system import FlightSystem
from reentry.trajectory.vehicle import ConstantAero, DatabaseAero, Propulsion, TableAero, VehicleModel

__all__ = [
    "STOP_REASONS",
    "ConstantAero",
    "Controls",
    "DatabaseAero",
    "Dynamics",
    "EntryState",
    "FlightState",
    "FlightSystem",
    "Forces",
    "GuidanceLaw",
    "Planar",
    "Propulsion",
    "SimulationOptions",
    "SphericalRotating",
    "StatelessLaw",
    "StopConditions",
    "TableAero",
    "Trajectory",
    "VehicleModel",
    "as_law",
    "dynamics_for",
    "simulate",
]
