from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.guidance import ConstantAttitude, DragTracking, Schedule
from reentry.trajectory import (
    ConstantAero,
    Controls,
    EntryState,
    SimulationOptions,
    StopConditions,
    TableAero,
    VehicleModel,
    simulate,
)
from reentry.trajectory.fast import fast_simulate

INIT = EntryState(120e3, 7500.0, math.radians(-1.5), math.radians(45.0), 0.1, 0.2)
LAW = Schedule(
    "speed",
    (1000.0, 3000.0, 5000.0, 8000.0),
    tuple(np.radians([15.0, 25.0, 40.0, 40.0])),
    tuple(np.radians([0.0, 50.0, 60.0, 60.0])),
)
AERO = TableAero(
    np.array([2.0, 10.0, 30.0]),
    np.radians([0.0, 20.0, 45.0]),
    np.array([[0.0, 0.4, 0.7], [0.0, 0.35, 0.6], [0.0, 0.3, 0.55]]),
    np.array([[0.08, 0.2, 0.6], [0.07, 0.18, 0.55], [0.06, 0.17, 0.5]]),
)


@pytest.mark.parametrize("gravity", ["point_mass", "j2"])
def test_compiled_path_matches_the_general_integrator(gravity):
    veh = VehicleModel(7000.0, 20.0, AERO)
    stop = StopConditions(mach_min=2.0)
    fast = fast_simulate(veh, INIT, LAW, stop=stop, step=0.5, gravity=gravity)
    ref = simulate(veh, INIT, LAW, stop=stop, options=SimulationOptions(gravity=gravity))
    assert fast.stop_reason == ref.stop_reason == "Mach threshold"
    assert fast.time[-1] == pytest.approx(ref.time[-1], rel=2e-3)
    assert fast.load_factor.max() == pytest.approx(ref.load_factor.max(), rel=2e-3)
    assert fast.downrange[-1] == pytest.approx(ref.downrange[-1], rel=2e-3)
    assert fast.crossrange[-1] == pytest.approx(ref.crossrange[-1], rel=5e-3)


def test_compiled_path_constant_attitude_and_refusals():
    veh = VehicleModel(7000.0, 20.0, ConstantAero(0.5, 0.6))
    tr = fast_simulate(veh, INIT, ConstantAttitude(0.7, 0.0), stop=StopConditions(altitude_min=40e3))
    assert tr.stop_reason == "altitude floor" and tr.altitude[-1] == pytest.approx(40e3, abs=1.0)
    with pytest.raises(TypeError, match="guidance"):
        fast_simulate(veh, INIT, lambda s: Controls(0.5))
    with pytest.raises(TypeError, match="schedule or constant"):
        fast_simulate(veh, INIT, DragTracking(veh, np.array([1.0, 2.0]), np.array([1.0, 1.0]), LAW.__call__))


def test_compiled_monte_carlo_equals_the_numpy_lockstep():
    from reentry.thermal import SuttonGraves
    from reentry.trajectory.montecarlo import Dispersions, monte_carlo

    veh = VehicleModel(7000.0, 20.0, AERO)
    disp = Dispersions(speed=5.0, flight_path_angle=math.radians(0.05), mass=0.02, drag=0.05, density=0.1)
    # both paths at one RK4 step: any step checks the identity, 2 s halves the numpy lockstep's cost
    kw = {"seed": 4, "stop": StopConditions(mach_min=2.0), "heating": SuttonGraves(0.4), "step": 2.0}
    a = monte_carlo(veh, INIT, LAW, 40, disp, **kw)
    b = monte_carlo(veh, INIT, LAW, 40, disp, compiled=False, **kw)
    for k in (
        "peak_load_factor",
        "peak_dynamic_pressure",
        "peak_heat_flux",
        "downrange",
        "crossrange",
        "final_time",
    ):
        np.testing.assert_allclose(getattr(a, k), getattr(b, k), rtol=1e-5)
    assert a.stop_reason == b.stop_reason
