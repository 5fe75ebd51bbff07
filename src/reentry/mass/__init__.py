"""Mass models (layer 3): TPS mass from the sizing, the typed mass breakdown; component MERs and the
gross-mass closure build on these."""

from reentry.mass.breakdown import MassBreakdown, MassItem, tps_mass

__all__ = ["MassBreakdown", "MassItem", "tps_mass"]
