from __future__ import annotations

import numpy as np
import pytest

from reentry.atmosphere import (
    US76_ATMOSPHERE,
    Atmosphere,
    ExponentialAtmosphere,
    PerturbedAtmosphere,
    TabulatedAtmosphere,
    TabulatedMultiplier,
)
from reentry.errors import InputError


def test_exponential_closed_form():
    atm = ExponentialAtmosphere(density_sea_level=1.2, scale_height=7000.0)
    s = atm(np.array([0.0, 7000.0, 21000.0]))
    np.testing.assert_allclose(s.density, 1.2 * np.exp(-np.array([0.0, 1.0, 3.0])))
    # isothermal temperature consistent with the scale height: H = R T / (M g0)
    t = 7000.0 * 9.80665 * 28.9644e-3 / 8.31432
    np.testing.assert_allclose(s.temperature, t)
    np.testing.assert_allclose(s.pressure, s.density * 8.31432 * t / 28.9644e-3)


def test_exponential_rejects_bad_parameters():
    with pytest.raises(InputError, match="scale_height"):
        ExponentialAtmosphere(scale_height=-1.0)


def test_all_models_satisfy_the_interface(tmp_path):
    csv = tmp_path / "atm.csv"
    csv.write_text("altitude_m,temperature_K,density_kg_m3\n0,288.15,1.225\n10000,223.25,0.41351\n")
    for atm in (US76_ATMOSPHERE, ExponentialAtmosphere(), TabulatedAtmosphere.from_csv(csv)):
        assert isinstance(atm, Atmosphere)
        s = atm(5000.0)
        assert 0.5 < float(s.density) < 1.225


def test_tabulated_reproduces_us76_between_nodes():
    z = np.linspace(0, 100e3, 201)
    tab = TabulatedAtmosphere.from_state(US76_ATMOSPHERE(z))
    zq = np.linspace(1e3, 99e3, 37)
    # log-linear interpolation over 500 m steps of a near-exponential profile
    np.testing.assert_allclose(tab(zq).density, US76_ATMOSPHERE(zq).density, rtol=2e-3)


def test_tabulated_refuses_outside_its_table(tmp_path):
    csv = tmp_path / "atm.csv"
    csv.write_text(
        "# comment line\naltitude_m,temperature_K,pressure_Pa\n0,288.15,101325\n1000,281.65,89876\n"
    )
    atm = TabulatedAtmosphere.from_csv(csv)
    with pytest.raises(InputError, match="outside the valid range"):
        atm(2000.0)
    assert float(atm(2000.0, clamp=True).pressure) == pytest.approx(89876.0)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("altitude_m,temperature_K\n0,288\n1,287\n", "pressure_Pa or a density_kg_m3"),
        ("altitude_m,temperature_K,rho\n0,288,1\n", "unknown column 'rho'"),
        ("altitude_m,temperature_K,pressure_Pa\n0,288,abc\n1,2,3\n", "row 2, column pressure_Pa: 'abc'"),
        ("altitude_m,temperature_K,pressure_Pa\n10,288,1\n0,288,2\n", "strictly increasing"),
        ("altitude_m,temperature_K,pressure_Pa\n0,288,1\n1,288\n", "has 2 fields"),
        ("altitude_m,temperature_K,pressure_Pa\n0,288,1\n1,nan,1\n", "NaN"),
        ("", "empty"),
    ],
)
def test_malformed_csv_gives_clear_error(tmp_path, text, message):
    csv = tmp_path / "bad.csv"
    csv.write_text(text)
    with pytest.raises(InputError, match=message):
        TabulatedAtmosphere.from_csv(csv)


def test_perturbation_scales_density_and_keeps_temperature():
    prof = TabulatedMultiplier(np.array([0.0, 100e3]), np.array([1.0, 1.2]))
    atm = PerturbedAtmosphere(US76_ATMOSPHERE, prof)
    z = np.array([0.0, 50e3, 100e3, 200e3])
    base, pert = US76_ATMOSPHERE(z), atm(z)
    np.testing.assert_allclose(pert.density / base.density, [1.0, 1.1, 1.2, 1.2])
    np.testing.assert_allclose(pert.temperature, base.temperature)
    np.testing.assert_allclose(pert.pressure, pert.density * 8.31432 * pert.temperature / pert.molar_mass)
    assert atm.altitude_range == US76_ATMOSPHERE.altitude_range


def test_perturbation_refuses_nonpositive_factor():
    atm = PerturbedAtmosphere(US76_ATMOSPHERE, lambda z: np.zeros_like(z))
    with pytest.raises(InputError, match="positive"):
        atm(1000.0)
    with pytest.raises(InputError, match="positive"):
        TabulatedMultiplier(np.array([0.0, 1.0]), np.array([1.0, -1.0]))
