"""``[trajopt]``: trajectory optimization of a case's entry by direct collocation."""

from __future__ import annotations

import dataclasses
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from reentry.config.base import _Model
from reentry.geometry.families.hypersonic_xv import HypersonicXVParameters


class _Refined(_Model):
    """The mesh refinement of a collocation's last solve (:func:`reentry.mdo.collocation.refine.refine`;
    in a ``[codesign]`` the last step's, its NLPs with the mapped dynamics above 48 intervals)."""

    refine_tolerance: float | None = Field(
        None,
        gt=0.0,
        le=1.0,
        description="mesh refinement of the last solve: intervals whose re-integration misses by more than "
        "this (relative to each state's magnitude) are split and the problem solved again (none: no "
        "refinement)",
    )
    refine_passes: int = Field(4, ge=1, le=20, description="solves of the mesh refinement, at most")


class TrajoptSpec(_Refined):
    """``[trajopt]``: trajectory optimization of the case's entry by direct collocation
    (``reentry trajopt``): α(t), σ(t) as controls from the case's flight as the initial guess; limits
    default to the case's ``[thermal]`` (stagnation temperature, load factor); the stagnation limit as
    ``stagnation_limit`` says; the limits relaxed, then tightened by ``continuation``."""

    objective: Literal["max_crossrange", "min_time", "min_heat_load"] = Field("max_crossrange")
    transcription: Literal["hs", "trapezoid", "radau"] = Field(
        "hs", description="Hermite–Simpson, trapezoidal or Legendre–Gauss–Radau"
    )
    intervals: int = Field(60, ge=2, le=10_000, description="mesh intervals, 2..10000")
    final_speed_m_s: float = Field(1500.0, gt=0.0, le=2e4, description="terminal speed [m/s]")
    final_altitude_min_m: float = Field(
        15_000.0, ge=-5e3, le=1e6, description="terminal altitude, lower bound [m]"
    )
    final_altitude_max_m: float = Field(
        45_000.0, ge=-5e3, le=1e6, description="terminal altitude, upper bound [m]"
    )
    alpha_min_deg: float = Field(10.0, ge=-90.0, le=180.0)
    alpha_max_deg: float = Field(45.0, ge=-90.0, le=180.0)
    bank_max_deg: float = Field(90.0, gt=0.0, le=180.0, description="|σ| bound [deg]")
    alpha_rate_max_deg_s: float | None = Field(2.0, gt=0.0, le=1e3)
    bank_rate_max_deg_s: float | None = Field(10.0, gt=0.0, le=1e3)
    stagnation_temperature_limit_K: float | None = Field(
        None, gt=0.0, le=1e4, description="default: [thermal]'s"
    )
    max_load_factor_g: float | None = Field(None, gt=0.0, le=1e3, description="default: [thermal]'s")
    max_dynamic_pressure_Pa: float | None = Field(None, gt=0.0, le=1e8)
    max_iterations: int = Field(3000, ge=1, le=1_000_000)
    stagnation_limit: Literal["corridor", "radiative_equilibrium"] = Field(
        "corridor",
        description="the stagnation temperature limit as the case's corridor places it (the boundary its "
        "drag-tracking guidance flies: hot-wall factor, conduction into the nose with corridor_conduction), "
        "or one radiative-equilibrium flux sigma*eps*T^4",
    )
    stay_in_corridor: bool = Field(
        True,
        description="below the guided flight's pull-out speed, stay under the corridor's equilibrium-glide "
        "boundary (no skip out of the corridor, as the drag-tracking guidance flies)",
    )
    continuation_intervals: int | None = Field(
        None, ge=2, le=10_000, description="mesh intervals of the relaxed solves (default: half of intervals)"
    )
    continuation: list[Annotated[float, Field(gt=0.0, le=10.0)]] = Field(
        [1.3, 1.1, 1.0],
        min_length=1,
        max_length=20,
        description="the path limits multiplied by each factor in turn, each solve started from the last "
        "one's optimum (the last factor should be 1)",
    )


def _family_field(name: str, description: str) -> Any:
    """A ``[codesign]`` entry that is the hypersonic_xv family's parameter ``name``: its default and bounds
    (read from the family, so that they are written once)."""
    (f,) = [f for f in dataclasses.fields(HypersonicXVParameters) if f.name == name]
    bounds = {k: v for k, v in f.metadata.items() if k in ("gt", "ge", "lt", "le") and v is not None}
    doc = f"the hypersonic_xv family's {f.metadata['doc']} ({description})"
    doc += ", in the sampled vehicles and the mass model"
    return Field(f.default, **bounds, description=doc)


class CodesignSpec(_Refined):
    """``[codesign]``: seed 001's simultaneous design of the hypersonic experimental vehicle and its
    two-phase flight (take-off and acceleration to Mach ``final_mach``, return to the take-off point) for
    minimum gross mass, by direct collocation (``reentry trajopt``; :mod:`reentry.mdo.collocation.xv`).
    The aerodynamic and geometry response surfaces are fitted first on ``surface_samples`` vehicles of
    the family and kept in ``surfaces_file`` (relative to the case file) for the next run."""

    engine_count: int = Field(2, ge=1, le=6, description="PCTJ engines (001: two or four)")
    case: Literal[1, 2] = Field(
        1, description="1: final azimuth equal to the initial; 2: +180 deg, zero bank while accelerating"
    )
    intervals: int = Field(30, ge=4, le=2000, description="Hermite-Simpson intervals per phase")
    takeoff_run_max_m: float = Field(2000.0, gt=0.0, le=1e5)
    propellant_margin: float = Field(0.05, ge=0.0, le=1.0, description="fraction of the propellant burnt")
    tank_share: float = Field(0.5, gt=0.0, le=1.0, description="tank volume / fuselage volume, at most")
    alpha_max_deg: float = Field(10.0, gt=0.0, le=30.0, description="0 <= alpha <= this")
    elevon_max_deg: float = Field(10.0, gt=0.0, le=30.0, description="|elevon| <= this")
    bank_max_deg: float = Field(70.0, gt=0.0, le=89.0)
    max_dynamic_pressure_Pa: float = Field(50e3, gt=0.0, le=1e6)
    final_mach: float = Field(5.0, gt=1.0, le=6.0, description="Mach at the end of the acceleration")
    approach_altitude_max_m: float = Field(1000.0, gt=0.0, le=2e4)
    approach_altitude_min_m: float = Field(
        0.0,
        ge=0.0,
        lt=2e4,
        description="the return's floor [m]: no lower before the approach gate, which it ends in, up to "
        "approach_altitude_max_m (0: down to the ground)",
    )
    approach_speed_max_m_s: float = Field(150.0, gt=20.0, le=1000.0)
    length_min_m: float = Field(9.0, ge=8.0, le=16.0, description="fuselage length l_f bounds [m]")
    length_max_m: float = Field(16.0, ge=8.0, le=16.0)
    heading_deg: float = Field(90.0, ge=0.0, lt=360.0, description="initial azimuth [deg]")
    # 30, 001's upper end: of the 24 Mach 0.3/0.9 surfaces (ridge-fitted, xv_surfaces.SMOOTHED_UP_TO_MACH),
    # within held-out NMSE 1e-2 on 20 random vehicles of the design box: 17 with the 25 samples of seed 3,
    # 20 with 30, the vehicles analysed as the study samples them; with the family's default intake, 25
    # samples (seeds 3, 4, 5) 16, 12, 9 and 30 (seeds 3, 4) 19, 17
    surface_samples: int = Field(30, ge=8, le=200, description="vehicles sampled for the surfaces")
    surface_seed: int = Field(3, ge=0, description="Latin-hypercube seed of the samples")
    surfaces_file: str = Field(
        "hypersonic_xv_surfaces.json", min_length=1, description="relative to the case file"
    )
    max_iterations: int = Field(3000, ge=1, le=1_000_000)
    acceptable_tolerance: float = Field(
        1e-4,
        gt=0.0,
        le=1.0,
        description="IPOPT's acceptable_tol (with acceptable_iter 10): a step ends 'solved to acceptable "
        "level' when its scaled NLP error stays below this for 10 iterations, the constraints still held to "
        "1e-6 (measured: with the return down to the ground and l_f >= 10 m, the design step cycled at a "
        "dual infeasibility of ~1e-5 between two iterates whose objective agreed to 8 digits)",
    )
    engine_station: float = Field(
        0.42,
        ge=0.2,
        le=0.5,
        description=(
            "engine boxes' front x / l_f (the family's parameter, in the sampled vehicles and the mass "
            "model): 0.42 puts 001 Table 3's two-engine vehicle's c.g. at 57 % of l_f, where 001 SIII "
            "gives it; the family's default 0.3 puts it at 50.5 %, untrimmable by a 10 deg elevon"
        ),
    )

    wing_station: float = _family_field("wing_station", "not given by 001")
    wing_taper: float = _family_field("wing_taper", "not given by 001; its elevons are 25 % of the tip chord")
    fuselage_depth_ratio: float = Field(
        1.0,
        ge=1.0,
        le=3.5,
        description=(
            "the family's full fuselage depth / h_f, in the sampled vehicles and the mass model: 1 reads "
            "h_f as the depth (001's fuselage masses and supersonic L/D); 2.9 is the depth 001's tank rule "
            "implies (tests/validation/test_tsuchiya_hypersonic_xv_tank.py), at which its four vehicles hold "
            "their LH2 in half the hull"
        ),
    )
    refine_max_intervals: int = Field(
        120, ge=4, le=2000, description="the refinement stops before a phase would pass this many intervals"
    )
    initial_guess: Literal["simulated", "analytic"] = Field(
        "simulated",
        description="the first step's guess: 'simulated', the start vehicle flown by the NLP's dynamics "
        "under a climb, transonic dive and 50 kPa guidance (mdo/collocation/xv_simulated.py); 'analytic', "
        "a constant-dynamic-pressure profile that is not a flight (xv_guess.initial_guess)",
    )

    @model_validator(mode="after")
    def _check(self) -> CodesignSpec:
        if self.approach_altitude_min_m >= self.approach_altitude_max_m:
            raise ValueError(
                f"approach_altitude_min_m ({self.approach_altitude_min_m:g}) must be below "
                f"approach_altitude_max_m ({self.approach_altitude_max_m:g})"
            )
        if self.length_min_m >= self.length_max_m:
            raise ValueError(
                f"length_min_m ({self.length_min_m:g}) must be below length_max_m ({self.length_max_m:g})"
            )
        return self
