from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.guidance import ConstantAttitude, LateralLogic, Schedule, waypoints_000
from reentry.planet import EARTH
from reentry.trajectory import FlightState


def _state(speed=7000.0, mach=23.0, altitude=70e3, lon=0.0, lat=0.0):
    a = np.array
    return FlightState(
        0.0,
        a([EARTH.radius + altitude]),
        a([lon]),
        a([lat]),
        a([speed]),
        a([0.0]),
        a([0.0]),
        a([7000.0]),
        a([altitude]),
        a([1e-4]),
        a([mach]),
        a([1e3]),
    )


def test_constant_and_schedule():
    c = ConstantAttitude(0.5, 0.2)(_state())
    assert (c.alpha, c.bank) == (0.5, 0.2)
    s = Schedule("speed", (1000.0, 7000.0), (0.2, 0.7), (0.0, 1.0))
    c = s(_state(speed=4000.0))
    assert float(c.alpha[0]) == pytest.approx(0.45) and float(c.bank[0]) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="strictly increasing"):
        Schedule("mach", (2.0, 1.0), (0.1, 0.2))
    with pytest.raises(ValueError, match="speed, mach or altitude"):
        Schedule("time", (1.0,), (0.1,))


def test_waypoints_of_000_table_1():
    law = waypoints_000(alpha_hypersonic_deg=45.0, bank_deg=30.0)
    for mach, alpha, bank in ((23.0, 45.0, 30.0), (3.6, 19.0, 30.0), (2.0, 14.0, 30.0), (0.3, 10.0, 0.0)):
        c = law(_state(mach=mach))
        assert math.degrees(float(c.alpha[0])) == pytest.approx(alpha)
        assert math.degrees(float(c.bank[0])) == pytest.approx(bank)


def test_lateral_logic_reverses_outside_the_deadband():
    logic = LateralLogic(0.0, 0.0, math.pi / 2, EARTH.radius, target=0.0, deadband=20e3, speed_ref=7000.0)
    state = logic.initial_law_state(1)
    # heading east from (0, 0): positive crossrange is north
    north = _state(lat=30e3 / EARTH.radius)
    sign, state = logic.sign(north, state)
    assert sign[0] == 1.0  # banking right brings it back south
    south = _state(lat=-30e3 / EARTH.radius)
    sign, after = logic.sign(south, state)
    assert sign[0] == -1.0 and after.reversals[0] == 1
    assert state.reversals[0] == 0 and logic.reversals == 0  # pure: the old state and the law unchanged
    inside = _state(lat=5e3 / EARTH.radius)
    assert logic.sign(inside, after)[0][0] == -1.0  # inside the band: no reversal
    one_side = LateralLogic(0.0, 0.0, 0.0, EARTH.radius, max_crossrange=True, side=-1.0)
    sign, kept = one_side.sign(north, one_side.initial_law_state(1))
    assert sign[0] == -1.0 and kept.reversals[0] == 0


def test_trimmed_guidance_sets_the_trimming_control():
    """001-style elevon trim along the path: the deflection the law sets gives C_m = 0 about x_cg."""
    from reentry.aero.database import FamilyBuilder, Grid, build_database
    from reentry.aero.model import PressureModel, SurfaceMethods
    from reentry.aero.trim import cm_about
    from reentry.guidance import TrimmedGuidance

    grid = Grid(
        (4.0, 6.0),
        tuple(np.radians(np.arange(0.0, 21.0, 2.0))),
        controls={"elevon_deg": tuple(np.arange(-20.0, 21.0, 5.0))},
    )
    b = FamilyBuilder("hypersonic_xv", {"panel_size_m": 0.4, "wing_resolution": 6})
    db = build_database(
        b, grid, PressureModel(SurfaceMethods("tangent_cone", "prandtl_meyer")), progress=False
    )
    x_cg = 7.5  # the elevons (±20°) trim α = 6° at Mach 5 for a centre of mass near 7.3–7.65 m
    law = TrimmedGuidance(ConstantAttitude(math.radians(6.0)), db, x_cg, "elevon_deg")
    c = law(_state(mach=5.0))
    d = float(np.asarray(c.deflections["elevon_deg"]).reshape(-1)[0])
    r = db.interpolate(5.0, math.radians(6.0), 0.0, {"elevon_deg": d}, variables=("CA", "CN", "Cm"))
    ref = db.reference
    cm = cm_about(r["Cm"], r["CN"], r["CA"], ref.moment_point[0], x_cg, ref.length)
    assert abs(float(cm)) < 2e-3
    assert float(np.asarray(c.deflections["trimmed"]).reshape(-1)[0]) == 1.0
    # a centre of mass far aft: no elevon setting trims, which is flagged
    far = TrimmedGuidance(ConstantAttitude(math.radians(6.0)), db, 11.5, "elevon_deg")
    assert float(np.asarray(far(_state(mach=5.0)).deflections["trimmed"]).reshape(-1)[0]) == 0.0


def _entry_state(t, speed, gamma_deg, q, heading=0.9):
    a = np.array
    return FlightState(
        t,
        a([EARTH.radius + 75e3]),
        a([0.0]),
        a([0.0]),
        a([speed]),
        a([math.radians(gamma_deg)]),
        a([heading]),
        a([7000.0]),
        a([75e3]),
        a([2 * q / speed**2]),
        a([25.0]),
        a([q]),
    )


def test_drag_tracking_holds_zero_roll_until_the_pull_out_then_tracks():
    """003 §6(a)/§7(a): zero roll at the interface and through the pull-out, drag tracking after it,
    wings level below the reference's lowest speed; (L/D)_ref from the rotating-Earth g_eff."""
    from reentry.guidance import DragTracking
    from reentry.planet import glide_gravity
    from reentry.trajectory import ConstantAero, VehicleModel

    vehicle = VehicleModel(7000.0, 20.0, ConstantAero(0.5, 0.5))  # a_d = q S C_D / m, L/D = 1
    law = DragTracking(
        vehicle,
        np.array([1500.0, 8000.0]),
        np.array([3.0, 3.0]),
        ConstantAttitude(0.7),
        rotation_rate=EARTH.rotation_rate,
    )
    q_of = lambda a_d: a_d * 7000.0 / (20.0 * 0.5)  # noqa: E731
    ls = law.initial_law_state(1)

    def fly(s):
        """the law's bank, carrying its law state as the integrator does"""
        nonlocal ls
        c, ls = law.command(s, ls)
        return float(c.bank[0])

    # thin air: below 0.05 g the roll is zero, whatever the drag error
    assert fly(_entry_state(0.0, 7500.0, -1.5, q_of(0.1))) == 0.0
    # 0.3 g of drag but still sinking at γ = −1°: the pull-out is not over, roll still zero
    assert fly(_entry_state(100.0, 7450.0, -1.0, q_of(3.0))) == 0.0
    assert not ls.tracking[0]
    # sink arrested (ḣ ≥ ḣ_ref): tracking from now on, latched even if it sinks again
    s = _entry_state(150.0, 6500.0, 0.0, q_of(3.0))
    bank = fly(s)
    assert ls.tracking[0]
    g_eff = glide_gravity(EARTH.mu, s.radius, 6500.0, 0.0, 0.9, EARTH.rotation_rate)[0]
    hdot_ref = -law.scale_height * 2.0 * 3.0 / 6500.0  # flat profile, decelerating at a_ref
    # on the reference drag: (L/D)_v = g_eff / a_ref less the damping of the level flight's ḣ − ḣ_ref
    assert math.cos(bank) == pytest.approx(g_eff / 3.0 - law.k_hdot * (0.0 - hdot_ref), rel=1e-9)
    # too little drag, sinking a little faster than the reference: tracking rolls the lift down
    later = _entry_state(200.0, 6400.0, -0.1, q_of(1.0))
    assert fly(later) > math.pi / 2
    fresh = DragTracking(vehicle, law.reference_speed, law.reference_drag, ConstantAttitude(0.7))
    c, _ = fresh.command(later, fresh.initial_law_state(1))
    assert float(c.bank[0]) == 0.0  # never pulled out: still the zero-roll phase
    # below the reference's lowest speed: wings level
    assert fly(_entry_state(2000.0, 1400.0, -3.0, q_of(4.0))) == 0.0
    # a new pass starts from the law's initial state, in the pre-entry phase
    c, _ = law.command(_entry_state(0.0, 7450.0, -1.0, q_of(3.0)), law.initial_law_state(1))
    assert float(c.bank[0]) == 0.0
