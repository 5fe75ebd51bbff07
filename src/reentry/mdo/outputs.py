"""The named quantities of one evaluation that a study can optimize or constrain.

Each has a name with its unit (``crossrange_m``, ``peak_load_factor_g``) and a function of the
:class:`~reentry.mdo.evaluate.Evaluation`. Names of the form ``max_temperature_<MATERIAL>_K`` give the
hottest outer wall on the panels of that TPS material.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from reentry.errors import ParameterError
from reentry.mdo.evaluate import Evaluation


@dataclass(frozen=True)
class Output:
    """A quantity of an evaluation: name (with its unit), unit, description, and how it is read."""

    name: str
    unit: str
    description: str
    read: Callable[[Evaluation], float]


def _tps(ev: Evaluation):
    if ev.tps is None:
        raise ParameterError("thermal", "this output needs the TPS design: give the study a [thermal] table")
    return ev.tps


def _touchdown(ev: Evaluation) -> float:
    # the landing check's lift-carries-weight speed where the study asks for it, else the speed of a
    # flight that reached the ground (NaN for one that did not)
    if ev.landing is not None:
        return ev.landing.touchdown_speed
    tr = ev.trajectory
    return float(tr.speed[-1]) if tr.stop_reason == "altitude floor" else math.nan


OUTPUTS: dict[str, Output] = {
    o.name: o
    for o in (
        Output("mass_kg", "kg", "entry (gross) mass: the mass breakdown's total", lambda ev: ev.mass.total),
        Output("tps_mass_kg", "kg", "TPS mass from the sizing", lambda ev: _tps(ev).mass),
        Output(
            "crossrange_m",
            "m",
            "crossrange at the end of the flight (magnitude)",
            lambda ev: abs(float(ev.trajectory.crossrange[-1])),
        ),
        Output(
            "downrange_m",
            "m",
            "downrange at the end of the flight",
            lambda ev: float(ev.trajectory.downrange[-1]),
        ),
        Output("flight_time_s", "s", "flight time", lambda ev: float(ev.trajectory.time[-1])),
        Output(
            "peak_load_factor_g",
            "g",
            "peak total load factor",
            lambda ev: float(np.max(ev.trajectory.load_factor)),
        ),
        Output(
            "peak_normal_load_factor_g",
            "g",
            "peak load factor normal to the body axis (n_z)",
            lambda ev: float(np.max(np.abs(ev.trajectory.load_factor_normal))),
        ),
        Output(
            "peak_dynamic_pressure_Pa",
            "Pa",
            "peak dynamic pressure",
            lambda ev: float(np.max(ev.trajectory.dynamic_pressure)),
        ),
        Output(
            "peak_heat_flux_W_m2",
            "W/m²",
            "peak stagnation heat flux along the trajectory (Sutton–Graves)",
            lambda ev: float(np.max(ev.trajectory.heat_flux)),
        ),
        Output(
            "touchdown_speed_m_s",
            "m/s",
            "touchdown speed: the landing check's, else the speed at the ground",
            _touchdown,
        ),
        Output(
            "peak_stagnation_temperature_K",
            "K",
            "peak stagnation-point wall temperature",
            lambda ev: _tps(ev).peak_stagnation_temperature,
        ),
        Output(
            "max_surface_temperature_K",
            "K",
            "hottest outer wall on any panel",
            lambda ev: float(np.nanmax(_tps(ev).max_surface_temperature)),
        ),
        Output(
            "max_structure_temperature_K",
            "K",
            "hottest structure (TPS back face)",
            lambda ev: float(np.nanmax(_tps(ev).max_structure_temperature)),
        ),
        Output(
            "volume_m3", "m³", "enclosed volume of the vehicle mesh", lambda ev: float(ev.vehicle.mesh.volume)
        ),
        Output("planform_area_m2", "m²", "planform area of the vehicle", lambda ev: ev.vehicle.planform_area),
    )
}

_MATERIAL_PREFIX, _MATERIAL_SUFFIX = "max_temperature_", "_K"


def output(name: str) -> Output:
    """The output called ``name`` (one-line error listing the known names otherwise)."""
    if name in OUTPUTS:
        return OUTPUTS[name]
    if name.startswith(_MATERIAL_PREFIX) and name.endswith(_MATERIAL_SUFFIX):
        mat = name[len(_MATERIAL_PREFIX) : -len(_MATERIAL_SUFFIX)]

        def hottest(ev: Evaluation) -> float:
            for m in _tps(ev).materials:
                if m.material == mat:
                    return m.max_surface_temperature
            raise ParameterError(name, f"the TPS has no material {mat!r}")

        return Output(name, "K", f"hottest outer wall on the {mat} panels", hottest)
    known = ", ".join([*OUTPUTS, "max_temperature_<MATERIAL>_K"])
    raise ParameterError(name, f"unknown study quantity; known: {known}")
