"""Databases summed over separately built parts equal the full evaluation of every control combination
(1e-12: round-off of the panel sums), the build records when and why that is refused, and checkpoints
of parts resume."""

from __future__ import annotations

import json

import numpy as np
import pytest

from reentry.aero import FrictionModel, PressureModel, SurfaceMethods
from reentry.aero.database import FamilyBuilder, Grid, build_database, evaluate_mesh
from reentry.aero.database_build import NotAdditive, _check_apart, additive_refusal
from reentry.geometry import Reference

REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)
COARSE = {"n_theta": 32, "fin_resolution": 6}
MODELS = {
    "modified_newtonian": PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=()),
    "tangent_cone": PressureModel(SurfaceMethods("tangent_cone", "prandtl_meyer")),
}
KEYS = ("CA", "CY", "CN", "Cl", "Cm", "Cn")


@pytest.mark.parametrize("method", list(MODELS))
def test_sum_over_fin_groups_equals_full_evaluation(method):
    model = MODELS[method]
    grid = Grid(
        (3.0, 12.0),
        tuple(np.radians([0.0, 25.0, 70.0, 140.0])),
        tuple(np.radians([0.0, 4.0])),
        controls={"front_fin_deg": (-90.0, 20.0, 90.0), "rear_fin_deg": (-60.0, 50.0, 120.0)},
    )
    builder = FamilyBuilder("starship", COARSE, REF)
    db = build_database(builder, grid, model, progress=False)
    assert db.attrs["build"].startswith("additive")
    for f in grid.controls["front_fin_deg"]:
        for r in grid.controls["rear_fin_deg"]:
            full = evaluate_mesh(builder({"front_fin_deg": f, "rear_fin_deg": r}), grid, model, None, REF)
            sel = db.dataset.sel(front_fin_deg=f, rear_fin_deg=r)
            for k in KEYS:
                np.testing.assert_allclose(sel[k].values, full[k], rtol=0, atol=1e-12)


def test_one_control_axis_keeps_the_other_group_at_its_parameter():
    grid = Grid((6.0,), tuple(np.radians([10.0, 60.0])), controls={"rear_fin_deg": (-30.0, 40.0)})
    builder = FamilyBuilder("starship", {**COARSE, "front_fin_deg": -35.0}, REF)
    db = build_database(builder, grid, MODELS["modified_newtonian"], progress=False)
    assert db.attrs["build"].startswith("additive")
    full = evaluate_mesh(builder({"rear_fin_deg": 40.0}), grid, MODELS["modified_newtonian"], None, REF)
    np.testing.assert_allclose(db.dataset["Cm"].sel(rear_fin_deg=40.0).values, full["Cm"], rtol=0, atol=1e-12)


def test_refusals_name_their_reason():
    grid = Grid((6.0,), (0.1,), controls={"rear_fin_deg": (0.0, 10.0)})
    b = FamilyBuilder("starship", COARSE, REF)
    assert "skin friction" in additive_refusal(b, grid, FrictionModel(), None)
    assert "panel method" in additive_refusal(b, grid, None, object())

    class Custom(FamilyBuilder):
        def __call__(self, controls):
            return super().__call__(controls)

    assert "plain FamilyBuilder" in additive_refusal(Custom("starship", COARSE, REF), grid, None, None)
    shape = Grid((6.0,), (0.1,), controls={"fin_thickness_ratio": (0.08, 0.1)})
    assert "not a part control" in additive_refusal(b, shape, None, None)
    xv = Grid((6.0,), (0.1,), controls={"elevon_deg": (0.0, 10.0)})
    assert "no separately built parts" in additive_refusal(FamilyBuilder("hypersonic_xv"), xv, None, None)
    assert additive_refusal(b, grid, None, None) is None


def test_touching_groups_are_refused():
    apart = {"a": np.array([[0.0, 0, 0], [1, 1, 1]]), "b": np.array([[2.0, 0, 0], [3, 1, 1]])}
    _check_apart(apart, 3.0)
    touching = {**apart, "b": np.array([[0.5, 0.5, 0.5], [3, 1, 1]])}
    with pytest.raises(NotAdditive, match="a and b may touch"):
        _check_apart(touching, 3.0)


def test_refused_build_is_the_full_one_and_says_why():
    grid = Grid((6.0,), tuple(np.radians([20.0])), altitude=(40e3,), controls={"rear_fin_deg": (0.0, 30.0)})
    db = build_database(
        FamilyBuilder("starship", COARSE, REF),
        grid,
        MODELS["modified_newtonian"],
        FrictionModel(),
        progress=False,
    )
    assert db.attrs["build"].startswith("every control combination") and "skin friction" in db.attrs["build"]
    assert json.loads(db.attrs["friction"]) is not None


def test_checkpointed_parts_resume(tmp_path):
    grid = Grid((5.0,), tuple(np.radians([0.0, 45.0])), controls={"front_fin_deg": (-40.0, 0.0, 40.0)})
    b = FamilyBuilder("starship", COARSE, REF)
    first = build_database(b, grid, MODELS["modified_newtonian"], checkpoint=tmp_path / "p", progress=False)
    files = sorted(p.name for p in (tmp_path / "p").iterdir())
    parts = ["fixed_000000.npz", "part_000000.npz", "part_000001.npz", "part_000002.npz"]
    assert files == ["fingerprint.txt", *parts]
    (tmp_path / "p" / "part_000001.npz").unlink()  # as if killed before it finished
    second = build_database(b, grid, MODELS["modified_newtonian"], checkpoint=tmp_path / "p", progress=False)
    np.testing.assert_array_equal(second.dataset["Cm"].values, first.dataset["Cm"].values)
