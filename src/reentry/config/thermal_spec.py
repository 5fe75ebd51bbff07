"""``[thermal]``: TPS stacks, structure, limits, sizing, cabin and corridor limits."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from reentry.config.base import _Model
from reentry.thermal.names import (
    CONDUCTION_SCHEMES,
    CORRELATION_ALIASES,
    STAGNATION_CORRELATIONS,
    WALL_MODELS,
)


class CabinSpec(_Model):
    """``[thermal.cabin]``: 003 §4(c) cabin model (defaults are this project's, see the materials file)."""

    contents_mass_kg: float = Field(400.0, gt=0.0, le=1e6, description="cabin contents mass [kg]")
    contents_specific_heat_J_kgK: float = Field(
        3000.0, gt=0.0, le=1e5, description="contents specific heat [J/(kg K)]"
    )
    radius_m: float = Field(0.9, gt=0.0, le=100.0, description="pressure-vessel radius [m]")
    length_m: float = Field(3.0, gt=0.0, le=1e3, description="pressure-vessel length [m]")
    insulation_thickness_m: float = Field(
        0.05, gt=0.0, le=10.0, description="annular insulation thickness [m]"
    )
    insulation_conductivity_W_mK: float = Field(
        0.04, gt=0.0, le=1e3, description="insulation conductivity [W/(m K)]"
    )


class ThermalSpec(_Model):
    """``[thermal]``: TPS stacks (nose and body), structure, limits, sizing, cabin and corridor limits."""

    nose_tags: list[str] = Field(["nose"], description="panel tags that get the nose stack")
    nose_material: str = Field("RCC", max_length=64, description="nose TPS material (library name)")
    nose_thickness_m: float = Field(
        0.2, ge=1e-4, le=1.0, description="nose TPS thickness [m], at least 0.1 mm"
    )
    body_material: str = Field("HRSI", max_length=64, description="body TPS material (library name)")
    body_thickness_m: float = Field(
        0.045, ge=1e-4, le=1.0, description="body TPS thickness [m], at least 0.1 mm"
    )
    structure_material: str = Field(
        "aluminium_2024", max_length=64, description="structure material (library name)"
    )
    structure_thickness_m: float = Field(
        0.004, ge=1e-4, le=0.1, description="structure skin thickness [m], at least 0.1 mm"
    )
    structure_limit_K: float = Field(
        450.0, gt=0.0, le=1e4, description="structure (bondline) temperature limit [K]"
    )
    initial_temperature_K: float = Field(300.0, gt=0.0, le=1e4, description="initial temperature [K]")
    leeward_fraction: float = Field(0.02, ge=0.0, le=1.0, description="leeward flux / stagnation flux")
    leeward_temperature_K: float | None = Field(
        None, gt=0.0, le=1e4, description="hold always-leeward panels at this wall temperature [K] (000 §3.5)"
    )
    transition_reynolds: float = Field(
        1.0e6, ge=1e2, le=1e12, description="transition Reynolds number (003: 1e6)"
    )
    cells_per_layer: int = Field(12, ge=2, le=200, description="conduction cells per TPS layer")
    governing_panels: int | None = Field(
        None,
        ge=1,
        le=100_000,
        description="march only this many governing panels per zone and criterion (peak heating, heat load, "
        "load per thickness): a study's setting; default: every panel",
    )
    size: bool = Field(False, description="size the body TPS thickness per heat-load zone (true/false)")
    zones: int = Field(8, ge=1, le=200, description="heat-load zones for sizing")
    time_step_s: float = Field(2.0, ge=1e-3, le=60.0, description="conduction time step [s], 1e-3..60")
    cabin: CabinSpec | None = None
    max_load_factor_g: float | None = Field(
        None, gt=0.0, le=1e3, description="corridor load-factor limit [g]"
    )
    max_dynamic_pressure_Pa: float | None = Field(
        None, gt=0.0, le=1e8, description="corridor dynamic-pressure limit [Pa]"
    )
    stagnation_temperature_limit_K: float | None = Field(
        None, gt=0.0, le=1e4, description="corridor nose limit [K]"
    )
    lower_surface_temperature_limit_K: float | None = Field(
        None, gt=0.0, le=1e4, description="corridor lower-surface limit [K]"
    )
    lower_surface_x_m: float = Field(
        4.5, gt=0.0, le=1e3, description="lower-surface reference point (003: 4.5 m)"
    )
    wall_model: Literal[WALL_MODELS] = Field(
        "energy_balance",
        description="outer wall: energy balance coupled to conduction (003 eq. 4.1) or radiative-equilibrium "
        "temperature imposed on the conduction (000 §3.5)",
    )
    stagnation_correlation: Literal[STAGNATION_CORRELATIONS + tuple(CORRELATION_ALIASES)] = Field(
        "tauber",
        description="stagnation-point heating: Tauber's form of 003 eq. 4.3 (C = 1.83e-4; '003' is accepted "
        "for it), Sutton–Graves (1.7415e-4) or "
        "Fay–Riddell with an equilibrium-air edge (heating job; the corridor keeps 003 eq. 4.3)",
    )
    turbulent_origin: Literal["transition", "virtual"] = Field(
        "transition",
        description="turbulent running length x_T from the transition point (003 §4a) or from a virtual "
        "origin ahead of it where the turbulent heating equals the laminar heating at transition",
    )
    transition_edge: Literal["oblique_shock", "normal_shock_entropy"] = Field(
        "oblique_shock",
        description="boundary-layer edge state of the transition Reynolds number: behind an oblique shock "
        "at the surface's inclination (003 §4a as written) or the blunt-body edge, the normal shock's "
        "entropy at that surface pressure (003's results on its blunt vehicle; see "
        "thermal.heating.transition_length)",
    )
    hot_wall: bool = Field(
        True,
        description="heating falls with the wall temperature, (1 − h_w/h_0) of 003 eqs. 4.3–4.4, coupled to "
        "the wall and corridor temperatures (false: the fluxes to a 300 K wall)",
    )
    corridor_conduction: bool = Field(
        False,
        description="stagnation temperature boundary from the surface balance with conduction into the nose "
        "stack held at the limit along the boundary from the entry speed on (003 §3); false: radiative "
        "equilibrium",
    )
    conduction_scheme: Literal[CONDUCTION_SCHEMES] = Field(
        "backward_euler", description="time scheme of the in-depth conduction"
    )
    structure: bool = Field(
        True, description="structure layer under the TPS (false: adiabatic TPS back, 000)"
    )
    nose_zone: Literal["tags", "000"] = Field(
        "tags", description="panels with the nose material: nose_tags, or 000's nose + leading edges + belly"
    )
    thickness_law: Literal["uniform", "bilinear"] = Field(
        "uniform", description="uniform nose/body thicknesses or 000's bi-linear law from nose_thickness_m"
    )
    bilinear_body_ratio: float = Field(
        0.4, gt=0.0, le=1.0, description="bi-linear law: body / nose thickness"
    )
    bilinear_break_station: float = Field(
        0.2, gt=0.0, lt=1.0, description="bi-linear law: end of the first piece, fraction of the length"
    )
    bilinear_leeward_ratio: float = Field(
        0.5, gt=0.0, le=1.0, description="bi-linear law: leeward / windward thickness around a section"
    )
    inner_wall_limit_K: float | None = Field(
        None,
        gt=0.0,
        le=1e4,
        description="limit of the TPS inner-wall temperature T_w1 [K] (000: LI-900, 1644 K)",
    )

    @model_validator(mode="after")
    def _one_thickness_rule(self) -> ThermalSpec:
        if self.size and self.thickness_law == "bilinear":
            raise ValueError(
                "size = true sizes uniform zones; it cannot be combined with thickness_law = bilinear"
            )
        if self.size and self.wall_model != "energy_balance":
            raise ValueError(
                "size = true sizes against the energy-balance wall; set wall_model = energy_balance"
            )
        return self
