"""Vehicle families: a small validated parameter object in, a checked closed :class:`Mesh` out.

A family's parameters are a frozen dataclass whose fields carry their bounds and documentation in the
field metadata (:func:`parameter`). Constructing one validates it: unknown keys, wrong types, NaN/inf and
values outside the bounds raise :class:`reentry.errors.ParameterError` with the parameter's name, its
value and the range, in one line; a family's cross-parameter rules (``check``) do the same. Lengths are
in metres (``_m``); angles are in degrees at this surface (``_deg``, the case-file edge) and converted to
radians when the family builds.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import typing
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from typing import Any

from reentry.errors import MeshError, ParameterError
from reentry.geometry.components import Assembly
from reentry.geometry.mesh import Mesh

_TYPES = {"float": float, "int": int, "bool": bool}


def parameter(
    default: float | int | bool,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    doc: str = "",
) -> Any:
    """A family-parameter field: default, bounds (``gt``/``ge`` below, ``lt``/``le`` above), doc with
    the unit in brackets."""
    meta = {"gt": gt, "ge": ge, "lt": lt, "le": le, "doc": doc}
    return dataclasses.field(default=default, metadata=meta)


def _range_text(meta: Mapping[str, Any]) -> str:
    lo = (
        f"({meta['gt']:g}" if meta["gt"] is not None else f"[{meta['ge']:g}" if meta["ge"] is not None else ""
    )
    hi = (
        f"{meta['lt']:g})" if meta["lt"] is not None else f"{meta['le']:g}]" if meta["le"] is not None else ""
    )
    if lo and hi:
        return f"{lo}, {hi}"
    if lo:
        return ("> " if lo[0] == "(" else ">= ") + lo[1:]
    return ("< " if hi[-1] == ")" else "<= ") + hi[:-1]


def _inside(x: float, meta: Mapping[str, Any]) -> bool:
    return not (
        (meta["gt"] is not None and not x > meta["gt"])
        or (meta["ge"] is not None and not x >= meta["ge"])
        or (meta["lt"] is not None and not x < meta["lt"])
        or (meta["le"] is not None and not x <= meta["le"])
    )


def _coerced(name: str, kind: type, value: Any, meta: Mapping[str, Any]) -> float | int | bool:
    """``value`` as a ``kind`` (an int for a float, an integral float for an int), checked."""
    if kind is bool:
        if not isinstance(value, bool):
            raise ParameterError(name, f"expected true or false, got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ParameterError(name, f"expected a number, got {value!r}")
    if not math.isfinite(value):
        raise ParameterError(name, f"{value} is not a finite number")
    if kind is int:
        if not float(value).is_integer():
            raise ParameterError(name, f"expected a whole number, got {value:g}")
        value = int(value)
    else:
        value = float(value)
    if not _inside(value, meta):
        raise ParameterError(name, f"{value:g} is outside {_range_text(meta)}")
    return value


@dataclass(frozen=True)
class FamilyParameters:
    """Base of every family's parameters (frozen dataclass, validated on construction)."""

    def __post_init__(self) -> None:
        hints = _hints(type(self))
        for f in dataclasses.fields(self):
            kind = hints[f.name]
            object.__setattr__(self, f.name, _coerced(f.name, kind, getattr(self, f.name), f.metadata))
        self.check()

    def check(self) -> None:
        """Rules across parameters; raise :class:`ParameterError` naming the one to change."""

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None = None) -> FamilyParameters:
        """Validated parameters from ``name → value`` (defaults for the others); unknown names refused."""
        values = dict(values or {})
        known = {f.name for f in dataclasses.fields(cls)}
        for name in values:
            if name not in known:
                raise ParameterError(name, f"unknown parameter; known: {', '.join(sorted(known))}")
        return cls(**values)

    def as_dict(self) -> dict[str, float | int | bool]:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}


@functools.cache
def _hints(cls: type) -> dict[str, type]:
    return {k: _TYPES.get(v, v) if isinstance(v, str) else v for k, v in typing.get_type_hints(cls).items()}


@dataclass(frozen=True)
class GeometryQuantities:
    """Geometric quantities of a built vehicle that analyses downstream need (one source each).

    nose_radius : radius of curvature of the nose [m]; ``None`` for a sharp nose or a flat face
    leading_edge_radius : radius of the wing (or fin) leading edge [m]; ``None`` without wings or fins
    base_area : area of the flat base panels (tag ``base``) [m²]; 0 without a base
    planform_area : area projected on the x–y plane [m²]
    wetted_area : surface area [m²]
    length : extent along x [m]
    """

    nose_radius: float | None
    leading_edge_radius: float | None
    base_area: float
    planform_area: float
    wetted_area: float
    length: float


#: A family's radii from its parameters: (nose radius [m], leading-edge radius [m]), each or None.
Radii = Callable[[Any], tuple[float | None, float | None]]

#: Leading-edge radius of a NACA 4-digit section over chord per thickness ratio squared, r = 1.1019 t² c
#: (Abbott & von Doenhoff, *Theory of Wing Sections*, §6.4).
NACA_LEADING_EDGE = 1.1019


def naca_leading_edge_radius(thickness_ratio: float, chord: float) -> float:
    """Leading-edge radius [m] of a NACA 00tt section of ``chord`` [m]."""
    return NACA_LEADING_EDGE * thickness_ratio**2 * chord


@dataclass(frozen=True)
class Family:
    """A vehicle family: its parameter type, its mesh builder and its radii (nose, leading edge).

    A multi-part family may also give its ``assembly`` (parameters -> :class:`Assembly`, whose full
    union is the builder's mesh) and ``controls``: which parameters move which group of parts and
    nothing else (a database then rebuilds a group only when its own controls change)."""

    name: str
    parameters: type[FamilyParameters]
    builder: Callable[[Any], Mesh]
    description: str
    radii: Radii
    assembly: Callable[[Any], Assembly] | None = None
    controls: Mapping[str, str] = dataclasses.field(default_factory=dict)

    def bounds(self) -> dict[str, tuple[float, float]]:
        """(lower, upper) of every float parameter bounded on both sides (for sampling and docs)."""
        out = {}
        hints = _hints(self.parameters)
        for f in dataclasses.fields(self.parameters):
            m = f.metadata
            lo = m["ge"] if m["ge"] is not None else m["gt"]
            hi = m["le"] if m["le"] is not None else m["lt"]
            if lo is not None and hi is not None and hints[f.name] is float:
                out[f.name] = (float(lo), float(hi))
        return out

    def names(self) -> tuple[str, ...]:
        """The family's parameter names."""
        return tuple(f.name for f in dataclasses.fields(self.parameters))

    def defaults(self) -> FamilyParameters:
        return self.parameters()

    def parse(self, values: Mapping[str, Any] | None) -> FamilyParameters:
        """Validate parameter values; a bad one raises a one-line :class:`ParameterError` naming it."""
        return self.parameters.from_mapping(values)

    def build(self, values: Mapping[str, Any] | FamilyParameters | None = None) -> Mesh:
        """The family's closed, outward-oriented mesh (checked) from parameter values.

        Raises :class:`ParameterError` for a bad parameter, :class:`MeshError` for a parameter set that
        gives no usable surface."""
        params = values if isinstance(values, FamilyParameters) else self.parse(values)
        try:
            mesh = self.builder(params)
            return mesh.checked(require_closed=True, degenerate="drop", orient="refuse")
        except ParameterError:
            raise
        except MeshError as exc:
            raise MeshError(f"{self.name}: {exc.message}", exc.name) from None

    def partial(self, values: Mapping[str, Any] | FamilyParameters | None, groups: Collection[str]) -> Mesh:
        """The checked mesh of the fixed parts and the parts of ``groups`` only (:attr:`assembly`)."""
        if self.assembly is None:
            raise MeshError(f"{self.name}: the family has no parts to build separately")
        params = values if isinstance(values, FamilyParameters) else self.parse(values)
        try:
            mesh = self.assembly(params).mesh(groups)
            return mesh.checked(require_closed=True, degenerate="drop", orient="refuse")
        except MeshError as exc:
            raise MeshError(f"{self.name}: {exc.message}", exc.name) from None

    def derived(self, values: Mapping[str, Any] | FamilyParameters | None, mesh: Mesh) -> GeometryQuantities:
        """Derived geometric quantities of the vehicle built from ``values`` as ``mesh``."""
        params = values if isinstance(values, FamilyParameters) else self.parse(values)
        nose, edge = self.radii(params)
        base = mesh.area_of("base") if "base" in mesh.tag_names else 0.0
        bb = mesh.bounding_box
        return GeometryQuantities(
            None if nose is None else float(nose),
            None if edge is None else float(edge),
            float(base),
            float(mesh.planform_area),
            float(mesh.wetted_area),
            float(bb[1, 0] - bb[0, 0]),
        )
