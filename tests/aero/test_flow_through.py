"""Flow-through faces (engine intake planes): no pressure and no friction in the external aerodynamics,
for every compression/expansion pair of the fused kernel (against the straightforward sum to 1e-12), in
the per-panel C_p, in the friction sums, and from the case file's ``[vehicle.aero]``."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from panel_reference import REF, random_mesh, reference_sums

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.inclination import pressure_coefficients, pressure_sums
from reentry.aero.model import FrictionModel
from reentry.aero.pressure import COMPRESSION, EXPANSION
from reentry.cases.build import pressure_models
from reentry.config.schema import AeroSpec
from reentry.errors import InputError
from reentry.geometry.mesh import Mesh

PAIRS = list(itertools.product(COMPRESSION, EXPANSION))
TAGS = ("nose", "body", "base", "inlet")


def _mesh(seed: int) -> Mesh:
    """A random closed convex polyhedron; its eight most forward-facing panels are the inlet."""
    mesh = random_mesh(seed)
    tags = mesh.tag_ids.copy()
    tags[np.argsort(mesh.normals[:, 0])[:8]] = 3
    return Mesh(mesh.vertices, mesh.panels, tags, TAGS, REF)


def _conditions(seed: int) -> FlightConditions:
    rng = np.random.default_rng(seed)
    return FlightConditions(
        np.concatenate([rng.uniform(1.1, 30.0, 30), [2.5, 2.5, 7.0]]),
        np.concatenate([rng.uniform(-0.5, 1.5, 30), [0.1, 0.1, 0.1]]),
        rng.uniform(-0.3, 0.3, 33),
        np.nan,
    )


@pytest.mark.parametrize(("compression", "expansion"), PAIRS)
def test_flow_through_faces_drop_out_of_every_method_pair(compression, expansion):
    mesh = _mesh(PAIRS.index((compression, expansion)))
    assert mesh.area_of("inlet") > 0.0
    cond = _conditions(5)
    model = PressureModel(
        SurfaceMethods(compression, expansion),
        {"nose": SurfaceMethods("modified_newtonian", "vacuum")},
        flow_through_tags=("inlet",),
    )
    got = pressure_sums(mesh, cond, model, REF)
    np.testing.assert_allclose(got, reference_sums(mesh, cond, model), rtol=0, atol=1e-12)
    solid = pressure_sums(mesh, cond, PressureModel(model.default, model.per_tag), REF)
    assert np.abs(got - solid).max() > 1e-3  # the inlet did carry a force


def test_per_panel_pressure_is_freestream_on_flow_through_faces():
    mesh = _mesh(1)
    model = PressureModel(flow_through_tags=("inlet",))
    cp = pressure_coefficients(mesh, FlightConditions.grid(4.0, [0.0, 0.2]), model)
    inlet = mesh.tags == "inlet"
    assert np.all(cp[:, inlet] == 0.0) and np.all(cp[:, ~inlet] != 0.0)


def test_no_friction_on_flow_through_faces():
    """Friction on the walls only. With the flow from below (α = 90°) the stagnation point is a wall
    panel either way, so opening the inlet only removes the inlet panels' shear, each of which adds a
    positive share to the drag (τ_w along the flow's projection on the panel)."""
    mesh = _mesh(2)
    cond = FlightConditions.grid(5.0, [0.5 * np.pi], 0.0, 25e3)
    f = FrictionModel(state="laminar")

    def friction_drag(model):
        viscous = inclination_coefficients(mesh, cond, model, f).CD
        return viscous - inclination_coefficients(mesh, cond, model).CD

    walls = friction_drag(PressureModel(flow_through_tags=("inlet",)))
    closed = friction_drag(PressureModel())
    assert 0.0 < walls[0] < closed[0]


def test_case_file_flow_through_tags_reach_the_pressure_model():
    spec = AeroSpec(flow_through_tags=["engine_inlet"], base_tags=["base", "engine_exit"])
    model, _ = pressure_models(spec)
    assert model.flow_through_tags == ("engine_inlet",) and model.base_tags == ("base", "engine_exit")
    assert pressure_models(AeroSpec())[0].flow_through_tags == ()
    assert model.overridden("tangent_cone").flow_through_tags == ("engine_inlet",)


def test_a_face_cannot_be_both_base_and_flow_through():
    with pytest.raises(InputError, match="both base and flow-through"):
        PressureModel(base_tags=("base", "engine_exit"), flow_through_tags=("engine_exit",))


def test_base_wake_from_a_subset_of_the_base_tags():
    """``base_wake`` true: every base tag sheds a wake; a list: only those (the 001 engine exits none)."""
    from pydantic import ValidationError

    from reentry.cases.build import regime_options

    tags = ["base", "engine_exit"]
    assert regime_options(AeroSpec(base_tags=tags, base_wake=True)).potential.base_tags == tuple(tags)
    assert regime_options(AeroSpec(base_tags=tags, base_wake=["base"])).potential.base_tags == ("base",)
    assert regime_options(AeroSpec(base_tags=tags)).potential.base_tags == ()
    with pytest.raises(ValidationError, match="not in base_tags"):
        AeroSpec(base_tags=["base"], base_wake=["engine_exit"])
