"""The geometric primitives as vehicle families (``family = "sphere"``, ``"capsule"``, ...)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from reentry.errors import MeshError, ParameterError
from reentry.geometry import primitives as p
from reentry.geometry.families.base import Family, FamilyParameters, parameter


@dataclass(frozen=True)
class SphereParameters(FamilyParameters):
    radius_m: float = parameter(1.0, gt=0.0, le=1e3, doc="sphere radius [m]")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")


@dataclass(frozen=True)
class ConeParameters(FamilyParameters):
    length_m: float = parameter(1.0, gt=0.0, le=1e3, doc="cone length [m]")
    base_radius_m: float = parameter(0.5, gt=0.0, le=1e3, doc="base radius [m]")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")


@dataclass(frozen=True)
class SphereConeParameters(FamilyParameters):
    nose_radius_m: float = parameter(0.5, gt=0.0, le=1e3, doc="nose radius [m]")
    half_angle_deg: float = parameter(15.0, gt=0.0, lt=90.0, doc="cone half-angle [deg]")
    base_radius_m: float = parameter(1.0, gt=0.0, le=1e3, doc="base radius [m], > nose tangency radius")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")

    def check(self) -> None:
        tangency = self.nose_radius_m * math.cos(math.radians(self.half_angle_deg))
        if self.base_radius_m <= tangency:
            raise ParameterError(
                "base_radius_m", f"{self.base_radius_m} must exceed the nose tangency radius {tangency:.6g}"
            )


@dataclass(frozen=True)
class CylinderParameters(FamilyParameters):
    radius_m: float = parameter(0.5, gt=0.0, le=1e3, doc="radius [m]")
    length_m: float = parameter(2.0, gt=0.0, le=1e3, doc="length [m]")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")


@dataclass(frozen=True)
class OgiveParameters(FamilyParameters):
    length_m: float = parameter(3.0, gt=0.0, le=1e3, doc="ogive length [m]")
    base_radius_m: float = parameter(0.5, gt=0.0, le=1e3, doc="base radius [m]")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")

    def check(self) -> None:
        if self.length_m < self.base_radius_m:
            raise ParameterError(
                "length_m", f"a tangent ogive needs length_m {self.length_m} >= base_radius_m"
            )


@dataclass(frozen=True)
class EllipsoidParameters(FamilyParameters):
    semi_axis_x_m: float = parameter(3.0, gt=0.0, le=1e3, doc="semi-axis along x [m]")
    semi_axis_y_m: float = parameter(1.0, gt=0.0, le=1e3, doc="semi-axis along y [m]")
    semi_axis_z_m: float = parameter(1.0, gt=0.0, le=1e3, doc="semi-axis along z [m]")
    n_theta: int = parameter(32, ge=3, le=1024, doc="panels around the circumference")


@dataclass(frozen=True)
class FlatPlateParameters(FamilyParameters):
    length_m: float = parameter(1.0, gt=0.0, le=1e3, doc="chord length along x [m]")
    span_m: float = parameter(1.0, gt=0.0, le=1e3, doc="span along y [m]")
    thickness_m: float = parameter(0.02, gt=0.0, le=1e2, doc="thickness along z [m]")
    panel_size_m: float = parameter(0.1, gt=0.0, le=1e2, doc="target panel edge [m]")


@dataclass(frozen=True)
class WedgeParameters(FamilyParameters):
    length_m: float = parameter(1.0, gt=0.0, le=1e3, doc="length along x [m]")
    span_m: float = parameter(1.0, gt=0.0, le=1e3, doc="span along y [m]")
    half_angle_deg: float = parameter(10.0, gt=0.0, lt=60.0, doc="wedge half-angle [deg]")
    panel_size_m: float = parameter(0.1, gt=0.0, le=1e2, doc="target panel edge [m]")


@dataclass(frozen=True)
class CapsuleParameters(FamilyParameters):
    nose_radius_m: float = parameter(4.694, gt=0.0, le=1e3, doc="heat-shield spherical radius R_n [m]")
    max_radius_m: float = parameter(1.956, gt=0.0, le=1e3, doc="maximum radius R_m [m], <= R_n")
    shoulder_radius_m: float = parameter(0.196, gt=0.0, le=1e3, doc="shoulder torus radius r_s [m], < R_m")
    rear_length_m: float = parameter(2.662, gt=0.0, le=1e3, doc="conical afterbody axial length [m]")
    rear_angle_deg: float = parameter(33.0, gt=0.0, lt=90.0, doc="afterbody half-angle from the axis [deg]")
    n_theta: int = parameter(48, ge=3, le=1024, doc="panels around the circumference")

    def check(self) -> None:
        try:
            p.capsule_shape(
                self.nose_radius_m, self.max_radius_m, self.shoulder_radius_m, self.rear_length_m,
                math.radians(self.rear_angle_deg),
            )  # fmt: skip
        except MeshError as exc:  # the shape's rules name their parameter first
            raise ParameterError(str(exc).split()[0], str(exc)) from None


def _sharp(_q) -> tuple[None, None]:
    """A sharp nose (or a flat face): no radius of curvature to report."""
    return None, None


PRIMITIVE_FAMILIES = [
    Family(
        "sphere",
        SphereParameters,
        lambda q: p.sphere(q.radius_m, q.n_theta),
        "sphere",
        lambda q: (q.radius_m, None),
    ),
    Family(
        "cone", ConeParameters, lambda q: p.cone(q.length_m, q.base_radius_m, q.n_theta), "sharp cone", _sharp
    ),
    Family(
        "sphere_cone",
        SphereConeParameters,
        lambda q: p.sphere_cone(q.nose_radius_m, math.radians(q.half_angle_deg), q.base_radius_m, q.n_theta),
        "spherically blunted cone",
        lambda q: (q.nose_radius_m, None),
    ),
    Family(
        "cylinder",
        CylinderParameters,
        lambda q: p.cylinder(q.radius_m, q.length_m, q.n_theta),
        "cylinder",
        _sharp,
    ),
    Family(
        "ogive",
        OgiveParameters,
        lambda q: p.ogive(q.length_m, q.base_radius_m, q.n_theta),
        "tangent ogive",
        _sharp,
    ),
    Family(
        "ellipsoid",
        EllipsoidParameters,
        lambda q: p.ellipsoid((q.semi_axis_x_m, q.semi_axis_y_m, q.semi_axis_z_m), q.n_theta),
        "ellipsoid",
        # principal radii of curvature at the tip (a, 0, 0): b²/a and c²/a; their geometric mean b c / a
        lambda q: (q.semi_axis_y_m * q.semi_axis_z_m / q.semi_axis_x_m, None),
    ),
    Family(
        "flat_plate",
        FlatPlateParameters,
        lambda q: p.flat_plate(q.length_m, q.span_m, q.thickness_m, q.panel_size_m),
        "closed flat plate",
        _sharp,
    ),
    Family(
        "wedge",
        WedgeParameters,
        lambda q: p.wedge(q.length_m, q.span_m, math.radians(q.half_angle_deg), q.panel_size_m),
        "closed wedge",
        _sharp,
    ),
    Family(
        "capsule",
        CapsuleParameters,
        lambda q: p.capsule(
            q.nose_radius_m,
            q.max_radius_m,
            q.shoulder_radius_m,
            q.rear_length_m,
            math.radians(q.rear_angle_deg),
            q.n_theta,
        ),
        "Apollo-like capsule",
        lambda q: (q.nose_radius_m, None),
    ),
]
