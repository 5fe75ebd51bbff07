"""Flight-corridor figures."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from reentry.corridor.boundaries import ALTITUDE_TOP, Corridor
from reentry.report.aero_plot import _save


def plot_corridor(c: Corridor, path, title: str = "", fraction: float = 0.8):
    """Altitude–speed and drag–speed boundaries side by side (003 Figs. 3–4)."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 5))
    v = c.speed / 1e3
    shown = []
    for k in c.altitude:
        # a boundary at the ground, with infinite drag, or at the top of the atmosphere (a glide that
        # needs no lift) does not bind there: leave it out
        top = c.altitude[k] >= ALTITUDE_TOP
        binding = np.isfinite(c.drag[k]) & (c.altitude[k] > 0.0) & ~top
        a1.plot(v, np.where(binding, c.altitude[k] / 1e3, np.nan), label=k.label)
        a2.plot(v, np.where(binding, c.drag[k], np.nan), label=k.label)
        shown.append(c.drag[k][binding])
    ref = c.reference_drag(fraction)
    a2.plot(v, ref, "k--", label=f"reference ({fraction:g} of the band)")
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
    finite = np.concatenate(shown)
    if finite.size:
        a2.set_ylim(0.5 * finite.min(), 20.0 * min(finite.max(), 50.0 * np.median(finite)))
    a1.set_xlabel("speed [km/s]")
    a1.set_ylabel("altitude [km]")
    a2.set_xlabel("speed [km/s]")
    a2.set_ylabel("drag acceleration [m/s²]")
    a2.set_yscale("log")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(title or "flight corridor")
    return _save(fig, path)
