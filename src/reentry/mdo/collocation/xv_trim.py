"""Whether seed 001's trim and static-stability constraints (§II.F: C_m = 0 with the elevon; the c.g.
ahead of the aerodynamic centre) can hold along a flight of its co-design (:mod:`.xv`), node by node:
the c.g. that each elevon setting trims at the node's Mach number and α, the neutral point there, and the
flight's own c.g. (:func:`trim_check`, :func:`trim_summary`).

A trimmed co-design step that does not converge ends with IPOPT's worst violations, which do not say
whether the constraints could be met at all. This says it of the flight the step started from: how many
nodes the elevon's range cannot trim about the flight's c.g., where the c.g. would have to be, and at
which nodes no c.g. both trims and is stable (the two conditions then exclude each other at that α).

The moment is the NLP's (:func:`.xv.pitching_moment` of the surfaces, the c.g. of
:func:`.xv.centre_of_gravity`). The elevon trims a c.g. where the moment changes sign between two
neighbouring settings of :data:`ELEVON_POINTS` across the limits, and the moment's α derivative (a
central difference; the surfaces are quadratic in α) is evaluated at that root: stable at or below
:data:`STABILITY_TOLERANCE`. Stability is checked above ``study.stability_mach`` (every Mach number by
default), as the NLP gates it. Candidate c.g. positions: a grid of :data:`CG_POINTS` over ``CG_SHARES``
of l_f."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reentry.mdo.collocation.result import CollocationResult
from reentry.mdo.collocation.transcription import FEASIBILITY_TOLERANCE
from reentry.mdo.collocation.xv import (
    STABILITY_SCALE,
    XVModels,
    XVStudy,
    centre_of_gravity,
    geometry_of,
    pitching_moment,
)

#: elevon settings between the study's limits where the moment is evaluated (its roots between them)
ELEVON_POINTS = 11
#: the slope dC_m/dα (as M/(q l_f³) per rad) counted as stable: the NLP's, its feasibility tolerance on
#: the path constraint scaled by :data:`.xv.STABILITY_SCALE` (an optimum "at the very limit of the static
#: stability", as 001's, has slopes of -1e-10 there)
STABILITY_TOLERANCE = FEASIBILITY_TOLERANCE * STABILITY_SCALE
#: the c.g. positions tried, as shares of l_f
CG_SHARES = (0.3, 0.8)
CG_POINTS = 501
#: the α values tried between the study's limits
ALPHA_POINTS = 41
#: the α step of the moment derivative's central difference [rad]
ALPHA_STEP = 1e-4


@dataclass(frozen=True)
class PhaseTrim:
    """One phase's nodes: ``mach``, ``alpha`` [rad] and ``x_cg`` [m] of the flight; ``trimmed`` and
    ``stable``: the elevon's range trims the node about the flight's c.g., and the c.g. is ahead of the
    neutral point at that trim (True where not ``checked``, the Mach numbers up to ``stability_mach``);
    ``grid`` [m], candidate c.g. positions; ``trims``, ``stable_at`` (n, grid): the same for each of them
    (``stable_at`` False where the elevon does not trim); ``alpha_window`` (n, 2) [rad], the α range
    (of :data:`ALPHA_POINTS` between the study's limits) at which the node's Mach number is trimmed and
    stable about the flight's c.g. (NaN where no α is); ``length``: l_f [m]."""

    name: str
    mach: np.ndarray
    alpha: np.ndarray
    x_cg: np.ndarray
    trimmed: np.ndarray
    stable: np.ndarray
    checked: np.ndarray
    grid: np.ndarray
    trims: np.ndarray
    stable_at: np.ndarray
    alpha_window: np.ndarray
    length: float

    @property
    def possible(self) -> np.ndarray:
        """Some c.g. is trimmed at the node and stable there (where checked)."""
        return self.stable_at.any(axis=1)


def _moment(models: XVModels, coefficients, length, mach, alpha, elevon, x):
    """The moment about ``x`` (n, k) or (1, k) at the nodes' Mach and α (n,) with the elevon ``elevon``
    (a number or (n, k)), and its α derivative; ``coefficients``: the surfaces' at the geometry."""
    m, e = mach[:, None], np.broadcast_to(elevon, np.broadcast_shapes(np.shape(x), (mach.size, 1)))
    out = []
    for a in (alpha, alpha + ALPHA_STEP, alpha - ALPHA_STEP):
        lq, dq, mq = models.aero.forces_from(coefficients, m, a[:, None], e, np)
        out.append(pitching_moment(lq, dq, mq, a[:, None], x, length, np))
    return out[0], (out[1] - out[2]) / (2.0 * ALPHA_STEP)


def _window(models, coef, length, study, mach, alpha, x, checked):
    """(trims, stable) at the c.g. positions ``x`` ((n, k) or (1, k)) of each node: the first sign change
    of the moment between neighbouring settings of :data:`ELEVON_POINTS` across the limits, its root
    there by linear interpolation (the moment is near-linear in δ_e: only the drag has a δ_e² term), and
    the α derivative evaluated at that root (it is not linear in δ_e: measured at a stability-limited
    optimum, +1.8e-5 at both limits and -7e-10 at the trim)."""
    settings = np.linspace(*study.elevon, ELEVON_POINTS)
    cm = np.stack([_moment(models, coef, length, mach, alpha, e, x)[0] for e in settings])
    cross = cm[:-1] * cm[1:] <= 0.0
    trims = cross.any(axis=0)
    j = np.argmax(cross, axis=0)
    c0, c1 = np.take_along_axis(cm[:-1], j[None], 0)[0], np.take_along_axis(cm[1:], j[None], 0)[0]
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.clip(np.nan_to_num(np.where(trims, c0 / (c0 - c1), 0.0), nan=0.0), 0.0, 1.0)
    root = settings[j] + w * (settings[1] - settings[0])
    slope = _moment(models, coef, length, mach, alpha, root, x)[1]
    return trims, trims & (~checked[:, None] | (slope <= STABILITY_TOLERANCE))


def trim_check(result: CollocationResult, study: XVStudy, models: XVModels) -> tuple[PhaseTrim, ...]:
    """The trim and stability window at every node of ``result``'s phases (see the module docstring)."""
    p = dict(result.parameters)
    coef, length = models.aero.coefficients(geometry_of(p), np), float(p["length"])
    grid = np.linspace(*CG_SHARES, CG_POINTS) * length
    alphas = np.linspace(*study.alpha, ALPHA_POINTS)
    out = []
    for ph in result.phases:
        mach = np.asarray(ph.outputs["mach"], float)
        alpha = np.asarray(ph.controls["alpha"], float)
        x_cg = np.asarray(centre_of_gravity(study, models, p, np.asarray(ph.states["mass"], float), np))
        checked = mach > study.stability_mach
        trims, stable_at = _window(models, coef, length, study, mach, alpha, grid[None, :], checked)
        trimmed, stable = _window(models, coef, length, study, mach, alpha, x_cg[:, None], checked)
        n, k = mach.size, alphas.size  # every (node, α) pair in one call, node-major
        ok = _window(models, coef, length, study, np.repeat(mach, k), np.tile(alphas, n),
                     np.repeat(x_cg, k)[:, None], np.repeat(checked, k))[1][:, 0].reshape(n, k)  # fmt: skip
        window = np.full((mach.size, 2), np.nan)
        rows = ok.any(axis=1)
        window[rows, 0] = alphas[np.argmax(ok[rows], axis=1)]
        window[rows, 1] = alphas[ok.shape[1] - 1 - np.argmax(ok[rows][:, ::-1], axis=1)]
        out.append(PhaseTrim(ph.name, mach, alpha, x_cg, trimmed[:, 0], stable[:, 0], checked, grid, trims,
                             stable_at, window, length))  # fmt: skip
    return tuple(out)


def _share_range(mask: np.ndarray, grid: np.ndarray, length: float):
    """(first, last) of ``grid`` where ``mask``, as shares of l_f; None if nowhere."""
    idx = np.nonzero(mask)[0]
    return None if idx.size == 0 else (float(grid[idx[0]]) / length, float(grid[idx[-1]]) / length)


def _pct(r) -> str:
    return "none" if r is None else f"{100 * r[0]:.1f}-{100 * r[1]:.1f} %"


def trim_summary(checks: tuple[PhaseTrim, ...], study: XVStudy) -> dict:
    """Per phase: node counts (trimmed about the flight's c.g.; of them stable; nodes where no c.g. both
    trims and is stable), the flight's c.g. and the c.g. range that trims every node, and that trims
    every node stably [shares of l_f]; plus one line each (``lines``)."""
    lo_deg, hi_deg = np.degrees(study.elevon)
    phases, lines = [], []
    for c in checks:
        lf = c.length
        d = {
            "phase": c.name,
            "nodes": int(c.mach.size),
            "trimmed": int(c.trimmed.sum()),
            "trimmed_and_stable": int((c.trimmed & c.stable).sum()),
            "stability_checked": int(c.checked.sum()),
            "no_cg_trims_and_is_stable": int((~c.possible).sum()),
            "cg_share": (float(c.x_cg.min()) / lf, float(c.x_cg.max()) / lf),
            "cg_share_trimming_every_node": _share_range(c.trims.all(axis=0), c.grid, lf),
            "cg_share_trimming_every_node_stably": _share_range(c.stable_at.all(axis=0), c.grid, lf),
            "no_alpha_trims_stably_about_the_cg": int(np.isnan(c.alpha_window[:, 0]).sum()),
        }
        top = np.degrees(c.alpha_window[:, 1])
        for regime, nodes in (("subsonic", c.mach < 1.0), ("supersonic", c.mach >= 1.0)):
            if np.isfinite(top[nodes]).any():  # (0, 50, 100) percentiles over the regime's nodes
                pct = np.nanpercentile(top[nodes], [0, 50, 100])
                d[f"highest_alpha_trimmed_stably_deg_{regime}"] = tuple(float(v) for v in pct)
        line = (
            f"{c.name}: the elevon ({lo_deg:+.0f} to {hi_deg:+.0f} deg) trims {d['trimmed']} of {d['nodes']}"
            f" nodes about the flight's c.g. ({_pct(d['cg_share'])} of l_f), {d['trimmed_and_stable']} of"
            f" them stable; c.g. trimming every node: {_pct(d['cg_share_trimming_every_node'])}, stably:"
            f" {_pct(d['cg_share_trimming_every_node_stably'])}"
        )
        for regime in ("subsonic", "supersonic"):
            r = d.get(f"highest_alpha_trimmed_stably_deg_{regime}")
            if r is not None:
                line += (
                    f"; {regime}, the highest alpha trimmed stably about it: {r[0]:.1f}-{r[2]:.1f} deg"
                    f" (median {r[1]:.1f})"
                )
        none = np.nonzero(np.isnan(c.alpha_window[:, 0]))[0]
        if none.size:
            k = int(none[0])
            line += (
                f"; at {none.size} nodes no alpha in the limits trims stably about the flight's c.g. (first:"
                f" Mach {c.mach[k]:.2f})"
            )
        bad = np.nonzero(~c.possible)[0]
        if bad.size:
            k = int(bad[0])
            there = _share_range(c.trims[k], c.grid, lf)
            d["first_impossible"] = {"mach": float(c.mach[k]), "alpha_deg": float(np.degrees(c.alpha[k])),
                                     "cg_share_trimmed": there}  # fmt: skip
            line += (
                f"; at {bad.size} nodes no c.g. both trims and is stable (first: Mach {c.mach[k]:.2f},"
                f" alpha {np.degrees(c.alpha[k]):.1f} deg, trimmed c.g. {_pct(there)}, all unstable)"
            )
        phases.append(d)
        lines.append(line)
    return {"phases": phases, "lines": lines}
