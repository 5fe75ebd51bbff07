"""The aero model checks its own output: a closed body with C_D <= 0 (the 003 cases without the base
wake had C_D = -0.104 at Mach 0.5, alpha 40 deg) or a transonic blend whose L/D spikes beyond its two
ends warns in one line; the 003 case files shed the base wake as the 003 vehicle file does."""

from __future__ import annotations

import dataclasses
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel
from reentry.aero.options import PotentialOptions, RegimeOptions
from reentry.aero.regimes import MultiRegimeModel, _check_blend
from reentry.geometry import Reference, build_family

ROOT = Path(__file__).resolve().parents[2]


def _space_rescue(base_tags):
    mesh = build_family("space_rescue", {"panel_size_m": 0.3})
    opts = dataclasses.replace(RegimeOptions(), potential=PotentialOptions(base_tags=base_tags))
    return MultiRegimeModel(mesh, PressureModel(), options=opts)


def test_negative_drag_on_a_closed_body_warns():
    cond = FlightConditions.grid([0.5], np.radians([40.0]))
    with pytest.warns(UserWarning, match=r"C_D = .* <= 0 on a closed body at Mach 0.5"):
        c = _space_rescue(()).coefficients(cond)
    assert c.CD[0] <= 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _space_rescue(("base",)).coefficients(cond).CD[0] > 0.0


def test_blend_spike_warns_and_a_smooth_blend_does_not():
    c = FlightConditions.grid([1.0], np.radians([10.0]))
    ref = Reference(1.0, 1.0, (0.0, 0.0, 0.0))
    v1 = np.array([[0.10, 0.0, 0.50, 0.0, 0.0, 0.0]])
    v2 = np.array([[0.12, 0.0, 0.40, 0.0, 0.0, 0.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _check_blend(c, 0.5 * (v1 + v2), v1, v2, ref, (0.8, 1.2))
    with pytest.warns(UserWarning, match="transonic blend gives L/D"):
        _check_blend(c, np.array([[0.02, 0.0, 1.0, 0.0, 0.0, 0.0]]), v1, v2, ref, (0.8, 1.2))


@pytest.mark.parametrize("case", ["entry_003_guided.toml", "entry_003_rescue.toml"])
def test_003_cases_shed_the_base_wake(case):
    vehicle = tomllib.loads((ROOT / "examples/vehicles/space_rescue.toml").read_text())["vehicle"]
    data = tomllib.loads((ROOT / "examples/cases" / case).read_text())["vehicle"]
    assert vehicle["aero"]["base_wake"] is True
    assert data["aero"]["base_wake"] is True
