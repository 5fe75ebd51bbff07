"""Mass models: closure convergence, residual, cg/inertia carried, TPS rows, registry and bad input."""

import functools

import numpy as np
import pytest

from reentry.errors import InputError
from reentry.geometry.families import vehicle_geometry
from reentry.geometry.mesh import Reference
from reentry.geometry.vehicle import table_vehicle, vehicle_from_mesh
from reentry.mass import (
    MassBreakdown,
    MassItem,
    breakdown_at,
    close_gross,
    close_vehicle_mass,
    get_mass_model,
    mass_residual,
    vehicle_mass,
)

X = {"propellant_mass": 482.0, "engine_mass": 1751.0, "max_thrust": 46e3}


@functools.cache
def _vehicle(family: str):
    mesh, q = vehicle_geometry(family, {})
    return vehicle_from_mesh(family, family, {}, mesh, q)


def test_close_gross_fixed_point_of_a_linear_model():
    # m = 1000 + 0.2 m  ->  m = 1250
    def at(m):
        return MassBreakdown((MassItem("fixed", 1000.0, "s"), MassItem("frac", 0.2 * m, "s")))

    c = close_gross(at, 10.0)
    assert c.gross_mass == pytest.approx(1250.0, rel=1e-9)
    assert abs(c.residual) < 1e-9 and c.iterations < 40


def test_close_gross_refuses_a_design_that_does_not_close():
    with pytest.raises(InputError, match="gross_mass"):
        close_gross(lambda m: MassBreakdown((MassItem("x", 100.0 + 1.5 * m, "s"),)), 10.0)


def test_hypersonic_closure_residual_and_guess_independence():
    v = _vehicle("hypersonic_xv")
    a = close_vehicle_mass(v, guess=1000.0, **X)
    b = close_vehicle_mass(v, guess=9000.0, **X)
    assert a.gross_mass == pytest.approx(b.gross_mass, rel=1e-8)
    assert abs(mass_residual(v, a.gross_mass, **X)) < 1e-8
    assert mass_residual(v, 0.8 * a.gross_mass, **X) > 0.0 > mass_residual(v, 1.2 * a.gross_mass, **X)
    # units: subsystems 10 % of gross [kg]
    assert a.breakdown["subsystems"].mass == pytest.approx(0.1 * a.gross_mass)


def test_breakdown_carries_cg_and_inertia():
    v = _vehicle("hypersonic_xv")
    b = vehicle_mass(v, **X)
    assert 0.0 < b.cg[0] < v.length and abs(b.cg[1]) < 1e-9
    np.testing.assert_allclose(b.inertia, b.inertia.T, atol=1e-9)
    assert np.all(b.properties.principal_moments > 0.0)
    assert b.properties.mass == pytest.approx(b.total)
    # dropping the placements on append is explicit
    assert b.with_items(MassItem("extra", 1.0, "payload")).properties is None


def test_tps_rows_replace_the_model_estimate():
    v = _vehicle("hypersonic_xv")
    rows = (MassItem("TPS RCC", 40.0, "tps", "sizing"), MassItem("TPS LI-900", 60.0, "tps", "sizing"))
    b = vehicle_mass(v, tps_items=rows, **X)
    assert b.by_group()["tps"] == pytest.approx(100.0)
    assert "thermal protection system" not in [i.name for i in b.items]


def test_glider_and_launcher_models_registered_by_family():
    for fam in ("glider", "launcher", "hypersonic_xv"):
        assert get_mass_model(fam).name == fam
    g = vehicle_mass(_vehicle("glider"))
    assert g.total > 0 and all(i.source for i in g.items)
    launch = vehicle_mass(_vehicle("launcher"))
    assert launch["base vehicle"].mass == 50_754.0


def test_pure_function_of_frozen_inputs():
    v = _vehicle("hypersonic_xv")
    a, b = breakdown_at(v, 4000.0, **X), breakdown_at(v, 4000.0, **X)
    assert a.total == b.total and [i.mass for i in a.items] == [i.mass for i in b.items]


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda v: vehicle_mass(v, engine_mass=1.0, max_thrust=1.0), "propellant_mass"),
        (lambda v: vehicle_mass(v, wings=2, **X), "wings"),
        (lambda v: vehicle_mass(v, **{**X, "propellant_mass": -5.0}), "propellant_mass"),
        (lambda v: vehicle_mass(v, **{**X, "subsystem_fraction": 0.9}), "subsystem_fraction"),
        (lambda v: vehicle_mass(v, "no_such_model"), "mass_model"),
        (lambda v: vehicle_mass(v, tps_items=[3.0], **X), "tps_items"),
        (lambda v: mass_residual(v, 0.0, **X), "gross_mass"),
    ],
)
def test_bad_input_is_a_one_line_input_error(call, name):
    with pytest.raises(InputError) as err:
        call(_vehicle("hypersonic_xv"))
    assert err.value.name == name and "\n" not in str(err.value)


def test_table_vehicle_needs_a_model_and_a_mesh():
    v = table_vehicle("t", Reference(1.0, 1.0, (0.0, 0.0, 0.0)))
    with pytest.raises(InputError, match="mass_model"):
        vehicle_mass(v)
    with pytest.raises(InputError, match="mesh"):
        vehicle_mass(v, "hypersonic_xv", **X)
