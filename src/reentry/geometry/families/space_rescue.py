"""Space-rescue re-entry vehicle of seed 003 (§2, §5(a)): a flat-bottomed delta of aspect ratio 1.0 with
a blunt nose (R_n = 0.35 m baseline), blunted leading edges, a faired cabin of roughly semicircular
section on the upper surface, twin tip fins and a small base.

003 gives the shape in words and the body length through its mid-length station (x = 4.5 m, so 9 m);
the slab thickness, cabin and fin sizes here are this project's choices, stated as defaults. The delta's
leading edges run from a virtual apex with tan ε = AR / 4 (a sharp delta of aspect ratio AR); the nose
blend gives the tip a radius of curvature R_n in plan and side views. The lower surface is flat (a high
squareness exponent) with rounded edges of about half the slab thickness; the upper surface is the slab
outboard and the cabin fairing inboard, whose half-width equals its height above the slab. The body ends
in a flat base; the tip fins stand near the wing tips, their trailing edges at the base.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry.geometry.components import fin, union
from reentry.geometry.families.base import Family, FamilyParameters, parameter
from reentry.geometry.families.blended import (
    BlendedBody,
    blended_mesh,
    bspline_profile,
    edge_radius,
    mean_aerodynamic_chord,
    nose_blend,
    tagged,
)
from reentry.geometry.mesh import Mesh, Reference


@dataclass(frozen=True)
class SpaceRescueParameters(FamilyParameters):
    length_m: float = parameter(9.0, ge=4.0, le=20.0, doc="body length, nose to base [m] (003: 9 m)")
    aspect_ratio: float = parameter(1.0, ge=0.5, le=2.0, doc="delta aspect ratio (003: 1.0)")
    nose_radius_m: float = parameter(0.35, ge=0.1, le=1.0, doc="nose radius R_n [m] (003: 0.35 m)")
    slab_thickness_m: float = parameter(0.3, ge=0.06, le=1.0, doc="wing slab thickness [m]")
    lower_squareness: float = parameter(10.0, ge=4.0, le=30.0, doc="flatness exponent of the bottom")
    cabin_height_m: float = parameter(0.95, ge=0.3, le=2.5, doc="cabin fairing height above the slab [m]")
    cabin_peak_station: float = parameter(0.5, ge=0.2, le=0.8, doc="station of the cabin peak / length")
    base_height_ratio: float = parameter(0.55, ge=0.1, le=1.0, doc="cabin height at the base / peak")
    fin_height_m: float = parameter(1.3, ge=0.2, le=3.0, doc="tip-fin height [m]")
    fin_root_chord_m: float = parameter(2.2, ge=0.3, le=5.0, doc="tip-fin root chord [m]")
    fin_tip_chord_m: float = parameter(1.0, ge=0.1, le=5.0, doc="tip-fin tip chord [m]")
    fin_sweep_deg: float = parameter(45.0, ge=0.0, le=70.0, doc="tip-fin leading-edge sweep [deg]")
    fin_cant_deg: float = parameter(0.0, ge=-30.0, le=30.0, doc="tip-fin cant, positive outward [deg]")
    fin_thickness_ratio: float = parameter(0.08, ge=0.03, le=0.15, doc="tip-fin section (NACA 00tt)")
    moment_station: float = parameter(0.6, ge=0.3, le=0.8, doc="moment reference x / length")
    panel_size_m: float = parameter(0.12, ge=0.03, le=1.0, doc="target panel edge length [m]")
    fin_resolution: int = parameter(10, ge=4, le=48, doc="panels along a fin chord (per surface)")


def space_rescue_body(p: SpaceRescueParameters) -> BlendedBody:
    length, rn, half_t = p.length_m, p.nose_radius_m, p.slab_thickness_m / 2.0
    tan_e = p.aspect_ratio / 4.0
    w_b = nose_blend(rn, rn)

    def planform(x):
        return (rn + x * tan_e) * w_b(x)

    xm = p.cabin_peak_station * length
    top = half_t + p.cabin_height_m
    u0 = min(1.6 * rn, top)
    u_ctrl = np.array(
        [
            [0.0, u0],
            [0.5 * xm, 0.9 * top],
            [xm, top],
            [length, half_t + p.base_height_ratio * p.cabin_height_m],
        ]
    )
    u_s, u_b = bspline_profile(u_ctrl), nose_blend(u0, rn)
    l_b = nose_blend(half_t, rn)

    def upper(x):
        return np.maximum(u_s(x) * u_b(x), 0.0)

    return BlendedBody(
        length=length,
        planform=planform,
        upper=upper,
        lower=lambda x: half_t * l_b(x),
        camber=lambda x: np.zeros_like(x),
        body_half_width=lambda x: np.maximum(upper(x) - half_t, 0.0),
        wing_thickness_ratio=lambda x: half_t / np.maximum(upper(x), 1e-12),
        upper_squareness=2.0,
        lower_squareness=p.lower_squareness,
        edge_bluntness=0.5,
        base=True,
        thin_lower=False,
    )


def build_space_rescue(p: SpaceRescueParameters) -> Mesh:
    body = space_rescue_body(p)
    hull, is_base = blended_mesh(body, p.panel_size_m)
    c, n = hull.centroids, hull.normals
    tags = np.full(hull.n_panels, "upper", dtype=object)
    yf = body.body_half_width(c[:, 0])
    tags[(np.abs(c[:, 1]) < yf) & (n[:, 2] > -0.2)] = "cabin"
    tags[n[:, 2] < -0.5] = "lower"
    tags[c[:, 0] < 2.0 * p.nose_radius_m] = "nose"
    tags[is_base] = "base"
    hull = tagged(hull, tags, ("nose", "lower", "upper", "cabin", "base"))
    # tip fins: root along x ending just ahead of the base, inboard of the leading edge
    tan_e = p.aspect_ratio / 4.0
    x_le = p.length_m * 0.995 - p.fin_root_chord_m
    y_root = float(body.planform(np.array([x_le]))[0]) - 0.15 * p.fin_root_chord_m * tan_e
    cant = math.radians(p.fin_cant_deg)
    span_dir = np.array([0.0, math.sin(cant), math.cos(cant)])
    right = fin(
        [x_le, y_root, 0.0],
        [1.0, 0.0, 0.0],
        span_dir,
        p.fin_root_chord_m,
        p.fin_tip_chord_m,
        p.fin_height_m,
        math.radians(p.fin_sweep_deg),
        p.fin_thickness_ratio,
        root_extension=0.25 * p.slab_thickness_m,
        root_extension_direction=[0.0, 0.0, -1.0],
        n_chord=p.fin_resolution,
        n_span=max(3, p.fin_resolution // 2),
        tag="fin_right",
    )
    left = right.mirrored(1).retagged({"fin_right": "fin_left"})
    area, _ = mean_aerodynamic_chord(body.planform, p.length_m)
    ref = Reference(
        area,
        p.length_m,
        (p.moment_station * p.length_m, 0.0, 0.0),
        2.0 * float(body.planform(np.array([p.length_m]))[0]),
    )
    return union([hull, right, left], ref, symmetric=True)


def space_rescue_radii(p: SpaceRescueParameters) -> tuple[float, float]:
    """Nose radius R_n (the parameter) and the delta's leading-edge radius at mid semi-span [m]."""
    return p.nose_radius_m, edge_radius(space_rescue_body(p))


SPACE_RESCUE = Family(
    "space_rescue",
    SpaceRescueParameters,
    build_space_rescue,
    "space-rescue lifting body, flat-bottomed delta (seed 003)",
    space_rescue_radii,
)
