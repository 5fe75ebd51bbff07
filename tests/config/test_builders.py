from __future__ import annotations

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE, ExponentialAtmosphere, PerturbedAtmosphere
from reentry.cases.build import atmosphere as from_spec
from reentry.cases.build import planet as planet_from_spec
from reentry.config import parse_case


def test_us76_and_exponential_specs():
    assert from_spec(parse_case({}).atmosphere) is US76_ATMOSPHERE
    atm = from_spec(parse_case({"atmosphere": {"model": "exponential", "scale_height_m": 8000.0}}).atmosphere)
    assert isinstance(atm, ExponentialAtmosphere) and atm.scale_height == 8000.0


def test_density_dispersion_from_spec():
    spec = parse_case({"atmosphere": {"density_multiplier": 1.1}}).atmosphere
    atm = from_spec(spec)
    assert isinstance(atm, PerturbedAtmosphere)
    assert float(atm(50e3).density / US76_ATMOSPHERE(50e3).density) == pytest.approx(1.1)
    spec = parse_case(
        {"atmosphere": {"density_multiplier": 2.0, "density_multiplier_profile": [[0.0, 1.0], [1e5, 1.5]]}}
    ).atmosphere
    ratio = from_spec(spec)(np.array([0.0, 5e4])).density / US76_ATMOSPHERE(np.array([0.0, 5e4])).density
    np.testing.assert_allclose(ratio, [2.0, 2.5])


def test_table_spec_resolves_relative_to_case_folder(tmp_path):
    (tmp_path / "t.csv").write_text(
        "altitude_m,temperature_K,density_kg_m3\n0,288.15,1.225\n1000,281.65,1.1117\n"
    )
    atm = from_spec(
        parse_case({"atmosphere": {"model": "table", "table_file": "t.csv"}}).atmosphere, tmp_path
    )
    assert float(atm(1000.0).density) == pytest.approx(1.1117)


def test_planet_spec():
    planet, model = planet_from_spec(
        parse_case({"planet": {"rotation": False, "gravity": "point_mass"}}).planet
    )
    assert planet.rotation_rate == 0.0 and model == "point_mass"
    planet, model = planet_from_spec(parse_case({}).planet)
    assert planet.rotation_rate > 0.0 and model == "j2"
