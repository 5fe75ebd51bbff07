"""Settings of the aerodynamic models: the panel method's options and the regime boundaries (Mach bands
of the panel method, the transonic blend and the inclination methods). Plain frozen dataclasses, shared
by :mod:`.potential`, :mod:`.gothert` and :mod:`.regimes` (they sit below all three)."""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace

from reentry.aero.model import FrictionModel
from reentry.aero.names import BAND_REGIMES, COMPRESSIBILITY, INDUCED_DRAG, REGIMES
from reentry.errors import InputError

#: the most panels the dense panel method takes on the mesh itself (a 12,000² matrix is 1.15 GB)
MAX_DENSE_PANELS = 12_000
GOTHERT_BETA_NODES = (1.0, 0.8, 0.6, 0.4)  # β = √(1 − M²) of the solved bodies: Mach 0, 0.6, 0.8, 0.917
GOTHERT_MACH_LIMIT = math.sqrt(1.0 - min(GOTHERT_BETA_NODES) ** 2)
BLEND_STEP = 0.005  # Mach step of the central differences at the blend boundaries


@dataclass(frozen=True)
class PotentialOptions:
    """Settings of the panel method.

    compressibility: ``prandtl_glauert``, ``karman_tsien`` or ``none``; mach_limit: highest Mach number
    accepted (the corrections fail as M → 1); trailing_edge_angle [rad]: an edge is a trailing edge
    when the normals of its two panels differ by more than this (a thin edge that folds back) and both
    panels lie ahead of it; wake_tags: only edges between panels with these tags shed a wake (empty:
    any); wake_length: wake length in reference lengths; base_tags: panels of blunt flat-bottomed bases
    whose lower rim sheds a wake as a thick trailing edge (default none: on a body of revolution it
    over-predicts lift); far_field: distance in panel diameters beyond
    which point-singularity approximations are used; solve_panels: a mesh with more panels is solved on
    a coarsened copy of about this many (the dense matrix grows as its square, its factorization as its
    cube; 0, the default: the mesh as given, refused above MAX_DENSE_PANELS — the coarsened solve is an
    opt-in, its coefficients differ by several percent and it fails on the Starship union);
    max_aspect_ratio: panels with (longest edge)² / area above it are slivers whose μ is the mean of
    their neighbours' instead of a collocation equation of their own; symmetry: solve a mesh that is
    mirror symmetric about y = 0 (and z = 0) by its even and odd parts (exactly symmetric solutions,
    1/4 of the factorization per plane); jump_cut: neither the surface gradient nor a sliver's mean spans
    two panels on either side of a jump of μ (a wake's attachment line on the body behind a wing root, a
    thin part of the body; see :class:`~.potential.PotentialSolver`).
    """

    compressibility: str = "prandtl_glauert"
    mach_limit: float = 0.95
    trailing_edge_angle: float = math.radians(100.0)
    wake_tags: tuple[str, ...] = ()
    wake_length: float = 30.0
    base_tags: tuple[str, ...] = ()
    far_field: float = 6.0
    solve_panels: int = 0
    max_aspect_ratio: float = 200.0
    symmetry: bool = True
    jump_cut: bool = True

    def __post_init__(self) -> None:
        if self.compressibility not in COMPRESSIBILITY:
            raise InputError(
                "",
                f"unknown compressibility correction {self.compressibility!r}; expected one of "
                + ", ".join(COMPRESSIBILITY),
            )
        if not 0.0 < self.mach_limit < 1.0:
            raise InputError("", f"potential mach_limit must be in (0, 1), got {self.mach_limit}")
        if not math.radians(60.0) <= self.trailing_edge_angle < math.pi:
            raise InputError(
                "",
                "trailing_edge_angle must be in [60, 180) deg, "
                f"got {math.degrees(self.trailing_edge_angle):g} deg",
            )
        if self.solve_panels and self.solve_panels < 50:
            raise InputError(
                "", f"solve_panels must be 0 (no coarsening) or at least 50, got {self.solve_panels}"
            )
        if not self.wake_length > 0.0 or not self.far_field >= 2.0:
            raise InputError("", "wake_length must be positive and far_field at least 2 panel diameters")


@dataclass(frozen=True)
class RegimeBand:
    """Force ``regime`` ("potential" or "inclination") for mach_min <= M <= mach_max."""

    mach_min: float
    mach_max: float
    regime: str

    def __post_init__(self) -> None:
        if self.regime not in BAND_REGIMES:
            raise InputError("", f"a regime band needs potential or inclination, got {self.regime!r}")
        if not 0.0 <= self.mach_min < self.mach_max:
            raise InputError(
                "", f"regime band needs 0 <= mach_min < mach_max, got {self.mach_min}, {self.mach_max}"
            )
        if self.regime == "inclination" and self.mach_min <= 1.0:
            raise InputError("", f"inclination methods need supersonic flow: band from Mach {self.mach_min}")


@dataclass(frozen=True)
class SemiEmpiricalOptions:
    """Settings of 003's semi-empirical model ``hankey_mccormick_raymer`` (:mod:`.semi_empirical`).

    nose_radius, edge_radius [m]: the vehicle's nose and leading-edge radii; friction: skin friction in
    every regime (``None``: pressure forces only, 003 Fig. 8(a)); wave_drag_factor: E_WD, the wave drag
    over the Sears–Haack body's (003: 1.4); path: (Mach, altitude [m]) pairs, increasing in Mach, giving
    the freestream state of conditions without an altitude (a trajectory's Mach × α table), else
    ``altitude`` [m]."""

    nose_radius: float
    edge_radius: float
    friction: FrictionModel | None = field(default_factory=FrictionModel)
    wave_drag_factor: float = 1.4
    path: tuple[tuple[float, float], ...] = ()
    altitude: float = 0.0

    def __post_init__(self) -> None:
        if not (self.nose_radius >= 0.0 and self.edge_radius >= 0.0):
            raise InputError("", "nose and leading-edge radii must be >= 0")
        if not self.wave_drag_factor > 0.0:
            raise InputError("", f"wave_drag_factor must be positive, got {self.wave_drag_factor}")
        mach = [m for m, _ in self.path]
        if any(b <= a for a, b in itertools.pairwise(mach)):
            raise InputError("", "the friction path's Mach numbers must increase")


@dataclass(frozen=True)
class RegimeOptions:
    """Regime boundaries (M₁ = subsonic_mach_max, M₂ = supersonic_mach_min), band overrides, panel-method
    settings (Göthert's rule by default), induced drag ("trefftz" or "pressure"), skin friction on/off in
    every regime (``low_speed_friction``, the one switch: the subsonic build-up and the supersonic
    reference-temperature friction together), the altitude used for its Reynolds number where a
    condition has none [m], ``only``: one
    regime at every Mach number, and ``semi_empirical``: 003's semi-empirical model at every Mach number
    instead of the panel methods (``None``, the default); ``gothert_nodes``: the β = √(1 − M²) of Göthert's
    solved bodies (``None``: :data:`GOTHERT_BETA_NODES`, interpolated between for any Mach number; a point
    query of a few Mach numbers solves at exactly theirs, see :func:`reentry.aero.regimes.point_query`)."""

    subsonic_mach_max: float = 0.8
    supersonic_mach_min: float = 1.2
    bands: tuple[RegimeBand, ...] = ()
    potential: PotentialOptions = field(default_factory=lambda: PotentialOptions(compressibility="gothert"))
    induced_drag: str = "trefftz"
    low_speed_friction: bool = True
    friction_altitude: float = 0.0
    only: str | None = None
    semi_empirical: SemiEmpiricalOptions | None = None
    gothert_nodes: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        nodes = self.gothert_nodes
        if nodes is not None and (
            not nodes or len(set(nodes)) != len(nodes) or not all(0.0 < b <= 1.0 for b in nodes)
        ):
            raise InputError("", f"Göthert nodes must be distinct values of β in (0, 1], got {nodes}")
        m1, m2 = self.subsonic_mach_max, self.supersonic_mach_min
        if not 0.0 < m1 < 1.0 < m2:
            raise InputError(
                "", f"regime boundaries need 0 < subsonic_mach_max < 1 < supersonic_mach_min, got {m1}, {m2}"
            )
        limit = self.potential.mach_limit
        if self.potential.compressibility == "gothert":
            limit = min(limit, GOTHERT_MACH_LIMIT)
        if m1 + BLEND_STEP >= limit:
            raise InputError(
                "",
                f"subsonic_mach_max {m1} must lie below the potential method's Mach limit {limit:.3f} "
                f"(less {BLEND_STEP})",
            )
        if self.induced_drag not in INDUCED_DRAG:
            raise InputError("", f"induced_drag must be trefftz or pressure, got {self.induced_drag!r}")

    def forced(self, regime: str) -> RegimeOptions:
        """These options with one regime over every Mach number (the CLI's --regime)."""
        if regime not in REGIMES:
            raise InputError("", f"unknown regime {regime!r}; expected one of {', '.join(REGIMES)}")
        return replace(self, only=None if regime == "auto" else regime)
