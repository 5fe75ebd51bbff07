"""Trim and static stability (002 §4–5; 001 §II.F elevon trim).

Pitching moment about a centre of mass from moments about the reference point (002 eq. 9–13, general
vector form), equilibrium angles of attack as the zero crossings of C_m(α) with their open-loop
stability (dC_m/dα < 0), the stable-α domain against the centre-of-mass position, the families of
two-control settings with the same trim α and the lift/drag modulation they allow, and the trim setting
of one control for a given α.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.aero.database import AeroDatabase

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Equilibrium:
    """A zero of C_m(α): α [rad], open-loop stable if dC_m/dα < 0 (slope [1/rad])."""

    alpha: float
    slope: float

    @property
    def stable(self) -> bool:
        return self.slope < 0.0


def cm_about(
    cm_ref: ArrayLike,
    cn: ArrayLike,
    ca: ArrayLike,
    x_ref: float,
    x_cg: float,
    length: float,
    z_ref: float = 0.0,
    z_cg: float = 0.0,
) -> FloatArray:
    """C_m about a centre of mass at (x_cg, z_cg) [m, geometry frame: x aft, z up] from C_m about
    (x_ref, z_ref): 002 eq. 13 C_m,CoM = C_m,ref + (X_ref − X_CoM)/l C_N in its forward-positive X,
    i.e. C_m + (x_cg − x_ref)/l C_N here, plus the axial-force term for a vertical offset."""
    cm_ref, cn, ca = (np.asarray(v, dtype=float) for v in (cm_ref, cn, ca))
    return cm_ref + (x_cg - x_ref) / length * cn - (z_cg - z_ref) / length * ca


#: |C_m| below this fraction of the curve's largest |C_m| is round-off (C_m(0) = −1e-17 of an
#: axisymmetric body): a zero, at an end of the sweep an equilibrium
ROUNDOFF = 1e-9


def equilibria(alpha: ArrayLike, cm: ArrayLike, ends: bool = False) -> list[Equilibrium]:
    """Zero crossings of C_m(α) (α increasing [rad]) by linear interpolation, with the local slope; with
    ``ends``, also an end of the sweep where C_m is zero to round-off (:data:`ROUNDOFF`), its slope the
    one-sided difference."""
    a = np.asarray(alpha, dtype=float)
    c = np.asarray(cm, dtype=float)
    out = []
    for i in range(a.size - 1):
        c0, c1 = c[i], c[i + 1]
        if c0 == 0.0 and (i == 0 or np.sign(c[i - 1]) != 0):
            slope = (c1 - c[i - 1]) / (a[i + 1] - a[i - 1]) if i > 0 else (c1 - c0) / (a[i + 1] - a[i])
            out.append(Equilibrium(float(a[i]), float(slope)))
        elif c0 * c1 < 0.0:
            t = c0 / (c0 - c1)
            out.append(Equilibrium(float(a[i] + t * (a[i + 1] - a[i])), float((c1 - c0) / (a[i + 1] - a[i]))))
    if ends and a.size > 1:
        tol = ROUNDOFF * max(float(np.max(np.abs(c))), 1e-300)
        step = 1e-6 * float(np.min(np.diff(a)))
        for i, j in ((0, 1), (-1, -2)):
            if abs(c[i]) <= tol and not any(abs(e.alpha - a[i]) <= step for e in out):
                out.append(Equilibrium(float(a[i]), float((c[j] - c[i]) / (a[j] - a[i]))))
        out.sort(key=lambda e: e.alpha)
    return out


def sweep_equilibria(alpha: ArrayLike, cm: ArrayLike) -> list[Equilibrium]:
    """Equilibria within [α₁, α_{n−2}] of a sweep computed one step beyond each end of the range asked
    for (``alpha[0]`` and ``alpha[-1]`` are those extra points): a trim at an end of the range — the
    α = 0 of a symmetric capsule, whose C_m changes sign there — is then a crossing with its true slope
    (both signs of α searched), and one that only touches zero to round-off is still reported."""
    a = np.asarray(alpha, dtype=float)
    lo, hi = a[1], a[-2]
    pad = 1e-6 * float(np.min(np.diff(a)))
    out = []
    for e in equilibria(a, cm, ends=True):
        if lo - pad <= e.alpha <= hi + pad:
            out.append(Equilibrium(float(min(max(e.alpha, lo), hi)), e.slope))
    return out


def _pitch_curve(
    db: AeroDatabase,
    mach: float,
    alpha: FloatArray,
    controls: Mapping[str, ArrayLike],
    x_cg: float,
    z_cg: float = 0.0,
) -> dict[str, FloatArray]:
    r = db.interpolate(mach, alpha, 0.0, controls, variables=("CA", "CN", "Cm", "CL", "CD"))
    ref = db.reference
    r["Cm_cg"] = cm_about(
        r["Cm"], r["CN"], r["CA"], ref.moment_point[0], x_cg, ref.length, ref.moment_point[2], z_cg
    )
    return r


def database_equilibria(
    db: AeroDatabase, mach: float, x_cg: float, controls: Mapping[str, float], alpha: ArrayLike | None = None
) -> list[Equilibrium]:
    """Equilibria over the database's α range (or the given α [rad]) for fixed controls, those at an end
    of the range where C_m is zero to round-off included."""
    a = db.alpha if alpha is None else np.asarray(alpha, dtype=float)
    return equilibria(a, _pitch_curve(db, mach, a, controls, x_cg)["Cm_cg"], ends=True)


def stable_alpha_vs_xcg(
    db: AeroDatabase, mach: float, x_cg: Sequence[float], controls: Mapping[str, float]
) -> list[list[Equilibrium]]:
    """For each centre-of-mass position, the stable equilibria (002 Fig. 7)."""
    return [[e for e in database_equilibria(db, mach, x, controls) if e.stable] for x in x_cg]


@dataclass(frozen=True)
class TrimFamily:
    """Settings of a second control that trim at ``alpha`` as the first one varies, with CL and CD."""

    alpha: float
    first: str
    second: str
    first_values: FloatArray
    second_values: FloatArray  # NaN where no trim exists
    CL: FloatArray
    CD: FloatArray

    def modulation(self) -> tuple[float, float, float, float]:
        """(CL min, CL max, CD min, CD max) over the trimmed settings (002 Fig. 9)."""
        ok = np.isfinite(self.second_values)
        if not ok.any():
            return (np.nan,) * 4
        return (
            float(self.CL[ok].min()),
            float(self.CL[ok].max()),
            float(self.CD[ok].min()),
            float(self.CD[ok].max()),
        )


def trim_control(
    db: AeroDatabase,
    mach: float,
    alpha: float,
    x_cg: float,
    control: str,
    others: Mapping[str, float] | None = None,
    stable_only: bool = False,
) -> float | None:
    """Value of ``control`` (in its own units) giving C_m = 0 at α, or None when no trim exists in the
    database's control range (the caller reports that as 'no trim')."""
    others = dict(others or {})
    values = np.asarray(db.dataset[control].values, dtype=float)
    fine = np.linspace(values[0], values[-1], max(200, 10 * values.size))
    ctrl = {**others, control: fine}
    cm = _pitch_curve(db, mach, np.full_like(fine, alpha), ctrl, x_cg)["Cm_cg"]
    roots = equilibria(fine, cm)
    tol = 1e-6 * max(float(np.max(np.abs(cm))), 1e-12)
    for i in (0, -1):  # a trim exactly at an end of the control range
        if abs(cm[i]) <= tol and not any(abs(r.alpha - fine[i]) < 1e-9 for r in roots):
            roots.append(Equilibrium(float(fine[i]), float(cm[1] - cm[0] if i == 0 else cm[-1] - cm[-2])))
    if stable_only:
        roots = [r for r in roots if _stable_at(db, mach, alpha, x_cg, {**others, control: r.alpha})]
    if not roots:
        return None
    return min(roots, key=lambda r: abs(r.alpha - np.mean(fine))).alpha


def _stable_at(db, mach, alpha, x_cg, controls) -> bool:
    da = np.radians(0.5)
    cm = _pitch_curve(db, mach, np.array([alpha - da, alpha + da]), controls, x_cg)["Cm_cg"]
    return bool(cm[1] < cm[0])


def iso_trim_family(
    db: AeroDatabase, mach: float, alpha: float, x_cg: float, first: str, second: str, n: int = 37
) -> TrimFamily:
    """002 Fig. 8: for each value of ``first`` the value of ``second`` trimming at α (NaN if none)."""
    v1 = np.asarray(db.dataset[first].values, dtype=float)
    firsts = np.linspace(v1[0], v1[-1], n)
    seconds = np.array([trim_control(db, mach, alpha, x_cg, second, {first: f}) for f in firsts], dtype=float)
    ok = np.isfinite(seconds)
    cl = np.full(n, np.nan)
    cd = np.full(n, np.nan)
    if ok.any():
        r = db.interpolate(
            mach,
            np.full(ok.sum(), alpha),
            0.0,
            {first: firsts[ok], second: seconds[ok]},
            variables=("CL", "CD"),
        )
        cl[ok], cd[ok] = r["CL"], r["CD"]
    return TrimFamily(alpha, first, second, firsts, seconds, cl, cd)
