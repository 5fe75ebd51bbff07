from __future__ import annotations

import numpy as np
import pytest

from reentry.aero import (
    FlightConditions,
    FrictionModel,
    PressureModel,
    SurfaceMethods,
    inclination_coefficients,
    sim_preset,
)
from reentry.aero.friction import wall_shear
from reentry.cases.build import pressure_models
from reentry.config import AeroSpec
from reentry.geometry import Reference, build_family
from reentry.geometry.primitives import flat_plate


def test_flight_conditions_validation():
    with pytest.raises(ValueError, match="Mach number must be positive"):
        FlightConditions.grid(0.0, 0.0)
    with pytest.raises(ValueError, match="alpha contains NaN"):
        FlightConditions(np.array([5.0]), np.array([np.nan]), np.array([0.0]), np.array([np.nan]))
    g = FlightConditions.grid([2.0, 3.0], [0.0, 0.1, 0.2])
    assert g.size == 6 and list(g.mach) == [2.0] * 3 + [3.0] * 3


def test_wind_axes_from_body_axes():
    mesh = build_family("glider", {"panel_size_m": 0.3})
    c = inclination_coefficients(mesh, FlightConditions.grid(10.0, np.radians(30.0)), sim_preset("SIM-II"))
    a = np.radians(30.0)
    assert c.CL[0] == pytest.approx(c.CN[0] * np.cos(a) - c.CA[0] * np.sin(a))
    assert c.CD[0] == pytest.approx(c.CN[0] * np.sin(a) + c.CA[0] * np.cos(a))


def test_moment_transfer_002_eq13():
    """C_m,CoM = C_m,ref + (X_ref − X_CoM)/l C_N with 002's forward-positive X (our x is aft)."""
    mesh = build_family("starship", {"n_theta": 32, "fin_resolution": 6}).with_reference(
        Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)
    )
    c = inclination_coefficients(mesh, FlightConditions.grid(15.0, np.radians([20.0, 50.0, 80.0])))
    moved = c.about((27.5, 0.0, 0.0))
    x_ref, x_com = -25.0, -27.5  # 002's frame
    np.testing.assert_allclose(moved.Cm, c.Cm + (x_ref - x_com) / 9.0 * c.CN, rtol=1e-12)
    # and it equals integrating about the new point directly
    direct = inclination_coefficients(
        mesh.with_reference(Reference(64.0, 9.0, (27.5, 0.0, 0.0), 9.0)), c.conditions
    )
    np.testing.assert_allclose(moved.Cm, direct.Cm, rtol=1e-10, atol=1e-12)


def test_per_tag_methods_change_only_those_panels():
    mesh = build_family("glider", {"panel_size_m": 0.3})
    cond = FlightConditions.grid(10.0, np.radians(20.0))
    sim1 = inclination_coefficients(mesh, cond, sim_preset("SIM-I"))
    sim2 = inclination_coefficients(mesh, cond, sim_preset("SIM-II"))
    assert sim1.CN[0] != pytest.approx(sim2.CN[0], rel=1e-4)
    forced = sim_preset("SIM-I").overridden(compression="tangent_wedge")
    assert forced.methods_for("nose").compression == "tangent_wedge"


def test_models_from_vehicle_file_spec():
    spec = AeroSpec(preset="SIM-II", tags={"winglet": {"expansion": "vacuum"}}, friction=True)
    model, friction = pressure_models(spec)
    assert model.methods_for("wing_body").compression == "tangent_wedge"
    assert model.methods_for("nose").compression == "modified_newtonian"
    assert model.methods_for("winglet").expansion == "vacuum"
    assert friction is not None and friction.transition_reynolds == 1e6


def test_blasius_limit_of_laminar_friction():
    """At low Mach with the wall at the edge temperature, Eckert's reference temperature is the edge
    temperature and c_f = 0.664 / sqrt(Re_x) (Blasius) on a plate parallel to the flow."""
    m, p, t = np.array([0.05]), np.array([101325.0]), np.array([288.15])
    x = np.array([[0.5]])
    tau = wall_shear(
        np.zeros((1, 1)),
        np.zeros((1, 1), bool),
        x,
        m,
        p,
        t,
        FrictionModel(wall_temperature=288.15 * (1 + 0.2 * 0.05**2), state="laminar"),
    )
    from reentry.atmosphere import sutherland_viscosity

    rho = 101325.0 / (287.053 * 288.15)
    v = 0.05 * np.sqrt(1.4 * 287.053 * 288.15)
    re = rho * v * 0.5 / sutherland_viscosity(288.15)
    assert tau[0, 0] == pytest.approx(0.664 / np.sqrt(re), rel=2e-3)


def test_transition_raises_friction():
    m, p, t = np.array([6.0]), np.array([500.0]), np.array([230.0])
    x = np.array([[0.01, 5.0]])
    cp = np.full((1, 2), 0.05)
    w = np.ones((1, 2), bool)
    lam = wall_shear(cp, w, x, m, p, t, FrictionModel(state="laminar"))
    auto = wall_shear(cp, w, x, m, p, t, FrictionModel(transition_reynolds=1e5))
    assert auto[0, 0] == pytest.approx(lam[0, 0])  # short run: laminar
    assert auto[0, 1] > 2.0 * lam[0, 1]  # long run: turbulent


def test_friction_adds_drag_and_needs_altitude():
    plate = flat_plate(2.0, 1.0, 0.01, 0.25)
    model = PressureModel(SurfaceMethods("modified_newtonian", "prandtl_meyer"), base_tags=())
    cond = FlightConditions.grid(6.0, np.radians(5.0), 0.0, 30e3)
    bare = inclination_coefficients(plate, cond, model)
    rough = inclination_coefficients(plate, cond, model, FrictionModel())
    assert rough.CD[0] > bare.CD[0] * 1.01
    assert rough.CN[0] == pytest.approx(bare.CN[0], rel=0.02)
    with pytest.raises(ValueError, match="needs an altitude"):
        inclination_coefficients(plate, FlightConditions.grid(6.0, 0.1), model, FrictionModel())
