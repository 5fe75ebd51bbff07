"""Heating correlations, panel heating, materials, TPS sizing, the thickness law and the cabin model."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from reentry.mass import tps_mass
from reentry.thermal.conduction import Layer, Stack, radiative_equilibrium_temperature, solve_conduction
from reentry.thermal.heating import (
    laminar_plate_heat_flux,
    panel_heating,
    stagnation_heat_flux,
    transition_length,
    turbulent_plate_heat_flux,
)
from reentry.thermal.materials import material, material_names
from reentry.thermal.tps import CabinModel, bilinear_thickness, size_insulation


@pytest.mark.parametrize(
    ("name", "rho", "cp", "k", "eps"),
    [("RCC", 1656.0, 775.0, 1.34, 0.9), ("HRSI", 144.0, 1047.0, 0.075, 0.85)],
)
def test_003_table_1_properties(name, rho, cp, k, eps):
    m = material(name)
    assert m.density == rho and m.emissivity == eps
    assert m.specific_heat(300.0) == pytest.approx(cp) and m.conductivity(300.0) == pytest.approx(k)


def test_li900_against_the_lockheed_room_temperature_values():
    # Purdue chemistry demo sheet 13.4 (Lockheed data): 0.028 BTU/(ft h °F) at 70 °F, 1 atm; 9 lb/ft³
    li = material("LI900")
    assert float(li.conductivity(294.26)) == pytest.approx(0.028 * 1.730735, rel=0.05)
    assert li.density == pytest.approx(9.0 * 16.01846, rel=2e-3)
    # conductivity and heat capacity rise with temperature (radiation through the fibres)
    t = np.linspace(300.0, 1600.0, 14)
    assert np.all(np.diff(li.conductivity(t)) > 0) and np.all(np.diff(li.specific_heat(t)) >= 0)


def test_000_use_limits_and_unknown_material():
    assert material("RCC").max_temperature == 1920.0 and material("LI900").max_temperature == 1644.0
    assert {"carbon_carbon", "aluminium_2024", "titanium_6al4v"} <= set(material_names())
    with pytest.raises(ValueError, match="unobtainium"):
        material("unobtainium")


def test_stagnation_correlation_scaling_003_eq_4_3():
    q = stagnation_heat_flux(1e-4, 7000.0, 0.35)
    assert q == pytest.approx(1.83e-4 / math.sqrt(0.35) * 1e-2 * 7000.0**3)
    assert stagnation_heat_flux(4e-4, 7000.0, 0.35) == pytest.approx(2 * q)
    assert stagnation_heat_flux(1e-4, 7000.0, 1.4) == pytest.approx(q / 2)
    assert stagnation_heat_flux(1e-4, 7000.0, 0.35, hw_h0=0.25) == pytest.approx(0.75 * q)


def test_plate_fluxes_fall_with_running_length_and_vanish_at_zero_incidence():
    x = np.array([0.5, 1.0, 4.0])
    lam = laminar_plate_heat_flux(1e-4, 6000.0, math.radians(40), x)
    assert np.all(np.diff(lam) < 0) and lam[0] / lam[2] == pytest.approx(math.sqrt(8.0))
    assert laminar_plate_heat_flux(1e-4, 6000.0, 0.0, 1.0) == 0.0
    turb = turbulent_plate_heat_flux(1e-4, np.array([3900.0, 4000.0]), math.radians(40), 1.0, 500.0)
    assert np.all(turb > 0) and turb[0] != pytest.approx(turb[1], rel=1e-6)  # two forms meet at 3962 m/s


def test_transition_length_falls_as_density_rises():
    xt = transition_length(np.array([1e-5, 1e-4, 1e-3]), 5000.0, 230.0, math.radians(40))
    assert np.all(xt > 0) and np.all(np.diff(xt) < 0)
    # Re_tr scales the length linearly
    assert transition_length(1e-4, 5000.0, 230.0, 0.7, 2e6) == pytest.approx(
        2 * transition_length(1e-4, 5000.0, 230.0, 0.7, 1e6)
    )


def _trajectory(n=5, density=1e-4, speed=6000.0, altitude=65e3, mach=20.0, duration=100.0):
    """A constant flight condition held for ``duration`` [s] (6 km/s at 65 km by default)."""
    from reentry.atmosphere import US76_ATMOSPHERE

    air = US76_ATMOSPHERE(np.full(n, altitude))
    return SimpleNamespace(
        time=np.linspace(0, duration, n),
        density=np.full(n, density),
        speed=np.full(n, speed),
        altitude=np.full(n, altitude),
        mach=np.full(n, mach),
        alpha=np.zeros(n),
        temperature=air.temperature,
        pressure=air.pressure,
        speed_of_sound=air.speed_of_sound,
    )


def test_panel_heating_on_a_sphere_nose_windward_and_leeward():
    from reentry.geometry.primitives import sphere

    mesh = sphere(0.5, 24)
    h = panel_heating(mesh, _trajectory(), 0.5, leeward_fraction=0.05)
    q = h.heat_flux[0]
    q0 = h.stagnation[0]
    front = np.argmin(mesh.normals[:, 0])  # normal against the flow (+x)
    assert q[front] == pytest.approx(q0, rel=0.02)
    back = mesh.normals[:, 0] > 0.1
    assert np.allclose(q[back], 0.05 * q0)
    assert q.max() <= q0 * (1 + 1e-12)
    assert h.heat_flux.shape == (5, mesh.n_panels) and h.windward[0, front] and not h.windward[0, back].any()


def test_hot_wall_slope_is_the_wall_temperature_derivative():
    """The panel fluxes' slope −∂q/∂T_w equals the finite difference between two wall temperatures (the
    forms are linear in h_w/h_0 at this speed) and the 0 K intercept is the same from both."""
    from reentry.geometry.primitives import sphere

    mesh = sphere(1.0, 24)
    tr = _trajectory()
    cool, hot = (panel_heating(mesh, tr, 0.3, tw, leeward_fraction=0.05) for tw in (300.0, 900.0))
    fd = (cool.heat_flux - hot.heat_flux) / 600.0
    np.testing.assert_allclose(cool.slope, fd, rtol=1e-9, atol=1e-9)
    assert cool.slope.max() > 0.0
    np.testing.assert_allclose(cool.hot_wall_intercept()[0], hot.hot_wall_intercept()[0], rtol=1e-9)
    np.testing.assert_allclose(cool.stagnation - hot.stagnation, 600.0 * cool.stagnation_slope, rtol=1e-9)
    per_panel = panel_heating(mesh, tr, 0.3, np.full(mesh.n_panels, 300.0))
    with pytest.raises(ValueError, match="scalar wall temperature"):
        per_panel.hot_wall_intercept()


def _dense_slow_trajectory(n=3):
    """3 km/s in dense air (35 km): a 3 m sphere's windward side is partly turbulent."""
    return _trajectory(n, density=4e-3, speed=3000.0, altitude=35e3, mach=9.0, duration=10.0)


def test_low_speed_turbulent_chord_meets_its_radiative_equilibrium():
    """Below 3962 m/s the turbulent form is C (T_w/556)^-1/2: its linear model q₀ − s T_w passes through
    the exact flux at 300 K and at the form's own radiative-equilibrium wall, so the equilibrium of the
    model is the closed form (C √556 / σε)^(1/4.5) on the turbulent panels."""
    from reentry.constants import STEFAN_BOLTZMANN
    from reentry.geometry.primitives import sphere

    mesh = sphere(3.0, 24)
    tr = _dense_slow_trajectory()
    h = panel_heating(mesh, tr, 0.3, 300.0, nose_region=0.3, emissivity=0.85)
    q0, _ = h.hot_wall_intercept()
    t_model = radiative_equilibrium_temperature(q0[0], 0.85, hot_wall_slope=h.slope[0])
    c = h.heat_flux[0] * np.sqrt(300.0 / 556.0)
    t_power = (c * np.sqrt(556.0) / (STEFAN_BOLTZMANN * 0.85)) ** (1.0 / 4.5)
    turbulent = np.isclose(t_model, t_power, rtol=1e-8) & (h.slope[0] > 0)
    assert turbulent.sum() > 20  # the far side of the sphere's windward half
    # the exact flux at 300 K is kept (the chord's other end)
    np.testing.assert_allclose((q0 - h.slope * 300.0)[0], h.heat_flux[0])


def test_virtual_turbulent_origin_removes_the_jump_at_transition():
    """With the virtual origin the turbulent heating starts at the laminar value at the transition point,
    so it is never above the transition-point origin's (x_T larger) and the highest heating on the
    turbulent panels falls from the singular x_T → 0 value."""
    from reentry.geometry.primitives import sphere

    mesh = sphere(3.0, 24)
    tr = _dense_slow_trajectory()
    at_tr = panel_heating(mesh, tr, 0.3, 300.0, nose_region=0.3)
    virtual = panel_heating(mesh, tr, 0.3, 300.0, nose_region=0.3, turbulent_origin="virtual")
    assert np.all(virtual.heat_flux <= at_tr.heat_flux * (1 + 1e-12))
    changed = virtual.heat_flux[0] < at_tr.heat_flux[0] * (1 - 1e-9)
    assert changed.sum() > 10
    with pytest.raises(ValueError, match="turbulent_origin"):
        panel_heating(mesh, tr, 0.3, turbulent_origin="somewhere")


def test_stagnation_correlation_choices():
    """Sutton–Graves is 1.7415/1.83 of 003 eq. (4.3) on every panel (same 1 − h_w/h_0); Fay–Riddell's
    stagnation value is the direct call's at the trajectory's freestream."""
    from reentry.atmosphere import US76_ATMOSPHERE
    from reentry.geometry.primitives import sphere
    from reentry.thermal.stagnation import fay_riddell

    mesh = sphere(1.0, 12)
    tr = _trajectory(3)
    base = panel_heating(mesh, tr, 0.3)
    sg = panel_heating(mesh, tr, 0.3, stagnation="sutton_graves")
    np.testing.assert_allclose(sg.stagnation, base.stagnation * 1.7415 / 1.83, rtol=1e-12)
    fr = panel_heating(mesh, tr, 0.3, stagnation="fay_riddell")
    s = US76_ATMOSPHERE(65e3)
    direct = fay_riddell(s.pressure, s.temperature, 6000.0, 0.3).heat_flux
    np.testing.assert_allclose(fr.stagnation, direct, rtol=1e-9)
    assert np.all(fr.stagnation_slope > 0)
    with pytest.raises(ValueError, match="stagnation correlation"):
        panel_heating(mesh, tr, 0.3, stagnation="guess")


def test_sudden_flux_step_stays_below_radiative_equilibrium():
    # a cold wall hit by 2 MW/m²: the surface must converge, never overshoot the equilibrium temperature
    st = Stack([Layer(material("RCC"), 0.01, 10)])
    t = np.linspace(0, 200, 21)
    r = solve_conduction(st, t, surface_heat_flux=np.full(21, 2e6))
    t_eq = radiative_equilibrium_temperature(2e6, material("RCC").emissivity)
    assert r.max_surface_temperature[0] <= t_eq * (1 + 1e-9)
    assert r.surface_temperature[-1, 0] > 0.9 * t_eq


def _stack(th):
    return Stack([Layer(material("HRSI"), th, 10), Layer(material("aluminium_2024"), 0.004, 3)])


def test_sizing_meets_the_limit_and_grows_with_heating():
    t = np.linspace(0, 1500, 301)
    pulse = np.sin(np.pi * t / 1500) ** 2
    q = np.outer(pulse, [5e4, 1.5e5])
    s = size_insulation(_stack, t, q, 450.0)
    assert s.feasible.all() and s.thickness[1] > s.thickness[0]
    assert np.all(s.back_temperature <= 450.0 + 1e-6)
    thinner = solve_conduction(_stack(0.9 * s.thickness), t, surface_heat_flux=q).max_back_temperature
    assert np.all(thinner > 450.0)


def test_sizing_reports_infeasible_columns():
    t = np.linspace(0, 1500, 151)
    s = size_insulation(_stack, t, np.full((151, 1), 2e6), 350.0, bounds=(0.002, 0.01))
    assert not s.feasible[0] and np.isnan(s.thickness[0])


def test_bilinear_law_000_and_mass():
    th = bilinear_thickness([0.0, 1.0, 2.0, 8.0], [True, True, True, False], 10.0, 0.1)
    assert th == pytest.approx([0.1, 0.07, 0.04, 0.02])
    assert tps_mass([2.0, 3.0], [0.1, 0.05], [144.0, 1656.0]) == pytest.approx(
        2 * 0.1 * 144 + 3 * 0.05 * 1656
    )


def test_cabin_relaxes_to_structure_temperature_with_its_time_constant():
    cab = CabinModel()
    g = (
        2
        * math.pi
        * cab.insulation_conductivity
        * cab.length
        / math.log(1 + cab.insulation_thickness / cab.radius)
    )
    tau = cab.contents_mass * cab.contents_specific_heat / g
    t = np.linspace(0, tau, 20001)
    tc = cab.temperature_rise(t, np.full(t.size, 310.0), initial=300.0)
    assert tc[-1] - 300.0 == pytest.approx(10.0 * (1 - math.exp(-1)), rel=1e-3)
    assert np.all(np.diff(tc) > 0)


def test_bad_inputs_are_named():
    from reentry.geometry.primitives import sphere

    with pytest.raises(ValueError, match="nose radius"):
        panel_heating(sphere(0.5, 8), _trajectory(), -0.1)
    with pytest.raises(ValueError, match="leeward_fraction"):
        panel_heating(sphere(0.5, 8), _trajectory(), 0.5, leeward_fraction=2.0)
    with pytest.raises(ValueError, match="bounds"):
        size_insulation(_stack, np.linspace(0, 10, 3), np.ones((3, 1)), 400.0, bounds=(0.1, 0.01))
    with pytest.raises(ValueError, match="boundary history"):
        solve_conduction(_stack(0.05), np.linspace(0, 10, 3), surface_heat_flux=np.array([1.0, np.nan, 1.0]))


def test_bad_hot_wall_and_equilibrium_air_inputs_are_named():
    from reentry.thermal.equilibrium_air import air_state, equilibrium_normal_shock, temperature_from_enthalpy

    t = np.linspace(0, 10, 3)
    q = np.ones((3, 2))
    with pytest.raises(ValueError, match="hot_wall_slope must be finite and non-negative"):
        solve_conduction(_stack(0.05), t, surface_heat_flux=q, hot_wall_slope=-np.ones((3, 2)))
    with pytest.raises(ValueError, match="shape of the heat flux"):
        solve_conduction(_stack(0.05), t, surface_heat_flux=q, hot_wall_slope=np.ones((4, 2)))
    with pytest.raises(ValueError, match="needs surface_heat_flux"):
        solve_conduction(_stack(0.05), t, surface_temperature=q + 300.0, hot_wall_slope=q)
    with pytest.raises(ValueError, match="hot_wall_slope"):
        radiative_equilibrium_temperature(1e5, 0.9, hot_wall_slope=np.nan)
    with pytest.raises(ValueError, match="50 to 20000 K"):
        air_state(1e4, 25000.0)
    with pytest.raises(ValueError, match="positive, finite pressures"):
        air_state(-1.0, 300.0)
    with pytest.raises(ValueError, match="enthalpy outside"):
        temperature_from_enthalpy(1e4, 1e10)
    with pytest.raises(ValueError, match="supersonic"):
        equilibrium_normal_shock(1e4, 250.0, 200.0)
