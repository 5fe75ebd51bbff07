"""One design through the whole chain: geometry → flight aerodynamics → guided trajectory → panel heating
and TPS → mass. Deterministic, no file I/O, no plotting; the result is typed and picklable — the unit
that optimizers, parallel workers and the seed studies call."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from reentry.corridor.boundaries import Corridor
from reentry.corridor.setup import CorridorLimits
from reentry.errors import ParameterError
from reentry.geometry.families import ReferenceOverride, get_family
from reentry.geometry.mesh import Mesh, Reference
from reentry.geometry.vehicle import Vehicle, mesh_quantities, table_vehicle, vehicle_from_mesh
from reentry.mass import MassBreakdown, MassItem, vehicle_mass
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
from reentry.thermal.design import TPSDesign, TPSOptions, design_tps
from reentry.thermal.heating import PanelHeating, panel_heating
from reentry.trajectory import TableAero, simulate
from reentry.trajectory.result import Trajectory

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
        # no flight mass given: the first flight at the model's estimate with its own TPS guess
        vehicle = dataclasses.replace(vehicle, mass=_model_mass(vehicle, mo, ()).total)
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
        heating = vehicle_heating(vehicle, tr, options.tps)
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
    )
