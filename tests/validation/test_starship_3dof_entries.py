"""002 §6.1 and Fig. 10: planar entry of the 85 t Starship from 90 km at 7850 m/s, γ = 0, US76,
modified-Newtonian aerodynamics of the hypersonic issue, stop at Mach 4. The paper reports a peak load
factor of almost 9 g at α = 90° (fins −45°/−36°) and about 1.6 g at α = 50° (fins −75°/−8°).
Measured here: 9.26 g and 1.47 g (within 0.5 g of the paper's values, the tolerance asserted)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.aero.database import Grid, evaluate_mesh
from reentry.aero.model import PressureModel, SurfaceMethods
from reentry.geometry import Reference, build_family
from reentry.planet import EARTH
from reentry.trajectory import (
    Controls,
    EntryState,
    SimulationOptions,
    StopConditions,
    TableAero,
    VehicleModel,
    simulate,
)

MN = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=())
REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)


def _fly(alpha_deg: float, front: float, rear: float):
    mach = np.arange(2.0, 31.0, 2.0)
    alpha = np.radians(np.arange(0.0, 181.0, 5.0))
    mesh = build_family(
        "starship", {"front_fin_deg": front, "rear_fin_deg": rear, "n_theta": 48}
    ).with_reference(REF)
    c = evaluate_mesh(mesh, Grid(tuple(mach), tuple(alpha)), MN, None)
    ca, cn = c["CA"][:, :, 0, 0], c["CN"][:, :, 0, 0]
    a = alpha[None, :]
    aero = TableAero(mach, alpha, cn * np.cos(a) - ca * np.sin(a), ca * np.cos(a) + cn * np.sin(a))
    return simulate(
        VehicleModel(85_000.0, 64.0, aero),
        EntryState(90e3, 7850.0, 0.0, math.pi / 2, 0.0, 0.0),
        lambda s: Controls(math.radians(alpha_deg)),
        EARTH.non_rotating(),
        stop=StopConditions(mach_min=4.0, skip_out_altitude=200e3),
        options=SimulationOptions(planar=True, rotation=False),
    )


def test_alpha_90_peak_load_about_9_g():
    tr = _fly(90.0, -45.0, -36.0)
    assert tr.stop_reason == "Mach threshold"
    assert tr.load_factor.max() == pytest.approx(9.0, abs=0.5)
    assert 30e3 < tr.altitude[-1] < 40e3  # 002 §6: Mach 4 is reached near 35 km


def test_alpha_50_peak_load_about_1_6_g():
    tr = _fly(50.0, -75.0, -8.0)
    assert tr.stop_reason == "Mach threshold"
    assert tr.load_factor.max() == pytest.approx(1.6, abs=0.5)
    # lift keeps the vehicle high: much longer and farther than the α = 90° entry
    assert tr.time[-1] > 2 * _fly(90.0, -45.0, -36.0).time[-1]
