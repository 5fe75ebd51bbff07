"""Coarsening a closed mesh for the panel method (:mod:`reentry.geometry.remesh`)."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.geometry.mesh import MeshError
from reentry.geometry.primitives import sphere
from reentry.geometry.remesh import coarsened, nearest_panels


@pytest.fixture(scope="module")
def glider():
    from reentry.config import load_case
    from reentry.geometry import vehicle_mesh

    case = load_case("examples/vehicles/glider.toml")
    return vehicle_mesh(case.vehicle.family, {**case.vehicle.parameters, "panel_size_m": 0.25})


def test_coarsened_glider_keeps_closedness_tags_area_and_volume(glider):
    """A 3,300-triangle glider to 2,000 panels: closed and consistently oriented (Σ A n = 0), every tag
    kept, wetted area within 0.5 % and volume within 0.1 % (the collapse error bound keeps the shape)."""
    tri = glider.triangulated()
    coarse = coarsened(tri, 2000)
    assert 1900 <= coarse.n_panels <= 2000
    assert coarse.is_closed and coarse.is_consistently_oriented
    assert np.abs(coarse.area_vectors.sum(axis=0)).max() < 1e-10 * coarse.wetted_area
    assert set(coarse.tag_names) == set(glider.tag_names)
    assert set(np.unique(coarse.tags)) == set(np.unique(glider.tags))
    assert coarse.wetted_area == pytest.approx(glider.wetted_area, rel=5e-3)
    assert coarse.volume == pytest.approx(glider.volume, rel=1e-3)
    assert coarse.reference == glider.reference
    for tag in glider.tag_names:
        assert coarse.area_of(tag) == pytest.approx(glider.area_of(tag), rel=0.02)


def test_nearest_panels_stay_on_their_tag(glider):
    coarse = coarsened(glider, 1500)
    where = nearest_panels(glider, coarse)
    assert where.shape == (glider.n_panels,)
    assert np.all(coarse.tags[where] == glider.tags)


def test_small_mesh_unchanged_and_bad_targets_refused():
    m = sphere(1.0, 16)
    assert coarsened(m, m.n_panels) is m
    with pytest.raises(MeshError, match="at least 50"):
        coarsened(m, 10)
    with pytest.raises(MeshError, match="closed"):
        coarsened(m.subset(np.arange(m.n_panels) > 3), 50)
