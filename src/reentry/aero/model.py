"""Which pressure method applies where: per panel tag and per side (windward/leeward), as the seeds'
"SIM-I" and "SIM-II" groupings (000 Tables 2 and 4), plus skin-friction settings."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from reentry.aero.names import COMPRESSION_METHODS as COMPRESSION
from reentry.aero.names import EXPANSION_METHODS as EXPANSION
from reentry.aero.names import FRICTION_STATES, METHOD_PRESETS
from reentry.errors import InputError


@dataclass(frozen=True)
class SurfaceMethods:
    """Compression method for windward panels and expansion method for leeward ones."""

    compression: str = "modified_newtonian"
    expansion: str = "prandtl_meyer"

    def __post_init__(self) -> None:
        if self.compression not in COMPRESSION:
            raise InputError(
                "",
                f"unknown compression method {self.compression!r}; expected one of {', '.join(COMPRESSION)}",
            )
        if self.expansion not in EXPANSION:
            raise InputError(
                "", f"unknown expansion method {self.expansion!r}; expected one of {', '.join(EXPANSION)}"
            )


@dataclass(frozen=True)
class FrictionModel:
    """Compressible flat-plate skin friction by Eckert's reference temperature (see :mod:`.friction`).

    wall_temperature [K]; transition_reynolds: edge Reynolds number on the running length at which the
    boundary layer turns turbulent (003 §4: 1e6); laminar_only / turbulent_only force one state.
    """

    wall_temperature: float = 300.0
    transition_reynolds: float = 1.0e6
    state: str = "transition"  # "transition" | "laminar" | "turbulent"

    def __post_init__(self) -> None:
        if not self.wall_temperature > 0.0:
            raise InputError("", f"wall temperature must be positive, got {self.wall_temperature}")
        if not self.transition_reynolds > 0.0:
            raise InputError(
                "", f"transition Reynolds number must be positive, got {self.transition_reynolds}"
            )
        if self.state not in FRICTION_STATES:
            raise InputError(
                "", f"friction state must be transition, laminar or turbulent, got {self.state!r}"
            )


@dataclass(frozen=True)
class PressureModel:
    """Methods per tag (others use ``default``), base treatment, flow-through faces, gas.

    base_tags: panels whose pressure is the empirical base pressure (001 eq. 1) whatever their
    inclination; cp_max_gamma: effective γ for C_p,max of modified Newtonian (default: γ);
    flow_through_tags: faces that are not walls but the openings of an internal stream tube (engine
    intake and nozzle-exit planes): they carry neither pressure nor friction in the external
    aerodynamics (C_p = 0, freestream pressure, which a closed mesh integrates to no force), the captured
    stream's momentum belonging to the propulsion model's net thrust (001 §II.C counts the engines in their
    box-shaped casing; the intake's internal flow is the PCTJ's).
    """

    default: SurfaceMethods = SurfaceMethods()
    per_tag: dict[str, SurfaceMethods] = field(default_factory=dict)
    base_tags: tuple[str, ...] = ("base",)
    gamma: float = 1.4
    cp_max_gamma: float | None = None
    flow_through_tags: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        both = set(self.base_tags) & set(self.flow_through_tags)
        if both:
            raise InputError(
                "flow_through_tags", f"tags {sorted(both)} cannot be both base and flow-through faces"
            )

    def methods_for(self, tag: str) -> SurfaceMethods:
        return self.per_tag.get(tag, self.default)

    def overridden(self, compression: str | None = None, expansion: str | None = None) -> PressureModel:
        """The model with one method forced on every panel (the CLI's --compression/--expansion)."""
        if compression is None and expansion is None:
            return self

        def change(m: SurfaceMethods) -> SurfaceMethods:
            return SurfaceMethods(compression or m.compression, expansion or m.expansion)

        return replace(
            self, default=change(self.default), per_tag={k: change(v) for k, v in self.per_tag.items()}
        )


def sim_preset(name: str, nose_tags: tuple[str, ...] = ("nose",)) -> PressureModel:
    """000 Table 4: SIM-I (nose modified Newtonian, wing/body tangent cone) and SIM-II (wing/body tangent
    wedge), Prandtl–Meyer on every leeward panel."""
    key = name.upper().replace("_", "-")
    if key not in METHOD_PRESETS:
        raise InputError("", f"unknown method preset {name!r}; expected SIM-I or SIM-II")
    body = "tangent_cone" if key == "SIM-I" else "tangent_wedge"
    return PressureModel(
        SurfaceMethods(body, "prandtl_meyer"),
        {t: SurfaceMethods("modified_newtonian", "prandtl_meyer") for t in nose_tags},
    )
