"""The response surfaces of seed 001's hypersonic experimental vehicle (Tsuchiya, Takenaka & Taguchi,
§II.C–D, Table 2), built on the Gaussian RBF surfaces of :mod:`reentry.mdo.surrogates`:
:func:`xv_forces` (the analysis at 001 Table 2's points, every regime, skin friction included, on panel
layouts fixed for every sample, :class:`XVMesh`), :func:`xv_screen` (failed solutions out),
:func:`fit_xv_model` (the 96 surfaces, the engines' depth :func:`xv_engine_depth` a sixth input) and
:class:`XVAeroModel` (001's quadratic-in-α model of them, smooth in Mach, scaled in l_f, on numbers or
CasADi symbols, as JSON; :data:`XV_MODEL_FILE`: the one examples/trajopt/xv_response_surfaces.py fitted)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from reentry.errors import InputError
from reentry.mdo.surrogates import SMOOTHING, FloatArray, ResponseSurface, fit_surface, is_casadi, mach_basis

#: 001's response-surface inputs (l_f fixed at 10 m) as hypersonic_xv parameters
XV_INPUTS = ("fuselage_width_m", "fuselage_height_m", "ramp_angle_deg", "wing_root_chord_m", "wing_sweep_deg")
#: 001 Table 2: Mach numbers and (α, δ_e) [deg] of the response surfaces
XV_MACH = (0.3, 0.7, 0.9, 1.1, 3.0, 4.0, 5.0, 6.0)
XV_ALPHA_ELEVON_DEG = ((0.0, 0.0), (4.0, 0.0), (8.0, 0.0), (0.0, -8.0))
#: the Mach numbers of the shipped model: 001 Table 2's and 1.5 and 2, so that the spline over Mach does
#: not bridge 1.1–3 (Table 2's alone overshot: Table 3 vehicle, α = 0, D/q 1.09 m² at Mach 1.5, 0.91 at 1.1)
XV_MODEL_MACH = (0.3, 0.7, 0.9, 1.1, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0)
#: 001 §II.D: the surfaces' fuselage length [m]; other lengths by geometric similarity
XV_LENGTH_M = 10.0
#: reference flight condition of the skin friction: 001's dynamic-pressure limit line [Pa]
XV_DYNAMIC_PRESSURE_PA = 50e3
#: the surfaces' outputs: force / q [m²] and pitching moment / q [m³]
XV_OUTPUTS = ("L/q", "D/q", "M/q")
#: the surfaces up to this Mach number (the panel method's, whose forces scatter between nearby vehicles)
#: take a ridge by leave-one-out (``fit_xv_model(smoothed_up_to_mach=...)``: the shipped and co-design's)
XV_SMOOTHED_UP_TO_MACH = 1.1


def xv_reference_altitude(mach: ArrayLike, dynamic_pressure: float = XV_DYNAMIC_PRESSURE_PA) -> FloatArray:
    """Altitude [m] (US76) where the freestream dynamic pressure ½ γ p M² is ``dynamic_pressure`` [Pa],
    sea level where that line would lie below it (Mach < 0.84 at 50 kPa: takeoff and landing speeds)."""
    from scipy.optimize import brentq

    from reentry.atmosphere.us76 import US76_ATMOSPHERE

    def excess(h: float, m: float) -> float:  # q(h) − dynamic_pressure
        return 0.7 * float(US76_ATMOSPHERE(np.array([h])).pressure[0]) * m * m - dynamic_pressure

    m = np.atleast_1d(np.asarray(mach, float))
    if not np.all(m > 0.0):
        raise InputError("mach", f"Mach numbers must be positive, got {m[~(m > 0.0)][0]}")
    return np.array([0.0 if excess(0.0, k) <= 0.0 else brentq(excess, 0.0, 80e3, args=(k,)) for k in m])


def xv_aero_models():
    """The analysis behind the surfaces: (pressure model, friction model, regime options).

    001 §II.C: tangent-cone compression and Prandtl–Meyer expansion from Mach 1.2; the panel method
    (001: PANAIR; here :mod:`reentry.aero.potential` with Göthert's rule) up to Mach 0.9, 001 Table 2's
    highest subsonic point, with the Kutta condition at the base's lower rim (the vehicle file's
    ``base_wake``); between, 001's "transonic aerodynamic forces are interpolated from subsonic and
    supersonic forces": :mod:`reentry.aero.regimes`' C¹ Hermite blend of the two, so Mach 1.1 is the
    blend at t = 2/3, the number the project's multi-regime model gives there, rather than tangent-cone
    pressures at Mach 1.1 (their lift still grows like 1/√(M² − 1) there: L/q at α = 8° 9.7 m² at 1.1,
    8.0 at 1.2, 5.6 at 1.5 on one vehicle). Base pressure by 001 eq. (1) on the base and the engine exits;
    the intakes are flow-through faces (as examples/vehicles/hypersonic_xv.toml).

    Skin friction (no friction model: the regimes' ``low_speed_friction``): the turbulent flat-plate
    build-up of :mod:`reentry.aero.lowspeed` (Raymer eq. 12.27) at every Mach number. Eckert's reference
    temperature (001's local friction) was left: its running lengths and transition hop between panels
    as the geometry changes (D/q steps of 1e-3 m² in a Λ sweep at Mach 5, a spread of 6e-3 m²)."""
    from reentry.aero import PressureModel, SurfaceMethods
    from reentry.aero.options import PotentialOptions, RegimeOptions

    methods = SurfaceMethods("tangent_cone", "prandtl_meyer")
    pressure = PressureModel(methods, base_tags=("base", "engine_exit"), flow_through_tags=("engine_inlet",))
    potential = PotentialOptions(compressibility="gothert", base_tags=("base",))
    return pressure, None, RegimeOptions(subsonic_mach_max=0.9, supersonic_mach_min=1.2, potential=potential)


@dataclass(frozen=True)
class XVMesh:
    """Panel layout of the sampled vehicles. ``around_panels``: the fuselage's panels around a section
    (a multiple of 4, at least 16), the same for every vehicle: the family's ``panel_size_m`` is chosen
    per vehicle from its mean section perimeter to give it (a fixed size changed the count, and D/q by
    1.2 %, as w_f crossed a rounding boundary); ``None``: ``panel_size_m`` as given; the along count
    follows the panel size. ``wing_resolution``: panels along a wing chord. ``airframe_panels``: the
    panel method on :func:`_xv_airframe`, the same panels for every vehicle (its hull's (around, along)
    counts; the family's meshes then carry only the engines' increments). On the family's mesh, at Mach
    0.3, α = 8°, M/q stepped by 0.32 m³ (a quarter of its range over w_f) where the along count changed in
    a w_f sweep, and by 0.19 m³ (twice the neighbouring steps) in a Λ sweep at a fixed count."""

    around_panels: int | None = 28
    wing_resolution: int = 8
    panel_size_m: float = 0.2
    airframe_panels: tuple[int, int] | None = None

    def __post_init__(self) -> None:
        if self.around_panels is not None and (self.around_panels < 16 or self.around_panels % 4):
            raise InputError("around_panels", f"need a multiple of 4, at least 16, got {self.around_panels}")
        if self.airframe_panels is not None and not (self.airframe_panels[0] in (16, 20, 24, 28, 32, 36, 40)
                                                     and self.airframe_panels[1] >= 24):  # fmt: skip
            raise InputError("airframe_panels", f"need (16–40 by 4, >= 24), got {self.airframe_panels}")

    def parameters(self, params: dict) -> dict:
        """Family parameters of this layout for the vehicle ``params``."""
        out = {"wing_resolution": self.wing_resolution, "panel_size_m": self.panel_size_m}
        if self.around_panels is not None:
            out["panel_size_m"] = _section_perimeter({**params, **out}) / (self.around_panels - 2)
        return out


def _section_perimeter(params: dict) -> float:
    """Mean perimeter [m] of the hypersonic_xv fuselage's sections, measured as the family's
    :func:`blended_mesh` measures it to count the panels around (41 stations, 240 points each)."""
    from reentry.geometry.families.blended import surface_points
    from reentry.geometry.families.hypersonic_xv import HypersonicXVParameters, _fuselage

    body = _fuselage(HypersonicXVParameters(**params))
    probe = surface_points(body, np.linspace(0.0, body.length, 41), 240)
    loop = np.concatenate([probe, probe[:, :1]], axis=1)
    return float(np.linalg.norm(np.diff(loop, axis=1), axis=2).sum(axis=1).mean())


#: the panel-method mesh of the surfaces (the dense solve grows as the panel count cubed): one airframe grid
#: for every vehicle (:class:`XVMesh`); 24 around, so that the base's lower corner edge (Δy/Δz 0.30–0.83
#: over the box; 0.45–1.25 at 16) never turns "spanwise" and sheds a base wake (M/q at α = 8° jumped
#: by 0.8 m³ at h_f 0.26 m with 16)
XV_SUBSONIC_MESH = XVMesh(around_panels=16, wing_resolution=6, airframe_panels=(24, 40))


def xv_forces(
    inputs: ArrayLike,
    mach: ArrayLike,
    alpha_elevon_deg: tuple[tuple[float, float], ...] = XV_ALPHA_ELEVON_DEG,
    fixed: dict | None = None,
    dynamic_pressure: float | None = XV_DYNAMIC_PRESSURE_PA,
    mesh: XVMesh = XVMesh(),
    subsonic_mesh: XVMesh | None = XV_SUBSONIC_MESH,
) -> dict[str, FloatArray]:
    """L/q, D/q [m²] and M/q [m³] of hypersonic_xv vehicles (001's outputs: the force over dynamic
    pressure, C·S_ref, so the surfaces need not model S_ref; M about the family's moment point, 0.6 l_f,
    nose up positive) for each row of ``inputs`` (n, 5) in :data:`XV_INPUTS` order, l_f = 10 m, at every
    Mach × (α, δ_e): arrays (n, n_mach, n_points).

    The analysis is :func:`xv_aero_models`'; skin friction at the altitude of ``dynamic_pressure`` [Pa]
    (:func:`xv_reference_altitude`), so D/q is the total drag; ``None``: inviscid. Meshes: ``mesh`` for
    the inclination methods, ``subsonic_mesh`` (``None``: the same) below their range (panel method and
    transonic blend, both ends). ``fixed``: other family parameters (they win over the meshes')."""
    from dataclasses import replace
    from functools import partial

    from reentry.aero import FlightConditions
    from reentry.aero.coefficients import AeroCoefficients
    from reentry.geometry import vehicle_mesh

    p = np.atleast_2d(np.asarray(inputs, float))
    if p.ndim != 2 or p.shape[1] != len(XV_INPUTS):
        raise InputError("inputs", f"need (n, {len(XV_INPUTS)}) inputs {list(XV_INPUTS)}, got {p.shape}")
    m = np.asarray(mach, float).ravel()
    if m.size == 0 or np.any(m <= 0.0):
        raise InputError("mach", "need positive Mach numbers")
    pressure, friction, options = xv_aero_models()
    if dynamic_pressure is None:
        friction, options = None, replace(options, low_speed_friction=False)
        altitude = np.full(m.size, np.nan)
    else:
        altitude = xv_reference_altitude(m, dynamic_pressure)
    low = m < options.supersonic_mach_min
    groups = (
        [(mesh, np.ones(m.size, bool))] if subsonic_mesh is None else [(mesh, ~low), (subsonic_mesh, low)]
    )
    out = {k: np.empty((p.shape[0], m.size, len(alpha_elevon_deg))) for k in XV_OUTPUTS}
    elevons = sorted({d for _, d in alpha_elevon_deg})
    for i, row in enumerate(p):
        for d in elevons:
            params = {"fuselage_length_m": XV_LENGTH_M, "elevon_deg": d}
            params.update(zip(XV_INPUTS, map(float, row), strict=True))
            cols = [j for j, (_, dj) in enumerate(alpha_elevon_deg) if dj == d]
            alphas = np.radians([alpha_elevon_deg[j][0] for j in cols])
            for layout, which in groups:
                if not which.any():
                    continue
                family = {**params, **layout.parameters(params), **(fixed or {})}
                mm, aa = np.meshgrid(m[which], alphas, indexing="ij")
                hh = np.broadcast_to(altitude[which][:, None], mm.shape)
                cond = FlightConditions(mm.ravel(), aa.ravel(), 0.0, hh.ravel())
                vehicle = vehicle_mesh("hypersonic_xv", family)
                ref = vehicle.reference
                body = np.empty((cond.size, 6))
                slow = cond.mach < options.supersonic_mach_min
                for part, fn in ((slow, partial(_xv_low_speed, layout=layout)), (~slow, _xv_inclination)):
                    if part.any():
                        sub = FlightConditions(cond.mach[part], cond.alpha[part], 0.0, cond.altitude[part])
                        body[part] = fn(vehicle, family, sub, pressure, friction, options)
                c = AeroCoefficients.from_body(cond, body, ref)
                shape = mm.shape
                rows = np.nonzero(which)[0][:, None]
                out["L/q"][i][rows, cols] = np.asarray(c.CL).reshape(shape) * ref.area
                out["D/q"][i][rows, cols] = np.asarray(c.CD).reshape(shape) * ref.area
                out["M/q"][i][rows, cols] = np.asarray(c.Cm).reshape(shape) * ref.area * ref.length
    return out


def _body(c) -> FloatArray:
    return np.stack([c.CA, c.CY, c.CN, c.Cl, c.Cm, c.Cn], axis=1)


def _xv_inclination(vehicle, family, conditions, pressure, friction, options) -> FloatArray:
    """Body-axis coefficients (n, 6) at Mach >= 1.2: the multi-regime model's inclination methods."""
    from reentry.aero.regimes import MultiRegimeModel

    return _body(MultiRegimeModel(vehicle, pressure, friction, options).coefficients(conditions))


#: panels of at most this share of the mean panel area are removed (edge flips and collapses) from the
#: panel method's mesh (the coplanar wing, elevon and junction strips of the union leave ~300 of them)
XV_SLIVER_AREA = 1e-3


def _xv_low_speed(vehicle, family, conditions, pressure, friction, options, layout=None) -> FloatArray:
    """Body-axis coefficients (n, 6) below Mach 1.2: the panel method (and the transonic blend) on the
    airframe without its engine boxes, plus the engines' base drag and skin friction.

    Why without the boxes: the panel method cannot make the intakes flow-through (the inclination methods'
    treatment, as 001 §II.C's engine model swallows the captured stream tube); closed, a box's blunt intake
    face and edges carry suction peaks (C_p of −80 to −150) that added 0.7–1.0 m² to L/q at α = 0 and
    made 1 in 10 sampled vehicles' lift wrong by a factor. Added back: 001 eq. (1) base pressure on the
    exit planes and the boxes' wetted area in the friction build-up (:func:`reentry.aero.lowspeed.
    friction_increments` of the vehicle less that of the airframe), in the transonic blend interpolated
    linearly in Mach to the inclination methods' engine increment at 1.2. Union slivers below
    :data:`XV_SLIVER_AREA` of the mean panel area are removed first (they carried C_p of −1e7).
    ``layout`` with ``airframe_panels``: the panel method on :func:`_xv_airframe` (increments: family's)."""
    from reentry.aero.coefficients import body_axes
    from reentry.aero.inclination import inclination_coefficients
    from reentry.aero.lowspeed import friction_increments
    from reentry.aero.pressure import base_cp
    from reentry.aero.regimes import MultiRegimeModel
    from reentry.geometry import vehicle_mesh
    from reentry.geometry.components import flip_slivers, symmetrized

    ref = vehicle.reference
    clean = lambda m: (symmetrized(c := flip_slivers(m, XV_SLIVER_AREA)) or c).with_reference(ref)  # noqa: E731
    bare = clean(vehicle_mesh("hypersonic_xv", {**family, "engine_count": 0}))  # the engines' increments
    airframe = clean(_xv_airframe(family, layout)) if layout and layout.airframe_panels else bare
    out = _body(MultiRegimeModel(airframe, pressure, friction, options).coefficients(conditions))
    if not family.get("engine_count", 2):
        return out
    from reentry.aero import FlightConditions

    exits = vehicle.tag_mask("engine_exit")
    na = vehicle.area_vectors[exits]
    arm = np.cross(vehicle.centroids[exits] - np.asarray(ref.moment_point), na).sum(axis=0)
    basis = np.concatenate([na.sum(axis=0), arm])

    def exit_base(c):
        d = -base_cp(c.mach)[:, None] * basis[None, :]  # pressure force −C_p n A on the exit planes
        return body_axes(d, ref)

    m1, m2 = options.subsonic_mach_max, options.supersonic_mach_min
    t = np.clip((conditions.mach - m1) / (m2 - m1), 0.0, 1.0)[:, None]
    inc = exit_base(
        FlightConditions(np.minimum(conditions.mach, m1), conditions.alpha, 0.0, conditions.altitude)
    )
    if np.any(t > 0.0):
        c2 = FlightConditions(np.full(conditions.size, m2), conditions.alpha, 0.0, conditions.altitude)
        sup = _body(inclination_coefficients(vehicle, c2, pressure, None, ref)) - _body(
            inclination_coefficients(bare, c2, pressure, None, ref)
        )
        inc = (1.0 - t) * inc + t * sup
    if options.low_speed_friction:  # the build-up's share of the boxes, at the condition itself
        inc = inc + friction_increments(
            vehicle, conditions, ref, pressure.base_tags, options.friction_altitude
        )
        inc = inc - friction_increments(bare, conditions, ref, pressure.base_tags, options.friction_altitude)
    return out + inc


def _xv_airframe(family: dict, layout: XVMesh):
    """The hypersonic_xv airframe of ``family`` (no engine boxes; the family's shapes, tails, union) on
    panels that are the same for every vehicle (``layout``: :class:`XVMesh` with ``airframe_panels``): hull
    stations from the nose (clustered as the family's) to the wing root, midway between the root's
    chordwise nodes along it (so the wing's cut keeps its pattern as c_w changes: on a fixed count of
    the family's stations M/q at α = 8° wobbled by 0.05 m³ about a cubic in c_w, with their period), and
    on to the base; each wing one loft of NACA sections with a node at the hinge, the elevon's points
    rotated about the family's hinge line from 0.06 to 0.94 of the exposed semispan."""
    from reentry.geometry.components import union
    from reentry.geometry.families import hypersonic_xv as fam
    from reentry.geometry.families.blended import surface_points, tagged
    from reentry.geometry.mesh import Mesh, Reference, rotation_matrix
    from reentry.geometry.primitives import grid_panels, loft, naca_symmetric_thickness

    p = fam.HypersonicXVParameters(**family)
    body = fam._fuselage(p)
    lf, wf, cr = p.fuselage_length_m, p.fuselage_width_m, p.wing_root_chord_m
    ct, b, y0, x0 = p.wing_taper * cr, p.wing_semispan_ratio * cr, wf / 2.0, p.wing_station * lf
    ce, e0, e1, n = 0.25 * p.wing_taper * cr, 0.05, 0.95, p.wing_resolution
    cosine = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, n + 1)))
    fractions = lambda h: np.r_[h * cosine, np.linspace(h, 1.0, n // 2 + 2)[1:]]  # noqa: E731 (x/c, hinge h)
    root = fractions(1.0 - ce / cr)
    n_v, n_x = layout.airframe_panels
    n_aft = max(2, round(n_x * (1.0 - p.wing_station) * 0.35))
    n_nose = n_x - root.size - n_aft + 1
    x = np.r_[x0 * np.linspace(0.0, 1.0, n_nose + 1)[:-1] ** 1.2, x0 + cr * 0.5 * (root[1:] + root[:-1]),
              np.linspace(x0 + cr, lf, n_aft + 1)]  # fmt: skip
    pts = surface_points(body, x, n_v)
    centre = np.array([lf, 0.0, float(body.camber(np.array([lf]))[0])])
    grid = np.concatenate([pts, *[(centre + r * (pts[-1] - centre))[None] for r in (2 / 3, 1 / 3, 0.0)]])
    hull = Mesh.from_panels(grid.reshape(-1, 3), grid_panels(grid.shape[0], n_v, wrap_cols=True))
    hull = hull.welded(1e-10) if hull.volume > 0.0 else hull.welded(1e-10).flipped()  # as blended_mesh
    tags = np.where(hull.normals[:, 2] < -0.5, "fuselage_lower", "fuselage_upper").astype(object)
    tags[(x.size - 1) * n_v :] = "base"
    parts = [tagged(hull, tags, ("fuselage_lower", "fuselage_upper", "base"))]
    x_mid = np.array([x0 + 0.5 * cr])
    z_root = 0.5 * float(body.upper(x_mid)[0] - body.lower(x_mid)[0])
    tan_s = np.tan(np.radians(p.wing_sweep_deg))
    chord = lambda e: cr + (ct - cr) * max(e, 0.0)  # noqa: E731 (the family's)
    le = lambda e: np.array([x0 + max(e, 0.0) * b * tan_s, y0 + e * b, z_root])  # noqa: E731
    hinge = [le(e) + np.array([(chord(e) - ce), 0.0, 0.0]) for e in (e0, e1)]
    rot = rotation_matrix(hinge[1] - hinge[0], np.radians(p.elevon_deg))
    sections = []
    for e in [-0.35 * y0 / b, 0.0, e0, *np.linspace(e0 + 0.01, e1 - 0.01, 6), e1, 1.0]:
        xs = fractions(1.0 - ce / chord(e))
        zt = naca_symmetric_thickness(xs, p.thickness_ratio) * chord(e)
        zt[-1] = 0.0  # the closed trailing edge, one point (as the family's)
        xe = le(e)[0] + xs * chord(e)
        loop = np.stack([np.r_[xe[::-1], xe[1:-1]], np.full(2 * xs.size - 2, le(e)[1]),
                         z_root + np.r_[zt[::-1], -zt[1:-1]]], axis=1)  # fmt: skip
        if p.elevon_deg != 0.0 and e0 < e < e1:
            aft = np.r_[xs[::-1], xs[1:-1]] > xs[n] + 1e-9  # aft of the hinge
            loop[aft] = (loop[aft] - hinge[0]) @ rot.T + hinge[0]
        sections.append(loop)
    wing_area = 2.0 * b * 0.5 * (cr + ct)
    right = [loft(sections, "wing_right"), fam._tail(p, wing_area, body)]
    left = [m.mirrored(1).retagged({"wing_right": "wing_left", "tail_right": "tail_left"}) for m in right]
    return union(
        parts + right + left, Reference(wing_area, cr, (0.6 * lf, 0.0, 0.0), 2.0 * b), symmetric=True
    )


#: the derived sixth input of the surfaces: the engine boxes' depth below the nose line [m]
XV_ENGINE_DEPTH = "engine_depth_m"


def xv_engine_depth(height_m, ramp_angle_deg, xp: Any = np):
    """How far below the nose line the hypersonic_xv family hangs its engine boxes at l_f = 10 m [m]:
    the ramp's depth at the boxes' front, min(x₀ tan θ_f, 0.5 h_f) (family defaults: x₀ = 3 m, ramp
    depth 0.5 h_f), with a kink along 0.5 h_f / tan θ_f = 3 m, through 001's optimum (h_f 0.30 m, θ_f
    3°), where L/q and M/q at α = 0 change slope by a factor 3 (Mach 5). A sixth input of the surfaces,
    so that each is smooth in six inputs and the kink is this function's (casadi.fmin for symbols)."""
    x0 = 0.3 * XV_LENGTH_M
    if is_casadi(xp):
        return xp.fmin(x0 * xp.tan(ramp_angle_deg * (np.pi / 180.0)), 0.5 * height_m)
    return np.minimum(x0 * np.tan(np.radians(ramp_angle_deg)), 0.5 * np.asarray(height_m, float))


#: the record format written by :meth:`XVAeroModel.save`
XV_MODEL_FORMAT = "reentry.mdo.surrogates.XVAeroModel/1"
#: the fitted model shipped with the package (examples/trajopt/xv_response_surfaces.py -o writes it)
XV_MODEL_FILE = Path(__file__).parent / "data" / "xv_aero_model.json"


@dataclass(frozen=True, eq=False)
class XVAeroModel:
    """001 §II.D's aerodynamics of the hypersonic XV from its 96 response surfaces: for a geometry
    (numbers or CasADi symbols), Mach, α and δ_e, the lift, drag and pitching moment over dynamic
    pressure, L/q = C_L S, D/q = C_D S [m²], M/q = C_m S c_w [m³] (about 0.6 l_f, nose up positive).

    At each Mach number M_k of :attr:`mach` the four (α, δ_e) points of 001 Table 2 — (0, 0), (4°, 0),
    (8°, 0), (0, −8°) — give (001 §II.D) lift and moment quadratic in α and linear in δ_e,
    f = f₀ + f_α α + f_αα α² + f_δ δ_e (the parabola through the three α points, the δ_e slope from
    (0, −8°)), and drag quadratic in α and even in δ_e, D = D₀ + D_α α + D_αα α² + D_δδ δ_e² (one
    deflected point fixes one coefficient). Between the Mach numbers each coefficient is the cubic spline
    through them (:func:`mach_basis`), held at the ends; the shipped model's are :data:`XV_MODEL_MACH`.

    Other fuselage lengths by geometric similarity (001 fixes l_f at 10 m "because of their scaling
    relationship"): w_f, h_f, c_w scaled by 10 m / l_f, forces by (l_f / 10 m)², the moment by its cube;
    the engine boxes scale too (intake ∝ l_f²) and the Reynolds number's change of friction is ignored.

    The surfaces were fitted in a box of inputs (:meth:`bounds`); outside it they extrapolate (the
    Gaussians decay to their mean), so an optimizer should keep the scaled geometry inside. Surfaces
    fitted with a sixth input (:data:`XV_ENGINE_DEPTH`, the default of :func:`fit_xv_model`) get it
    from h_f and θ_f by :func:`xv_engine_depth` (a casadi.fmin for symbols: the family's own kink).

    About another point: M_cg/q = M/q + (x_cg − 0.6 l_f) N/q, N/q = L/q cos α + D/q sin α (x aft)."""

    mach: tuple[float, ...]
    surfaces: tuple[tuple[tuple[ResponseSurface, ...], ...], ...]  # [output][Mach][(α, δ_e) point]
    points_deg: tuple[tuple[float, float], ...] = XV_ALPHA_ELEVON_DEG
    length_m: float = XV_LENGTH_M
    notes: str = ""

    def __post_init__(self) -> None:
        if tuple(map(tuple, self.points_deg)) != XV_ALPHA_ELEVON_DEG:
            raise InputError(
                "points_deg", f"the quadratic model needs 001 Table 2's points {XV_ALPHA_ELEVON_DEG}"
            )
        if len(self.surfaces) != len(XV_OUTPUTS) or any(
            len(per) != len(self.mach) or any(len(q) != len(self.points_deg) for q in per)
            for per in self.surfaces
        ):
            raise InputError("surfaces", "need one surface per output × Mach × (α, δ_e) point")
        if len(self.mach) < 4 or np.any(np.diff(self.mach) <= 0.0):
            raise InputError("mach", "need at least 4 increasing Mach numbers (a cubic spline)")

    @property
    def names(self) -> tuple[str, ...]:
        """The geometry inputs (:data:`XV_INPUTS`)."""
        return XV_INPUTS

    def bounds(self, fuselage_length_m: float = XV_LENGTH_M) -> dict[str, tuple[float, float]]:
        """The box the surfaces were fitted in, for a vehicle of length ``fuselage_length_m`` [m]:
        family parameter name → (lower, upper), lengths scaled by l_f / 10 m."""
        rs = self.surfaces[0][0][0]
        k = fuselage_length_m / self.length_m
        return {
            n: (float(lo) * (k if n.endswith("_m") else 1.0), float(hi) * (k if n.endswith("_m") else 1.0))
            for n, lo, hi in zip(rs.names, rs.lower, rs.upper, strict=False)
            if n in XV_INPUTS
        }

    def _scaled(self, geometry: dict, xp: Any):
        missing = [n for n in self.names if n not in geometry]
        if missing:
            raise InputError(
                "geometry", f"missing {missing}; need {list(self.names)} (and fuselage_length_m)"
            )
        length = geometry.get("fuselage_length_m", self.length_m)
        ratio = self.length_m / length
        p = [geometry[n] * ratio if n.endswith("_m") else geometry[n] for n in self.names]
        if XV_ENGINE_DEPTH in self.surfaces[0][0][0].names:
            p.append(xv_engine_depth(p[1], p[2], xp))
        return p, 1.0 / ratio

    def coefficients(self, geometry: dict, xp: Any = np) -> list[list[list]]:
        """The polynomial coefficients [output][Mach] → (f₀, f_α, f_αα, f_δ) with α, δ_e in radians
        (for D/q the last is D_δδ, of δ_e²), scaled to the geometry's fuselage length: values of
        ``geometry`` (family parameter names, :data:`XV_INPUTS` and optionally ``fuselage_length_m``,
        default 10 m) are numbers, numpy arrays (broadcast) or CasADi symbols (``xp=casadi``)."""
        p, k = self._scaled(geometry, xp)
        h = np.radians(self.points_deg[1][0])  # α step of the three δ_e = 0 points
        de = np.radians(self.points_deg[3][1])
        out = []
        for o, name in enumerate(XV_OUTPUTS):
            scale = k**3 if name == "M/q" else k**2
            per = []
            for j in range(len(self.mach)):
                f0, f4, f8, fd = (rs.evaluate(p, xp) * scale for rs in self.surfaces[o][j])
                a2 = (f8 - 2.0 * f4 + f0) / (2.0 * h * h)
                a1 = (f4 - f0) / h - a2 * h
                d = (fd - f0) / (de * de) if name == "D/q" else (fd - f0) / de
                per.append([f0, a1, a2, d])
            out.append(per)
        return out

    def forces_from(self, coefficients, mach, alpha_rad, elevon_rad, xp: Any = np) -> tuple:
        """(L/q, D/q, M/q) at Mach, α, δ_e [rad] from :meth:`coefficients` (so that an NLP with the
        geometry as parameters evaluates the 96 surfaces once, not at every node)."""
        b = mach_basis(mach, self.mach, xp)
        a, d = alpha_rad, elevon_rad
        out = []
        for o, name in enumerate(XV_OUTPUTS):
            c = [sum(b[j] * coefficients[o][j][i] for j in range(len(self.mach))) for i in range(4)]
            out.append(c[0] + c[1] * a + c[2] * a * a + c[3] * (d * d if name == "D/q" else d))
        return tuple(out)

    def forces(self, geometry: dict, mach, alpha_rad, elevon_rad, xp: Any = np) -> tuple:
        """(L/q, D/q [m²], M/q [m³]) for ``geometry`` (see :meth:`coefficients`) at ``mach``, α and δ_e
        [rad] (positive trailing edge down): numbers, numpy arrays (broadcast) or CasADi symbols."""
        return self.forces_from(self.coefficients(geometry, xp), mach, alpha_rad, elevon_rad, xp)

    def casadi_functions(self):
        """Two CasADi functions for a collocation NLP: ``coefficients(p[6]) -> C[12×K]`` with p = (w_f,
        h_f, θ_f [deg], c_w, Λ [deg], l_f) and C's rows (output, power) = (L/q: f₀, f_α, f_αα, f_δ; D/q;
        M/q), columns the Mach numbers; and ``forces(C[12×K], mach, alpha, elevon) -> [L/q; D/q; M/q]``."""
        import casadi as ca

        p = ca.SX.sym("p", len(self.names) + 1)
        geometry = {n: p[i] for i, n in enumerate(self.names)} | {"fuselage_length_m": p[len(self.names)]}
        coef = self.coefficients(geometry, ca)
        k = len(self.mach)
        rows = [ca.horzcat(*[coef[o][j][i] for j in range(k)]) for o in range(3) for i in range(4)]
        f_coef = ca.Function("xv_coefficients", [p], [ca.vertcat(*rows)], ["p"], ["C"])
        c = ca.SX.sym("C", 12, k)
        m, a, d = ca.SX.sym("mach"), ca.SX.sym("alpha"), ca.SX.sym("elevon")
        nested = [[[c[4 * o + i, j] for i in range(4)] for j in range(k)] for o in range(3)]
        f_forces = ca.Function(
            "xv_forces", [c, m, a, d], [ca.vertcat(*self.forces_from(nested, m, a, d, ca))],
            ["C", "mach", "alpha", "elevon"], ["forces"],
        )  # fmt: skip
        return f_coef, f_forces

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": XV_MODEL_FORMAT,
            "outputs": list(XV_OUTPUTS),
            "mach": list(self.mach),
            "points_deg": [list(q) for q in self.points_deg],
            "length_m": self.length_m,
            "notes": self.notes,
            "surfaces": [[[rs.to_dict() for rs in per] for per in out] for out in self.surfaces],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> XVAeroModel:
        if not isinstance(data, dict) or data.get("format") != XV_MODEL_FORMAT:
            raise InputError("model", f"not a {XV_MODEL_FORMAT} record")
        if list(data.get("outputs", ())) != list(XV_OUTPUTS):
            raise InputError("model", f"outputs must be {list(XV_OUTPUTS)}")
        surfaces = tuple(
            tuple(tuple(ResponseSurface.from_dict(r) for r in per) for per in out) for out in data["surfaces"]
        )
        return cls(
            tuple(float(m) for m in data["mach"]),
            surfaces,
            tuple((float(a), float(d)) for a, d in data["points_deg"]),
            float(data["length_m"]),
            str(data.get("notes", "")),
        )

    def save(self, path) -> None:
        """Write the model as JSON (centres, weights, widths, offsets, bounds, Mach grid)."""
        Path(path).write_text(json.dumps(self.to_dict()))

    @classmethod
    def load(cls, path=XV_MODEL_FILE) -> XVAeroModel:
        """The model :meth:`save` wrote (default: the one shipped, :data:`XV_MODEL_FILE`)."""
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, ValueError) as exc:
            raise InputError("model", f"cannot read {path}: {exc}") from None
        return cls.from_dict(data)


def fit_xv_model(
    samples: ArrayLike,
    forces: dict[str, FloatArray],
    lower: ArrayLike,
    upper: ArrayLike,
    mach: tuple[float, ...] = XV_MACH,
    notes: str = "",
    engine_depth: bool = True,
    smoothed_up_to_mach: float | None = None,
    **fit_options,
) -> XVAeroModel:
    """The 3 × K × 4 surfaces of :class:`XVAeroModel` through :func:`xv_forces`' ``forces`` at
    ``samples`` (n, 5) in the box [``lower``, ``upper``] (``fit_options``: of :func:`fit_surface`).
    ``engine_depth``: a sixth input, :func:`xv_engine_depth` of each sample (see there). NaN values
    (:func:`xv_screen`) leave that sample out of that surface. Surfaces at Mach ≤ ``smoothed_up_to_mach``
    (:data:`XV_SMOOTHED_UP_TO_MACH`) take a ridge from :data:`~reentry.mdo.surrogates.SMOOTHING`."""
    s = np.asarray(samples, float)
    names = XV_INPUTS
    if engine_depth:
        lo, hi = np.asarray(lower, float), np.asarray(upper, float)
        s = np.column_stack([s, xv_engine_depth(s[:, 1], s[:, 2])])
        lower = [*lo, float(xv_engine_depth(lo[1], lo[2]))]
        upper = [*hi, float(xv_engine_depth(hi[1], hi[2]))]
        names = (*XV_INPUTS, XV_ENGINE_DEPTH)
    surfaces = []
    for key in XV_OUTPUTS:
        f = np.asarray(forces[key], float)
        if f.shape != (s.shape[0], len(mach), len(XV_ALPHA_ELEVON_DEG)):
            raise InputError("forces", f"{key}: need shape {(s.shape[0], len(mach), 4)}, got {f.shape}")
        per = []
        for k in range(len(mach)):
            smooth = smoothed_up_to_mach is not None and mach[k] <= smoothed_up_to_mach
            row, options = [], fit_options | ({"smoothing": SMOOTHING} if smooth else {})
            for j in range(4):
                ok = np.isfinite(f[:, k, j])  # NaN: a sample screened out (xv_screen)
                row.append(fit_surface(s[ok], f[ok, k, j], lower, upper, names, **options))
            per.append(tuple(row))
        surfaces.append(tuple(per))
    return XVAeroModel(
        tuple(float(m) for m in mach), tuple(surfaces), XV_ALPHA_ELEVON_DEG, XV_LENGTH_M, notes
    )


def xv_screen(
    forces: dict[str, FloatArray], threshold: float = 8.0
) -> tuple[dict[str, FloatArray], FloatArray]:
    """``forces`` (of :func:`xv_forces`) with the failed panel-method solutions set to NaN, and the
    number screened per (output, Mach, point), (3, K, 4).

    A check on the panel method's gross failures on this family's union meshes (C_p of −1e3 to −1e7 at
    the wing-root trailing edge against the fuselage side or on slivers: L/q of 40,000 m² where 1–5 is
    right): a value further than ``threshold`` scaled median absolute deviations (1.4826 MAD) from the
    median of its (output, Mach, point) column is dropped, with the vehicle's other outputs there."""
    out = {k: np.array(v, float) for k, v in forces.items()}
    bad = np.zeros_like(out[XV_OUTPUTS[0]], bool)
    for k in XV_OUTPUTS:
        v = out[k]
        med = np.nanmedian(v, axis=0)
        mad = 1.4826 * np.nanmedian(np.abs(v - med), axis=0)
        bad |= np.abs(v - med) > threshold * np.maximum(mad, 1e-12 * np.abs(med) + 1e-300)
    for k in XV_OUTPUTS:
        out[k][bad] = np.nan
    return out, np.broadcast_to(bad.sum(axis=0), (3, *bad.shape[1:])).astype(float)
