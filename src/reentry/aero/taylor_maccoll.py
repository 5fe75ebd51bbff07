"""Supersonic flow over a sharp cone at zero incidence: the Taylor–Maccoll equation, and the table of cone
surface pressure used by the tangent-cone method.

With V' = V / V_max and ψ the ray angle from the cone axis, the conical flow between shock and cone obeys
(Anderson, *Modern Compressible Flow*, eq. 10.15)

    V_r'' = [V_θ² V_r − A (2 V_r + V_θ cot ψ)] / (A − V_θ²),   V_θ = V_r',   A = (γ−1)/2 (1 − V_r² − V_θ²),

integrated from just behind the conical shock (oblique-shock jump at the shock angle β) towards the
axis until V_θ = 0, which is the cone surface. The surface pressure follows isentropically from the
state behind the shock.

The table ``data/taylor_maccoll.csv`` holds, for 86 free-stream Mach numbers from 1.05 to 60, the cone
surface pressure coefficient on a march in shock angle from the Mach angle to the largest attached cone
angle; ``python -m reentry.aero.taylor_maccoll`` regenerates it. It is checked against Sims (1964, NASA
SP-3004) in tests/validation.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from reentry.aero.gas import deflection_from_shock
from reentry.errors import InputError

FloatArray = NDArray[np.float64]
TABLE_FILE = "data/taylor_maccoll.csv"


@dataclass(frozen=True)
class ConeSolution:
    """Cone surface state for free-stream Mach M and shock angle β (radians)."""

    mach: float
    shock_angle: float
    cone_angle: float
    pressure_ratio: float  # p_cone / p_inf
    surface_mach: float
    cp: float  # (p_cone - p_inf) / q_inf


def _rhs(psi: float, y: np.ndarray, gamma: float) -> list[float]:
    vr, vt = y
    a = 0.5 * (gamma - 1.0) * (1.0 - vr**2 - vt**2)
    return [vt, (vt**2 * vr - a * (2.0 * vr + vt / math.tan(psi))) / (a - vt**2)]


def cone_from_shock(mach: float, shock_angle: float, gamma: float = 1.4) -> tuple[float, float, float]:
    """(cone angle [rad], p_cone/p_inf, surface Mach) for a conical shock of angle β at Mach M."""
    g = gamma
    delta = float(deflection_from_shock(mach, shock_angle, g))
    mn1 = mach * math.sin(shock_angle)
    mn2 = math.sqrt((1.0 + 0.5 * (g - 1.0) * mn1**2) / (g * mn1**2 - 0.5 * (g - 1.0)))
    m2 = mn2 / math.sin(shock_angle - delta)
    p2 = 1.0 + 2.0 * g / (g + 1.0) * (mn1**2 - 1.0)
    v2 = (2.0 / ((g - 1.0) * m2**2) + 1.0) ** -0.5
    y0 = [v2 * math.cos(shock_angle - delta), -v2 * math.sin(shock_angle - delta)]

    def surface(psi, y, g=g):
        return y[1]

    surface.terminal = True
    surface.direction = 1
    sol = solve_ivp(_rhs, (shock_angle, 1e-6), y0, args=(g,), events=surface, rtol=1e-11, atol=1e-13)
    if not sol.t_events[0].size:
        raise InputError(
            "", f"no cone surface found for M={mach}, shock angle {math.degrees(shock_angle):.3f} deg"
        )
    cone = float(sol.t_events[0][0])
    vs = float(np.hypot(*sol.y_events[0][0]))
    ms = math.sqrt(2.0 / (g - 1.0) * vs**2 / (1.0 - vs**2))
    ps = p2 * ((1.0 + 0.5 * (g - 1.0) * m2**2) / (1.0 + 0.5 * (g - 1.0) * ms**2)) ** (g / (g - 1.0))
    return cone, ps, ms


def solve_cone(mach: float, cone_angle: float, gamma: float = 1.4) -> ConeSolution:
    """Shock angle and surface state on a cone of half-angle ``cone_angle`` [rad] (weak, attached)."""
    mu = math.asin(1.0 / mach)
    beta_max = _beta_of_max_cone(mach, gamma)
    cmax = cone_from_shock(mach, beta_max, gamma)[0]
    if cone_angle > cmax:
        raise InputError(
            "",
            f"shock detaches: cone half-angle {math.degrees(cone_angle):.3f} deg exceeds "
            f"{math.degrees(cmax):.3f} deg at Mach {mach}",
        )
    beta = brentq(lambda b: cone_from_shock(mach, b, gamma)[0] - cone_angle, mu + 1e-9, beta_max, xtol=1e-14)
    c, p, ms = cone_from_shock(mach, beta, gamma)
    return ConeSolution(mach, beta, c, p, ms, (p - 1.0) / (0.5 * gamma * mach**2))


@functools.cache
def _beta_of_max_cone(mach: float, gamma: float) -> float:
    """Shock angle of the largest attached cone (maximize the cone angle over β)."""
    from scipy.optimize import minimize_scalar

    mu = math.asin(1.0 / mach)
    res = minimize_scalar(
        lambda b: -cone_from_shock(mach, b, gamma)[0],
        bounds=(mu + 1e-6, 0.5 * math.pi - 1e-6),
        method="bounded",
        options={"xatol": 1e-10},
    )
    return float(res.x)


def table_mach_numbers() -> FloatArray:
    return np.unique(np.concatenate([1.0 + np.geomspace(0.05, 59.0, 80), [1.5, 2.0, 3.0, 5.0, 10.0, 20.0]]))


def build_table(gamma: float = 1.4, n_beta: int = 120) -> FloatArray:
    """Rows (Mach, shock angle [deg], cone angle [deg], Cp, surface Mach), marching in shock angle."""
    rows = []
    for m in table_mach_numbers():
        mu = math.asin(1.0 / m)
        bmax = _beta_of_max_cone(float(m), gamma)
        # cluster near the Mach angle, where the cone angle changes fastest
        for s in np.linspace(0.0, 1.0, n_beta)[1:] ** 3:
            b = mu + (bmax - mu) * s
            c, p, ms = cone_from_shock(float(m), b, gamma)
            rows.append((m, math.degrees(b), math.degrees(c), (p - 1.0) / (0.5 * gamma * m**2), ms))
    return np.array(rows)


def write_table(path: str | Path) -> None:
    t = build_table()
    header = "# Taylor-Maccoll cone surface states, gamma = 1.4 (python -m reentry.aero.taylor_maccoll)\n"
    header += "mach,shock_angle_deg,cone_angle_deg,cp,surface_mach\n"
    body = "\n".join(",".join(f"{v:.10g}" for v in r) for r in t)
    Path(path).write_text(header + body + "\n")


@dataclass(frozen=True)
class ConeTable:
    """Cone surface C_p for each tabulated Mach number on a regular grid of the normalized cone angle
    s = θ_c / θ_c,max(M) in [0, 1]. Interpolating bilinearly in (M, s) keeps every row defined up to its
    own attached-shock limit, so C_p is continuous in Mach and angle right up to detachment."""

    mach: FloatArray  # (n_m,)
    cp: FloatArray  # (n_m, n_s) on s = linspace(0, 1, n_s)
    max_angle: FloatArray  # (n_m,) largest attached cone angle [rad]

    def _row(self, mach: ArrayLike):
        m = np.clip(np.asarray(mach, dtype=float), self.mach[0], self.mach[-1])
        i = np.clip(np.searchsorted(self.mach, m) - 1, 0, self.mach.size - 2)
        w = (m - self.mach[i]) / (self.mach[i + 1] - self.mach[i])
        return i, w, self.max_angle[i] * (1.0 - w) + self.max_angle[i + 1] * w

    def __call__(self, mach: ArrayLike, angle: ArrayLike) -> FloatArray:
        """Bilinear C_p(M, θ_c); NaN where the shock is detached. Mach is clamped to the table range
        (1.05–60: above 60 the cone C_p is within 0.1 % of its limit)."""
        i, w, limit = self._row(mach)
        a = np.asarray(angle, dtype=float)
        n = self.cp.shape[1] - 1
        x = np.clip(a / limit, 0.0, 1.0) * n
        j = np.minimum(x.astype(np.intp), n - 1)
        f = x - j
        c0 = self.cp[i, j] * (1.0 - f) + self.cp[i, j + 1] * f
        c1 = self.cp[i + 1, j] * (1.0 - f) + self.cp[i + 1, j + 1] * f
        return np.where(a <= limit, c0 * (1.0 - w) + c1 * w, np.nan)

    def attached_limit(self, mach: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Largest cone angle with an attached shock at ``mach`` [rad] and the C_p there."""
        i, w, limit = self._row(mach)
        return limit, self.cp[i, -1] * (1.0 - w) + self.cp[i + 1, -1] * w


@functools.cache
def cone_table(n_s: int = 1201) -> ConeTable:
    """The shipped Taylor–Maccoll table, resampled on ``n_s`` normalized cone angles per Mach number."""
    with resources.files("reentry.aero").joinpath(TABLE_FILE).open() as fh:
        data = np.loadtxt(fh, delimiter=",", comments="#", skiprows=2)
    machs = np.unique(data[:, 0])
    s = np.linspace(0.0, 1.0, n_s)
    cp = np.empty((machs.size, n_s))
    amax = np.empty(machs.size)
    for k, m in enumerate(machs):
        rows = data[data[:, 0] == m]
        cone = np.radians(np.concatenate([[0.0], rows[:, 2]]))
        c = np.concatenate([[0.0], rows[:, 3]])  # a zero-angle cone is a Mach line: C_p = 0
        order = np.argsort(cone, kind="stable")
        amax[k] = cone.max()
        cp[k] = np.interp(s * amax[k], cone[order], c[order])
    return ConeTable(machs, cp, amax)


if __name__ == "__main__":
    target = Path(__file__).with_name("data") / "taylor_maccoll.csv"
    write_table(target)
    print(f"wrote {target}")
