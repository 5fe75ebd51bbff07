"""Blended bodies: one closed surface lofted through cross-sections along x, shared by the glider
(seed 000) and the space-rescue vehicle (seed 003).

At station x the planform half-width is w(x), the centre-line upper height U(x) and lower depth D(x)
about the camber line z_c(x). With η = y / w(x) a section is

    z = z_c + U E_u(η) T(y)   (upper),     z = z_c − D E_l(η) T(y)   (lower),

E(η) = (1 − |η|^p)^q (squareness p, edge bluntness q: q = 0.5 gives round edges), and T(y) a wing–body
thickness blend, 1 within the body half-width y_f(x) and falling smoothly to the wing-thickness ratio at
the edge. Since E and T never increase outboard, every section is star-shaped about (0, z_c): the
sections, the planar base cap built from them and the surface never fold. An optional winglet shears the
outer span up (z += tan θ g(|y| − y_h)), which cannot fold either. The nose (w = U = D = 0) collapses to
one vertex; the tail is either a sharp trailing-edge seam (U = D = 0 at x = L) or a flat base.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.interpolate import BSpline

from reentry.geometry.mesh import Mesh
from reentry.geometry.primitives import grid_panels

FloatArray = NDArray[np.float64]
Profile = Callable[[FloatArray], FloatArray]


def bspline_curve(ctrl: np.ndarray, n: int = 400) -> np.ndarray:
    """Clamped B-spline (cubic, or lower order for few points) of a control polygon, sampled at n points.

    It passes through the end points; a point repeated k times (k = degree) is passed through too."""
    k = min(3, len(ctrl) - 1)
    inner = np.linspace(0.0, 1.0, len(ctrl) - k + 1)
    knots = np.concatenate([np.zeros(k), inner, np.ones(k)])
    return BSpline(knots, ctrl, k)(np.linspace(0.0, 1.0, n))


def bspline_profile(ctrl: np.ndarray) -> Profile:
    """A wireframe curve z(x) from a control polygon with increasing x."""
    c = bspline_curve(np.asarray(ctrl, dtype=float))
    return lambda x: np.interp(x, c[:, 0], c[:, 1])


def nose_blend(f0: float, radius: float) -> Profile:
    """sqrt(1 − (1 − x/x_n)²), x_n = f0²/R: a profile f0·blend(x) has tip curvature radius R."""
    xn = f0**2 / radius

    def blend(x: FloatArray) -> FloatArray:
        u = np.clip(np.asarray(x) / xn, 0.0, 1.0)
        return np.sqrt(1.0 - (1.0 - u) ** 2)

    return blend


@dataclass(frozen=True)
class Winglet:
    """Shear of the outer span: hinge half-span y_h [m], blend length [m], tan of the bent angle."""

    hinge: float
    blend: float
    tan_angle: float


@dataclass(frozen=True)
class BlendedBody:
    """Wireframe of a blended body (see the module docstring)."""

    length: float
    planform: Profile
    upper: Profile
    lower: Profile
    camber: Profile
    body_half_width: Profile
    wing_thickness_ratio: float | Profile
    upper_squareness: float
    lower_squareness: float
    edge_bluntness: float
    winglet: Winglet | None = None
    base: bool = False
    thin_lower: bool = True  # apply the wing-body thickness blend to the lower surface too


def _section_parameter(n_v: int, mix: float = 0.6) -> tuple[FloatArray, NDArray[np.bool_]]:
    """η around the section and an upper flag, symmetric so that t and π − t share η (the points merge
    into the trailing-edge seam)."""
    t = 2.0 * np.pi * np.arange(n_v) / n_v
    tri = (2.0 / np.pi) * np.arcsin(np.sin(t))  # triangle wave with the zeros and peaks of sin t
    return (1.0 - mix) * tri + mix * np.sin(t), np.cos(t) >= -1e-12


def surface_points(body: BlendedBody, x: FloatArray, n_v: int) -> FloatArray:
    """Surface points of the stations x, shape (len(x), n_v, 3)."""
    w, up, lo, zc = body.planform(x), body.upper(x), body.lower(x), body.camber(x)
    yf = np.minimum(body.body_half_width(x), w)
    eta, upper = _section_parameter(n_v)
    a = np.abs(eta)
    y = w[:, None] * eta[None, :]
    span_out = np.maximum(w - yf, 1e-12)
    u = np.clip((np.abs(y) - yf[:, None]) / span_out[:, None], 0.0, 1.0)
    ratio = body.wing_thickness_ratio
    ratio = np.clip(ratio(x), 0.0, 1.0)[:, None] if callable(ratio) else ratio  # <= 1 keeps T non-increasing
    t = ratio + (1.0 - ratio) * 0.5 * (1.0 + np.cos(np.pi * u))
    t_l = t if body.thin_lower else 1.0
    e_u = np.clip(1.0 - a**body.upper_squareness, 0.0, 1.0) ** body.edge_bluntness
    e_l = np.clip(1.0 - a**body.lower_squareness, 0.0, 1.0) ** body.edge_bluntness
    z = zc[:, None] + np.where(
        upper[None, :], up[:, None] * e_u[None, :] * t, -lo[:, None] * e_l[None, :] * t_l
    )
    wl = body.winglet
    if wl is not None and wl.tan_angle > 0.0:
        d = np.abs(y) - wl.hinge
        g = np.where(d <= 0.0, 0.0, np.where(d < wl.blend, d**2 / (2.0 * wl.blend), d - wl.blend / 2.0))
        z = z + wl.tan_angle * g
    return np.stack([np.broadcast_to(x[:, None], y.shape), y, z], axis=-1)


def blended_mesh(body: BlendedBody, panel_size: float, base_rings: int = 3) -> tuple[Mesh, NDArray[np.bool_]]:
    """Closed structured-quadrilateral mesh of ``body`` with about ``panel_size`` edges, and a mask of the
    base-cap panels. The around-section count follows the mean section perimeter, the along-body count
    the length (mildly clustered towards the nose)."""
    length = body.length
    probe = surface_points(body, np.linspace(0.0, length, 41), 240)
    loop = np.concatenate([probe, probe[:, :1]], axis=1)
    perim = np.linalg.norm(np.diff(loop, axis=1), axis=2).sum(axis=1).mean()
    n_v = max(16, 4 * math.ceil(perim / panel_size / 4.0))  # a multiple of 4 samples the edges (η = ±1)
    n_x = max(8, math.ceil(length / panel_size))
    x = length * np.linspace(0.0, 1.0, n_x + 1) ** 1.2
    pts = surface_points(body, x, n_v)
    rows = [pts]
    if body.base:
        # planar cap: the last section shrunk towards its centre (star-shaped sections never fold)
        centre = np.array([length, 0.0, float(body.camber(np.array([length]))[0])])
        for s in np.linspace(1.0, 0.0, base_rings + 1)[1:]:
            rows.append((centre + s * (pts[-1] - centre))[None])
    grid = np.concatenate(rows)
    panels = grid_panels(grid.shape[0], n_v, wrap_cols=True)
    is_base = np.zeros(panels.shape[0], dtype=bool)
    if body.base:
        is_base[n_x * n_v :] = True
    mesh = Mesh.from_panels(grid.reshape(-1, 3), panels).welded(1e-10)
    if mesh.volume < 0.0:
        mesh = mesh.flipped()
    return mesh, is_base


def mean_aerodynamic_chord(planform: Profile, length: float) -> tuple[float, float]:
    """(area, MAC) of a planform whose trailing edge is x = length: S = 2∫c dy, MAC = (2/S)∫c² dy."""
    x = np.linspace(0.0, length, 2001)
    w = np.maximum.accumulate(planform(x))
    y = np.linspace(0.0, w.max() * (1 - 1e-9), 801)
    c = length - np.interp(y, w, x)
    area = 2.0 * np.trapezoid(c, y)
    return float(area), float(2.0 / area * np.trapezoid(c**2, y))


def tagged(mesh: Mesh, tags: NDArray[np.object_], order: tuple[str, ...]) -> Mesh:
    """The mesh with one tag per panel, tag names in the given order (absent ones left out)."""
    present = set(tags.tolist())
    names = tuple(n for n in order if n in present)
    ids = np.array([names.index(t) for t in tags], dtype=np.intp)
    return Mesh(mesh.vertices, mesh.panels, ids, names, mesh.reference)


def edge_radius(body: BlendedBody, span_fraction: float = 0.5) -> float:
    """Radius of curvature of the section edge (η = ±1) [m] at the station where the planform half-width
    reaches ``span_fraction`` of its largest value, upper and lower surfaces averaged.

    Near the edge E(η) = (1 − |η|^p)^q ≈ (p (1 − |η|))^q; for a round edge (q = 1/2) the surface is the
    parabola z² = p h² (w − |y|) / w (h: the local thickness at the edge), of vertex radius p h² / (2 w).
    For q ≠ 1/2 the edge is not round and this is the radius of the round edge of the same section."""
    x = np.linspace(0.0, body.length, 801)
    w = body.planform(x)
    xs = np.array([x[np.argmax(w >= span_fraction * w.max())]])
    ws = float(body.planform(xs)[0])
    ratio = body.wing_thickness_ratio
    r = float(np.clip(ratio(xs), 0.0, 1.0)[0]) if callable(ratio) else float(ratio)
    h_u = float(body.upper(xs)[0]) * r
    h_l = float(body.lower(xs)[0]) * (r if body.thin_lower else 1.0)
    return (body.upper_squareness * h_u**2 + body.lower_squareness * h_l**2) / (4.0 * ws)
