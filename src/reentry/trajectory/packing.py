"""The flat pack ``D`` of the compiled flight (layout in :mod:`.kernels`): the system block, the atmosphere
and aerodynamic tables and the compiled law, built in Python once per flight; the kernels only read it."""

from __future__ import annotations

import numpy as np

from reentry.trajectory.kernels import (
    ATM_H0,
    ATM_KINK_AT,
    ATM_NK,
    ATM_RHO,
    HEADER,
    L_DATA,
    L_GAINS,
    L_NA,
    L_NM,
    L_NORMAL,
    L_STATE0,
    LAW_AT,
    SAME_AERO,
    SCHEDULE,
    CompiledLaw,
    FloatArray,
)


def pack(sysp, atm, aero, law: CompiledLaw) -> FloatArray:
    """The flat pack ``D`` of a system block (:func:`system_pack`), atmosphere table, aero tables and
    compiled law."""
    h0, dh, log_rho, sound = atm
    am, aa, cl, cd = aero
    lm, la, lcl, lcd = law.aero
    n_atm = log_rho.size
    head = np.zeros(HEADER)
    head[:7] = sysp
    o_atm = HEADER
    o_aero = o_atm + 2 * n_atm
    o_law = o_aero + am.size + aa.size + 2 * cl.size
    head[ATM_H0 : LAW_AT + 1] = (h0, dh, n_atm, o_atm, o_atm + n_atm, am.size, aa.size, o_aero, o_law)
    same = all(
        np.array_equal(np.asarray(x, float), np.asarray(y, float))
        for x, y in zip(aero, law.aero, strict=True)
    )
    head[SAME_AERO] = 1.0 if same else 0.0
    lh = np.zeros(L_DATA)
    lh[:4] = (law.kind, law.variable, law.points.size, law.reference.shape[1])
    lh[L_GAINS:L_NORMAL], lh[L_NORMAL:L_STATE0], lh[L_STATE0:L_NM] = law.gains, law.normal, law.state0
    lh[L_NM], lh[L_NA] = lm.size, la.size
    parts = [head, log_rho, sound, am, aa, cl.ravel(), cd.ravel(), lh, law.points, law.alpha, law.bank]
    parts += [law.reference.ravel(), lm, la, lcl.ravel(), lcd.ravel()]
    head[ATM_RHO] = sum(np.asarray(x).size for x in parts)
    parts.append(np.exp(np.asarray(log_rho, float)))
    kinks = atmosphere_kinks(h0, dh, log_rho, sound)
    head[ATM_KINK_AT], head[ATM_NK] = head[ATM_RHO] + n_atm, kinks.size
    parts.append(kinks)
    return np.ascontiguousarray(np.concatenate([np.asarray(x, float).ravel() for x in parts]))


#: a node of the atmosphere table is a kink where the change of its slope (of ln ρ or of a) is more than
#: this many times the larger of those :data:`KINK_GAP` nodes to either side (US76: its layer boundaries,
#: 1e3 to 1e5 times the changes within the layers, which come from their curvature)
KINK_RATIO = 30.0
KINK_GAP = 3


def atmosphere_kinks(h0: float, dh: float, log_rho, sound) -> FloatArray:
    """Altitudes [m] of the tabulated atmosphere's kinks, ascending: the nodes where the slope of ln ρ or
    of the speed of sound changes by more than :data:`KINK_RATIO` times the changes a few nodes off (a
    layer boundary of a piecewise-linear temperature profile). The right-hand side has a kink there,
    which a DOP853 step across it rejects (003: the US76 boundaries at 11, 20, 32, 47, 51, 71, 86 and
    100 km, two nodes each where the boundary falls between them). Cached per table (by identity)."""
    key = (id(log_rho), id(sound), float(h0), float(dh))
    hit = _KINKS.get(key)
    if hit is not None and hit[0] is log_rho and hit[1] is sound:
        return hit[2]
    hit_nodes = np.zeros(np.size(log_rho), bool)
    g = KINK_GAP
    for t in (np.asarray(log_rho, float), np.asarray(sound, float)):
        if t.size < 2 * g + 3:
            continue
        change = np.abs(np.diff(t, 2))  # at nodes 1 … n-2
        pad = np.full(g, np.nan)
        before, after = np.concatenate([pad, change[:-g]]), np.concatenate([change[g:], pad])
        near = np.fmax(before, after)  # one side only at the table's ends
        floor = 1e-6 * np.max(np.abs(np.diff(t)))
        hit_nodes[1:-1] |= change > KINK_RATIO * near + floor
    out = float(h0) + float(dh) * np.nonzero(hit_nodes)[0]
    if len(_KINKS) >= 16:
        _KINKS.pop(next(iter(_KINKS)))
    _KINKS[key] = (log_rho, sound, out)
    return out


_KINKS: dict = {}


def aero_pack(aero) -> tuple:
    """(Mach, α, C_L, C_D) tables of a TableAero or ConstantAero (two-point axes where degenerate);
    TypeError for any other aerodynamic model."""
    cl_const = getattr(aero, "CL", None)
    if np.ndim(cl_const) == 0 and cl_const is not None and not hasattr(aero, "mach"):
        return (
            np.array([0.0, 100.0]),
            np.array([-np.pi, np.pi]),
            np.full((2, 2), float(aero.CL)),
            np.full((2, 2), float(aero.CD)),
        )
    if not all(hasattr(aero, k) for k in ("mach", "alpha", "CL", "CD")):
        raise TypeError("the compiled path takes ConstantAero or TableAero aerodynamics")
    m, a = np.asarray(aero.mach, float), np.asarray(aero.alpha, float)
    cl = np.asarray(aero.CL, float).reshape(m.size, a.size)
    cd = np.asarray(aero.CD, float).reshape(m.size, a.size)
    if m.size < 2:
        m, cl, cd = np.array([m[0], m[0] + 1.0]), np.repeat(cl, 2, 0), np.repeat(cd, 2, 0)
    if a.size < 2:
        a, cl, cd = np.array([a[0], a[0] + 1.0]), np.repeat(cl, 2, 1), np.repeat(cd, 2, 1)
    return m, a, np.ascontiguousarray(cl), np.ascontiguousarray(cd)


def side_coefficient(aero) -> float:
    """C_S of a constant model (a table has none)."""
    return float(getattr(aero, "CS", 0.0)) if not hasattr(aero, "mach") else 0.0


def system_pack(mu, radius, j2, omega, reference_area, cs, planar) -> FloatArray:
    """``sysp`` of the module docstring."""
    return np.array([mu, radius, j2, omega, reference_area, cs, 1.0 if planar else 0.0])


def schedule_law(variable: str, points, alpha, bank=None) -> CompiledLaw:
    """The :class:`CompiledLaw` of a piecewise-linear α, σ schedule (one point: held constant)."""
    code = {"speed": 0, "mach": 1, "altitude": 2}[variable]
    pts = np.atleast_1d(np.asarray(points, float))
    al = np.atleast_1d(np.asarray(alpha, float))
    bk = np.zeros_like(al) if bank is None else np.atleast_1d(np.asarray(bank, float))
    if pts.size == 1:
        pts, al, bk = np.array([pts[0], pts[0] + 1.0]), np.repeat(al, 2), np.repeat(bk, 2)
    dummy = np.zeros((3, 2))
    dummy[0] = (0.0, 1.0)
    return CompiledLaw(
        SCHEDULE, code, pts, al, bk, dummy, np.zeros(13), np.zeros(3), aero_pack_dummy(),
        np.array([0.0, 1.0, 0.0]),
    )  # fmt: skip


def aero_pack_dummy() -> tuple:
    """a constant zero table: the aero of a law that needs none"""
    return np.array([0.0, 1.0]), np.array([0.0, 1.0]), np.zeros((2, 2)), np.zeros((2, 2))
