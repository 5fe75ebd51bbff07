"""Heating-job figures: stagnation-point surface temperature and cabin contents temperature in time;
the per-panel peak heat flux and maximum surface temperature on the vehicle."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from reentry.geometry.mesh import Mesh
from reentry.report.aero_plot import _save
from reentry.report.mesh_plot import plot_mesh
from reentry.thermal.design import TPSDesign


def plot_heating(tps: TPSDesign, path, title: str = ""):
    """Temperatures in time as 003 Fig. 9: (a) stagnation-point surface, and with a cabin model (b) the
    lower-surface reference point's surface, (c) its structure, (d) the cabin contents rise."""
    t = tps.time
    panels = [("(a) stagnation-point surface [K]", tps.stagnation_temperature)]
    if tps.cabin_temperature is not None:
        panels += [
            ("(b) lower surface, reference point [K]", tps.lower_surface_temperature),
            ("(c) lower-surface structure [K]", tps.lower_structure_temperature),
            ("(d) cabin contents rise [K]", tps.cabin_temperature - tps.cabin_temperature[0]),
        ]
    n = len(panels)
    cols = 2 if n > 1 else 1
    fig, axes = plt.subplots((n + 1) // 2, cols, figsize=(6.5 * cols, 4.0 * ((n + 1) // 2)), squeeze=False)
    for ax, (label, y) in zip(axes.flat, panels, strict=False):
        ax.plot(t, y)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.suptitle(title or "aeroheating")
    return _save(fig, path)


def plot_heating_fields(mesh: Mesh, tps: TPSDesign, path, title: str = "") -> tuple[Path, Path]:
    """The peak heat flux [kW/m²] and the maximum surface temperature [K] of every panel on the vehicle
    (bottom, side, front and isometric views): ``<stem>_heat_flux.png`` and ``<stem>_temperature.png``
    next to ``path``."""
    p = Path(path)
    flux = p.with_name(f"{p.stem}_heat_flux.png")
    temp = p.with_name(f"{p.stem}_temperature.png")
    name = title or "aeroheating"
    plot_mesh(
        mesh,
        flux,
        field=tps.peak_heat_flux / 1e3,
        field_label="peak heat flux [kW/m²]",
        title=f"{name}: peak heat flux",
        edges=False,
        from_below=True,
    )
    plot_mesh(
        mesh,
        temp,
        field=tps.max_surface_temperature,
        field_label="maximum surface temperature [K]",
        title=f"{name}: maximum surface temperature",
        edges=False,
        from_below=True,
    )
    return flux, temp
