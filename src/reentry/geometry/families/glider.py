"""Re-entry glider of seed 000: a monolithic blended wing-body, one closed surface homeomorphic to a
sphere, as a structured quadrilateral mesh.

Construction (000 §3.2: a wireframe of cubic B-spline curves sampled into a structured grid of flat
quadrilaterals). Three wireframe curves along x are clamped cubic B-splines through control polygons
set by the parameters: the planform half-width w(x) (blunt nose, strake of sweep Λ1 up to the
fore-overhang station, wing leading edge of sweep Λ2 up to the tip, constant tip to the trailing edge:
a double delta), the upper height U(x) and the lower depth D(x) of the centre line (flat bottom, closed
sharp trailing edge). All three are multiplied by a nose blend sqrt(1 - (1 - x/x_n)^2) whose length x_n
makes the tip's radius of curvature equal to the nose radius in plan and side views. A cross-section at
x is z = z_c(x) + U(x) E_u(η) T(η) above and z_c(x) - D(x) E_l(η) T(η) below, η = y / w(x), with
E(η) = (1 - |η|^p)^q (squareness p, edge bluntness q) and T(η) a wing–body thickness blend (thick within
the body fraction, thin outboard). The outer part of the span is sheared up into a winglet at the bent
angle (a shear never folds the surface). The nose collapses to one vertex and the trailing edge to a
seam, so the surface stays one closed sheet for every parameter set.

Frame: x aft from the nose, y starboard, z up; z = 0 is the waterline.
Defaults approximate configuration (B) of 000 (§4, Table 3): length 9.252 m, height 1.5 m, span 8.6 m,
nose radius 0.469 m, bent angle 40°, S_ref 44.6 m², l_ref 6.22 m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry.errors import MeshError, ParameterError
from reentry.geometry.families.base import Family, FamilyParameters, parameter
from reentry.geometry.families.blended import (
    BlendedBody,
    Winglet,
    blended_mesh,
    bspline_profile,
    edge_radius,
    mean_aerodynamic_chord,
    nose_blend,
    tagged,
)
from reentry.geometry.mesh import Mesh, Reference


@dataclass(frozen=True)
class GliderParameters(FamilyParameters):
    """24 continuous parameters with bounds, plus the panel size."""

    length_m: float = parameter(9.252, ge=7.0, le=12.0, doc="total length l [m]")
    span_m: float = parameter(8.6, ge=5.0, le=11.0, doc="wing span w_s, tip to tip [m]")
    height_m: float = parameter(1.5, ge=1.0, le=2.5, doc="body height on the centre line [m]")
    nose_radius_m: float = parameter(0.469, ge=0.2, le=0.65, doc="nose radius R_N [m], <= height/2")
    nose_blend: float = parameter(1.6, ge=1.05, le=3.0, doc="nose blend: far-field width at the tip / R_N")
    fore_overhang_ratio: float = parameter(0.38, ge=0.2, le=0.5, doc="strake end (fore-overhang) / length")
    strake_sweep_deg: float = parameter(82.0, ge=72.0, le=86.0, doc="strake leading-edge sweep Λ1 [deg]")
    wing_sweep_deg: float = parameter(50.0, ge=35.0, le=62.0, doc="wing leading-edge sweep Λ2 [deg]")
    min_tip_chord_ratio: float = parameter(0.04, ge=0.02, le=0.2, doc="smallest allowed tip chord / length")
    lower_fraction: float = parameter(0.28, ge=0.1, le=0.6, doc="part of the height below the waterline")
    max_height_station: float = parameter(0.58, ge=0.3, le=0.8, doc="station of the maximum height / length")
    tail_height_ratio: float = parameter(0.75, ge=0.2, le=1.0, doc="height at 90 % length / maximum height")
    flat_bottom_start: float = parameter(0.25, ge=0.1, le=0.5, doc="start of the full-depth bottom / length")
    body_width_fraction: float = parameter(0.36, ge=0.12, le=0.8, doc="thick-body fraction of the half-width")
    wing_thickness_ratio: float = parameter(0.18, ge=0.04, le=0.9, doc="outboard thickness / body thickness")
    upper_squareness: float = parameter(2.0, ge=1.2, le=6.0, doc="exponent p of the upper section")
    lower_squareness: float = parameter(5.0, ge=1.2, le=12.0, doc="exponent p of the lower section (flat)")
    edge_bluntness: float = parameter(0.5, ge=0.3, le=0.9, doc="exponent q of the edge (0.5: round)")
    camber_ratio: float = parameter(0.0, ge=-0.04, le=0.04, doc="longitudinal camber / length")
    winglet_span_ratio: float = parameter(0.2, ge=0.0, le=0.35, doc="winglet part of the half-span")
    winglet_bent_deg: float = parameter(40.0, ge=0.0, le=70.0, doc="winglet bent angle θ_w [deg]")
    winglet_blend_ratio: float = parameter(0.3, ge=0.05, le=1.0, doc="bend transition / winglet span")
    moment_station: float = parameter(0.55, ge=0.2, le=0.8, doc="moment reference x / length (000: 55 %)")
    nose_tag_radii: float = parameter(2.0, ge=0.5, le=6.0, doc="nose panel group: x < this many R_N")
    panel_size_m: float = parameter(0.12, ge=0.02, le=1.0, doc="target panel edge length [m]")

    def check(self) -> None:
        if self.nose_radius_m > 0.5 * self.height_m:
            raise ParameterError(
                "nose_radius_m", f"{self.nose_radius_m} must not exceed half of height_m {self.height_m}"
            )
        _planform_polygon(self)  # raises naming the parameter when the planform cannot close


def _planform_polygon(p: GliderParameters) -> np.ndarray:
    """Control polygon (x, w) of the planform half-width."""
    length, s = p.length_m, p.span_m / 2.0
    w0 = min(p.nose_blend * p.nose_radius_m, 0.5 * s)
    xk = p.fore_overhang_ratio * length
    wk = w0 + xk / math.tan(math.radians(p.strake_sweep_deg))
    if wk >= 0.9 * s:
        raise ParameterError(
            "span_m",
            f"{p.span_m} is too small: the strake already reaches {2 * wk:.3g} m at the fore-overhang "
            "station (reduce fore_overhang_ratio or raise strake_sweep_deg)",
        )
    x_tip = xk + (s - wk) * math.tan(math.radians(p.wing_sweep_deg))
    if x_tip > length * (1.0 - p.min_tip_chord_ratio):
        raise ParameterError(
            "wing_sweep_deg",
            f"{p.wing_sweep_deg} is too large for span_m {p.span_m} and "
            f"length_m {p.length_m}: "
            f"the leading edge reaches the tip at x = {x_tip:.3g} m, beyond the trailing edge minus the "
            "minimum tip chord",
        )
    # the kink point twice (a rounded double-delta corner) and the tip point three times (the clamped cubic
    # B-spline passes through it, so the tip chord is straight)
    return np.array([[0.0, w0], [xk, wk], [xk, wk], [x_tip, s], [x_tip, s], [x_tip, s], [length, s]])


def glider_body(p: GliderParameters) -> BlendedBody:
    """The glider's wireframe: B-spline planform and centre-line profiles, nose blend, winglet shear."""
    length = p.length_m
    hu = (1.0 - p.lower_fraction) * p.height_m
    hl = p.lower_fraction * p.height_m
    xm = p.max_height_station * length
    tail = p.tail_height_ratio
    w_ctrl = _planform_polygon(p)
    u0 = min(p.nose_blend * p.nose_radius_m, 0.8 * hu)
    u_ctrl = np.array(
        [
            [0.0, u0],
            [0.4 * xm, 0.95 * hu],
            [xm, hu],
            [0.5 * (xm + 0.9 * length), 0.5 * (1 + tail) * hu],
            [0.9 * length, tail * hu],
            [length, 0.0],
        ]
    )
    l0 = min(p.nose_blend * p.nose_radius_m, 0.8 * hl)
    xf = p.flat_bottom_start * length
    l_ctrl = np.array([[0.0, l0], [0.5 * xf, 0.95 * hl], [xf, hl], [0.9 * length, hl], [length, 0.0]])
    w_s, u_s, l_s = bspline_profile(w_ctrl), bspline_profile(u_ctrl), bspline_profile(l_ctrl)
    w_b = nose_blend(w_ctrl[0, 1], p.nose_radius_m)
    u_b, l_b = nose_blend(u0, p.nose_radius_m), nose_blend(l0, p.nose_radius_m)

    def planform(x):
        return w_s(x) * w_b(x)

    winglet = None
    if p.winglet_span_ratio > 0.0 and p.winglet_bent_deg > 0.0:
        span = p.winglet_span_ratio * p.span_m / 2.0
        winglet = Winglet(
            p.span_m / 2.0 - span, p.winglet_blend_ratio * span, math.tan(math.radians(p.winglet_bent_deg))
        )
    return BlendedBody(
        length=length,
        planform=planform,
        upper=lambda x: u_s(x) * u_b(x),
        lower=lambda x: l_s(x) * l_b(x),
        camber=lambda x: 4.0 * p.camber_ratio * length * (x / length) * (1.0 - x / length),
        body_half_width=lambda x: p.body_width_fraction * planform(x),
        wing_thickness_ratio=p.wing_thickness_ratio,
        upper_squareness=p.upper_squareness,
        lower_squareness=p.lower_squareness,
        edge_bluntness=p.edge_bluntness,
        winglet=winglet,
    )


def build_glider(p: GliderParameters) -> Mesh:
    body = glider_body(p)
    mesh, _ = blended_mesh(body, p.panel_size_m)
    c = mesh.centroids
    tags = np.full(mesh.n_panels, "wing_body", dtype=object)
    if body.winglet is not None:
        tags[np.abs(c[:, 1]) > body.winglet.hinge] = "winglet"
    tags[c[:, 0] < p.nose_tag_radii * p.nose_radius_m] = "nose"
    out = tagged(mesh, tags, ("nose", "wing_body", "winglet"))
    _, mac = mean_aerodynamic_chord(body.planform, p.length_m)
    ref = Reference(out.planform_area, mac, (p.moment_station * p.length_m, 0.0, 0.0), p.span_m)
    if not out.is_closed:
        raise MeshError("glider surface did not close (report this parameter set)")
    return out.with_reference(ref)


def glider_radii(p: GliderParameters) -> tuple[float, float]:
    """Nose radius R_N (the parameter) and the wing's edge radius at mid semi-span [m]."""
    return p.nose_radius_m, edge_radius(glider_body(p))


GLIDER = Family(
    "glider", GliderParameters, build_glider, "re-entry glider, blended wing-body (seed 000)", glider_radii
)
