"""Primitive areas and volumes converge to their closed-form values under refinement."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from reentry.geometry.mesh import MeshError
from reentry.geometry.primitives import (
    capsule,
    capsule_shape,
    cone,
    cylinder,
    ellipsoid,
    flat_plate,
    ogive,
    ogive_radius,
    sphere,
    sphere_cone,
    wedge,
)

RESOLUTIONS = (12, 24, 48, 96)


def _sphere_cone_exact(rn, th_deg, rb):
    th = math.radians(th_deg)
    h = rn * (1 - math.sin(th))
    rt = rn * math.cos(th)
    lc = (rb - rt) / math.tan(th)
    area = 2 * math.pi * rn * h + math.pi * (rt + rb) * math.hypot(lc, rb - rt) + math.pi * rb**2
    vol = math.pi * h**2 * (3 * rn - h) / 3 + math.pi * lc * (rt**2 + rt * rb + rb**2) / 3
    return area, vol


def _ogive_exact(length, radius):
    rho = (radius**2 + length**2) / (2 * radius)
    dr = lambda x: (length - x) / math.sqrt(rho**2 - (length - x) ** 2)  # noqa: E731
    area = (
        2
        * math.pi
        * quad(lambda x: ogive_radius(x, length, radius) * math.sqrt(1 + dr(x) ** 2), 0, length)[0]
    )
    vol = math.pi * quad(lambda x: ogive_radius(x, length, radius) ** 2, 0, length)[0]
    return area + math.pi * radius**2, vol


def _capsule_exact(rn, rm, rs, lr, th_deg):
    s = capsule_shape(rn, rm, rs, lr, math.radians(th_deg))
    phi, th = s.sphere_angle, math.radians(th_deg)
    _, rc = s.torus_center
    (_, r0), (_, r1) = s.rear_start, s.rear_end
    h = rn * (1 - math.cos(phi))
    a_cap, v_cap = 2 * math.pi * rn * h, math.pi * h**2 * (3 * rn - h) / 3
    p0, p1 = phi, math.pi / 2 + th
    a_tor = 2 * math.pi * rs * (rc * (p1 - p0) - rs * (math.cos(p1) - math.cos(p0)))  # Pappus
    v_tor = math.pi * quad(lambda p: (rc + rs * math.sin(p)) ** 2 * rs * math.sin(p), p0, p1)[0]
    a_fr = math.pi * (r0 + r1) * math.hypot(lr, r0 - r1)
    v_fr = math.pi * lr * (r0**2 + r0 * r1 + r1**2) / 3
    return a_cap + a_tor + a_fr + math.pi * r1**2, v_cap + v_tor + v_fr


def _spheroid_area(a, b):
    e = math.sqrt(1 - b**2 / a**2)
    return 2 * math.pi * b**2 * (1 + a / (b * e) * math.asin(e))


CASES = {
    "sphere": (lambda n: sphere(1.3, n), (4 * math.pi * 1.3**2, 4 / 3 * math.pi * 1.3**3)),
    "cone": (
        lambda n: cone(2.0, 0.6, n),
        (math.pi * 0.6 * (0.6 + math.hypot(2.0, 0.6)), math.pi * 0.36 * 2 / 3),
    ),
    "cylinder": (lambda n: cylinder(0.5, 3.0, n), (2 * math.pi * 0.5 * 3.5, math.pi * 0.25 * 3.0)),
    "sphere_cone": (
        lambda n: sphere_cone(0.4, math.radians(12.0), 1.0, n),
        _sphere_cone_exact(0.4, 12.0, 1.0),
    ),
    "ogive": (lambda n: ogive(3.0, 0.5, n), _ogive_exact(3.0, 0.5)),
    "ellipsoid": (lambda n: ellipsoid((3.0, 1.0, 1.0), n), (_spheroid_area(3.0, 1.0), 4 / 3 * math.pi * 3.0)),
    "capsule": (lambda n: capsule(n_theta=n), _capsule_exact(4.694, 1.956, 0.196, 2.662, 33.0)),
}


@pytest.mark.parametrize("name", CASES)
def test_area_and_volume_converge_to_closed_form(name):
    build, (area, vol) = CASES[name]
    errors = []
    for n in RESOLUTIONS:
        m = build(n)
        assert m.is_closed and m.is_consistently_oriented and m.volume > 0
        errors.append((abs(m.wetted_area / area - 1), abs(m.volume / vol - 1)))
    ea, ev = np.array(errors).T
    assert np.all(np.diff(ea) < 0) and np.all(np.diff(ev) < 0), errors
    # second-order convergence: doubling the resolution cuts the error about four times
    assert ea[-2] / ea[-1] > 3.0 and ev[-2] / ev[-1] > 3.0
    assert ea[-1] < 2e-3 and ev[-1] < 2e-3


def test_general_ellipsoid_volume():
    m = ellipsoid((2.0, 1.0, 0.5), 96)
    assert m.volume == pytest.approx(4 / 3 * math.pi, rel=2e-3)


@pytest.mark.parametrize("panel", [0.25, 0.05])
def test_flat_plate_and_wedge_are_exact_at_any_resolution(panel):
    p = flat_plate(2.0, 1.0, 0.05, panel)
    assert p.is_closed and p.volume == pytest.approx(0.1) and p.wetted_area == pytest.approx(4.0 + 2 * 0.15)
    w = wedge(1.5, 0.8, math.radians(8.0), panel)
    t = math.tan(math.radians(8.0))
    assert w.is_closed and w.is_consistently_oriented
    assert w.volume == pytest.approx(1.5**2 * t * 0.8)
    assert w.area_of("upper") == pytest.approx(0.8 * 1.5 / math.cos(math.radians(8.0)))
    assert w.area_of("sides") == pytest.approx(2 * 1.5**2 * t)


def test_tags_and_reference_quantities():
    c = capsule()
    assert c.tag_names == ("heatshield", "shoulder", "afterbody", "base")
    assert c.reference.area == pytest.approx(math.pi * 1.956**2)
    assert np.max(np.hypot(c.vertices[:, 1], c.vertices[:, 2])) == pytest.approx(1.956, rel=1e-3)
    assert sphere_cone().tag_names == ("nose", "cone", "base")


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: sphere(-1.0), "radius must be a positive number"),
        (lambda: sphere(1.0, 2), "n_theta must be an integer >= 3"),
        (lambda: cone(float("nan"), 1.0), "length must be a positive number"),
        (lambda: sphere_cone(1.0, math.radians(10.0), 0.5), "base_radius 0.5 must exceed"),
        (
            lambda: sphere_cone(1.0, math.radians(95.0), 2.0),
            "half_angle must be between 0 and 90 deg, got 95 deg",
        ),
        (lambda: capsule(shoulder_radius_m=3.0), "shoulder_radius_m 3.0 must be smaller than max_radius_m"),
        (lambda: capsule(max_radius_m=5.0), "max_radius_m 5.0 cannot exceed nose_radius_m"),
        (lambda: capsule(rear_length_m=10.0), "rear_length_m 10.0"),
        (lambda: wedge(half_angle=math.radians(70.0)), "half_angle must be between 0 and 60 deg, got 70 deg"),
    ],
)
def test_bad_parameters_name_the_parameter(call, message):
    with pytest.raises(MeshError, match=message):
        call()
