"""1D conduction against closed forms (Carslaw & Jaeger, Conduction of Heat in Solids, 2nd ed.):
- semi-infinite solid, constant surface flux q: T_s − T_0 = 2 q sqrt(α t / π) / k (§2.9);
- semi-infinite solid, step surface temperature: (T − T_0)/(T_s − T_0) = erfc(x / (2 sqrt(α t))) (§2.5);
- steady two-layer slab: T drops in proportion to the layers' resistances L/k (series resistance);
- energy balance of the solver closes to 1e-6 relative;
- radiative equilibrium: q = σ ε T⁴ closed form.
Tolerance 1 % (the issue's), met with 200–400 cells."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import erfc

from reentry.constants import STEFAN_BOLTZMANN
from reentry.thermal.conduction import Layer, Stack, radiative_equilibrium_temperature, solve_conduction
from reentry.thermal.materials import Material

STEEL = Material.constant_properties("steel", 7800.0, 500.0, 50.0, emissivity=0.8)
ALPHA = 50.0 / (7800.0 * 500.0)


def test_semi_infinite_constant_flux():
    t = np.linspace(0.0, 200.0, 401)
    q = 1e5
    res = solve_conduction(
        Stack([Layer(STEEL, 0.5, 400)]), t, surface_heat_flux=np.full(t.size, q), radiation=False
    )
    exact = 300.0 + 2 * q * np.sqrt(ALPHA * t[1:] / np.pi) / 50.0
    np.testing.assert_allclose(res.surface_temperature[1:, 0], exact, rtol=0.01)
    assert res.surface_temperature[-1, 0] == pytest.approx(exact[-1], rel=1e-3)


def test_semi_infinite_step_temperature():
    t = np.linspace(0.0, 200.0, 801)
    res = solve_conduction(Stack([Layer(STEEL, 0.5, 400)]), t, surface_temperature=np.full(t.size, 1000.0))
    x = (np.arange(400) + 0.5) * 0.5 / 400
    exact = 300.0 + 700.0 * erfc(x / (2 * np.sqrt(ALPHA * 200.0)))
    assert np.abs(res.final_temperature[0] - exact).max() < 0.01 * 700.0


def test_steady_two_layer_series_resistance():
    tile = Material.constant_properties("tile", 144.0, 1047.0, 0.075)
    al = Material.constant_properties("al", 2780.0, 875.0, 121.0)
    stack = Stack([Layer(tile, 0.045, 30), Layer(al, 0.004, 4)])
    t = np.linspace(0.0, 3e5, 3001)  # long enough to be steady
    res = solve_conduction(
        stack, t, surface_temperature=np.full(t.size, 1200.0), inner="sink", inner_temperature=300.0
    )
    r1, r2 = 0.045 / 0.075, 0.004 / 121.0
    q = 900.0 / (r1 + r2)
    assert res.surface_flux[-1, 0] == pytest.approx(q, rel=0.01)
    interface = 1200.0 - q * r1
    temps = res.final_temperature[0]
    assert temps[30] == pytest.approx(interface, abs=0.01 * 900.0)


def test_energy_balance_closes():
    tile = Material.constant_properties("tile", 144.0, 1047.0, 0.075, emissivity=0.85)
    al = Material.constant_properties("al", 2780.0, 875.0, 121.0)
    t = np.linspace(0.0, 1500.0, 1501)
    q = 2e5 * np.sin(np.pi * t / 1500.0) ** 2
    res = solve_conduction(
        Stack([Layer(tile, 0.03, 20), Layer(al, 0.003, 3)], contact_resistance=1e-3),
        t,
        surface_heat_flux=np.stack([q, 0.5 * q], axis=1),
    )
    np.testing.assert_allclose(res.stored_energy, res.energy_in, rtol=1e-6)


def test_radiative_equilibrium_closed_form_and_solver_limit():
    q = np.array([1e4, 1e5, 5e5])
    t = radiative_equilibrium_temperature(q, 0.85)
    np.testing.assert_allclose(STEFAN_BOLTZMANN * 0.85 * t**4, q, rtol=1e-12)
    # a thick insulating surface approaches radiative equilibrium under a steady flux
    foam = Material.constant_properties("foam", 50.0, 1000.0, 0.001, emissivity=0.85)
    time = np.linspace(0.0, 2000.0, 2001)
    res = solve_conduction(Stack([Layer(foam, 0.1, 40)]), time, surface_heat_flux=np.full(time.size, 1e5))
    assert res.surface_temperature[-1, 0] == pytest.approx(
        float(radiative_equilibrium_temperature(1e5, 0.85)), rel=0.01
    )


def test_crank_nicolson_second_order_in_time():
    """Constant surface flux (Carslaw & Jaeger §2.9), 800 cells, 40 to 160 steps over 200 s: halving the
    step cuts the error about 2× with backward Euler (first order) and at least 3× with Crank–Nicolson
    (second order; CN reaches it once the step resolves the fast modes), so at 160 steps CN is 10× more
    accurate; the energy balance of both closes."""
    q = 1e5
    exact = 300.0 + 2 * q * np.sqrt(ALPHA * 200.0 / np.pi) / 50.0
    err = {}
    for scheme in ("backward_euler", "crank_nicolson"):
        for n in (41, 81, 161):
            t = np.linspace(0.0, 200.0, n)
            res = solve_conduction(
                Stack([Layer(STEEL, 0.5, 800)]),
                t,
                surface_heat_flux=np.full(t.size, q),
                radiation=False,
                scheme=scheme,
            )
            err[scheme, n] = abs(res.surface_temperature[-1, 0] - exact)
            assert np.all(np.abs(res.stored_energy - res.energy_in) <= 1e-9 * np.abs(res.energy_in))
    first_order = err["backward_euler", 81] / err["backward_euler", 161]
    assert first_order == pytest.approx(2.0, abs=0.3)
    assert err["crank_nicolson", 41] / err["crank_nicolson", 81] > 3.0
    assert err["crank_nicolson", 81] / err["crank_nicolson", 161] > 3.0
    assert err["crank_nicolson", 161] < 0.1 * err["backward_euler", 161]
    with pytest.raises(ValueError, match="scheme"):
        solve_conduction(Stack([Layer(STEEL, 0.1, 5)]), t, surface_heat_flux=np.ones(t.size), scheme="rk4")


def test_hot_wall_equilibrium_is_the_quartic_root_and_the_solver_limit():
    """q₀ − s T = σ ε T⁴ (003 eq. 4.3's 1 − h_w/h_0 with s = q₀ c_p / h_0): the root of the quartic
    σε T⁴ + s T − q₀ = 0 (numpy.roots), and the limit the coupled solver reaches on an insulator; the
    energy audit still closes with the wall-dependent heating."""
    q0 = np.array([2e5, 1e6])
    s = q0 * 1004.5 / 1.8e7  # 6 km/s
    t = radiative_equilibrium_temperature(q0, 0.9, hot_wall_slope=s)
    for qi, si, ti in zip(q0, s, t, strict=True):
        roots = np.roots([STEFAN_BOLTZMANN * 0.9, 0.0, 0.0, si, -qi])
        real = roots[(np.abs(roots.imag) < 1e-9) & (roots.real > 0)].real
        assert ti == pytest.approx(real[0], rel=1e-10)
    assert np.all(t < radiative_equilibrium_temperature(q0, 0.9))
    foam = Material.constant_properties("foam", 50.0, 1000.0, 0.001, emissivity=0.9)
    time = np.linspace(0.0, 2000.0, 2001)
    res = solve_conduction(
        Stack([Layer(foam, 0.1, 40)]),
        time,
        surface_heat_flux=np.full((time.size, 2), q0),
        hot_wall_slope=np.full((time.size, 2), s),
    )
    np.testing.assert_allclose(res.surface_temperature[-1], t, rtol=0.01)
    np.testing.assert_allclose(res.stored_energy, res.energy_in, rtol=1e-6)
