"""The `Vehicle`: built once per design, the one source of every geometric quantity downstream.

A design evaluation builds its vehicle once — the family's mesh, its reference quantities, its mass and
the geometric quantities that heating, the corridor and the mass models need (nose radius, base and
planform areas) — and every consumer reads them from here. Nothing downstream re-reads a parameter.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from reentry.errors import ParameterError
from reentry.geometry.families.base import GeometryQuantities
from reentry.geometry.mesh import Mesh, Reference


@dataclass(frozen=True)
class Vehicle:
    """One design's vehicle (frozen).

    name : label; family : geometry family name ("" for a vehicle given by an aerodynamic table only)
    parameters : the family parameters it was built from (name → value, family units)
    mesh : the closed panel mesh (``None`` for a table-only vehicle)
    reference : aerodynamic reference area [m²], length [m], moment point [m]
    mass : entry mass [kg] (``None``: not given)
    nose_radius : stagnation-point radius of curvature [m] (``None``: the geometry gives none)
    leading_edge_radius : wing or fin leading-edge radius [m] (``None`` without wings)
    base_area, planform_area, wetted_area, length : from the mesh [m², m² , m², m] (NaN without one)
    """

    name: str
    family: str
    parameters: Mapping[str, float] = field(default_factory=dict)
    mesh: Mesh | None = None
    reference: Reference | None = None
    mass: float | None = None
    nose_radius: float | None = None
    leading_edge_radius: float | None = None
    base_area: float = math.nan
    planform_area: float = math.nan
    wetted_area: float = math.nan
    length: float = math.nan

    def __post_init__(self) -> None:
        if self.mass is not None and not (math.isfinite(self.mass) and self.mass > 0.0):
            raise ParameterError("mass", f"must be a positive mass [kg], got {self.mass}")
        if self.nose_radius is not None and not (math.isfinite(self.nose_radius) and self.nose_radius > 0.0):
            raise ParameterError("nose_radius", f"must be a positive length [m], got {self.nose_radius}")
        object.__setattr__(self, "parameters", dict(self.parameters))

    def require_nose_radius(self) -> float:
        """The nose radius [m], or a one-line error saying the vehicle has none."""
        if self.nose_radius is None:
            raise ParameterError(
                "nose_radius_m",
                f"vehicle {self.name!r} ({self.family or 'aerodynamic table'}) reports no nose radius: "
                "give the family parameter nose_radius_m, or [vehicle] nose_radius_m for a vehicle "
                "without one",
            )
        return self.nose_radius

    def require_mass(self) -> float:
        if self.mass is None:
            raise ParameterError("mass_kg", f"vehicle {self.name!r} has no mass [kg]")
        return self.mass


def vehicle_from_mesh(
    name: str,
    family: str,
    parameters: Mapping[str, float],
    mesh: Mesh,
    quantities: GeometryQuantities,
    mass: float | None = None,
    nose_radius: float | None = None,
) -> Vehicle:
    """A :class:`Vehicle` around a built mesh and the family's derived ``quantities``. ``nose_radius``:
    an explicit value for a geometry that reports none (a sharp or flat nose); for one that reports its
    own, a different value is refused — one source per quantity."""
    own = quantities.nose_radius
    if own is not None and nose_radius is not None and not math.isclose(own, nose_radius):
        raise ParameterError(
            "nose_radius_m",
            f"the {family} geometry has nose radius {own:g} m; a second value {nose_radius:g} m would "
            "make heating and mesh disagree — set the family parameter only",
        )
    q = quantities
    return Vehicle(
        name, family, parameters, mesh, mesh.reference, mass, own if own is not None else nose_radius,
        q.leading_edge_radius, q.base_area, q.planform_area, q.wetted_area, q.length,
    )  # fmt: skip


def mesh_quantities(mesh: Mesh) -> GeometryQuantities:
    """The geometric quantities a bare mesh gives (no family: no nose or leading-edge radius)."""
    base = mesh.area_of("base") if "base" in mesh.tag_names else 0.0
    bb = mesh.bounding_box
    return GeometryQuantities(
        None,
        None,
        float(base),
        float(mesh.planform_area),
        float(mesh.wetted_area),
        float(bb[1, 0] - bb[0, 0]),
    )


def table_vehicle(
    name: str, reference: Reference, mass: float | None = None, nose_radius: float | None = None
) -> Vehicle:
    """A vehicle known by its aerodynamic table and reference quantities only (no geometry)."""
    return Vehicle(name, "", {}, None, reference, mass, nose_radius)
