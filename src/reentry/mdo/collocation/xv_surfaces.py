"""Seed 001's response surfaces of the hypersonic XV as the simultaneous-design study uses them
(:mod:`reentry.mdo.collocation.xv`): the shape box and the wider box the vehicles are sampled in, the
sampled analyses (aerodynamics at :data:`STUDY_MACH` and 001's (α, δ_e) points by
:func:`reentry.mdo.surrogates.xv_forces`; the geometry the mass model needs from the family's meshes), their
fit (:func:`reentry.mdo.surrogates.fit_xv_model` and :class:`GeometryModel`, both Gaussian RBF surfaces of
001 eq. 2) and the surfaces file that keeps the samples between runs."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from reentry.errors import InputError
from reentry.mdo.surrogates import fit_surface
from reentry.mdo.xv_aero import XV_INPUTS, XV_SMOOTHED_UP_TO_MACH

#: the shape box at l_f = 10 m that the response surfaces are sampled on (XV_INPUTS order, degrees). c_w up
#: to 2.85 m, so that every sampled wing's root trailing edge (0.6 l_f + c_w) stays ahead of the tails'
#: leading edge, which it reaches at c_w 3.0 m; beyond, the two cut the same hull stations and the panel
#: method's subsonic forces scatter (examples/trajopt/xv_response_surfaces.py's ``LOWER``). With c_w up to
#: 3.4 m (sampled to 3.55) the surfaces' held-out NMSE at Mach 0.3 and 0.9 (L/q, D/q, M/q at 001's four
#: (α, δ_e) points, 20 random vehicles of the box) had a median of 3.3e-2 and reached 0.21, 5 of the 24
#: within 1e-2; on the vehicles with c_w > 2.95 m the root-mean-square errors at α 0-8° were 1.9-2.9
#: times those below it for M/q, 0.8-1.9 times for L/q. Now 9.6e-3, at most 4.0e-2, 13 of 24 (those figures:
#: 25 samples, interpolating, the family's default intake; SMOOTHED_UP_TO_MACH has today's). 001's four
#: optima scale to c_w 2.50 m.
SHAPE_LOWER = (1.4, 0.30, 2.0, 2.4, 45.0)
SHAPE_UPPER = (2.2, 0.48, 5.0, 2.85, 60.0)
SHAPE_PARAMETERS = ("width", "height", "ramp", "chord", "sweep")  # NLP names of the XV_INPUTS
#: the box the surfaces are sampled in: the design box widened by 15 % of its size on each side, so that the
#: optimizer's corners (where minimum mass drives a design) lie inside the samples' hull rather than where
#: the Gaussians of eq. 2 decay to their mean (measured on the first fits: the elevon's moment derivative
#: at a corner came out +1.7 and −0.01 m³/rad at Mach 0.7 and 1.1, where the analysis gives −12 and −10)
SAMPLE_MARGIN = 0.15
SAMPLE_LOWER = tuple(lo - SAMPLE_MARGIN * (hi - lo) for lo, hi in zip(SHAPE_LOWER, SHAPE_UPPER, strict=True))
SAMPLE_UPPER = tuple(hi + SAMPLE_MARGIN * (hi - lo) for lo, hi in zip(SHAPE_LOWER, SHAPE_UPPER, strict=True))
GEOMETRY_OUTPUTS = ("body_area", "fuselage_volume", "x_body", "x_wing", "x_tail", "x_tank", "x_tps")


# ---------------------------------------------------------------------------------------------------
# geometry surfaces


def _family_parameters(shape, engine_count: int, fixed: Mapping | None = None) -> dict:
    """hypersonic_xv parameters of one shape row (XV_INPUTS order) at l_f = 10 m."""
    p = {**(fixed or {}), "fuselage_length_m": 10.0, "engine_count": int(engine_count)}
    p.update(zip(XV_INPUTS, map(float, shape), strict=True))
    return p


def geometry_samples(shapes, engine_count: int = 2, fixed: Mapping | None = None) -> np.ndarray:
    """The :data:`GEOMETRY_OUTPUTS` of the family's meshes at l_f = 10 m, one row per shape (n, 7):
    fuselage wetted area [m²] (tags fuselage_*, base), hull volume [m³], and the x of the centroids [m]
    of the fuselage shell, wings (with elevons), tails, tank (fuselage shell without the base) and TPS
    (lower fuselage and wings) — the placements of :mod:`reentry.mass.hypersonic`."""
    from reentry.geometry.families import get_family, vehicle_geometry
    from reentry.geometry.families.hypersonic_xv import fuselage_volume
    from reentry.mass.model import shell_placement

    family = get_family("hypersonic_xv")
    wings = ("wing_right", "wing_left", "elevon_right", "elevon_left")
    groups = (
        ("fuselage_lower", "fuselage_upper", "base"),
        wings,
        ("tail_right", "tail_left"),
        ("fuselage_lower", "fuselage_upper"),
        ("fuselage_lower", *wings),
    )
    rows = []
    for shape in np.atleast_2d(np.asarray(shapes, float)):
        params = _family_parameters(shape, engine_count, fixed)
        mesh, _ = vehicle_geometry("hypersonic_xv", params)
        area = mesh.area_of(*groups[0])
        volume = fuselage_volume(family.parse(params))
        xs = [shell_placement("x", 1.0, mesh, tags).position[0] for tags in groups]
        rows.append([area, volume, *xs])
    return np.asarray(rows, float)


@dataclass(frozen=True)
class GeometryModel:
    """RBF surfaces (:func:`reentry.mdo.surrogates.fit_surface`) of :data:`GEOMETRY_OUTPUTS` over the
    shape at l_f = 10 m; :meth:`values` scales them to l_f (areas l², volume l³, positions l)."""

    surfaces: Mapping[str, object]

    @classmethod
    def fit(cls, shapes, samples) -> GeometryModel:
        s = np.asarray(samples, float)
        return cls(
            {
                name: fit_surface(shapes, s[:, j], SAMPLE_LOWER, SAMPLE_UPPER, XV_INPUTS, anisotropic=False)
                for j, name in enumerate(GEOMETRY_OUTPUTS)
            }
        )

    def values(self, shape, length, xp=np) -> dict:
        """The outputs of ``shape`` (five values, XV_INPUTS order, at l_f = 10 m) for fuselage length
        ``length`` [m] (symbols with ``xp=casadi``)."""
        k = length / 10.0
        power = {"body_area": 2, "fuselage_volume": 3}
        return {n: s.evaluate(shape, xp=xp) * k ** power.get(n, 1) for n, s in self.surfaces.items()}


#: format of the surfaces file (aerodynamics and geometry), bumped when the sampled analysis changes
#: (6: the subsonic panel method on xv_aero's one airframe layout for every vehicle; 7: the box's c_w up to
#: 2.85 m, :data:`SHAPE_UPPER`)
SURFACES_VERSION = 7
#: version of what :func:`fit_surfaces` makes of the samples (part of a co-design's step-record key, not of
#: the samples' key: the samples stay valid). 2: the α = 8° points up to Mach 1.1 fitted as analysed. Until
#: then they were replaced by the extension of the 0° and 4° points (lift and moment linear in α, drag
#: parabolic), because the union meshes' α = 8° solutions scattered (L/q −11.6 to 6.3 m² at Mach 0.3).
#: Since the one airframe layout and the jump cut the points are sound (L/q 3.1–5.5 m² at Mach 0.3 over
#: the study's 25 vehicles, |L₈ − 2L₄ + L₀| at most 0.09 m²), and the extension is the larger error: 5-fold
#: held-out NMSE against the analysed α = 8° values, fitted / extended, D/q 2.5e-2 / 1.6e-1 (Mach 0.3),
#: 8.2e-2 / 7.5e-1 (0.9); M/q 1.5e-2 / 3.2e-2 (0.3), 4.3e-2 / 7.0e-1 (1.1). 3: the surfaces up to Mach 1.1
#: take a ridge chosen by leave-one-out (:data:`SMOOTHED_UP_TO_MACH`).
FIT_VERSION = 3
#: the surfaces up to this Mach number (the subsonic panel method's, whose forces scatter between nearby
#: vehicles) are fitted with a ridge λ from :data:`~reentry.mdo.surrogates.SMOOTHING`, chosen by leave-one-out
#: with ε (λ = 0 among them: interpolation where it predicts best); the inclination methods' interpolate.
#: Held-out NMSE of the 24 Mach 0.3 and 0.9 surfaces (L/q, D/q, M/q at 001's four (α, δ_e) points) on 20
#: random vehicles of the design box, analysed as the study samples them (the intake of 001's Table 3),
#: interpolating → ridge: the study's 25 samples (its count until then) median 8.8e-3 → 5.8e-3, worst
#: 4.0e-2 → 2.7e-2, 16 → 17 within 1e-2; its 30 now, 7.3e-3 → 5.2e-3, 9.7e-2 → 3.9e-2, 14 → 20. The shipped
#: XV model's value (examples/trajopt/xv_response_surfaces.py), one constant for both
SMOOTHED_UP_TO_MACH = XV_SMOOTHED_UP_TO_MACH
#: Mach numbers of the study's surfaces: 001 Table 2's eight and four more between 1.1 and 3. Through 001's
#: eight alone the cubic spline over Mach overshoots in the 1.1-3 gap, after the transonic peak of the
#: blend (L/q 7.4 m² at Mach 1.5 against 5.8 at 1.1 and 1.6 at 3 for Table 3's vehicle at α 4°; D/q 1.42
#: against 0.93 and 0.36), a drag wall that no thrust crosses; the added points are surface-inclination
#: analyses, as cheap as Mach 3's.
STUDY_MACH = (0.3, 0.7, 0.9, 1.1, 1.3, 1.6, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0)


@dataclass(frozen=True)
class SurfaceSamples:
    """The analyses the surfaces are fitted on: ``shapes`` (n, 5) at l_f = 10 m (XV_INPUTS order),
    ``forces`` (:func:`~reentry.mdo.surrogates.xv_forces`' L/q, D/q, M/q, each (n, n_mach, 4)) at
    ``mach``, and ``geometry`` (:func:`geometry_samples`, (n, 7))."""

    shapes: np.ndarray
    mach: tuple[float, ...]
    forces: Mapping[str, np.ndarray]
    geometry: np.ndarray

    def to_dict(self) -> dict:
        return {"shapes": self.shapes.tolist(), "mach": list(self.mach),
                "forces": {k: np.asarray(v).tolist() for k, v in self.forces.items()},
                "geometry": self.geometry.tolist()}  # fmt: skip

    @classmethod
    def from_dict(cls, d: Mapping) -> SurfaceSamples:
        forces = {k: np.asarray(v, float) for k, v in d["forces"].items()}
        return cls(np.asarray(d["shapes"], float), tuple(map(float, d["mach"])), forces,
                   np.asarray(d["geometry"], float))  # fmt: skip


def sample_surfaces(shapes, engine_count: int, fixed: Mapping, progress=None) -> SurfaceSamples:
    """The analyses of the family's vehicles at ``shapes`` (n, 5), l_f = 10 m: aerodynamics at
    :data:`STUDY_MACH` and 001's (α, δ_e) points on ``fixed``'s mesh, geometry on the family's default
    mesh (the numeric mass model's); ``progress(done, total)`` is told after each vehicle. A vehicle whose
    analysis fails its own check (a drag that is not positive, or forces ten times the samples' median: the
    panel method broken on that geometry) is left out."""
    from reentry.mdo.xv_aero import xv_forces

    shapes = np.atleast_2d(np.asarray(shapes, float))
    rows = []
    for i, row in enumerate(shapes):
        rows.append(xv_forces(row[None, :], STUDY_MACH, fixed={**fixed, "engine_count": engine_count}))
        if progress is not None:
            progress(i + 1, shapes.shape[0])
    forces = {k: np.concatenate([r[k] for r in rows]) for k in rows[0]}
    values = np.stack([forces[k] for k in forces])
    good = np.all(forces["D/q"] > 0.0, axis=(1, 2)) & np.all(np.isfinite(values), axis=(0, 2, 3))
    # and one whose forces are out of all proportion to the others' (a solve near singular: L/q of 10⁶ m²)
    peak = np.abs(values).max(axis=(2, 3))  # (outputs, n)
    good &= np.all(peak <= 10.0 * np.median(peak, axis=1, keepdims=True), axis=0)
    if good.sum() < max(8, 0.6 * good.size):
        raise InputError(
            "surfaces", f"only {int(good.sum())} of {good.size} sampled vehicles analysed soundly"
        )
    shapes = shapes[good]
    mesh = {k: v for k, v in fixed.items() if k not in ("panel_size_m", "wing_resolution")}
    geometry = geometry_samples(shapes, engine_count, mesh)
    return SurfaceSamples(shapes, STUDY_MACH, {k: v[good] for k, v in forces.items()}, geometry)


def fit_surfaces(samples: SurfaceSamples):
    """The aerodynamic model (:func:`reentry.mdo.surrogates.fit_xv_model`) and the
    :class:`GeometryModel` through ``samples``, in the sampling box. One shape parameter per surface
    (``anisotropic=False``): on the study's 25 vehicles the per-input widths of the Nelder–Mead search
    (11.4 against 0.7 CPU-s for the 144 surfaces) lowered the held-out median NMSE of the Mach 0.3 and 0.9
    surfaces only from 9.6e-3 to 7.7e-3 (15 of 24 within 1e-2 against 13), and on the tests' 10 vehicles
    the simulated guess's 2 s RK4 steps over its first 100 s then missed an adaptive integration's speed
    by 4.2e-4 of it, against 1.3e-5. Every sampled point is fitted as analysed, α = 8° below Mach 1.1
    included (see :data:`FIT_VERSION`), with a ridge up to :data:`SMOOTHED_UP_TO_MACH`."""
    from reentry.mdo.xv_aero import fit_xv_model, xv_screen

    forces, _ = xv_screen(dict(samples.forces))  # the panel method's gross failures left out per surface
    forces = {k: np.array(v, float) for k, v in forces.items()}
    aero = fit_xv_model(
        samples.shapes, forces, SAMPLE_LOWER, SAMPLE_UPPER, samples.mach, anisotropic=False,
        smoothed_up_to_mach=SMOOTHED_UP_TO_MACH,
    )  # fmt: skip
    geometry = GeometryModel.fit(samples.shapes, samples.geometry)
    return aero, geometry


def save_surfaces(path: str | Path, key: Mapping, samples: SurfaceSamples) -> Path:
    """Write the samples as JSON with the ``key`` they were analysed for (the fit is repeated on reading:
    it is deterministic and takes seconds)."""
    import json

    data = {"key": dict(key), "samples": samples.to_dict()}
    path = Path(path)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data))
    tmp.replace(path)  # a kill mid-write leaves the old file or none, never half of one
    return path


def load_samples(path: str | Path, key: Mapping) -> SurfaceSamples | None:
    """The samples :func:`save_surfaces` wrote for the same ``key`` (None: no file, another key, or a
    file that does not read as one)."""
    import json

    path = Path(path)
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
        if data.get("key") != json.loads(json.dumps(dict(key))):
            return None
        samples = SurfaceSamples.from_dict(data["samples"])
    except (ValueError, KeyError, TypeError, InputError):
        return None
    if samples.geometry.shape != (samples.shapes.shape[0], len(GEOMETRY_OUTPUTS)):
        return None
    return samples
