"""The mass of a vehicle: the family's registered model, evaluated at a given gross mass or closed on it.

``vehicle_mass(vehicle, model, tps_items, **inputs)`` is what the optimization chain calls; it is a pure
function of frozen inputs (the vehicle, the TPS rows of its sizing, plain numbers) and returns a
:class:`MassBreakdown` whose ``properties`` hold the centre of gravity and inertia tensor.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from reentry.errors import InputError
from reentry.geometry.vehicle import Vehicle
from reentry.mass.breakdown import MassBreakdown, MassItem
from reentry.mass.glider import GLIDER_MASS
from reentry.mass.hypersonic import HYPERSONIC_XV_MASS
from reentry.mass.launcher import LAUNCHER_MASS
from reentry.mass.model import Closure, MassModel, breakdown_of, close_gross, gross_residual

#: Mass models by the vehicle-family name they serve.
MASS_MODELS: dict[str, MassModel] = {m.name: m for m in (HYPERSONIC_XV_MASS, GLIDER_MASS, LAUNCHER_MASS)}


def register_mass_model(model: MassModel) -> MassModel:
    """Register ``model`` under its name (a family name)."""
    MASS_MODELS[model.name] = model
    return model


def get_mass_model(name: str) -> MassModel:
    """The mass model called ``name``; an unknown name is a one-line :class:`InputError`."""
    if name not in MASS_MODELS:
        raise InputError("mass_model", f"no mass model {name!r}; known: {', '.join(MASS_MODELS)}")
    return MASS_MODELS[name]


def _resolve(vehicle: Vehicle, model: str | MassModel | None) -> MassModel:
    if isinstance(model, MassModel):
        return model
    name = model or vehicle.family
    if not name:
        raise InputError("mass_model", f"vehicle {vehicle.name!r} has no family: name a mass model")
    return get_mass_model(name)


def _items(tps_items: Iterable[MassItem]) -> tuple[MassItem, ...]:
    out = tuple(tps_items)
    for i in out:
        if not isinstance(i, MassItem):
            raise InputError("tps_items", f"expected MassItem rows, got {type(i).__name__}")
    return out


def breakdown_at(
    vehicle: Vehicle,
    gross_mass: float,
    model: str | MassModel | None = None,
    tps_items: Iterable[MassItem] = (),
    **inputs: Any,
) -> MassBreakdown:
    """The model's breakdown with its gross-dependent relations evaluated at ``gross_mass`` [kg] (its
    total is not ``gross_mass`` unless that is the closed value)."""
    m = _resolve(vehicle, model)
    return breakdown_of(m.components(vehicle, m.parse(inputs), float(gross_mass), _items(tps_items)))


def mass_residual(
    vehicle: Vehicle,
    gross_mass: float,
    model: str | MassModel | None = None,
    tps_items: Iterable[MassItem] = (),
    **inputs: Any,
) -> float:
    """Relative closure residual (Σ mᵢ(m) − m) / m at gross mass ``m`` [kg]: an optimizer's equality
    constraint when it carries the gross mass as a design variable (001 §II.B)."""
    tps = _items(tps_items)
    return gross_residual(lambda g: breakdown_at(vehicle, g, model, tps, **inputs).total, gross_mass)


def close_vehicle_mass(
    vehicle: Vehicle,
    model: str | MassModel | None = None,
    tps_items: Iterable[MassItem] = (),
    guess: float | None = None,
    **inputs: Any,
) -> Closure:
    """The closed gross mass (fixed point of :func:`breakdown_at`), its breakdown and iteration record.
    ``guess`` [kg]: start of the iteration (default: the vehicle's mass, else 1,000 kg)."""
    m = _resolve(vehicle, model)
    x = m.parse(inputs)
    tps = _items(tps_items)

    def at(g: float) -> MassBreakdown:
        return breakdown_of(m.components(vehicle, x, g, tps))

    start = guess or vehicle.mass or 1000.0
    if not m.closes:
        b = at(start)
        return Closure(b.total, b, 0, 0.0)
    return close_gross(at, start)


def vehicle_mass(
    vehicle: Vehicle,
    model: str | MassModel | None = None,
    tps_items: Iterable[MassItem] = (),
    **inputs: Any,
) -> MassBreakdown:
    """The closed mass breakdown of ``vehicle`` (components, groups, sources, centre of gravity and
    inertia) by the mass model registered for its family, or ``model``. ``tps_items``: the TPS rows of
    the sizing (e.g. ``TPSDesign.mass_items()``), replacing the model's own TPS estimate; ``inputs``: the
    model's inputs (see its ``inputs`` dataclass). Bad input raises a one-line :class:`InputError`."""
    return close_vehicle_mass(vehicle, model, tps_items, **inputs).breakdown
