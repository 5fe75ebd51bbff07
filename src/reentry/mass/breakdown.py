"""The mass breakdown of a design: named components with their masses and sources, and the TPS mass
from per-panel areas, thicknesses and densities."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reentry.errors import InputError
from reentry.mass.properties import MassProperties


def tps_mass(areas: ArrayLike, thickness: ArrayLike, density: ArrayLike) -> float:
    """Σ A t ρ [kg] over panels: areas [m²], thickness [m], density [kg/m³] (broadcast together)."""
    a, t, rho = (np.asarray(x, float) for x in (areas, thickness, density))
    if not (np.all(np.isfinite(t)) and np.all(t >= 0.0)):
        raise InputError("thickness", "TPS thicknesses must be finite and non-negative [m]")
    return float(np.sum(a * t * rho))


@dataclass(frozen=True)
class MassItem:
    """One component: name, mass [kg], group (structure, tps, subsystems, propellant, payload…), and
    the source of its estimate (a reference and equation, or "sizing")."""

    name: str
    mass: float
    group: str
    source: str = ""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.mass) and self.mass >= 0.0):
            raise InputError(self.name, f"component mass must be finite and non-negative, got {self.mass}")


@dataclass(frozen=True)
class MassBreakdown:
    """A design's components (a table) and their totals; ``properties``: centre of gravity and inertia
    tensor of the placed components (``None`` where the model placed none)."""

    items: tuple[MassItem, ...] = ()
    properties: MassProperties | None = None

    @property
    def cg(self):
        """Centre of gravity [m], shape (3,) (requires placed components)."""
        return self._require_properties().cg

    @property
    def inertia(self):
        """Inertia tensor about the centre of gravity [kg m²], shape (3, 3)."""
        return self._require_properties().inertia

    def _require_properties(self) -> MassProperties:
        if self.properties is None:
            raise InputError("properties", "this mass breakdown carries no component placement")
        return self.properties

    @property
    def total(self) -> float:
        return float(sum(i.mass for i in self.items))

    def by_group(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for i in self.items:
            out[i.group] = out.get(i.group, 0.0) + i.mass
        return out

    def __getitem__(self, name: str) -> MassItem:
        for i in self.items:
            if i.name == name:
                return i
        raise KeyError(name)

    def with_items(self, *items: MassItem) -> MassBreakdown:
        """The breakdown with ``items`` appended (unplaced: the mass properties are dropped)."""
        return MassBreakdown((*self.items, *items))

    def table(self) -> list[dict[str, object]]:
        """Rows for a report: name, group, mass [kg], fraction of the total, source."""
        tot = self.total or 1.0
        return [
            {
                "name": i.name,
                "group": i.group,
                "mass_kg": i.mass,
                "fraction": i.mass / tot,
                "source": i.source,
            }
            for i in self.items
        ]
