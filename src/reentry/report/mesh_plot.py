"""Pictures of panel meshes: three-view plus isometric, coloured by tag or by a per-panel field."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from numpy.typing import ArrayLike

from reentry.files import atomic_path
from reentry.geometry.mesh import Mesh

# (horizontal axis, vertical axis, depth axis, depth sign toward the viewer, title)
_VIEWS = [
    (0, 1, 2, 1.0, "top (x–y)"),
    (0, 2, 1, -1.0, "side (x–z)"),
    (1, 2, 0, -1.0, "front (y–z)"),
]


def _colours(mesh: Mesh, field: np.ndarray | None, cmap_name: str) -> tuple[np.ndarray, object]:
    if field is None:
        cmap = plt.get_cmap("tab10" if len(mesh.tag_names) <= 10 else "tab20")
        return cmap(mesh.tag_ids % cmap.N), None
    norm = plt.Normalize(np.nanmin(field), np.nanmax(field))
    cmap = plt.get_cmap(cmap_name)
    return cmap(norm(field)), plt.cm.ScalarMappable(norm=norm, cmap=cmap)


def plot_mesh(
    mesh: Mesh,
    path: str | Path,
    *,
    field: ArrayLike | None = None,
    field_label: str = "",
    title: str = "",
    cmap: str = "inferno",
    edges: bool = True,
    from_below: bool = False,
) -> Path:
    """Write a PNG with top, side and front views and an isometric view of ``mesh``.

    Panels are coloured by tag (with a legend) or, with ``field`` (shape (M,)), by that per-panel value
    with a colour bar. Views are drawn back to front and shaded by the panel normal. ``from_below``: the
    plan view and the isometric view look at the lower (windward) side.
    """
    f = None if field is None else np.asarray(field, dtype=float)
    if f is not None and f.shape != (mesh.n_panels,):
        raise ValueError(f"field has shape {f.shape}, expected ({mesh.n_panels},) values, one per panel")
    base, mappable = _colours(mesh, f, cmap)
    corners = mesh.corners
    light = np.array([0.3, -0.5, 0.8])
    shade = 0.55 + 0.45 * np.abs(mesh.normals @ (light / np.linalg.norm(light)))
    colours = base.copy()
    colours[:, :3] *= shade[:, None]
    lw = 0.15 if edges and mesh.n_panels < 40_000 else 0.0

    fig = plt.figure(figsize=(14, 10))
    bbox = mesh.bounding_box
    views = [(0, 1, 2, -1.0, "bottom (x–y)"), *_VIEWS[1:]] if from_below else _VIEWS
    for k, (h, v, d, sign, name) in enumerate(views):
        ax = fig.add_subplot(2, 2, k + 1)
        order = np.argsort(sign * mesh.centroids[:, d])
        polys = corners[order][:, :, [h, v]]
        ax.add_collection(PolyCollection(polys, facecolors=colours[order], edgecolors="k", linewidths=lw))
        ax.set_xlim(bbox[0, h], bbox[1, h])
        ax.set_ylim(bbox[0, v], bbox[1, v])
        ax.set_aspect("equal")
        ax.set_title(name)
        ax.set_xlabel("xyz"[h] + " [m]")
        ax.set_ylabel("xyz"[v] + " [m]")
        if h == 0 and v == 1:
            ax.invert_yaxis()  # starboard (+y) down in the top view, nose to the left
    ax3 = fig.add_subplot(2, 2, 4, projection="3d")
    ax3.add_collection3d(Poly3DCollection(corners, facecolors=colours, edgecolors="k", linewidths=lw * 0.5))
    span = (bbox[1] - bbox[0]).max() / 2.0
    mid = bbox.mean(axis=0)
    for setter, m in zip((ax3.set_xlim, ax3.set_ylim, ax3.set_zlim), mid, strict=True):
        setter(m - span, m + span)
    ax3.view_init(elev=-25 if from_below else 25, azim=-125)
    ax3.set_title("isometric")
    ax3.set_box_aspect((1, 1, 1))
    if mappable is not None:
        fig.colorbar(mappable, ax=fig.axes, shrink=0.6, label=field_label)
    else:
        cmap = plt.get_cmap("tab10" if len(mesh.tag_names) <= 10 else "tab20")
        handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i % cmap.N)) for i in range(len(mesh.tag_names))]
        fig.legend(handles, mesh.tag_names, loc="lower center", ncol=min(6, len(handles)))
    fig.suptitle(title or f"{mesh.n_panels} panels")
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=100, format=Path(path).suffix.lstrip(".") or "png")
    plt.close(fig)
    return path
