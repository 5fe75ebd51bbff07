"""Mass models: a family's component relations as a pure function of the vehicle, the model's inputs and
a gross mass, and the gross-mass closure around it.

A model's ``components(vehicle, inputs, gross_mass, tps_items)`` returns its :class:`Component` rows — a
:class:`MassItem` and, where the model places it, a :class:`Placement`. Relations that depend on the gross
mass (landing gear, subsystems as a fraction of gross) make the total a function of the gross mass
itself; the gross mass is the fixed point m = Σ mᵢ(m) (:func:`close_gross`), or, for an optimizer that
carries the gross mass as a design variable, the equality constraint :func:`gross_residual` = 0 (seed
001 §II.B does the latter).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from reentry.errors import InputError
from reentry.geometry.mesh import Mesh
from reentry.geometry.vehicle import Vehicle
from reentry.mass.breakdown import MassBreakdown, MassItem
from reentry.mass.properties import Placement, mass_properties, point_mass


@dataclass(frozen=True)
class Component:
    """One row of a model's breakdown and where it sits (``None``: unplaced)."""

    item: MassItem
    placement: Placement | None = None


#: components(vehicle, inputs, gross_mass [kg], tps_items) -> component rows
Components = Callable[[Vehicle, Any, float, tuple[MassItem, ...]], tuple[Component, ...]]


@dataclass(frozen=True)
class MassModel:
    """A mass model: ``name`` (registered under the family it serves), its ``inputs`` dataclass (fields
    with their defaults and units), its component relations, and whether they depend on the gross mass
    (``closes``: the breakdown is the fixed point of the closure)."""

    name: str
    inputs: type
    components: Components
    closes: bool
    description: str

    def parse(self, values: Mapping[str, Any] | None = None) -> Any:
        """The model's validated inputs from ``name → value``; unknown or missing names are an
        :class:`InputError` naming them."""
        values = dict(values or {})
        fields = {f.name: f for f in dataclasses.fields(self.inputs)}
        for name in values:
            if name not in fields:
                raise InputError(
                    name, f"unknown input of mass model {self.name!r}; known: {', '.join(fields)}"
                )
        required = [n for n, f in fields.items() if f.default is f.default_factory is dataclasses.MISSING]
        missing = [n for n in required if n not in values]
        if missing:
            raise InputError(missing[0], f"mass model {self.name!r} needs this input (also: {missing[1:]})")
        return self.inputs(**values)


def check_inputs(obj: Any, positive: Sequence[str] = (), non_negative: Sequence[str] = ()) -> None:
    """Raise a one-line :class:`InputError` for the first field of ``obj`` that is not finite and positive
    (``positive``) or finite and non-negative (``non_negative``)."""
    for name in positive:
        v = getattr(obj, name)
        if not (isinstance(v, int | float) and math.isfinite(v) and v > 0.0):
            raise InputError(name, f"must be a finite positive number, got {v!r}")
    for name in non_negative:
        v = getattr(obj, name)
        if not (isinstance(v, int | float) and math.isfinite(v) and v >= 0.0):
            raise InputError(name, f"must be a finite non-negative number, got {v!r}")


def shell_placement(name: str, mass: float, mesh: Mesh, tags: Iterable[str] = ()) -> Placement:
    """``mass`` [kg] spread uniformly over the area of the panels with ``tags`` (all panels if none): a
    thin shell whose centroid and inertia are those of point masses m A_k / ΣA at the panel centroids."""
    tags = tuple(tags)
    mask = mesh.tag_mask(*tags) if tags else np.ones(mesh.n_panels, dtype=bool)
    a = mesh.areas[mask]
    c = mesh.centroids[mask]
    if a.size == 0 or a.sum() <= 0.0:
        raise InputError(name, f"no panel area under tags {tags} to place this component on")
    w = mass * a / a.sum()
    cg = (w[:, None] * c).sum(axis=0) / max(mass, 1e-300) if mass > 0.0 else c.mean(axis=0)
    d = c - cg
    inertia = np.einsum("i,ij,ij->", w, d, d) * np.eye(3) - np.einsum("i,ij,ik->jk", w, d, d)
    return Placement(name, mass, cg, inertia)


def breakdown_of(components: Sequence[Component]) -> MassBreakdown:
    """The :class:`MassBreakdown` of component rows, with the mass properties of the placed ones."""
    placed = [c.placement for c in components if c.placement is not None and c.placement.mass > 0.0]
    props = mass_properties(placed) if placed else None
    return MassBreakdown(tuple(c.item for c in components), props)


def at_cg_of(name: str, mass: float, group: str, source: str, others: Sequence[Component]) -> Component:
    """A component placed at the centre of gravity of ``others`` (001 §II.B: "the subsystems are put all
    over the vehicle, their c.g. … corresponding to the c.g. of the vehicle")."""
    placed = [c.placement for c in others if c.placement is not None and c.placement.mass > 0.0]
    item = MassItem(name, mass, group, source)
    if not placed:
        return Component(item)
    return Component(item, point_mass(name, mass, mass_properties(placed).cg))


@dataclass(frozen=True)
class Closure:
    """A closed gross mass [kg], its breakdown, the fixed-point iterations taken and the final relative
    residual (Σ mᵢ − m) / m."""

    gross_mass: float
    breakdown: MassBreakdown
    iterations: int
    residual: float


def gross_residual(total_of: Callable[[float], float], gross_mass: float) -> float:
    """Relative closure residual (Σ mᵢ(m) − m) / m for a gross mass ``m`` [kg]: the equality an optimizer
    drives to zero when it carries the gross mass as a design variable."""
    if not (math.isfinite(gross_mass) and gross_mass > 0.0):
        raise InputError("gross_mass", f"must be a finite positive mass [kg], got {gross_mass}")
    return (total_of(gross_mass) - gross_mass) / gross_mass


def close_gross(
    breakdown_at: Callable[[float], MassBreakdown],
    guess: float,
    rtol: float = 1e-10,
    max_iter: int = 200,
) -> Closure:
    """Gross mass m = Σ mᵢ(m) by fixed-point iteration from ``guess`` [kg].

    Converges when the gross-dependent part grows more slowly than the gross mass (dΣ/dm < 1, true of
    every model here: subsystems at 10 % plus gear ~3 % plus wing); otherwise raises a one-line
    :class:`InputError` (the design does not close)."""
    if not (math.isfinite(guess) and guess > 0.0):
        raise InputError("gross_mass", f"closure guess must be a finite positive mass [kg], got {guess}")
    m = guess
    for k in range(1, max_iter + 1):
        b = breakdown_at(m)
        new = b.total
        if not (math.isfinite(new) and new > 0.0):
            raise InputError("gross_mass", f"closure diverged at iteration {k} (total {new} kg)")
        if abs(new - m) <= rtol * new:
            b = breakdown_at(new)
            return Closure(new, b, k, (b.total - new) / new)
        m = new
    raise InputError("gross_mass", f"gross mass did not close in {max_iter} iterations (last {m:.6g} kg)")
