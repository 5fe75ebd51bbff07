"""Registry of vehicle families (the five seed vehicles and the geometric primitives) and the mesh of a
vehicle given by plain values: family name, parameter mapping, optional reference overrides."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from reentry.errors import MeshError, ParameterError
from reentry.geometry.families.base import Family, FamilyParameters, GeometryQuantities, parameter
from reentry.geometry.families.glider import GLIDER
from reentry.geometry.families.hypersonic_xv import HYPERSONIC_XV
from reentry.geometry.families.launcher import LAUNCHER
from reentry.geometry.families.primitives import PRIMITIVE_FAMILIES
from reentry.geometry.families.space_rescue import SPACE_RESCUE
from reentry.geometry.families.starship import STARSHIP
from reentry.geometry.mesh import Mesh, Reference

FAMILIES: dict[str, Family] = {
    f.name: f for f in [GLIDER, HYPERSONIC_XV, STARSHIP, SPACE_RESCUE, LAUNCHER, *PRIMITIVE_FAMILIES]
}

#: Names of the built-in families, for the case-file schema to validate ``[vehicle] family`` against.
FAMILY_NAMES: tuple[str, ...] = tuple(FAMILIES)


def register(family: Family) -> Family:
    FAMILIES[family.name] = family
    return family


def get_family(name: str) -> Family:
    """The family called ``name``; an unknown name raises :class:`ParameterError` (name ``family``)."""
    if name not in FAMILIES:
        raise ParameterError("family", f"unknown family {name!r}; known: {', '.join(FAMILIES)}")
    return FAMILIES[name]


def build_family(name: str, parameters: Mapping[str, Any] | None = None) -> Mesh:
    """Mesh of family ``name`` with the given parameters (defaults for the others)."""
    return get_family(name).build(parameters)


@dataclass(frozen=True)
class ReferenceOverride:
    """Reference quantities that replace the family's: area [m²], length [m], moment point [m]; ``None``
    keeps the family's value."""

    area: float | None = None
    length: float | None = None
    moment_point: Sequence[float] | None = None

    def applied(self, ref: Reference | None) -> Reference:
        area = self.area or (ref.area if ref else None)
        length = self.length or (ref.length if ref else None)
        if area is None or length is None:
            raise MeshError("the family gives no reference: both a reference area and length are needed")
        point = self.moment_point or (ref.moment_point if ref else (0.0, 0.0, 0.0))
        return Reference(area, length, tuple(float(v) for v in point), ref.span if ref else None)


def vehicle_mesh(
    family: str,
    parameters: Mapping[str, Any] | None = None,
    reference: ReferenceOverride | None = None,
) -> Mesh:
    """The checked closed mesh of ``family`` built from ``parameters`` (``name → value``, family units;
    defaults for the others), with ``reference`` replacing its reference quantities where given.

    Raises :class:`ParameterError` (``.name``: the parameter) or :class:`MeshError`.
    """
    fam = get_family(family)
    mesh = fam.build(parameters)
    if reference is not None:
        mesh = mesh.with_reference(reference.applied(mesh.reference))
    return mesh


def vehicle_geometry(
    family: str, parameters: Mapping[str, Any] | None = None, reference: ReferenceOverride | None = None
) -> tuple[Mesh, GeometryQuantities]:
    """The mesh of :func:`vehicle_mesh` and the family's derived geometric quantities for it."""
    fam = get_family(family)
    params = fam.parse(parameters)
    mesh = vehicle_mesh(family, params.as_dict(), reference)
    return mesh, fam.derived(params, mesh)


__all__ = [
    "FAMILIES",
    "FAMILY_NAMES",
    "Family",
    "FamilyParameters",
    "GeometryQuantities",
    "ReferenceOverride",
    "build_family",
    "get_family",
    "parameter",
    "register",
    "vehicle_geometry",
    "vehicle_mesh",
]
