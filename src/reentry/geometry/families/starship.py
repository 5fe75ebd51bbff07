"""Starship-like vehicle of seed 002 (§3.1): a 9 m diameter, 51 m body with a 13 m nose "blending into a
cylinder", two actuated front fins, two actuated rear fins and a fixed dorsal fin, NACA 0010 sections.

The nose: 002 modelled it in OpenVSP from photographs and gives only its length. Its meridian here is
a blend of the tangent ogive (``nose_fullness`` 0, the slimmest reading: radius 3.47 m at 6.5 m from
the tip) and the half ellipse of the same length (1: 3.90 m there). The default 0.8 is the round value
that best meets 002 Fig. 6's two trims (CoM 27.5 m: 32.5° with fins 0/0, 70° with fins −90/−60;
least squares over k gives 0.79); it gives 32.1° and 70.2°, against 29.7° and 59.5° for the ogive.
Every other published trim (Figs. 7-8, §6.1) is an independent check, see
tests/validation/test_starship_3dof_trim.py.

Placement (002 §3.1, Fig. 2–3): the front fins' leading point is 2.6 m aft of the nose on the side of
the ogive; their root section is tangent to the body, at 22° about Z, and they span 3 m orthogonally to
it (root chord 3.5 m, tip 2.2 m, sweep 30°). The rear fins' leading point is 37.8 m aft, at 30° below the
XY plane (root 11.4 m, tip 3.7 m, span 6.2 m, sweep 64°); the dorsal fin is a rear fin on the top of the
body, kept vertical. Each actuated fin turns about the axis tangent to the body along its root chord
(the X axis for the rear fins); the control (dihedral) angle is negative up, positive down, 0° with
the fins parallel to the XY plane; front −90…90°, rear −60…120°. Fins are joined to the body by a
mesh union, so every deflection gives one closed surface. Reference: S_ref = π D²/4 (002 Table 1 rounds
it to 64 m²), l_ref = D, moment point 25 m aft of the nose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry.errors import ParameterError
from reentry.geometry.components import Assembly, fin
from reentry.geometry.families.base import Family, FamilyParameters, naca_leading_edge_radius, parameter
from reentry.geometry.mesh import Mesh, Reference
from reentry.geometry.primitives import ProfileSegment, _line, ogive_radius, revolve


@dataclass(frozen=True)
class StarshipParameters(FamilyParameters):
    body_length_m: float = parameter(51.0, ge=48.0, le=60.0, doc="body length, nose to base [m]")
    diameter_m: float = parameter(9.0, ge=7.0, le=11.0, doc="body diameter [m]")
    ogive_length_m: float = parameter(13.0, ge=9.0, le=18.0, doc="nose length, tip to the cylinder [m]")
    nose_fullness: float = parameter(
        0.8, ge=0.0, le=1.0, doc="nose meridian from the tangent ogive (0) to the half ellipse (1)"
    )
    front_fin_x_m: float = parameter(2.6, ge=1.5, le=5.0, doc="front fins' leading point aft of the nose [m]")
    front_root_chord_m: float = parameter(3.5, ge=2.5, le=5.0, doc="front fin root chord [m]")
    front_tip_chord_m: float = parameter(2.2, ge=1.2, le=3.5, doc="front fin tip chord [m]")
    front_span_m: float = parameter(3.0, ge=2.0, le=4.5, doc="front fin span [m]")
    front_sweep_deg: float = parameter(30.0, ge=10.0, le=45.0, doc="front fin leading-edge sweep [deg]")
    front_root_angle_deg: float = parameter(
        22.0, ge=10.0, le=30.0, doc="front root chord angle about Z [deg]"
    )
    rear_fin_x_m: float = parameter(
        37.8, ge=34.0, le=39.0, doc="rear fins' leading point aft of the nose [m]"
    )
    rear_fin_azimuth_deg: float = parameter(
        30.0, ge=20.0, le=40.0, doc="rear fin root below the XY plane [deg]"
    )
    rear_root_chord_m: float = parameter(11.4, ge=9.0, le=12.0, doc="rear fin root chord [m]")
    rear_tip_chord_m: float = parameter(3.7, ge=2.5, le=5.0, doc="rear fin tip chord [m]")
    rear_span_m: float = parameter(6.2, ge=4.5, le=8.0, doc="rear fin span [m]")
    rear_sweep_deg: float = parameter(64.0, ge=50.0, le=70.0, doc="rear fin leading-edge sweep [deg]")
    fin_thickness_ratio: float = parameter(0.10, ge=0.04, le=0.2, doc="fin section thickness (NACA 00tt)")
    front_fin_deg: float = parameter(0.0, ge=-90.0, le=90.0, doc="front fin control angle, negative up [deg]")
    rear_fin_deg: float = parameter(0.0, ge=-60.0, le=120.0, doc="rear fin control angle, negative up [deg]")
    dorsal_fin: bool = parameter(True, doc="include the fixed dorsal (vertical) fin")
    moment_reference_x_m: float = parameter(25.0, ge=20.0, le=32.0, doc="moment reference aft of nose [m]")
    n_theta: int = parameter(76, ge=16, le=512, doc="panels around the body")
    fin_resolution: int = parameter(16, ge=4, le=64, doc="panels along a fin chord (per surface)")

    def check(self) -> None:
        if self.ogive_length_m < self.diameter_m / 2.0:
            raise ParameterError(
                "ogive_length_m", f"{self.ogive_length_m} must be at least the radius (tangent ogive)"
            )
        if self.ogive_length_m >= self.body_length_m:
            raise ParameterError(
                "ogive_length_m", f"{self.ogive_length_m} must be shorter than body_length_m"
            )
        end = self.rear_fin_x_m + self.rear_root_chord_m
        if end > self.body_length_m:
            raise ParameterError(
                "rear_root_chord_m",
                f"rear_fin_x_m + rear_root_chord_m = {end:g} m runs past the base at body_length_m "
                f"{self.body_length_m:g} m",
            )
        front_end = self.front_fin_x_m + self.front_root_chord_m
        if front_end >= self.rear_fin_x_m:
            raise ParameterError(
                "front_root_chord_m",
                f"front fins (ending at {front_end:g} m) overlap the rear fins at rear_fin_x_m",
            )


def _nose_profile(p: StarshipParameters, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nose radius r(x) and slope dr/dx for 0 <= x <= L: ``nose_fullness`` k blends the tangent ogive
    and the half ellipse of the same length and base radius, r = (1 - k) r_ogive + k r_ellipse. Both are
    tangent to the cylinder at x = L, so the blend is too; for k > 0 the tip is blunt (slope infinite at
    x = 0, nose radius k² R² / L)."""
    r, length, k = p.diameter_m / 2.0, p.ogive_length_m, p.nose_fullness
    x = np.asarray(x, dtype=float)
    d = length - x
    rho = (r**2 + length**2) / (2.0 * r)
    r_og = ogive_radius(x, length, r)
    s_og = d / np.sqrt(rho**2 - d**2)
    root = np.sqrt(np.maximum(1.0 - (d / length) ** 2, 0.0))
    r_el = r * root
    with np.errstate(divide="ignore"):
        s_el = np.where(root > 0.0, r * d / (length**2 * np.maximum(root, 1e-300)), np.inf)
    if k == 0.0:
        return r_og, s_og
    return (1.0 - k) * r_og + k * r_el, (1.0 - k) * s_og + k * s_el


def _body_radius(p: StarshipParameters, x: float) -> tuple[float, float]:
    """Body radius and its slope dr/dx at station x."""
    if x >= p.ogive_length_m:
        return p.diameter_m / 2.0, 0.0
    r, slope = _nose_profile(p, np.array([x]))
    return float(r[0]), float(slope[0])


def _body(p: StarshipParameters) -> Mesh:
    r = p.diameter_m / 2.0
    h = 2.0 * math.pi * r / p.n_theta
    n_og = max(4, math.ceil(math.hypot(p.ogive_length_m, r) / h))
    t = np.linspace(0.0, 1.0, n_og + 1)
    x = p.ogive_length_m * (1.0 - np.cos(0.5 * np.pi * t)) ** 0.8 / (1.0 - np.cos(0.5 * np.pi)) ** 0.8
    x[-1] = p.ogive_length_m
    nose = ProfileSegment(x, _nose_profile(p, x)[0], "nose")
    n_cyl = max(2, math.ceil((p.body_length_m - p.ogive_length_m) / (2.0 * h)))
    segs = [
        nose,
        _line(p.ogive_length_m, r, p.body_length_m, r, n_cyl, "body"),
        _line(p.body_length_m, r, p.body_length_m, 0.0, max(2, math.ceil(r / (4.0 * h))), "base"),
    ]
    return revolve(segs, p.n_theta)


def _deflected(s0: np.ndarray, c: np.ndarray, angle_deg: float) -> np.ndarray:
    """Span direction turned about the hinge (chord) axis; negative angles turn it up (002 convention)."""
    up = np.cross(c, s0)
    a = math.radians(angle_deg)
    return math.cos(a) * s0 - math.sin(a) * up


#: Which fins each control moves (the groups of :func:`starship_assembly`).
STARSHIP_CONTROLS = {"front_fin_deg": "front_fins", "rear_fin_deg": "rear_fins"}


def build_starship(p: StarshipParameters) -> Mesh:
    return starship_assembly(p).mesh()


def starship_assembly(p: StarshipParameters) -> Assembly:
    """Body and dorsal fin (fixed), front fins and rear fins (moved by their controls), in union order."""
    r = p.diameter_m / 2.0
    nc, ns = p.fin_resolution, max(3, p.fin_resolution // 2)
    # front fins: root LE on the side of the ogive (azimuth 0), root chord at 22° about Z
    xf = p.front_fin_x_m
    rf, slope = _body_radius(p, xf)
    g = math.radians(p.front_root_angle_deg)
    c_f = np.array([math.cos(g), math.sin(g), 0.0])
    s0_f = np.array([-math.sin(g), math.cos(g), 0.0])
    inward_f = -np.array([-slope, 1.0, 0.0]) / math.hypot(slope, 1.0)
    front = fin(
        [xf, rf, 0.0],
        c_f,
        _deflected(s0_f, c_f, p.front_fin_deg),
        p.front_root_chord_m,
        p.front_tip_chord_m,
        p.front_span_m,
        math.radians(p.front_sweep_deg),
        p.fin_thickness_ratio,
        root_extension=0.35 * rf,
        root_extension_direction=inward_f,
        n_chord=nc,
        n_span=ns,
        tag="fin_front_right",
    )
    # rear fins: root LE on the cylinder, 30° below the XY plane, hinge along X
    az = math.radians(p.rear_fin_azimuth_deg)
    root_r = np.array([p.rear_fin_x_m, r * math.cos(az), -r * math.sin(az)])
    c_r = np.array([1.0, 0.0, 0.0])
    s0_r = np.array([0.0, 1.0, 0.0])
    inward_r = -np.array([0.0, math.cos(az), -math.sin(az)])
    rear = fin(
        root_r,
        c_r,
        _deflected(s0_r, c_r, p.rear_fin_deg),
        p.rear_root_chord_m,
        p.rear_tip_chord_m,
        p.rear_span_m,
        math.radians(p.rear_sweep_deg),
        p.fin_thickness_ratio,
        root_extension=0.3 * r,
        root_extension_direction=inward_r,
        n_chord=nc,
        n_span=ns,
        tag="fin_rear_right",
    )
    parts = [
        (None, _body(p)),
        ("front_fins", front),
        ("front_fins", front.mirrored(1).retagged({"fin_front_right": "fin_front_left"})),
        ("rear_fins", rear),
        ("rear_fins", rear.mirrored(1).retagged({"fin_rear_right": "fin_rear_left"})),
    ]
    if p.dorsal_fin:
        parts.append(
            (
                None,
                fin(
                    [p.rear_fin_x_m, 0.0, r],
                    c_r,
                    [0.0, 0.0, 1.0],
                    p.rear_root_chord_m,
                    p.rear_tip_chord_m,
                    p.rear_span_m,
                    math.radians(p.rear_sweep_deg),
                    p.fin_thickness_ratio,
                    root_extension=0.3 * r,
                    root_extension_direction=[0.0, 0.0, -1.0],
                    n_chord=nc,
                    n_span=ns,
                    tag="fin_dorsal",
                ),
            )
        )
    ref = Reference(math.pi * r**2, p.diameter_m, (p.moment_reference_x_m, 0.0, 0.0), p.diameter_m)
    return Assembly(tuple(parts), ref, symmetric=True)


def starship_radii(p: StarshipParameters) -> tuple[float | None, float]:
    """The nose radius k² R² / L of the blended nose (None for the sharp tangent ogive, k = 0); the
    front fins' leading-edge radius at their mean chord [m]."""
    chord = 0.5 * (p.front_root_chord_m + p.front_tip_chord_m)
    r = p.diameter_m / 2.0
    nose = p.nose_fullness**2 * r**2 / p.ogive_length_m if p.nose_fullness > 0.0 else None
    return nose, naca_leading_edge_radius(p.fin_thickness_ratio, chord)


STARSHIP = Family(
    "starship",
    StarshipParameters,
    build_starship,
    "Starship-like vehicle with actuated fins (seed 002)",
    starship_radii,
    starship_assembly,
    STARSHIP_CONTROLS,
)
