"""Two-stage launcher with four stabilizer fins, seed 004 (Table 1, Fig. 2, Tables 4–5).

Body from the nose aft: tangent-ogive nose on the upper stage (1.3 m × 5.4 m, Table 1), conical
interstage, first-stage motor section (2.5 m × 6 m, Table 1), flat base. The nose and interstage lengths
are not given in 004 and are parameters here. Four fins at the aft end of the first stage, trailing edge
at the base and unswept: root chord C_r, wetted semi-span Span_wet (from the body surface) and
leading-edge sweep Λ are 004's design variables, so the tip chord is C_r − Span_wet tan Λ (004 Table 4
requires Span_wet tan Λ / C_r ≤ 1; here at least 10 % of C_r is kept). Defaults: case 4 of Table 5
(C_r 1.254 m, Span_wet 0.537 m, Λ 13.6°). Reference: S_ref = π D1²/4, l_ref = D1 (first-stage
diameter), moment point at the nose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry.errors import ParameterError
from reentry.geometry.components import fin, union
from reentry.geometry.families.base import Family, FamilyParameters, naca_leading_edge_radius, parameter
from reentry.geometry.mesh import Mesh, Reference
from reentry.geometry.primitives import ProfileSegment, _line, ogive_radius, revolve


@dataclass(frozen=True)
class LauncherParameters(FamilyParameters):
    first_stage_length_m: float = parameter(6.0, ge=4.0, le=10.0, doc="first-stage motor length [m]")
    first_stage_diameter_m: float = parameter(2.5, ge=1.5, le=3.5, doc="first-stage diameter D1 [m]")
    upper_stage_length_m: float = parameter(5.4, ge=3.0, le=8.0, doc="upper-stage length [m]")
    upper_stage_diameter_m: float = parameter(1.3, ge=0.8, le=2.0, doc="upper-stage diameter [m], <= D1")
    nose_length_m: float = parameter(2.6, ge=1.5, le=4.0, doc="ogive nose length [m]")
    interstage_length_m: float = parameter(1.2, ge=0.5, le=2.0, doc="conical interstage length [m]")
    fin_root_chord_m: float = parameter(1.254, ge=0.2, le=3.0, doc="fin root chord C_r [m] (004: 0.2..3)")
    fin_span_m: float = parameter(0.537, ge=0.1, le=1.2, doc="fin wetted semi-span Span_wet [m]")
    fin_sweep_deg: float = parameter(13.6, ge=0.0, le=45.0, doc="fin leading-edge sweep Λ [deg]")
    fin_thickness_ratio: float = parameter(0.06, ge=0.02, le=0.15, doc="fin section thickness (NACA 00tt)")
    fin_roll_deg: float = parameter(0.0, ge=0.0, le=90.0, doc="roll of the first fin from +y [deg] (45: X)")
    fin_count: int = parameter(4, ge=0, le=8, doc="number of fins, equally spaced")
    n_theta: int = parameter(64, ge=16, le=512, doc="panels around the body")
    fin_resolution: int = parameter(10, ge=4, le=64, doc="panels along a fin chord (per surface)")

    def check(self) -> None:
        if self.upper_stage_diameter_m > self.first_stage_diameter_m:
            raise ParameterError(
                "upper_stage_diameter_m",
                f"{self.upper_stage_diameter_m} exceeds first_stage_diameter_m {self.first_stage_diameter_m}",
            )
        if self.nose_length_m < self.upper_stage_diameter_m / 2.0:
            raise ParameterError(
                "nose_length_m", f"{self.nose_length_m} must be at least the upper-stage radius (ogive)"
            )
        if self.fin_root_chord_m > self.first_stage_length_m:
            raise ParameterError(
                "fin_root_chord_m", f"{self.fin_root_chord_m} is longer than first_stage_length_m"
            )
        run = self.fin_span_m * math.tan(math.radians(self.fin_sweep_deg))
        if self.fin_root_chord_m - run < 0.1 * self.fin_root_chord_m:
            raise ParameterError(
                "fin_span_m",
                f"fin_span_m x tan(fin_sweep_deg) = {run:.3g} m leaves a tip chord under 10 % of "
                f"fin_root_chord_m {self.fin_root_chord_m} (004 Table 4)",
            )


def build_launcher(p: LauncherParameters) -> Mesh:
    r1, r2 = p.first_stage_diameter_m / 2.0, p.upper_stage_diameter_m / 2.0
    h = 2.0 * math.pi * r1 / p.n_theta
    xs = [0.0, p.nose_length_m]
    xs.append(xs[-1] + p.upper_stage_length_m)
    xs.append(xs[-1] + p.interstage_length_m)
    xs.append(xs[-1] + p.first_stage_length_m)
    n_nose = max(4, math.ceil(math.hypot(p.nose_length_m, r2) / h))
    t = np.linspace(0.0, 1.0, n_nose + 1)
    xn = p.nose_length_m * t**1.5
    segs = [
        ProfileSegment(xn, ogive_radius(xn, p.nose_length_m, r2), "nose"),
        _line(xs[1], r2, xs[2], r2, max(2, math.ceil(p.upper_stage_length_m / (2 * h))), "upper_stage"),
        _line(
            xs[2],
            r2,
            xs[3],
            r1,
            max(2, math.ceil(math.hypot(p.interstage_length_m, r1 - r2) / h)),
            "interstage",
        ),
        _line(xs[3], r1, xs[4], r1, max(2, math.ceil(p.first_stage_length_m / h)), "first_stage"),
        _line(xs[4], r1, xs[4], 0.0, max(2, math.ceil(r1 / (3 * h))), "base"),
    ]
    parts = [revolve(segs, p.n_theta)]
    tip = p.fin_root_chord_m - p.fin_span_m * math.tan(math.radians(p.fin_sweep_deg))
    x_le = xs[4] - p.fin_root_chord_m
    for k in range(p.fin_count):
        a = math.radians(p.fin_roll_deg) + 2.0 * math.pi * k / p.fin_count
        radial = np.array([0.0, math.cos(a), math.sin(a)])
        parts.append(
            fin(
                [x_le, 0.0, 0.0] + r1 * radial,
                [1.0, 0.0, 0.0],
                radial,
                p.fin_root_chord_m,
                tip,
                p.fin_span_m,
                math.radians(p.fin_sweep_deg),
                p.fin_thickness_ratio,
                root_extension=0.25 * r1,
                n_chord=p.fin_resolution,
                n_span=max(3, p.fin_resolution // 2),
                tag=f"fin_{k + 1}",
            )
        )
    ref = Reference(math.pi * r1**2, p.first_stage_diameter_m, (0.0, 0.0, 0.0))
    if len(parts) == 1:
        return parts[0].with_reference(ref)
    # mirror image (y -> -y) of the fin at roll angle a is at pi - a: symmetric when that is a fin too
    angles = [math.radians(p.fin_roll_deg) + 2.0 * math.pi * k / p.fin_count for k in range(p.fin_count)]
    mapping = _mirror_fins(angles, math.pi)
    # and its image z -> -z is at -a: a cruciform (or X) is symmetric about z = 0 too
    z_mapping = _mirror_fins(angles, 0.0)
    return union(
        parts,
        ref,
        symmetric=len(mapping) == p.fin_count,
        mirror_tags=mapping,
        z_mirror_tags=z_mapping if len(z_mapping) == p.fin_count else None,
    )


def _mirror_fins(angles: list[float], plane: float) -> dict[str, str]:
    """Fin tags paired by the mirror that maps roll angle a to ``plane`` − a (π: y → −y, 0: z → −z)."""
    mapping = {}
    for k, a in enumerate(angles):
        for j, b in enumerate(angles):
            if abs(math.remainder(plane - a - b, 2.0 * math.pi)) < 1e-9:
                mapping[f"fin_{k + 1}"] = f"fin_{j + 1}"
    return mapping


def launcher_radii(p: LauncherParameters) -> tuple[None, float | None]:
    """The ogive nose is sharp (no nose radius); the fins' leading-edge radius at their mean chord [m]
    (``None`` without fins)."""
    if p.fin_count == 0:
        return None, None
    tip = p.fin_root_chord_m - p.fin_span_m * math.tan(math.radians(p.fin_sweep_deg))
    return None, naca_leading_edge_radius(p.fin_thickness_ratio, 0.5 * (p.fin_root_chord_m + tip))


LAUNCHER = Family(
    "launcher",
    LauncherParameters,
    build_launcher,
    "two-stage launcher with stabilizer fins (seed 004)",
    launcher_radii,
)
