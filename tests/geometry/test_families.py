"""Vehicle families: defaults reproduce the seeds' published dimensions; every sampled parameter set
inside the bounds gives a valid closed mesh or a clear error naming the parameter."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from reentry.errors import InputError, MeshError, ParameterError
from reentry.geometry import FAMILIES, build_family

VEHICLES = ("glider", "hypersonic_xv", "starship", "space_rescue", "launcher")
# coarse resolution keeps 200 samples per family fast; topology does not depend on it (the resolutions
# are the bounds' minima where a family has them: the same samples are refused as at 0.3 m / 32 panels
# around / 6 per chord, measured; 15 CPU-s for the five families instead of 21)
COARSE = {
    "glider": {"panel_size_m": 0.35},
    "hypersonic_xv": {"panel_size_m": 0.6, "wing_resolution": 4},
    "starship": {"n_theta": 16, "fin_resolution": 4},
    "space_rescue": {"panel_size_m": 0.6, "fin_resolution": 4},
    "launcher": {"n_theta": 16, "fin_resolution": 4},
}


def _valid(mesh) -> None:
    assert mesh.is_closed, "not closed"
    assert mesh.is_consistently_oriented, "inconsistent orientation"
    assert mesh.volume > 0.0, "normals not outward"
    assert np.all(mesh.areas > 1e-12 * mesh.areas.mean()), "degenerate panels"
    np.testing.assert_allclose(mesh.area_vectors.sum(axis=0), 0.0, atol=1e-9 * mesh.wetted_area)


def test_registry_matches_the_case_file_schema():
    from reentry.config import FAMILIES as SCHEMA_FAMILIES

    assert set(SCHEMA_FAMILIES) == set(FAMILIES)


@pytest.mark.parametrize("name", FAMILIES)
def test_defaults_are_inside_the_bounds_and_build(name):
    fam = FAMILIES[name]
    assert fam.parameters.from_mapping(fam.defaults().as_dict()) == fam.defaults()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _valid(fam.build())


@pytest.mark.parametrize("name", VEHICLES)
def test_property_sampled_parameters_give_valid_meshes(name):
    """≥ 200 valid random parameter sets per family (seeded); the others must be one-line errors that
    name a parameter (combinations that cannot form a body)."""
    fam = FAMILIES[name]
    rng = np.random.default_rng(2026)
    bounds = {k: v for k, v in fam.bounds().items() if k not in COARSE[name]}
    valid = refused = 0
    while valid < 200:
        assert valid + refused < 400, f"only {valid} of {valid + refused} samples form a body"
        values = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in bounds.items()} | COARSE[name]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                mesh = fam.build(values)
        except InputError as exc:
            msg = str(exc)
            assert "\n" not in msg
            assert exc.name in bounds or any(k in msg for k in bounds), msg
            refused += 1
            continue
        _valid(mesh)
        valid += 1


def test_glider_configuration_b_of_000():
    """000 §4 and Table 3, configuration (B): l 9.252 m, w_s 8.6 m, R_N 0.469 m, θ_w 40°;
    000 §4: S_ref 44.6 m², l_ref 6.22 m. Tolerance 2 %: our planform and MAC are computed, not set."""
    m = build_family("glider")
    bb = m.bounding_box
    assert bb[1, 0] - bb[0, 0] == pytest.approx(9.252, rel=1e-9)
    assert bb[1, 1] - bb[0, 1] == pytest.approx(8.6, rel=1e-6)
    assert m.reference.area == pytest.approx(44.6, rel=0.02)
    assert m.reference.length == pytest.approx(6.22, rel=0.02)
    assert m.reference.moment_point[0] == pytest.approx(0.55 * 9.252)
    assert set(m.tag_names) == {"nose", "wing_body", "winglet"}
    assert all(m.is_triangle.sum() < 0.2 * m.n_panels for _ in [0])  # structured quadrilaterals
    assert 5000 < m.n_panels < 8000  # 000 §3.3: 6282 panels at 120 mm
    # winglets bent up: their outer edge is higher than the wing at the hinge
    tip = m.select("winglet")
    assert tip.vertices[:, 2].max() > 0.3


def test_glider_is_one_sheet_of_quadrilaterals():
    m = build_family("glider", {"panel_size_m": 0.2})
    # a closed surface homeomorphic to a sphere: Euler characteristic V - E + F = 2
    a, b = m._edges()
    edges = np.unique(np.minimum(a, b) * m.n_vertices + np.maximum(a, b)).size
    assert m.n_vertices - edges + m.n_panels == 2


def test_starship_of_002():
    """002 §3.1 and Table 1: 51 m body, 9 m diameter, fins to 55 m overall; ~16,800 triangles;
    S_ref = π 4.5² (Table 1 rounds to 64 m²), l_ref 9 m, moment point 25 m aft of the nose."""
    m = build_family("starship")
    assert m.bounding_box[1, 0] == pytest.approx(55.0, abs=0.8)
    assert m.n_panels == pytest.approx(16_800, rel=0.1)
    assert m.reference.area == pytest.approx(64.0, rel=0.01)
    assert m.reference.length == 9.0 and m.reference.moment_point == (25.0, 0.0, 0.0)
    assert {"fin_front_left", "fin_front_right", "fin_rear_left", "fin_rear_right", "fin_dorsal"} <= set(
        m.tag_names
    )


@pytest.mark.parametrize(("front", "rear"), [(-90.0, -60.0), (90.0, 120.0), (-45.0, -36.0)])
def test_starship_fin_deflection_convention(front, rear):
    """Negative control angles turn the fins up (002 §3.1), positive down."""
    flat = build_family("starship", {"n_theta": 32, "fin_resolution": 6})
    turned = build_family(
        "starship", {"n_theta": 32, "fin_resolution": 6, "front_fin_deg": front, "rear_fin_deg": rear}
    )
    for tag, angle in (("fin_front_right", front), ("fin_rear_right", rear)):
        z0 = flat.select(tag).centroids[:, 2].mean()
        z1 = turned.select(tag).centroids[:, 2].mean()
        assert np.sign(z1 - z0) == -np.sign(angle)


def test_hypersonic_xv_table_3_vehicles_of_001():
    two = build_family("hypersonic_xv")
    assert two.select("fuselage_upper", "fuselage_lower", "base").bounding_box[1, 0] == pytest.approx(
        11.97, rel=1e-6
    )
    assert sum("engine" in t for t in two.tag_names) == 3  # engine, inlet, exit faces
    four = build_family(
        "hypersonic_xv",
        {
            "fuselage_length_m": 12.39,
            "fuselage_width_m": 1.97,
            "fuselage_height_m": 0.37,
            "wing_root_chord_m": 3.10,
            "wing_sweep_deg": 55.7,
            "engine_count": 4,
            "engine_intake_area_m2": 0.528,
        },
    )
    assert four.area_of("engine_inlet") == pytest.approx(4 * 0.528, rel=0.05)
    assert two.area_of("engine_inlet") == pytest.approx(2 * 0.393, rel=0.05)


def test_hypersonic_xv_fuselage_depth_ratio_deepens_the_hull_only():
    from reentry.geometry.families.hypersonic_xv import HypersonicXVParameters, fuselage_depth

    flat = build_family("hypersonic_xv", {"panel_size_m": 0.3})
    deep = build_family("hypersonic_xv", {"panel_size_m": 0.3, "fuselage_depth_ratio": 2.0})
    assert fuselage_depth(HypersonicXVParameters(fuselage_depth_ratio=2.0)) == pytest.approx(0.72)
    hull = ("fuselage_upper", "fuselage_lower", "base")

    def extent(mesh, axis):
        box = mesh.select(*hull).bounding_box
        return box[1, axis] - box[0, axis]

    assert 0.33 < extent(flat, 2) <= 0.36  # h_f is the full depth by default (0.340 m)
    assert extent(deep, 2) == pytest.approx(2.0 * extent(flat, 2), rel=0.02)
    assert extent(deep, 1) == pytest.approx(extent(flat, 1), rel=1e-6)  # width and length kept
    assert extent(deep, 0) == pytest.approx(extent(flat, 0), rel=1e-6)
    assert deep.area_of("engine_inlet") == pytest.approx(flat.area_of("engine_inlet"), rel=0.01)


def test_elevon_deflection_moves_the_trailing_edge_down():
    up = build_family("hypersonic_xv", {"elevon_deg": -10.0, "panel_size_m": 0.3})
    down = build_family("hypersonic_xv", {"elevon_deg": 10.0, "panel_size_m": 0.3})

    # elevon chord 25 % of the tip chord (0.19 m): ±10° moves its trailing edge by ±0.033 m
    def trailing_edge_z(mesh):
        v = mesh.select("elevon_right").vertices
        return v[np.argmax(v[:, 0]), 2]

    assert trailing_edge_z(down) < trailing_edge_z(up) - 0.05


def test_space_rescue_of_003():
    """003 §2: flat-bottomed delta of aspect ratio 1.0, 9 m long (mid-length 4.5 m), R_n 0.35 m."""
    m = build_family("space_rescue")
    span = m.bounding_box[1, 1] - m.bounding_box[0, 1]
    assert span**2 / m.reference.area == pytest.approx(1.0, rel=0.05)
    assert {"nose", "lower", "cabin", "base", "fin_left", "fin_right"} <= set(m.tag_names)
    lower = m.select("lower")
    assert np.mean(lower.normals[:, 2]) < -0.95  # flat bottom


def test_launcher_table_1_of_004():
    m = build_family("launcher")
    r = np.hypot(m.vertices[:, 1], m.vertices[:, 2])
    body = m.select("first_stage")
    assert np.hypot(body.vertices[:, 1], body.vertices[:, 2]).max() == pytest.approx(1.25, rel=1e-3)
    up = m.select("upper_stage")
    assert np.hypot(up.vertices[:, 1], up.vertices[:, 2]).max() == pytest.approx(0.65, rel=1e-3)
    assert r.max() == pytest.approx(1.25 + 0.537, rel=0.02)  # fin tips: wetted semi-span (Table 5 case 4)
    assert [t for t in m.tag_names if t.startswith("fin_")] == ["fin_1", "fin_2", "fin_3", "fin_4"]
    assert m.area_of("base") == pytest.approx(math.pi * 1.25**2, rel=0.01)


@pytest.mark.parametrize(
    ("name", "values", "fragment"),
    [
        ("glider", {"span_m": 30.0}, "span_m: 30 is outside [5, 11]"),
        ("glider", {"nose_radius_m": float("nan")}, "nose_radius_m: nan is not a finite number"),
        ("glider", {"wingspan": 8.0}, "wingspan: unknown parameter"),
        ("glider", {"span_m": "wide"}, "span_m: expected a number, got 'wide'"),
        ("glider", {"span_m": True}, "span_m: expected a number, got True"),
        ("starship", {"n_theta": 40.5}, "n_theta: expected a whole number, got 40.5"),
        ("starship", {"dorsal_fin": 1}, "dorsal_fin: expected true or false, got 1"),
        ("sphere", {"radius_m": 0.0}, "radius_m: 0 is outside (0, 1000]"),
        (
            "glider",
            {
                "span_m": 5.0,
                "length_m": 12.0,
                "fore_overhang_ratio": 0.5,
                "strake_sweep_deg": 72.0,
                "nose_radius_m": 0.5,
                "nose_blend": 3.0,
            },
            "span_m: 5.0 is too small",
        ),
        ("starship", {"rear_fin_deg": 150.0}, "rear_fin_deg: 150 is outside [-60, 120]"),
        (
            "starship",
            {"body_length_m": 48.0, "rear_fin_x_m": 39.0, "rear_root_chord_m": 12.0},
            "runs past the base",
        ),
        ("launcher", {"fin_span_m": 1.2, "fin_sweep_deg": 45.0, "fin_root_chord_m": 1.0}, "fin_span_m x tan"),
        ("hypersonic_xv", {"engine_count": 9}, "engine_count"),
        ("capsule", {"max_radius_m": 6.0}, "max_radius_m 6.0 cannot exceed nose_radius_m"),
    ],
)
def test_bad_parameters_give_one_line_naming_the_parameter(name, values, fragment):
    with pytest.raises((ParameterError, MeshError)) as err:
        build_family(name, values)
    assert fragment in str(err.value) and "\n" not in str(err.value)
    if isinstance(err.value, ParameterError):
        assert err.value.name == fragment.split(":")[0] or err.value.name in str(err.value)
