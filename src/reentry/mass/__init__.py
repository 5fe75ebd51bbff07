"""Mass models (layer 3): component mass-estimating relations with their sources, TPS mass from the sizing,
centre of gravity and inertia from component placement, gross-mass closure, and the typed breakdown.

``vehicle_mass(vehicle, model, tps_items, **inputs)`` is the chain's entry point; a model is registered per
vehicle-family name (``hypersonic_xv``: HASA as seed 001 uses it; ``glider``: a HASA lifting-body set for
seed 000; ``launcher``: seed 004's fin and vernier relations).
"""

from reentry.mass.api import (
    MASS_MODELS,
    breakdown_at,
    close_vehicle_mass,
    get_mass_model,
    mass_residual,
    register_mass_model,
    vehicle_mass,
)
from reentry.mass.breakdown import MassBreakdown, MassItem, tps_mass
from reentry.mass.model import Closure, Component, MassModel, close_gross, gross_residual, shell_placement
from reentry.mass.properties import (
    MassProperties,
    Placement,
    mass_properties,
    point_mass,
    solid_box,
    solid_cylinder,
    thin_plate,
)

__all__ = [
    "MASS_MODELS",
    "Closure",
    "Component",
    "MassBreakdown",
    "MassItem",
    "MassModel",
    "MassProperties",
    "Placement",
    "breakdown_at",
    "close_gross",
    "close_vehicle_mass",
    "get_mass_model",
    "gross_residual",
    "mass_properties",
    "mass_residual",
    "point_mass",
    "register_mass_model",
    "shell_placement",
    "solid_box",
    "solid_cylinder",
    "thin_plate",
    "tps_mass",
    "vehicle_mass",
]
