"""Flight-corridor boundaries for a vehicle flying an α(V) schedule (003 §3, Figs. 3–5).

For each speed V the boundary is the density ρ(V) at which a constraint is just met, turned into an
altitude through the atmosphere and into a drag acceleration a_d = ρ V² C_D S / (2 m):
- equilibrium glide (the upper, low-drag boundary): L = m g_eff at zero bank, g_eff = g − V²/r on a
  non-rotating planet; on a rotating one also less the Coriolis and centrifugal terms for a heading ψ
  and latitude φ held along the corridor (:func:`reentry.planet.glide_gravity`), V the planet-relative
  speed — an eastward entry needs less lift, so its glide boundary lies higher;
- maximum load factor: sqrt(L² + D²)/m = n_max g0;
- maximum dynamic pressure: ρ V²/2 = q_max;
- maximum surface temperature at a point whose radiative-equilibrium heating is q = C(V) ρ^N
  (stagnation point, lower-surface point, ...): σ ε T_max⁴ = C(V) ρ^N (1 − κ h_w/h_0), the hot-wall
  factor of 003 eqs. (4.3)–(4.4) at the limit temperature (κ = 0: cold wall), h_0 = c_p T∞ + V²/2 with
  T∞ at the boundary's own altitude; where h_0 ≤ κ h_w the wall cannot get that hot and the limit does
  not bind. With ``conducted`` the wall also loses the heat conducted into its TPS (003 eq. 4.1): the
  allowed heating is σ ε T_max⁴ + q_cond(V).
The feasible band is between the equilibrium-glide drag and the smallest of the limit drags; where it
closes the corridor is reported infeasible at those speeds. A reference drag profile for the
drag-tracking guidance is a chosen fraction of the way from the lower to the upper drag boundary.
Where no lift is needed for level flight (g_eff ≤ 0) the glide boundary is at the top of the atmosphere
table with a vanishing drag.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.constants import CP_AIR, G0, STEFAN_BOLTZMANN
from reentry.planet import EARTH, glide_gravity

FloatArray = NDArray[np.float64]

BoundaryKind = Literal["glide", "load_factor", "dynamic_pressure", "temperature"]


@dataclass(frozen=True)
class Boundary:
    """A corridor boundary: its kind, its limit in ``unit`` (SI; the load factor in g) and, for a
    temperature limit, the point it belongs to (``name``: "stagnation", "lower surface"…)."""

    kind: BoundaryKind
    limit: float = 0.0
    unit: str = ""
    name: str = ""

    @property
    def label(self) -> str:
        """How a report names it: "equilibrium glide", "1.1 g", "q 30 kPa", "stagnation 1800 K"."""
        if self.kind == "glide":
            return "equilibrium glide"
        if self.kind == "load_factor":
            return f"{self.limit:g} g"
        if self.kind == "dynamic_pressure":
            return f"q {self.limit / 1e3:g} kPa"
        return f"{self.name} {self.limit:g} K"

    def __str__(self) -> str:
        return self.label


GLIDE = Boundary("glide")


@dataclass(frozen=True)
class TemperatureLimit:
    """A radiative-equilibrium temperature limit at a point heated as q = coefficient(V) · ρ^exponent ·
    (1 − hot_wall · h_w/h_0), ``coefficient`` the cold-wall form."""

    name: str
    max_temperature: float
    emissivity: float
    coefficient: Callable[[FloatArray], FloatArray]
    exponent: float = 0.5
    hot_wall: float = 0.0
    conducted: Callable[[FloatArray], FloatArray] | None = None
    """heat flux conducted into the wall held at the limit [W/m²] against speed: added to what the wall
    re-radiates (003 §3: the boundary from the surface balance of §4, not radiative equilibrium)."""

    @property
    def boundary(self) -> Boundary:
        return Boundary("temperature", self.max_temperature, "K", self.name)


@dataclass(frozen=True)
class Corridor:
    """Boundaries on a speed grid: altitude [m] and drag acceleration [m/s²] per :class:`Boundary`; the
    feasible band, where it is empty, and which limit binds at each speed."""

    speed: FloatArray
    altitude: dict[Boundary, FloatArray]
    drag: dict[Boundary, FloatArray]
    lower_drag: FloatArray
    upper_drag: FloatArray
    feasible: NDArray[np.bool_]
    limiting: list[Boundary] = field(default_factory=list)

    def boundary(self, kind: BoundaryKind, name: str = "") -> Boundary:
        """The boundary of this kind (and point name, for temperature limits)."""
        for b in self.drag:
            if b.kind == kind and (not name or b.name == name):
                return b
        raise KeyError(f"the corridor has no {kind} boundary {name!r}".replace(" ''", ""))

    def reference_drag(self, fraction: float = 0.8, closed: str = "nan") -> FloatArray:
        """A drag profile ``fraction`` of the way from the equilibrium-glide drag to the nearest limit,
        geometrically (a_ref = a_glide^(1−f) a_limit^f: the drags span decades). Where the corridor is
        closed: NaN, or with ``closed="glide"`` the glide drag (the highest, coolest flight there is:
        what a guidance flies)."""
        if not 0.0 <= fraction <= 1.0:
            raise ValueError(f"fraction must be within [0, 1], got {fraction}")
        if closed not in ("nan", "glide"):
            raise ValueError(f"closed must be 'nan' or 'glide', got {closed!r}")
        ref = self.lower_drag ** (1.0 - fraction) * self.upper_drag**fraction
        return np.where(self.feasible, ref, np.nan if closed == "nan" else self.lower_drag)

    @property
    def infeasible_speeds(self) -> FloatArray:
        return self.speed[~self.feasible]


#: highest altitude a boundary is placed at [m]: a boundary there does not bind
ALTITUDE_TOP = 200e3


def _altitude_of_density(rho: FloatArray, atmosphere, top: float = ALTITUDE_TOP) -> FloatArray:
    h = np.linspace(0.0, top, 4001)
    log_rho = np.log(atmosphere(h).density)
    # density falls with altitude: interpolate altitude on increasing log density
    return np.interp(np.log(np.maximum(rho, 1e-30)), log_rho[::-1], h[::-1], left=top, right=0.0)


def corridor(
    speed: ArrayLike,
    mass: float,
    reference_area: float,
    coefficients: Callable[[FloatArray], tuple[FloatArray, FloatArray]],
    atmosphere,
    mu: float = EARTH.mu,
    radius: float = EARTH.radius,
    max_load_factor: float | None = None,
    max_dynamic_pressure: float | None = None,
    temperature_limits: tuple[TemperatureLimit, ...] = (),
    coefficients_at_altitude: Callable[[FloatArray, FloatArray], tuple[FloatArray, FloatArray]] | None = None,
    iterations: int = 4,
    rotation_rate: float = 0.0,
    latitude: float = 0.0,
    heading: float = 0.0,
) -> Corridor:
    """Corridor boundaries on the speed grid. ``coefficients(V) -> (C_L, C_D)`` along the α(V) schedule.

    With ``coefficients_at_altitude(V, h)`` each boundary is iterated (``iterations`` passes) so that its
    coefficients are those at its own altitude (the local Mach number) and the glide boundary uses the
    radius R + h; without it, every boundary uses ``coefficients(V)`` and r = R + 60 km. The glide
    boundary takes the planet's ``rotation_rate`` Ω [rad/s] at ``latitude`` φ and ``heading`` ψ [rad,
    clockwise from north] (Ω = 0: non-rotating)."""
    v = np.asarray(speed, float)
    if v.ndim != 1 or np.any(v <= 0):
        raise ValueError("speeds must be a positive 1-D array")
    if not all(np.isfinite(x) for x in (rotation_rate, latitude, heading)):
        raise ValueError("corridor: rotation_rate, latitude and heading must be finite")
    cl0, cd0 = (np.broadcast_to(np.asarray(c, float), v.shape) for c in coefficients(v))
    s_m = reference_area / mass

    def densities(cl, cd, alt):
        r = radius + alt[GLIDE]
        out: dict[Boundary, FloatArray] = {}
        # where g_eff ≤ 0 a level flight needs no lift (the eastward entry near orbital speed): the
        # boundary goes to the top of the atmosphere table with a vanishing drag (floor 1e-6 m/s²)
        g_eff = np.maximum(glide_gravity(mu, r, v, latitude, heading, rotation_rate), 1e-6)
        out[GLIDE] = 2.0 * g_eff / (np.maximum(cl[GLIDE], 1e-9) * s_m * v**2)
        if max_load_factor is not None:
            k = Boundary("load_factor", max_load_factor, "g")
            out[k] = 2.0 * max_load_factor * G0 / (s_m * v**2 * np.hypot(cl[k], cd[k]))
        if max_dynamic_pressure is not None:
            out[Boundary("dynamic_pressure", max_dynamic_pressure, "Pa")] = 2.0 * max_dynamic_pressure / v**2
        for lim in temperature_limits:
            key = lim.boundary
            q_max = STEFAN_BOLTZMANN * lim.emissivity * lim.max_temperature**4
            if lim.conducted is not None:
                q_max = q_max + np.maximum(lim.conducted(v), 0.0)
            h0 = CP_AIR * atmosphere(np.clip(alt[key], 0.0, 999e3)).temperature + 0.5 * v**2
            factor = 1.0 - lim.hot_wall * CP_AIR * lim.max_temperature / h0
            c = np.maximum(lim.coefficient(v), 1e-30) * np.maximum(factor, 1e-30)
            out[key] = np.where(factor > 0.0, (q_max / c) ** (1.0 / lim.exponent), np.inf)
        return out

    names = [GLIDE]
    if max_load_factor is not None:
        names.append(Boundary("load_factor", max_load_factor, "g"))
    if max_dynamic_pressure is not None:
        names.append(Boundary("dynamic_pressure", max_dynamic_pressure, "Pa"))
    names += [lim.boundary for lim in temperature_limits]
    cl = dict.fromkeys(names, cl0)
    cd = dict.fromkeys(names, cd0)
    alt = dict.fromkeys(names, np.full_like(v, 60e3))
    rho = densities(cl, cd, alt)
    alt = {k: _altitude_of_density(x, atmosphere) for k, x in rho.items()}
    if coefficients_at_altitude is not None or any(lim.hot_wall for lim in temperature_limits):
        for _ in range(max(1, iterations)):
            if coefficients_at_altitude is not None:
                for k in names:
                    cl[k], cd[k] = (
                        np.broadcast_to(np.asarray(c, float), v.shape)
                        for c in coefficients_at_altitude(v, alt[k])
                    )
            rho = densities(cl, cd, alt)
            alt = {k: _altitude_of_density(x, atmosphere) for k, x in rho.items()}
    drag = {k: 0.5 * x * v**2 * cd[k] * s_m for k, x in rho.items()}
    return _band(v, alt, drag)


def _band(v: FloatArray, alt: dict[Boundary, FloatArray], drag: dict[Boundary, FloatArray]) -> Corridor:
    """The feasible band between the glide drag and the smallest limit drag, and the limit that binds."""
    lower = drag[GLIDE]
    limits = [k for k in drag if k != GLIDE]
    if limits:
        stacked = np.stack([drag[k] for k in limits])
        upper = stacked.min(axis=0)
        which = [limits[i] for i in np.argmin(stacked, axis=0)]
    else:
        upper = np.full_like(lower, np.inf)
        which = []
    return Corridor(v, alt, drag, lower, upper, lower < upper, which)
