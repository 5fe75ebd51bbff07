"""Thermal-protection sizing, the 000 thickness law, TPS mass, and the 003 cabin model."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.thermal.conduction import Stack, solve_conduction

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SizingResult:
    """Minimum insulation thickness per column [m] (NaN where even the largest allowed thickness fails),
    the resulting peak back-face (bondline) temperature [K] and whether the limit is met."""

    thickness: FloatArray
    back_temperature: FloatArray
    feasible: NDArray[np.bool_]


def size_insulation(
    stack_for: Callable[[FloatArray], Stack],
    time: ArrayLike,
    heat_flux: ArrayLike,
    limit: float,
    bounds: tuple[float, float] = (0.002, 0.5),
    tolerance: float = 1e-4,
    **conduction_kwargs,
) -> SizingResult:
    """Smallest insulation thickness keeping the back face below ``limit`` over the whole history, for
    every column of ``heat_flux`` (n_t, P) at once, by bisection on the conduction solver (the peak back
    temperature falls monotonically with thickness). ``stack_for(thickness (P,)) -> Stack``."""
    if not 0.0 < bounds[0] < bounds[1]:
        raise ValueError(f"thickness bounds must satisfy 0 < low < high, got {bounds}")
    q = np.asarray(heat_flux, float)
    if q.ndim == 1:
        q = q[:, None]
    lo = np.full(q.shape[1], bounds[0])
    hi = np.full(q.shape[1], bounds[1])

    def peak(th):
        return solve_conduction(
            stack_for(th), time, surface_heat_flux=q, **conduction_kwargs
        ).max_back_temperature

    feasible = peak(hi) <= limit
    thin_ok = peak(lo) <= limit
    while np.any((hi - lo) > tolerance * hi):
        mid = 0.5 * (lo + hi)
        ok = peak(mid) <= limit
        hi = np.where(ok, mid, hi)
        lo = np.where(ok, lo, mid)
    th = np.where(thin_ok, bounds[0], hi)
    th = np.where(feasible, th, np.nan)
    return SizingResult(th, peak(np.where(feasible, th, bounds[1])), feasible)


def bilinear_thickness(
    x: ArrayLike,
    windward: ArrayLike,
    length: float,
    nose_thickness: float,
    body_ratio: float = 0.4,
    break_station: float = 0.2,
    leeward_ratio: float = 0.5,
) -> FloatArray:
    """000 §3.4's thickness law as read here: along the body the thickness falls linearly from the nose
    value t_n at x = 0 to body_ratio · t_n at the break station (fraction of length) and stays there
    (two linear pieces); around each cross-section leeward panels get leeward_ratio of the windward value.
    t_n is the design variable."""
    xs = np.clip(np.asarray(x, float) / length, 0.0, 1.0)
    along = np.where(xs < break_station, 1.0 + (body_ratio - 1.0) * xs / break_station, body_ratio)
    return nose_thickness * along * np.where(np.asarray(windward, bool), 1.0, leeward_ratio)


@dataclass(frozen=True)
class CabinModel:
    """003 §4(c): cabin contents (mass [kg], specific heat [J/(kg K)]) inside a cylindrical vessel of radius
    r_i [m] and length [m], wrapped in an annular insulation of thickness t [m] and conductivity k
    [W/(m K)] whose outer surface is at the structure temperature. Quasi-steady radial conduction through
    the annulus: Q = 2π k L (T_s − T_c) / ln(r_o / r_i); m c dT_c/dt = Q."""

    contents_mass: float = 400.0
    contents_specific_heat: float = 3000.0
    radius: float = 0.9
    length: float = 3.0
    insulation_thickness: float = 0.05
    insulation_conductivity: float = 0.04

    def temperature_rise(
        self, time: ArrayLike, structure_temperature: ArrayLike, initial: float | None = None
    ) -> FloatArray:
        """Cabin-contents temperature history [K] (implicit Euler) for a structure temperature history."""
        t = np.asarray(time, float)
        ts = np.asarray(structure_temperature, float)
        g = (
            2.0
            * np.pi
            * self.insulation_conductivity
            * self.length
            / np.log((self.radius + self.insulation_thickness) / self.radius)
        )
        cap = self.contents_mass * self.contents_specific_heat
        tc = np.empty_like(ts)
        tc[0] = ts[0] if initial is None else initial
        for i in range(1, t.size):
            dt = t[i] - t[i - 1]
            tc[i] = (cap * tc[i - 1] + g * dt * ts[i]) / (cap + g * dt)
        return tc
