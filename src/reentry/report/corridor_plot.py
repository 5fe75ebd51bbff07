"""Flight-corridor figures."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from reentry.corridor.boundaries import ALTITUDE_TOP, Corridor
from reentry.report.aero_plot import _save


def plot_corridor(c: Corridor, path, title: str = "", fraction: float = 0.8, trajectory=None):
    """Altitude–speed and drag–speed boundaries side by side (003 Figs. 3–4), the reference drag
    ``fraction`` of the way across the band, and the flown ``trajectory`` (a :class:`Trajectory`) over
    them when given. The legend lists only what is drawn: a boundary that binds nowhere is left out."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 5))
    v = c.speed / 1e3
    shown = []
    for i, k in enumerate(c.altitude):
        # a boundary at the ground, with infinite drag, or at the top of the atmosphere (a glide that
        # needs no lift) does not bind there: leave it out
        top = c.altitude[k] >= ALTITUDE_TOP
        binding = np.isfinite(c.drag[k]) & (c.altitude[k] > 0.0) & ~top
        # fewer than two binding speeds draw no line: no legend entry either
        if binding.sum() < 2:
            continue
        a1.plot(v, np.where(binding, c.altitude[k] / 1e3, np.nan), color=f"C{i}", label=k.label)
        a2.plot(v, np.where(binding, c.drag[k], np.nan), color=f"C{i}", label=k.label)
        shown.append(c.drag[k][binding])
    ref = c.reference_drag(fraction)
    if np.isfinite(ref).sum() >= 2:
        a2.plot(v, ref, "k--", label=f"reference ({fraction:g} of the band)")
    if trajectory is not None:
        _flown(a1, a2, trajectory, c)
    # where the band is empty (limit drag below the glide drag), shade the speeds
    closed = ~c.feasible
    edges = np.flatnonzero(np.diff(np.concatenate([[0], closed.astype(int), [0]])))
    for i, (lo, hi) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        for a in (a1, a2):
            a.axvspan(
                v[lo],
                v[hi - 1],
                color="0.85",
                zorder=0,
                label="corridor closed" if (i == 0 and a is a2) else None,
            )
    finite = np.concatenate(shown) if shown else np.array([])
    if finite.size:
        a2.set_ylim(0.5 * finite.min(), 20.0 * min(finite.max(), 50.0 * np.median(finite)))
    a1.set_xlabel("speed [km/s]")
    a1.set_ylabel("altitude [km]")
    a2.set_xlabel("speed [km/s]")
    a2.set_ylabel("drag acceleration [m/s²]")
    a2.set_yscale("log")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8)
    fig.suptitle(title or "flight corridor")
    return _save(fig, path)


def _flown(a1, a2, tr, c: Corridor) -> None:
    """The flown entry over the corridor's speed range: altitude and drag acceleration against speed."""
    v = np.asarray(tr.speed, dtype=float)
    inside = (v >= c.speed.min()) & (v <= c.speed.max())
    a1.plot(v[inside] / 1e3, np.asarray(tr.altitude)[inside] / 1e3, color="k", lw=2, label="flown")
    a2.plot(v[inside] / 1e3, np.asarray(tr.drag_acceleration)[inside], color="k", lw=2, label="flown")
