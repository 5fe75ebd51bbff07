from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reentry.atmosphere import US76, US76_ATMOSPHERE, geopotential_height
from reentry.errors import InputError


@pytest.mark.parametrize("bad", [-5001.0, 1_000_001.0, 2e6, -1e5])
def test_out_of_range_altitude_is_refused_with_value_and_range(bad):
    with pytest.raises(InputError) as err:
        US76_ATMOSPHERE(np.array([0.0, bad]))
    msg = str(err.value)
    assert f"{bad:g}" in msg and "-5000" in msg and "1e+06" in msg


def test_nan_altitude_is_refused():
    with pytest.raises(InputError, match="not a finite number"):
        US76_ATMOSPHERE([0.0, float("nan")])


def test_clamp_only_when_asked():
    s = US76_ATMOSPHERE(np.array([-10e3, 2e6]), clamp=True)
    ref = US76_ATMOSPHERE(np.array([-5e3, 1e6]))
    np.testing.assert_allclose(s.density, ref.density)


def test_shape_is_preserved():
    z = np.linspace(0, 900e3, 12).reshape(3, 4)
    s = US76_ATMOSPHERE(z)
    assert s.density.shape == (3, 4) and s.viscosity.shape == (3, 4)
    assert US76_ATMOSPHERE(1000.0).temperature.shape == ()


def test_continuous_at_86_km():
    z = np.array([86e3 - 1e-3, 86e3])
    s = US76_ATMOSPHERE(z)
    for f in ("temperature", "pressure", "density", "molar_mass"):
        a, b = getattr(s, f)
        assert a == pytest.approx(b, rel=2e-4), f


def test_geopotential_height_closed_form():
    # H = r0 Z / (r0 + Z); 84.852 km' is 86 km geometric (US76 Table 4 note)
    assert geopotential_height(86e3) == pytest.approx(84_852.0, abs=0.5)
    assert geopotential_height(0.0) == 0.0


def test_ideal_gas_law_holds_everywhere():
    z = np.linspace(-5e3, 1e6, 2001)
    s = US76_ATMOSPHERE(z)
    np.testing.assert_allclose(s.pressure, s.density * 8.31432 * s.temperature / s.molar_mass, rtol=1e-9)


def test_grid_step_convergence():
    """The upper model's integral does not depend on the integration step (5 m vs 20 m), second order."""
    z = np.array([120e3, 300e3, 700e3, 1e6])
    fine = US76_ATMOSPHERE(z).density
    coarse = US76(grid_step=20.0)(z).density
    np.testing.assert_allclose(coarse, fine, rtol=1e-6)


@settings(max_examples=200, deadline=None)
@given(st.floats(-5e3, 999e3), st.floats(1.0, 1e3))
def test_density_and_pressure_decrease_with_altitude(z, dz):
    s = US76_ATMOSPHERE(np.array([z, z + dz]))
    assert s.density[1] < s.density[0]
    assert s.pressure[1] < s.pressure[0]
