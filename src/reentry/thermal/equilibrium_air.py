"""Five-species equilibrium air (N2, O2, NO, N, O) and the equilibrium normal shock, for the stagnation
edge state of Fay–Riddell (``stagnation.fay_riddell``).

Ideal gases; rigid rotor, harmonic oscillator and tabulated electronic levels (statistical mechanics,
e.g. Anderson, *Hypersonic and High-Temperature Gas Dynamics*, ch. 11); no ionization, so valid to about
9,000 K (stagnation edges up to about 8 km/s). Data and sources: ``data/air5.toml``. The composition at
(p, T) follows from two element potentials (nitrogen, oxygen): p_i = p° exp(−μ°_i/kT + Σ_e a_ie λ_e),
solved by Newton's method for Σ p_i = p and the air's N/O atom ratio. Enthalpies are per kg with the
elements (N2, O2) at 0 K as zero, so cold air has h ≈ c_p T as elsewhere in the project.
All functions broadcast over arrays.
"""

from __future__ import annotations

import dataclasses
import functools
import tomllib
from dataclasses import dataclass
from importlib import resources

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.constants import AVOGADRO, BOLTZMANN, CP_AIR, GAS_CONSTANT

FloatArray = NDArray[np.float64]
PLANCK = 6.62607015e-34  # J s (CODATA 2018, exact)
P_STANDARD = 1.0e5  # Pa
T_MAX = 20000.0
T_MIN = 50.0


@dataclass(frozen=True)
class _Species:
    name: str
    molar_mass: float
    e0: float  # energy of the ground state relative to the elements at 0 K [J/mol]
    theta_vib: float  # 0 for atoms
    theta_rot: float
    symmetry: int
    levels: FloatArray
    degeneracy: FloatArray
    blottner: tuple[float, float, float]
    atoms: tuple[int, int]  # (N, O)

    @property
    def diatomic(self) -> bool:
        return self.theta_vib > 0.0

    def thermal_enthalpy(self, t: FloatArray) -> FloatArray:
        """H(T) − H(0) [J/mol]."""
        t = np.asarray(t, float)
        w = self.degeneracy * np.exp(-self.levels / t[..., None])
        h_el = GAS_CONSTANT * (w * self.levels).sum(-1) / w.sum(-1)
        if not self.diatomic:
            return 2.5 * GAS_CONSTANT * t + h_el
        vib = GAS_CONSTANT * self.theta_vib / np.expm1(self.theta_vib / t)
        return 3.5 * GAS_CONSTANT * t + vib + h_el

    def reduced_potential(self, t: FloatArray) -> FloatArray:
        """μ°_i / (R T) at the standard pressure, from the partition function (ground state at e0)."""
        t = np.asarray(t, float)
        m = self.molar_mass / AVOGADRO
        ln_q = 1.5 * np.log(2.0 * np.pi * m * BOLTZMANN * t / PLANCK**2) + np.log(BOLTZMANN * t / P_STANDARD)
        ln_q = ln_q + np.log((self.degeneracy * np.exp(-self.levels / t[..., None])).sum(-1))
        if self.diatomic:
            ln_q = (
                ln_q + np.log(t / (self.symmetry * self.theta_rot)) - np.log(-np.expm1(-self.theta_vib / t))
            )
        return -ln_q + self.e0 / (GAS_CONSTANT * t)

    def viscosity(self, t: FloatArray) -> FloatArray:
        a, b, c = self.blottner
        lt = np.log(t)
        return 0.1 * np.exp((a * lt + b) * lt + c)


@dataclass(frozen=True)
class AirState:
    """Equilibrium air at (p, T): pressure [Pa], temperature [K], density [kg/m³], enthalpy [J/kg],
    chemical (formation) part of the enthalpy [J/kg], molar mass [kg/mol], mole fractions (..., 5) in the
    order N2, O2, NO, N, O, viscosity [Pa s]."""

    pressure: FloatArray
    temperature: FloatArray
    density: FloatArray
    enthalpy: FloatArray
    chemical_enthalpy: FloatArray
    molar_mass: FloatArray
    mole_fractions: FloatArray
    viscosity: FloatArray


@functools.cache
def _species() -> tuple[tuple[_Species, ...], float]:
    with resources.files("reentry.thermal").joinpath("data/air5.toml").open("rb") as fh:
        raw = tomllib.load(fh)
    first = []
    for name, d in raw["species"].items():
        first.append(
            _Species(
                name,
                d["molar_mass"],
                0.0,
                d.get("theta_vib", 0.0),
                d.get("theta_rot", 0.0),
                d.get("symmetry", 1),
                np.asarray(d["levels_K"], float),
                np.asarray(d["degeneracy"], float),
                tuple(d["blottner"]),
                (d["atoms"]["N"], d["atoms"]["O"]),
            )
        )
    raw_h = {name: d["formation_enthalpy_298"] for name, d in raw["species"].items()}
    by = {s.name: s for s in first}
    t298 = np.asarray(298.15)
    # 0 K energies from the 298 K formation enthalpies with this model's H(298) − H(0)
    h_elem = {"N": 0.5 * by["N2"].thermal_enthalpy(t298), "O": 0.5 * by["O2"].thermal_enthalpy(t298)}
    out = []
    for s in first:
        e0 = raw_h[s.name] - s.thermal_enthalpy(t298) + s.atoms[0] * h_elem["N"] + s.atoms[1] * h_elem["O"]
        out.append(dataclasses.replace(s, e0=float(e0)))
    return tuple(out), float(raw["nitrogen_oxygen_atom_ratio"])


def _composition(p: FloatArray, t: FloatArray, iterations: int = 60) -> FloatArray:
    """Mole fractions (..., 5) at (p, T) by Newton's method on the element potentials (λ_N, λ_O)."""
    species, ratio = _species()
    a = np.array([s.atoms for s in species], float)  # (5, 2)
    g = np.stack([s.reduced_potential(t) for s in species], axis=-1)  # (..., 5)
    ln_p = np.log(p / P_STANDARD)
    # start from undissociated air: x_N2 = 0.79, x_O2 = 0.21
    lam = np.stack(
        [
            0.5 * (ln_p + np.log(ratio / (1 + ratio)) + g[..., 0]),
            0.5 * (ln_p + np.log(1 / (1 + ratio)) + g[..., 1]),
        ],
        axis=-1,
    )
    for _ in range(iterations):
        ln_pi = -g + lam @ a.T
        pi = np.exp(ln_pi - ln_p[..., None])  # p_i / p
        s = pi.sum(-1)
        n_n, n_o = pi @ a[:, 0], pi @ a[:, 1]
        f = np.stack([np.log(s), np.log(n_n) - np.log(n_o) - np.log(ratio)], axis=-1)
        j11 = (pi @ a[:, 0]) / s
        j12 = (pi @ a[:, 1]) / s
        j21 = (pi @ (a[:, 0] ** 2)) / n_n - (pi @ (a[:, 0] * a[:, 1])) / n_o
        j22 = (pi @ (a[:, 0] * a[:, 1])) / n_n - (pi @ (a[:, 1] ** 2)) / n_o
        det = j11 * j22 - j12 * j21
        d0 = (f[..., 0] * j22 - f[..., 1] * j12) / det
        d1 = (j11 * f[..., 1] - j21 * f[..., 0]) / det
        step = np.clip(np.stack([d0, d1], axis=-1), -5.0, 5.0)
        lam = lam - step
        if np.all(np.abs(f) < 1e-13):
            break
    x = np.exp(-g + lam @ a.T - ln_p[..., None])
    return x / x.sum(-1, keepdims=True)


def _mixture_viscosity(species, x: FloatArray, t: FloatArray) -> FloatArray:
    """Wilke's mixing rule on the species' Blottner viscosities."""
    mu = np.stack([s.viscosity(t) for s in species], axis=-1)
    m = np.array([s.molar_mass for s in species])
    ratio_mu = mu[..., :, None] / mu[..., None, :]
    ratio_m = m[:, None] / m[None, :]
    phi = (1.0 + np.sqrt(ratio_mu) * (m[None, :] / m[:, None]) ** 0.25) ** 2 / np.sqrt(8.0 * (1.0 + ratio_m))
    return (x * mu / np.einsum("...j,...ij->...i", x, phi)).sum(-1)


def air_state(pressure: ArrayLike, temperature: ArrayLike) -> AirState:
    """Equilibrium air at pressure [Pa] and temperature [K] (50–20,000 K; no ionization)."""
    p, t = np.broadcast_arrays(np.asarray(pressure, float), np.asarray(temperature, float))
    if np.any(~np.isfinite(p)) or np.any(p <= 0.0):
        raise ValueError("equilibrium air needs positive, finite pressures [Pa]")
    if np.any(~np.isfinite(t)) or np.any(t < T_MIN) or np.any(t > T_MAX):
        raise ValueError(f"equilibrium air is modelled from {T_MIN:g} to {T_MAX:g} K")
    species, _ = _species()
    x = _composition(p, t)
    m = np.array([s.molar_mass for s in species])
    e0 = np.array([s.e0 for s in species])
    h_mol = np.stack([s.thermal_enthalpy(t) for s in species], axis=-1) + e0
    mm = x @ m
    return AirState(
        p,
        t,
        p * mm / (GAS_CONSTANT * t),
        (x * h_mol).sum(-1) / mm,
        (x @ e0) / mm,
        mm,
        x,
        _mixture_viscosity(species, x, t),
    )


def temperature_from_enthalpy(pressure: ArrayLike, enthalpy: ArrayLike, iterations: int = 60) -> FloatArray:
    """T [K] with h(p, T) = enthalpy [J/kg]: safeguarded Newton in T (h rises with T), bracketed."""
    p, h = np.broadcast_arrays(np.asarray(pressure, float), np.asarray(enthalpy, float))
    lo = np.full(p.shape, T_MIN)
    hi = np.full(p.shape, T_MAX)
    if np.any(h < air_state(p, lo).enthalpy) or np.any(h > air_state(p, hi).enthalpy):
        raise ValueError("enthalpy outside the equilibrium-air range (50–20,000 K)")
    t = np.clip(h / CP_AIR, 200.0, 6000.0)
    for _ in range(iterations):
        s = air_state(p, t)
        r = s.enthalpy - h
        lo = np.where(r < 0.0, t, lo)
        hi = np.where(r > 0.0, t, hi)
        dt = 1e-4 * t
        cp = (air_state(p, t + dt).enthalpy - s.enthalpy) / dt
        new = t - r / cp
        # bisect where Newton leaves the bracket
        new = np.where((new <= lo) | (new >= hi), 0.5 * (lo + hi), new)
        if np.all(np.abs(new - t) <= 1e-9 * t):
            return new
        t = new
    return t


@dataclass(frozen=True)
class ShockState:
    """Behind an equilibrium normal shock (``post``) and at the stagnation point (``stagnation``), with
    the density ratio ε = ρ1/ρ2."""

    post: AirState
    stagnation: AirState
    density_ratio: FloatArray


def equilibrium_normal_shock(
    pressure: ArrayLike, temperature: ArrayLike, speed: ArrayLike, iterations: int = 60
) -> ShockState:
    """Equilibrium-air normal shock at freestream pressure [Pa], temperature [K] and speed [m/s]:
    p2 = p1 + ρ1 V²(1 − ε), h2 = h1 + V²(1 − ε²)/2, ρ2 = ρ(p2, h2), iterated on ε = ρ1/ρ2; then the
    stagnation point at p0 = p2 + ρ2 (ε V)²/2 (low-speed subsonic flow behind the shock) and h0."""
    p1, t1, v = np.broadcast_arrays(*(np.asarray(a, float) for a in (pressure, temperature, speed)))
    if np.any(v <= 0.0):
        raise ValueError("the normal shock needs positive speeds [m/s]")
    s1 = air_state(p1, t1)
    a1 = np.sqrt(1.4 * p1 / s1.density)
    if np.any(v <= a1):
        raise ValueError("the normal shock needs a supersonic freestream")
    eps = np.full(p1.shape, 0.2)
    h0 = s1.enthalpy + 0.5 * v**2
    for _ in range(iterations):
        p2 = p1 + s1.density * v**2 * (1.0 - eps)
        h2 = s1.enthalpy + 0.5 * v**2 * (1.0 - eps**2)
        post = air_state(p2, temperature_from_enthalpy(p2, h2))
        new = s1.density / post.density
        done = np.all(np.abs(new - eps) < 1e-11)
        eps = 0.5 * (eps + new) if not done else new
        if done:
            break
    p0 = post.pressure + 0.5 * post.density * (eps * v) ** 2
    stag = air_state(p0, temperature_from_enthalpy(p0, h0))
    return ShockState(post, stag, eps)
