"""Local-surface-inclination pressure methods: C_p of a panel from its impact angle δ (the angle between the
freestream and the panel surface, positive on the windward side) and the freestream Mach number.

Compression (δ > 0): ``newtonian`` 2 sin²δ; ``modified_newtonian`` C_p,max sin²δ (Lees), C_p,max from
the Rayleigh pitot formula; ``tangent_wedge`` the exact weak oblique shock at deflection δ;
``tangent_cone`` the Taylor–Maccoll cone of half-angle δ; ``van_dyke`` the unified supersonic–
hypersonic small-disturbance form C_p = δ² [(γ+1)/2 + sqrt(((γ+1)/2)² + 4/K²)], K = sqrt(M²−1) δ
(Anderson, *Hypersonic and High-Temperature Gas Dynamics*, eq. 14.27). Where the wedge or cone shock
detaches, C_p continues from its value at the detachment angle like sin²δ to C_p,max at 90° (continuous
in δ and Mach); below Mach 1.05 both are modified Newtonian.

Expansion (δ < 0): ``prandtl_meyer`` expansion from the freestream through |δ|, bounded by the vacuum
limit −2/(γM²); ``vacuum`` that limit; ``zero`` C_p = 0 (Newtonian shadow).

Base panels: the empirical base pressure of 001 eq. (1) (flight data of X-15, Space Shuttle and lifting
bodies): C_p,base = −0.139 − 0.419 (M − 0.161)² for M ≤ 1, −1/M² + 0.57/M⁴ for M > 1.

For speed every method is evaluated once per (method, Mach) on a fine uniform grid of δ (0.005°) and
panels are read off it by linear interpolation; the grid error is below 1e-7 in C_p.
"""

from __future__ import annotations

import functools
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.aero import gas
from reentry.aero.names import COMPRESSION_METHODS, EXPANSION_METHODS
from reentry.aero.taylor_maccoll import cone_table
from reentry.errors import InputError

FloatArray = NDArray[np.float64]
Compression = Literal["newtonian", "modified_newtonian", "tangent_wedge", "tangent_cone", "van_dyke"]
Expansion = Literal["prandtl_meyer", "vacuum", "zero"]
COMPRESSION = COMPRESSION_METHODS
EXPANSION = EXPANSION_METHODS

GRID_STEP = np.radians(0.005)
_N_GRID = round(0.5 * np.pi / GRID_STEP) + 1
_DELTA = np.linspace(0.0, 0.5 * np.pi, _N_GRID)


def compression_cp(
    method: str, mach: float, delta: ArrayLike, gamma: float = 1.4, cp_max_gamma: float | None = None
) -> FloatArray:
    """C_p of a compression method at impact angles δ >= 0 [rad] (exact evaluation, no grid)."""
    d = np.asarray(delta, dtype=float)
    s2 = np.sin(d) ** 2
    cpm = float(gas.cp_max(mach, cp_max_gamma or gamma))
    if method == "newtonian":
        return 2.0 * s2
    if method == "modified_newtonian":
        return cpm * s2
    if method == "tangent_wedge":
        if mach <= 1.05:
            return cpm * s2
        beta = gas.oblique_shock_angle(mach, d, gamma)
        limit = float(gas.max_deflection(mach, gamma)) * (1.0 - 1e-9)
        at_limit = float(gas.oblique_shock_cp(mach, gas.oblique_shock_angle(mach, limit, gamma), gamma))
        attached = gas.oblique_shock_cp(mach, np.nan_to_num(beta), gamma)
        return np.where(np.isfinite(beta), attached, _detached(s2, limit, at_limit, cpm))
    if method == "tangent_cone":
        if mach <= 1.05:
            return cpm * s2
        table = cone_table()
        cone = table(mach, d)
        limit, at_limit = (float(v) for v in table.attached_limit(mach))
        return np.where(np.isfinite(cone), cone, _detached(s2, limit, at_limit, cpm))
    if method == "van_dyke":
        if mach <= 1.0:
            return cpm * s2
        g = 0.5 * (gamma + 1.0)
        k2 = (mach**2 - 1.0) * d**2
        with np.errstate(divide="ignore", invalid="ignore"):
            cp = d**2 * (g + np.sqrt(g**2 + 4.0 / k2))
        cp = np.where(d > 0.0, cp, 0.0)
        return np.minimum(cp, cpm)
    raise InputError("", f"unknown compression method {method!r}; expected one of {', '.join(COMPRESSION)}")


def _detached(s2: FloatArray, limit: float, at_limit: float, cpm: float) -> FloatArray:
    """Beyond shock detachment: from the attached value at the detachment angle, rising like sin²δ to the
    stagnation value C_p,max at δ = 90° — continuous in δ and in Mach (a jump to plain modified Newtonian
    would give trajectories and optimizers a step at every detachment)."""
    s2d = np.sin(limit) ** 2
    return at_limit + (cpm - at_limit) * (s2 - s2d) / max(1.0 - s2d, 1e-12)


def expansion_cp(method: str, mach: float, delta: ArrayLike, gamma: float = 1.4) -> FloatArray:
    """C_p of an expansion method at turning angles |δ| (δ <= 0 or its magnitude) [rad]."""
    d = np.abs(np.asarray(delta, dtype=float))
    vac = -2.0 / (gamma * mach**2)
    if method == "zero":
        return np.zeros_like(d)
    if method == "vacuum":
        return np.where(d > 0.0, vac, 0.0)
    if method == "prandtl_meyer":
        if mach <= 1.0:
            return np.zeros_like(d)  # no supersonic expansion from a subsonic freestream
        nu = gas.prandtl_meyer(mach, gamma) + d
        m2 = gas.inverse_prandtl_meyer(nu, gamma)
        with np.errstate(over="ignore", invalid="ignore"):
            ratio = gas.stagnation_pressure_ratio(mach, gamma) / gas.stagnation_pressure_ratio(m2, gamma)
        ratio = np.where(np.isfinite(ratio), ratio, 0.0)
        return np.maximum((ratio - 1.0) / (0.5 * gamma * mach**2), vac)
    raise InputError("", f"unknown expansion method {method!r}; expected one of {', '.join(EXPANSION)}")


def base_cp(mach: ArrayLike) -> FloatArray:
    """Base pressure coefficient of 001 eq. (1)."""
    m = np.asarray(mach, dtype=float)
    with np.errstate(divide="ignore"):
        sup = -1.0 / m**2 + 0.57 / m**4
    return np.where(m <= 1.0, -0.139 - 0.419 * (m - 0.161) ** 2, sup)


@functools.lru_cache(maxsize=4096)
def cp_table(
    compression: str, expansion: str, mach: float, gamma: float, cp_max_gamma: float | None
) -> FloatArray:
    """C_p on the δ grid from −π/2 to π/2 (expansion side mirrored), shape (2 N − 1,)."""
    comp = compression_cp(compression, mach, _DELTA, gamma, cp_max_gamma)
    expn = expansion_cp(expansion, mach, _DELTA, gamma)
    return np.concatenate([expn[:0:-1], comp])


def panel_cp(
    compression: str,
    expansion: str,
    mach: ArrayLike,
    delta: ArrayLike,
    gamma: float = 1.4,
    cp_max_gamma: float | None = None,
) -> FloatArray:
    """C_p for impact angles δ (n_cond, n_panels) [rad] at per-condition Mach numbers (n_cond,)."""
    d = np.atleast_2d(np.asarray(delta, dtype=float))
    m = np.broadcast_to(np.asarray(mach, dtype=float).reshape(-1), (d.shape[0],))
    if compression in ("newtonian", "modified_newtonian") and expansion in ("zero", "vacuum"):
        # closed forms, cheaper than the grid: C_p = a(M) sin²δ windward, 0 or vacuum leeward
        a = 2.0 * np.ones_like(m) if compression == "newtonian" else gas.cp_max(m, cp_max_gamma or gamma)
        lee = 0.0 if expansion == "zero" else (-2.0 / (gamma * m**2))[:, None]
        return np.where(d > 0.0, a[:, None] * np.sin(d) ** 2, np.where(d < 0.0, lee, 0.0))
    out = np.empty_like(d)
    s = (np.clip(d, -0.5 * np.pi, 0.5 * np.pi) + 0.5 * np.pi) / GRID_STEP
    i = np.minimum(s.astype(np.intp), 2 * _N_GRID - 3)
    f = s - i
    for mach_value in np.unique(m):
        rows = np.nonzero(m == mach_value)[0]
        tab = cp_table(compression, expansion, float(mach_value), float(gamma), cp_max_gamma)
        ii, ff = i[rows], f[rows]
        out[rows] = tab[ii] * (1.0 - ff) + tab[ii + 1] * ff
    return out
