"""Geometric primitives with resolution control: bodies of revolution built from a meridian profile
(sphere, cone, sphere-cone, cylinder, tangent ogive, ellipsoid, Apollo-like capsule) and closed flat
solids (flat plate, wedge).

Bodies of revolution lie along +x from the nose at the origin; ``n_theta`` is the number of panels
around the circumference and the meridian is divided so that panels are about as long as they are wide.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.geometry.mesh import Mesh, MeshError, Reference, merge

FloatArray = NDArray[np.float64]


def _positive(**values: float) -> None:
    for k, v in values.items():
        if not (isinstance(v, int | float) and math.isfinite(v) and v > 0.0):
            raise MeshError(f"{k} must be a positive number, got {v}")


def _check_resolution(n_theta: int) -> None:
    if not isinstance(n_theta, int | np.integer) or n_theta < 3:
        raise MeshError(f"n_theta must be an integer >= 3, got {n_theta}")


@dataclass(frozen=True)
class ProfileSegment:
    """Part of a meridian: sampled points (x, r) from its start to its end, and the tag of its panels."""

    x: FloatArray
    r: FloatArray
    tag: str


def _line(x0: float, r0: float, x1: float, r1: float, n: int, tag: str) -> ProfileSegment:
    t = np.linspace(0.0, 1.0, n + 1)
    return ProfileSegment(x0 + (x1 - x0) * t, r0 + (r1 - r0) * t, tag)


def _arc(xc: float, rc: float, radius: float, a0: float, a1: float, n: int, tag: str) -> ProfileSegment:
    """Circular arc (x, r) = (xc - R cos a, rc + R sin a) for a from a0 to a1."""
    a = np.linspace(a0, a1, n + 1)
    return ProfileSegment(xc - radius * np.cos(a), rc + radius * np.sin(a), tag)


#: divisions of one profile segment beyond which a mesh cannot be held (panels grow as its square)
MAX_DIVISIONS = 1_000_000


def _divisions(length: float, panel_size: float) -> int:
    """Panels along a segment of ``length`` at ``panel_size``; a panel size that underflows against the
    length (a radius of 5e-324 makes the circumferential step 0) is a :class:`MeshError`, not a
    ZeroDivisionError or a mesh of 1e300 panels."""
    ratio = length / panel_size if panel_size > 0.0 else math.inf
    if not ratio < MAX_DIVISIONS:
        raise MeshError(
            f"a segment of {length:.3g} m at panel size {panel_size:.3g} m needs {ratio:.3g} divisions, "
            f"more than {MAX_DIVISIONS:,}: the proportions are too extreme to mesh"
        )
    return max(1, math.ceil(ratio - 1e-9))


def _turns(angle: float, n_theta: int) -> int:
    """Divisions of an arc turning by ``angle`` at the circumferential angular step 2 pi / n_theta."""
    return max(1, math.ceil(abs(angle) / (2.0 * np.pi / n_theta) - 1e-9))


def revolve(segments: Sequence[ProfileSegment], n_theta: int, reference: Reference | None = None) -> Mesh:
    """Revolve a meridian about the x axis into a closed mesh.

    The meridian is the concatenation of ``segments`` (each starting where the previous ended); it must
    start and end on the axis (r = 0) and stay off the axis in between. Points on the axis become single
    vertices joined by triangles; elsewhere panels are quadrilaterals.
    """
    _check_resolution(n_theta)
    xs = [segments[0].x[:1]]
    rs = [segments[0].r[:1]]
    tags: list[str] = []
    for s in segments:
        xs.append(s.x[1:])
        rs.append(s.r[1:])
        tags += [s.tag] * (len(s.x) - 1)
    x = np.concatenate(xs)
    r = np.concatenate(rs)
    if abs(r[0]) > 1e-12 or abs(r[-1]) > 1e-12:
        raise MeshError("a revolved profile must start and end on the axis")
    if np.any(r[1:-1] <= 0.0):
        raise MeshError("a revolved profile must stay off the axis between its ends")
    k = len(x) - 2  # number of rings
    theta = 2.0 * np.pi * np.arange(n_theta) / n_theta
    ring = np.stack(
        [
            np.repeat(x[1:-1], n_theta),
            np.outer(r[1:-1], np.cos(theta)).ravel(),
            np.outer(r[1:-1], np.sin(theta)).ravel(),
        ],
        axis=1,
    )
    verts = np.concatenate([[[x[0], 0.0, 0.0]], ring, [[x[-1], 0.0, 0.0]]])
    j = np.arange(n_theta)
    jn = (j + 1) % n_theta
    tip, end = 0, len(verts) - 1

    def ring_idx(i: int, jj: np.ndarray) -> np.ndarray:
        return 1 + i * n_theta + jj

    panels = [np.stack([np.full(n_theta, tip), ring_idx(0, jn), ring_idx(0, j), ring_idx(0, j)], axis=1)]
    panel_tags = [tags[0]] * n_theta
    for i in range(k - 1):
        panels.append(
            np.stack([ring_idx(i, j), ring_idx(i, jn), ring_idx(i + 1, jn), ring_idx(i + 1, j)], axis=1)
        )
        panel_tags += [tags[i + 1]] * n_theta
    panels.append(
        np.stack(
            [ring_idx(k - 1, j), ring_idx(k - 1, jn), np.full(n_theta, end), np.full(n_theta, end)], axis=1
        )
    )
    panel_tags += [tags[-1]] * n_theta
    return Mesh.from_panels(verts, np.concatenate(panels), panel_tags, reference)


# ------------------------------------------------------------------------------------------ revolved


def sphere(radius: float = 1.0, n_theta: int = 32) -> Mesh:
    """Sphere of ``radius`` centred at (R, 0, 0) (nose at the origin). Tag ``sphere``; S_ref = pi R^2,
    l_ref = 2R, moment point at the centre."""
    _positive(radius=radius)
    n_mer = max(2, n_theta // 2)
    seg = _arc(radius, 0.0, radius, 0.0, np.pi, n_mer, "sphere")
    return revolve([seg], n_theta, Reference(np.pi * radius**2, 2.0 * radius, (radius, 0.0, 0.0)))


def ellipsoid(semi_axes: tuple[float, float, float] = (3.0, 1.0, 1.0), n_theta: int = 32) -> Mesh:
    """Ellipsoid with semi-axes (a, b, c) along x, y, z, nose at the origin. Tag ``ellipsoid``;
    S_ref = pi b c, l_ref = 2a, moment point at the centre."""
    a, b, c = semi_axes
    _positive(a=a, b=b, c=c)
    n_mer = max(2, n_theta // 2)
    # equal steps in the parametric angle, denser where the meridian turns fastest
    seg = _arc(1.0, 0.0, 1.0, 0.0, np.pi, n_mer, "ellipsoid")
    unit = revolve([seg], n_theta)
    verts = unit.vertices * np.array([a, b, c])
    return Mesh(
        verts, unit.panels, unit.tag_ids, unit.tag_names, Reference(np.pi * b * c, 2.0 * a, (a, 0.0, 0.0))
    )


def cone(length: float = 1.0, base_radius: float = 0.5, n_theta: int = 32) -> Mesh:
    """Sharp cone, apex at the origin, closed by a flat base. Tags ``cone``, ``base``; S_ref = pi R^2,
    l_ref = L, moment point at the apex."""
    _positive(length=length, base_radius=base_radius)
    h = 2.0 * np.pi * base_radius / n_theta
    slant = math.hypot(length, base_radius)
    segs = [
        _line(0.0, 0.0, length, base_radius, _divisions(slant, h), "cone"),
        _line(length, base_radius, length, 0.0, _divisions(base_radius, h), "base"),
    ]
    return revolve(segs, n_theta, Reference(np.pi * base_radius**2, length))


def sphere_cone(
    nose_radius: float = 0.5,
    half_angle: float = math.radians(15.0),
    base_radius: float = 1.0,
    n_theta: int = 32,
) -> Mesh:
    """Spherically blunted cone: a spherical cap of ``nose_radius`` tangent to a cone of half-angle
    ``half_angle`` [rad], up to ``base_radius``, closed by a flat base. Tags ``nose``, ``cone``, ``base``;
    S_ref = pi R_b^2, l_ref = 2 R_b, moment point at the nose."""
    _positive(nose_radius=nose_radius, base_radius=base_radius)
    if not 0.0 < half_angle < 0.5 * math.pi:
        raise MeshError(f"half_angle must be between 0 and 90 deg, got {math.degrees(half_angle):g} deg")
    th = half_angle
    r_t = nose_radius * math.cos(th)  # tangency radius
    if base_radius <= r_t:
        raise MeshError(f"base_radius {base_radius} must exceed the nose tangency radius {r_t:.6g}")
    x_t = nose_radius * (1.0 - math.sin(th))
    length = x_t + (base_radius - r_t) / math.tan(th)
    h = 2.0 * np.pi * base_radius / n_theta
    segs = [
        _arc(
            nose_radius,
            0.0,
            nose_radius,
            0.0,
            np.pi / 2 - th,
            _divisions(nose_radius * (np.pi / 2 - th), h),
            "nose",
        ),
        _line(x_t, r_t, length, base_radius, _divisions((base_radius - r_t) / math.sin(th), h), "cone"),
        _line(length, base_radius, length, 0.0, _divisions(base_radius, h), "base"),
    ]
    return revolve(segs, n_theta, Reference(np.pi * base_radius**2, 2.0 * base_radius))


def cylinder(radius: float = 0.5, length: float = 2.0, n_theta: int = 32) -> Mesh:
    """Circular cylinder along x from 0 to L with flat ends. Tags ``front``, ``body``, ``base``;
    S_ref = pi R^2, l_ref = L, moment point at mid-length."""
    _positive(radius=radius, length=length)
    h = 2.0 * np.pi * radius / n_theta
    segs = [
        _line(0.0, 0.0, 0.0, radius, _divisions(radius, h), "front"),
        _line(0.0, radius, length, radius, _divisions(length, h), "body"),
        _line(length, radius, length, 0.0, _divisions(radius, h), "base"),
    ]
    return revolve(segs, n_theta, Reference(np.pi * radius**2, length, (length / 2.0, 0.0, 0.0)))


def ogive_radius(x: FloatArray, length: float, base_radius: float) -> FloatArray:
    """Tangent-ogive radius r(x) = sqrt(rho^2 - (L - x)^2) + R - rho, rho = (R^2 + L^2) / (2R)."""
    rho = (base_radius**2 + length**2) / (2.0 * base_radius)
    return np.sqrt(np.maximum(rho**2 - (length - np.asarray(x)) ** 2, 0.0)) + base_radius - rho


def ogive(length: float = 3.0, base_radius: float = 0.5, n_theta: int = 32) -> Mesh:
    """Tangent ogive of ``length`` and ``base_radius`` (tangent to a cylinder at the base), closed by a
    flat base. Tags ``ogive``, ``base``; S_ref = pi R^2, l_ref = L, moment point at the nose."""
    _positive(length=length, base_radius=base_radius)
    if length < base_radius:
        raise MeshError(f"a tangent ogive needs length {length} >= base_radius {base_radius}")
    h = 2.0 * np.pi * base_radius / n_theta
    n = _divisions(math.hypot(length, base_radius), h)
    # cluster points toward the sharp nose, where the meridian is steepest
    t = (1.0 - np.cos(np.linspace(0.0, np.pi / 2, n + 1))) ** 0.5
    x = length * t**2
    seg = ProfileSegment(x, ogive_radius(x, length, base_radius), "ogive")
    base = _line(length, base_radius, length, 0.0, _divisions(base_radius, h), "base")
    return revolve([seg, base], n_theta, Reference(np.pi * base_radius**2, length))


@dataclass(frozen=True)
class CapsuleShape:
    """Derived dimensions of the Apollo-like capsule (meridian in (x, r), nose at x = 0)."""

    sphere_angle: float  # half-angle of the heat-shield spherical segment [rad]
    torus_center: tuple[float, float]
    rear_start: tuple[float, float]  # start of the conical afterbody (end of the shoulder)
    rear_end: tuple[float, float]  # end of the afterbody, edge of the rear cap


def capsule_shape(
    nose_radius_m: float,
    max_radius_m: float,
    shoulder_radius_m: float,
    rear_length_m: float,
    rear_angle: float,
) -> CapsuleShape:
    """Check the capsule parameters and derive its meridian's key points; errors name the parameter."""
    _positive(
        nose_radius_m=nose_radius_m,
        max_radius_m=max_radius_m,
        shoulder_radius_m=shoulder_radius_m,
        rear_length_m=rear_length_m,
    )
    if not 0.0 < rear_angle < 0.5 * math.pi:
        raise MeshError(f"rear_angle must be between 0 and 90 deg, got {math.degrees(rear_angle):g} deg")
    if shoulder_radius_m >= max_radius_m:
        raise MeshError(
            f"shoulder_radius_m {shoulder_radius_m} must be smaller than max_radius_m {max_radius_m}"
        )
    if max_radius_m >= nose_radius_m:
        # equal radii make the heat shield a full hemisphere meeting the shoulder edge-on (no surface)
        raise MeshError(
            f"max_radius_m {max_radius_m} cannot exceed nose_radius_m {nose_radius_m} nor equal it "
            "(a heat-shield segment)"
        )
    phi = math.asin((max_radius_m - shoulder_radius_m) / (nose_radius_m - shoulder_radius_m))
    xc = nose_radius_m - (nose_radius_m - shoulder_radius_m) * math.cos(phi)
    rc = max_radius_m - shoulder_radius_m
    th = rear_angle
    psi = math.pi / 2 + th
    x0, r0 = xc - shoulder_radius_m * math.cos(psi), rc + shoulder_radius_m * math.sin(psi)
    r1 = r0 - rear_length_m * math.tan(th)
    if r1 <= 0.0:
        raise MeshError(
            f"rear_length_m {rear_length_m} at rear angle {math.degrees(rear_angle):g} deg "
            "closes the afterbody before its end"
        )
    return CapsuleShape(phi, (xc, rc), (x0, r0), (x0 + rear_length_m, r1))


def capsule(
    nose_radius_m: float = 4.694,
    max_radius_m: float = 1.956,
    shoulder_radius_m: float = 0.196,
    rear_length_m: float = 2.662,
    rear_angle: float = math.radians(33.0),
    n_theta: int = 48,
) -> Mesh:
    """Apollo-like capsule: spherical heat shield of radius R_n, toroidal shoulder of radius r_s reaching
    the maximum radius R_m, conical afterbody of axial length L converging at ``rear_angle`` [rad] from the
    axis, flat rear cap. Defaults approximate Apollo (R_n 4.694 m, R_m 1.956 m, r_s 0.196 m, 33 deg).
    Tags ``heatshield``, ``shoulder``, ``afterbody``, ``base``; S_ref = pi R_m^2, l_ref = 2 R_m, moment
    point at the heat-shield apex."""
    s = capsule_shape(nose_radius_m, max_radius_m, shoulder_radius_m, rear_length_m, rear_angle)
    th = rear_angle
    h = 2.0 * np.pi * max_radius_m / n_theta
    xc, rc = s.torus_center
    (x0, r0), (x1, r1) = s.rear_start, s.rear_end
    segs = [
        _arc(
            nose_radius_m,
            0.0,
            nose_radius_m,
            0.0,
            s.sphere_angle,
            _divisions(nose_radius_m * s.sphere_angle, h),
            "heatshield",
        ),
        # the shoulder in two arcs so that a ring sits exactly on the maximum radius
        _arc(
            xc,
            rc,
            shoulder_radius_m,
            s.sphere_angle,
            np.pi / 2,
            _turns(np.pi / 2 - s.sphere_angle, n_theta),
            "shoulder",
        ),
        _arc(xc, rc, shoulder_radius_m, np.pi / 2, np.pi / 2 + th, _turns(th, n_theta), "shoulder"),
        _line(x0, r0, x1, r1, _divisions(rear_length_m / math.cos(th), h), "afterbody"),
        _line(x1, r1, x1, 0.0, _divisions(r1, h), "base"),
    ]
    return revolve(segs, n_theta, Reference(np.pi * max_radius_m**2, 2.0 * max_radius_m))


# ------------------------------------------------------------------------------------------ flat solids


def _patch(a: FloatArray, b: FloatArray, c: FloatArray, d: FloatArray, nu: int, nv: int, tag: str) -> Mesh:
    """Bilinear patch through corners a (s=0,t=0), b (1,0), c (1,1), d (0,1); normal along dP/ds x dP/dt.

    Coincident corners (a triangle as a collapsed quad) give triangles once the vertices are welded.
    """
    s, t = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    s, t = s[..., None], t[..., None]
    pts = (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d
    return Mesh.from_panels(pts.reshape(-1, 3), grid_panels(nu + 1, nv + 1), tag)


def _grid_face(origin: FloatArray, u: FloatArray, v: FloatArray, nu: int, nv: int, tag: str) -> Mesh:
    """A planar structured face origin + s u + t v, s, t in [0, 1], normal along u x v."""
    return _patch(origin, origin + u, origin + u + v, origin + v, nu, nv, tag)


def grid_panels(n_rows: int, n_cols: int, wrap_cols: bool = False) -> NDArray[np.intp]:
    """Quad panels of a structured grid of vertices indexed row * n_cols + col.

    Panel (i, j) is (i, j), (i+1, j), (i+1, j+1), (i, j+1): counter-clockwise when rows run along u and
    columns along v for a normal along u x v. With ``wrap_cols`` the last column joins the first.
    """
    i, j = np.meshgrid(np.arange(n_rows - 1), np.arange(n_cols if wrap_cols else n_cols - 1), indexing="ij")
    i, j = i.ravel(), j.ravel()
    jn = (j + 1) % n_cols
    return np.stack([i * n_cols + j, (i + 1) * n_cols + j, (i + 1) * n_cols + jn, i * n_cols + jn], axis=1)


def _box_like(faces: list[Mesh], reference: Reference) -> Mesh:
    return merge(faces).welded(1e-9).with_reference(reference)


def flat_plate(
    length: float = 1.0, span: float = 1.0, thickness: float = 0.02, panel_size: float | None = None
) -> Mesh:
    """Closed flat plate: a box of length (x), span (y) and thickness (z), centred on y = z = 0 with its
    leading edge at x = 0. Tags ``upper``, ``lower``, ``edges``; S_ref = L b, l_ref = L, moment point at
    the leading edge."""
    _positive(length=length, span=span, thickness=thickness)
    h = panel_size or min(length, span) / 10.0
    _positive(panel_size=h)
    nx, ny, nz = _divisions(length, h), _divisions(span, h), _divisions(thickness, h)
    o = np.array([0.0, -span / 2, -thickness / 2])
    ex, ey, ez = np.array([length, 0, 0.0]), np.array([0, span, 0.0]), np.array([0, 0, thickness])
    faces = [
        _grid_face(o + ez, ex, ey, nx, ny, "upper"),
        _grid_face(o, ey, ex, ny, nx, "lower"),
        _grid_face(o, ez, ey, nz, ny, "edges"),  # leading edge, normal -x
        _grid_face(o + ex, ey, ez, ny, nz, "edges"),
        _grid_face(o, ex, ez, nx, nz, "edges"),  # y = -b/2, normal -y
        _grid_face(o + ey, ez, ex, nz, nx, "edges"),
    ]
    return _box_like(faces, Reference(length * span, length))


def wedge(
    length: float = 1.0,
    span: float = 1.0,
    half_angle: float = math.radians(10.0),
    panel_size: float | None = None,
) -> Mesh:
    """Closed symmetric wedge: sharp leading edge along y at x = 0, surfaces z = +-x tan(theta), flat base
    at x = L, flat sides at y = +-b/2. Tags ``upper``, ``lower``, ``base``, ``sides``; S_ref = L b,
    l_ref = L, moment point at the leading edge."""
    _positive(length=length, span=span)
    if not 0.0 < half_angle < math.radians(60.0):
        raise MeshError(f"half_angle must be between 0 and 60 deg, got {math.degrees(half_angle):g} deg")
    h = panel_size or min(length, span) / 10.0
    _positive(panel_size=h)
    t = math.tan(half_angle)
    zt = length * t
    nx, ny, nz = _divisions(math.hypot(length, zt), h), _divisions(span, h), _divisions(zt, h)
    o = np.array([0.0, -span / 2, 0.0])
    ey = np.array([0.0, span, 0.0])
    up, lo = np.array([length, 0.0, zt]), np.array([length, 0.0, -zt])
    faces = [
        _grid_face(o, up, ey, nx, ny, "upper"),
        _grid_face(o, ey, lo, ny, nx, "lower"),
        _grid_face(o + lo, ey, np.array([0.0, 0.0, 2 * zt]), ny, 2 * nz, "base"),
    ]
    # triangular sides as collapsed quads, conforming with the upper, lower and base subdivisions
    for y, sign in ((-span / 2, 1), (span / 2, -1)):
        apex = np.array([0.0, y, 0.0])
        bot, top = np.array([length, y, -zt]), np.array([length, y, zt])
        if sign > 0:
            faces.append(_patch(apex, bot, top, apex, nx, 2 * nz, "sides"))
        else:
            faces.append(_patch(apex, top, bot, apex, nx, 2 * nz, "sides"))
    return _box_like(faces, Reference(length * span, length))


def naca_symmetric_thickness(x_c: ArrayLike, thickness_ratio: float) -> FloatArray:
    """Half-thickness / chord of a NACA 4-digit symmetric section (00tt), closed trailing edge
    (last coefficient -0.1036 instead of -0.1015, Abbott & von Doenhoff §6.4)."""
    x = np.asarray(x_c, dtype=float)
    return (
        5.0
        * thickness_ratio
        * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    )


def loft(sections: Sequence[FloatArray], tag: str = "body") -> Mesh:
    """Closed mesh through closed section loops (each (n, 3), same n, consistently ordered), the first
    and last sections capped by fans from their centres (sections must be star-shaped about them)."""
    pts = np.concatenate([np.asarray(s, dtype=float) for s in sections])
    n_loop = len(sections[0])
    side = grid_panels(len(sections), n_loop, wrap_cols=True)
    centres = [np.mean(sections[0], axis=0), np.mean(sections[-1], axis=0)]
    i0, i1 = pts.shape[0], pts.shape[0] + 1
    j = np.arange(n_loop)
    jn = (j + 1) % n_loop
    last = (len(sections) - 1) * n_loop
    caps = np.concatenate(
        [np.stack([np.full(n_loop, i0), jn, j], 1), np.stack([np.full(n_loop, i1), last + j, last + jn], 1)]
    )
    panels = np.concatenate([side, np.concatenate([caps, caps[:, 2:]], axis=1)])
    mesh = Mesh.from_panels(np.concatenate([pts, centres]), panels, tag).welded(1e-10)
    if not mesh.is_consistently_oriented:
        p = mesh.panels.copy()
        p[side.shape[0] :] = p[side.shape[0] :, ::-1]
        mesh = Mesh(mesh.vertices, p, mesh.tag_ids, mesh.tag_names)
    return mesh if mesh.volume > 0.0 else mesh.flipped()


WING_PLANFORMS = ("rectangular", "elliptic", "delta")


def wing(
    span: float = 6.0,
    root_chord: float = 1.0,
    planform: str = "rectangular",
    thickness_ratio: float = 0.06,
    n_chord: int = 16,
    n_span: int = 24,
) -> Mesh:
    """A closed, untwisted wing of NACA 00tt section with a sharp trailing edge, symmetric about y = 0,
    for potential-flow checks. Planforms: ``rectangular`` (chord c everywhere), ``elliptic`` (chord
    c √(1 − (2y/b)²), straight unswept trailing edge), ``delta`` (leading edge from the apex at the origin
    to the tips at the trailing edge x = c, aspect ratio 2b/c). Chords are cosine-spaced (dense at both
    edges), span stations cosine-spaced (dense at the tips); the elliptic and delta tips are cut where
    the chord is 2 % of the root chord. Tags ``wing`` (sides) and ``tip`` (caps). The reference is the
    mesh's own planform area, root chord and span, moment point at the root quarter chord.
    """
    _positive(span=span, root_chord=root_chord)
    if planform not in WING_PLANFORMS:
        raise MeshError(f"unknown wing planform {planform!r}; expected one of {', '.join(WING_PLANFORMS)}")
    if not 0.0 < thickness_ratio < 0.5:
        raise MeshError(f"wing thickness_ratio must be between 0 and 0.5, got {thickness_ratio}")
    if n_chord < 4 or n_span < 4:
        raise MeshError(f"wing needs n_chord >= 4 and n_span >= 4, got {n_chord}, {n_span}")
    half = 0.5 * span
    cut = 0.0 if planform == "rectangular" else (0.02 if planform == "delta" else math.sqrt(1.0 - 0.02**2))
    eta_max = 1.0 - cut if planform == "delta" else (1.0 if planform == "rectangular" else cut)
    theta = np.linspace(0.0, np.pi, n_span + 1)
    y = -half * eta_max * np.cos(theta)  # tip to tip, dense at the tips
    if planform == "delta" and n_span % 2:
        raise MeshError("a delta wing needs an even n_span (a station at the apex line y = 0)")
    eta = np.abs(y) / half
    if planform == "rectangular":
        chord = np.full_like(y, root_chord)
        x_le = np.zeros_like(y)
    elif planform == "elliptic":
        chord = root_chord * np.sqrt(np.clip(1.0 - eta**2, 0.0, None))
        x_le = root_chord - chord
    else:
        chord = root_chord * (1.0 - eta)
        x_le = root_chord * eta
    beta = np.linspace(0.0, np.pi, n_chord + 1)
    xc = 0.5 * (1.0 - np.cos(beta))
    zt = naca_symmetric_thickness(xc, thickness_ratio)
    lx = np.concatenate([xc[::-1], xc[1:-1]])  # TE -> upper -> LE -> lower
    lz = np.concatenate([zt[::-1], -zt[1:-1]])
    sections = [
        np.stack([x0 + c * lx, np.full_like(lx, yy), c * lz], axis=1)
        for x0, c, yy in zip(x_le, chord, y, strict=True)
    ]
    mesh = loft(sections, tag="wing")
    tags = mesh.is_triangle.astype(int)  # the side grid is quads; the tip caps are fans of triangles
    area = float(np.trapezoid(chord, y))
    ref = Reference(area, root_chord, (0.25 * root_chord, 0.0, 0.0), span * eta_max)
    return Mesh(mesh.vertices, mesh.panels, tags, ("wing", "tip"), ref)
