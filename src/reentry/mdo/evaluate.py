"""One design through the whole chain: geometry → flight aerodynamics → guided trajectory → panel heating
and TPS → mass. Deterministic, no file I/O, no plotting; the result is typed and picklable — the unit
that optimizers, parallel workers and the seed studies call."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from reentry.corridor.boundaries import Corridor
from reentry.corridor.setup import CorridorLimits
from reentry.errors import ParameterError
from reentry.geometry.families import ReferenceOverride, get_family
from reentry.geometry.mesh import Mesh, Reference
from reentry.geometry.vehicle import Vehicle, mesh_quantities, table_vehicle, vehicle_from_mesh
from reentry.mass import MassBreakdown, MassItem, tps_mass, vehicle_mass
from reentry.mdo.chain import (
    AeroOptions,
    Landing,
    LandingOptions,
    Mission,
    corridor_of,
    flight_aero,
    flight_inputs,
    landing,
)
from reentry.thermal.design import (
    UNSIZED_THICKNESS,
    TPSDesign,
    TPSOptions,
    design_tps,
    nose_zone,
    tps_thickness,
)
from reentry.thermal.heating import PanelHeating, panel_heating
from reentry.trajectory import TableAero, simulate
from reentry.trajectory.result import Trajectory

FloatArray = NDArray[np.float64]

#: wall temperature [K] the panel fluxes are computed for (the hot-wall slope carries them to the wall's own)
COLD_WALL_K = 300.0

#: stop reasons that make a flight unusable as a design (a physical outcome, reported as the failure)
FAILED_STOPS = ("skip-out", "time limit")


@dataclass(frozen=True)
class VehicleDesign:
    """A vehicle as an optimizer sees it: family and parameter values (family units, ``_deg`` at this
    surface), entry mass [kg], reference overrides (:class:`ReferenceOverride`); or, with
    ``aero_table``, a vehicle known by its aerodynamic table and its :class:`Reference` only.
    ``nose_radius`` [m]: only for a vehicle whose geometry reports none (a table vehicle, a sharp or
    flat-nosed family)."""

    name: str
    family: str = ""
    parameters: Mapping[str, float] = field(default_factory=dict)
    mass: float | None = None
    reference: ReferenceOverride | Reference | None = None
    nose_radius: float | None = None
    aero_table: TableAero | None = None
    mesh: Mesh | None = None

    def with_parameters(self, **values: float) -> VehicleDesign:
        """The same design with some family parameters changed (a design-variable update)."""
        if self.mesh is not None:
            raise ParameterError(
                next(iter(values), "parameters"), "a mesh-file vehicle has no family parameters"
            )
        return VehicleDesign(
            self.name, self.family, {**self.parameters, **values}, self.mass, self.reference,
            self.nose_radius, self.aero_table, self.mesh,
        )  # fmt: skip


@dataclass(frozen=True)
class MassOptions:
    """The mass model of the chain: ``model`` (a registered name; ``"family"``: the one of the vehicle's
    family), its ``inputs`` (plain numbers, see the model's inputs), and how many flights the closure may
    take (``passes``: fly at a mass, size the TPS, estimate the gross mass, fly again while it moves by
    more than ``tolerance``)."""

    model: str = "family"
    inputs: Mapping[str, float] = field(default_factory=dict)
    passes: int = 2
    tolerance: float = 0.01

    def __post_init__(self) -> None:
        if not 1 <= self.passes <= 10 or not 0.0 < self.tolerance < 1.0:
            raise ParameterError(
                "mass", f"passes must be 1..10 and tolerance in (0, 1), got {self.passes}, {self.tolerance}"
            )
        object.__setattr__(self, "inputs", dict(self.inputs))


@dataclass(frozen=True)
class EvaluationOptions:
    """The analyses' settings: flight-table aerodynamics, TPS design (``None``: no heating/TPS), corridor
    limits (for a drag-tracking reference and the corridor output) and the landing check (``None``: none)."""

    aero: AeroOptions | None = None
    tps: TPSOptions | None = None
    corridor: CorridorLimits | None = None
    corridor_output: bool = False
    landing: LandingOptions | None = None
    mass: MassOptions | None = None


@dataclass(frozen=True)
class Evaluation:
    """One design's results: its vehicle, flight table, trajectory, heating, TPS, mass breakdown,
    corridor (when asked) and the failure reason (``None``: the design flew; otherwise a physical outcome
    such as a skip-out, said in words)."""

    vehicle: Vehicle
    aero: Callable
    trajectory: Trajectory
    heating: PanelHeating | None
    tps: TPSDesign | None
    mass: MassBreakdown
    corridor: Corridor | None
    failure: str | None = None
    landing: Landing | None = None

    @property
    def feasible(self) -> bool:
        return self.failure is None


def build_vehicle(design: VehicleDesign) -> Vehicle:
    """The design's :class:`Vehicle`, its mesh built once (a table vehicle has none)."""
    if design.aero_table is not None:
        if design.reference is None:
            raise ParameterError("reference_area_m2", "a table vehicle needs its reference area")
        return table_vehicle(design.name, design.reference, design.mass, design.nose_radius)
    if design.mesh is not None:
        if design.reference is None:
            raise ParameterError("reference_area_m2", "a mesh-file vehicle needs its reference quantities")
        ref = design.reference if isinstance(design.reference, Reference) else design.reference.applied(None)
        mesh = design.mesh.with_reference(ref)
        return vehicle_from_mesh(
            design.name, design.family, {}, mesh, mesh_quantities(mesh), design.mass, design.nose_radius
        )
    family = get_family(design.family)
    params = family.parse(design.parameters)
    mesh = family.build(params)
    if design.reference is not None:
        mesh = mesh.with_reference(design.reference.applied(mesh.reference))
    return vehicle_from_mesh(
        design.name, design.family, params.as_dict(), mesh, family.derived(params, mesh), design.mass,
        design.nose_radius,
    )  # fmt: skip


def evaluate(
    design: VehicleDesign, mission: Mission, options: EvaluationOptions, vehicle: Vehicle | None = None
) -> Evaluation:
    """Fly and size one design (see the module docstring). ``vehicle``: the design's vehicle when the
    caller has already built it (it is built here otherwise). With a mass model the flight mass is closed
    on the model's gross estimate over the flights: the first at the design's mass (or, without one, the
    model's estimate with its own TPS guess), the next at the estimate with the sized TPS."""
    vehicle = vehicle if vehicle is not None else build_vehicle(design)
    if design.aero_table is not None:
        aero = design.aero_table
    else:
        if options.aero is None:
            raise ParameterError("aero", "evaluating a vehicle with a mesh needs the aerodynamic options")
        aero = flight_aero(vehicle, options.aero)
    mo = options.mass
    if mo is not None and vehicle.mass is None:
        # no flight mass given: the first flight at the model's estimate with the TPS of the thickness law
        # before any heating (tps_estimate), or the model's own TPS guess without TPS options
        guess = tps_estimate(vehicle, mission, options.tps) if options.tps is not None else ()
        vehicle = dataclasses.replace(vehicle, mass=_model_mass(vehicle, mo, guess).total)
    for _ in range(mo.passes if mo is not None else 1):
        fi, tr, heating, tps = _fly_and_heat(vehicle, aero, mission, options)
        if mo is None:
            mass, over = mass_breakdown(vehicle.require_mass(), tps)
            break
        mass, over = _model_mass(vehicle, mo, tps.mass_items() if tps is not None else ()), False
        moved = abs(mass.total - vehicle.mass) / vehicle.mass
        vehicle = dataclasses.replace(vehicle, mass=mass.total)
        if moved <= mo.tolerance:
            break
    corridor = corridor_of(fi.model, vehicle, mission, options.corridor) if options.corridor_output else None
    land = None
    if options.landing is not None:
        if options.aero is None:
            raise ParameterError("landing", "the landing check needs the vehicle's aerodynamic options")
        land = landing(vehicle, mass.total, options.landing, options.aero)
    failure = None
    if tr.stop_reason in FAILED_STOPS:
        failure = f"the entry ended on {tr.stop_reason} at t = {tr.time[-1]:.0f} s"
    elif over:
        failure = f"the TPS ({tps.mass:.0f} kg) is heavier than the entry mass ({vehicle.mass:.0f} kg)"
    return Evaluation(vehicle, aero, tr, heating, tps, mass, corridor, failure, land)


def _guidance_alphas(mission: Mission) -> tuple[float, ...]:
    """The angles of attack [rad] the guidance flies down to the end of the heating (000's waypoints:
    the entry α, then 19° and 14° to Mach 2; a schedule: its α values; otherwise its one α)."""
    g = mission.guidance
    if g.kind == "waypoints_000":
        return (g.alpha, math.radians(19.0), math.radians(14.0))
    return tuple(g.schedule_alpha) or (g.alpha,)


def tps_estimate(vehicle: Vehicle, mission: Mission, options: TPSOptions) -> tuple[MassItem, ...]:
    """The TPS rows before any flight: the thickness law of ``options`` on the panels that face the flow at
    one of the guidance's angles of attack (the sizing's windward set is those facing it at any time of
    the flight). The first flight's mass is the model's estimate with these rows; the closure then
    proceeds on the sized TPS as before, so the estimate only decides how many flights it takes (exact
    for a prescribed thickness law whose windward set this reproduces)."""
    mesh = vehicle.mesh
    if mesh is None:
        raise ParameterError("thermal", f"TPS design needs the vehicle's mesh; {vehicle.name!r} has none")
    a = np.asarray(_guidance_alphas(mission), float)
    flow = np.stack([np.cos(a), np.zeros_like(a), np.sin(a)], axis=1)
    windward = (mesh.normals @ flow.T < 0.0).any(axis=1)
    nose = nose_zone(mesh, options, windward)
    thick = np.nan_to_num(tps_thickness(mesh, options, windward, nose), nan=UNSIZED_THICKNESS)
    return tuple(
        MassItem(f"TPS {m.name}", tps_mass(mesh.areas[sel], thick[sel], m.density), "tps", "pre-flight law")
        for sel, m in ((nose, options.nose_material), (~nose, options.body_material))
    )


def _model_mass(vehicle: Vehicle, options: MassOptions, tps_items) -> MassBreakdown:
    model = None if options.model == "family" else options.model
    return vehicle_mass(vehicle, model, tps_items, **options.inputs)


def _fly_and_heat(vehicle: Vehicle, aero, mission: Mission, options: EvaluationOptions):
    """One flight at the vehicle's mass and, with TPS options, its panel heating and TPS design."""
    fi = flight_inputs(vehicle, aero, mission, options.corridor)
    tr = simulate(
        fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, fi.options, fi.heating
    )
    heating = tps = None
    if options.tps is not None:
        if vehicle.mesh is None:
            raise ParameterError("thermal", f"TPS design needs the vehicle's mesh; {vehicle.name!r} has none")
        sampled = thinned(tr, heating_stride(tr.time, options.tps.time_step_s))
        heating = vehicle_heating(vehicle, sampled, options.tps)
        tps = design_tps(vehicle.mesh, heating, options.tps)
    return fi, tr, heating, tps


def mass_breakdown(entry_mass: float, tps: TPSDesign | None) -> tuple[MassBreakdown, bool]:
    """The entry mass split into the sized TPS (per material) and the rest, not yet allocated to
    components (their mass models come with the design studies); ``True`` when the TPS alone exceeds
    the entry mass."""
    items = tps.mass_items() if tps is not None else ()
    rest = entry_mass - sum(i.mass for i in items)
    unallocated = MassItem(
        "unallocated (entry mass less TPS)", max(rest, 0.0), "unallocated", "vehicle definition"
    )
    return MassBreakdown((*items, unallocated)), rest < 0.0


def heating_stride(time: FloatArray, step: float) -> int:
    """Every how many trajectory samples the panel heating is needed: the conduction marches on a grid of
    ``step`` [s] from t = 0 to the last sample and interpolates the heating linearly onto it, so with
    samples every Δt from t = 0 and ``step`` a whole multiple k of Δt, every k-th sample and the last are
    all it reads (the grid times are samples themselves): the same conduction loads at 1/k of the
    heating's cost. Only the windward set (panels windward at any sample) is then taken over the kept
    samples; on 000 Table 3's A–D the TPS and every constraint come out identical. 1 when the samples
    are not evenly spaced from 0 or ``step`` is not a multiple of their spacing."""
    if time.size < 3:
        return 1
    dt = np.diff(time[:-1])  # the last sample is the stop event, off the output grid
    if time[0] != 0.0 or dt[0] <= 0.0 or not np.allclose(dt, dt[0], rtol=1e-9, atol=1e-9):
        return 1
    k = step / dt[0]
    return max(1, round(k)) if abs(k - round(k)) < 1e-9 else 1


def thinned(trajectory: Trajectory, every: int) -> Trajectory:
    """The trajectory at every ``every``-th sample and its last (the stop event); itself for 1."""
    n = trajectory.time.size
    if every <= 1 or n < 3:
        return trajectory
    idx = np.unique(np.append(np.arange(0, n, every), n - 1))
    series = {k: getattr(trajectory, k)[idx] for k in ("time", *Trajectory.SERIES)}
    series["deflections"] = {k: v[idx] for k, v in trajectory.deflections.items()}
    return dataclasses.replace(trajectory, **series)


def vehicle_heating(vehicle: Vehicle, trajectory: Trajectory, options: TPSOptions) -> PanelHeating:
    """Panel heating of the vehicle's mesh along the trajectory, on the vehicle's own nose radius and
    the atmosphere the trajectory recorded."""
    return panel_heating(
        vehicle.mesh,
        trajectory,
        vehicle.require_nose_radius(),
        COLD_WALL_K,
        leeward_fraction=options.leeward_fraction,
        transition_reynolds=options.transition_reynolds,
        stagnation=options.stagnation_correlation,
        emissivity=options.body_material.emissivity,
        turbulent_origin=options.turbulent_origin,
        transition_edge=options.transition_edge,
    )
