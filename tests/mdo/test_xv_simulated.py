"""The simulated initial guess of seed 001's co-design (issue 19, item 4): the start vehicle flown by the
NLP's own dynamics (mdo/collocation/xv_simulated.py), on the test surfaces (10 sampled vehicles)."""

from dataclasses import replace

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reentry.errors import InputError
from reentry.mdo.collocation import xv, xv_solve
from reentry.mdo.collocation.solve import transcribe
from reentry.mdo.collocation.xv_guess import START, initial_guess
from reentry.mdo.collocation.xv_simulated import CONTROLS, FlightGuidance, _numeric_ode, simulated_guess
from reentry.planet import EARTH, great_circle_distance
from reentry.trajectory.eom import STATE_NAMES

#: the design step's study (no trim, stability or tank; the acceleration capped at 1,200 s)
STUDY = xv.XVStudy(trim=False, stability=False, tank=False, acceleration_duration=(60.0, 1200.0))
GUIDANCE = FlightGuidance(step=2.0)


@pytest.fixture(scope="module")
def flown(models):
    return simulated_guess(STUDY, models, EARTH, START, GUIDANCE)


def _states(g):
    return np.column_stack([g.states[n] for n in STATE_NAMES])


def _mach_q(models, g):
    h = g.states["radius"] - EARTH.radius
    v = g.states["speed"]
    a = np.array([float(models.atmosphere.speed_of_sound(x)) for x in h])
    rho = np.array([float(models.atmosphere.density(x)) for x in h])
    return v / a, 0.5 * rho * v * v


def test_the_guess_is_a_flight_of_the_nlps_dynamics(models, flown):
    """The first 100 s of each phase (the lift-off and climb, the return's turn) re-integrated from its
    first state with its own controls (held over each step) by an adaptive integrator of the same ode end
    where the guess is then (the RK4 steps' error only)."""
    f = _numeric_ode(STUDY, models, EARTH, flown.parameters)
    for g in flown.phases:
        n = int(100.0 / GUIDANCE.step)
        t, y = g.time[: n + 1], _states(g)[: n + 1]
        u = np.column_stack([g.controls[c] for c in CONTROLS])[: n + 1]

        def rhs(tt, yy, t=t, u=u):
            i = min(int(np.searchsorted(t, tt, side="right")) - 1, len(t) - 1)
            return f(yy, u[i])[0]

        sol = solve_ivp(rhs, (t[0], t[-1]), y[0], method="DOP853", rtol=1e-8, atol=1e-8, t_eval=[t[-1]])
        end = sol.y[:, -1]
        assert end[0] - EARTH.radius == pytest.approx(y[-1, 0] - EARTH.radius, abs=10.0)
        assert end[3] == pytest.approx(y[-1, 3], rel=1e-4)
        assert great_circle_distance(end[1], end[2], y[-1, 1], y[-1, 2], EARTH.radius) < 50.0
        assert end[5] == pytest.approx(y[-1, 5], abs=1e-4)
        assert end[6] == pytest.approx(y[-1, 6], rel=1e-6)
        assert abs(y[-1, 0] - y[0, 0]) > 1000.0  # the window is a real piece of flight


def test_the_acceleration_climbs_dives_through_mach_1_and_reaches_mach_5_on_the_pressure_limit(models, flown):
    """001 §III.A's acceleration: full throttle from lift-off on the ground, a climb at high subsonic
    speed, a dive through the transonic range, then along the 50 kPa limit to Mach 5."""
    acc, ret = flown.phases
    assert flown.reached
    mach, q = _mach_q(models, acc)
    assert acc.states["radius"][0] == EARTH.radius
    assert acc.states["speed"][0] == pytest.approx(float(xv.takeoff(STUDY, models, START, ca)["speed"]))
    assert mach[-1] >= STUDY.final_mach and mach[-2] < STUDY.final_mach
    assert np.all(acc.controls["throttle"] == 1.0) and np.all(ret.controls["throttle"] == 0.0)
    transonic = (mach > 0.9) & (mach < 1.5)
    assert np.degrees(acc.states["flight_path_angle"][transonic].min()) < -10.0
    top = np.argmax(acc.states["radius"][mach < 1.0])
    assert acc.states["radius"][top] - EARTH.radius > 8000.0
    supersonic = mach > 2.0
    assert np.max(q[supersonic]) < 1.1 * STUDY.dynamic_pressure_max
    assert np.median(q[supersonic]) > 0.9 * STUDY.dynamic_pressure_max
    alpha = np.concatenate([acc.controls["alpha"], ret.controls["alpha"]])
    assert alpha.min() >= STUDY.alpha[0] and alpha.max() <= STUDY.alpha[1] + 1e-12
    assert np.all(acc.controls["elevon"] == 0.0)  # no trim asked for


def test_the_return_glides_towards_the_take_off_point(models, flown):
    """Engines off, the heading turned to the take-off point; it ends at the approach speed or
    altitude, nearer home than it started, its times continuing the acceleration's."""
    acc, ret = flown.phases
    assert ret.time[0] == acc.time[-1]
    assert np.all(np.diff(ret.states["mass"]) == 0.0)
    home = great_circle_distance(ret.states["longitude"], ret.states["latitude"], 0.0, 0.0, EARTH.radius)
    assert home[-1] < 0.5 * home[0]
    end_h, end_v = ret.states["radius"][-1] - EARTH.radius, ret.states["speed"][-1]
    assert end_v <= STUDY.approach[1] + 5.0 or end_h <= STUDY.approach[0] + 50.0
    assert np.max(np.abs(ret.controls["bank"])) <= STUDY.bank_max + 1e-12


def test_the_parameters_are_those_the_flight_needs(models, flown):
    acc, ret = flown.phases
    p = flown.parameters
    burnt = acc.states["mass"][0] - ret.states["mass"][-1]
    assert p["propellant_mass"] == pytest.approx(1.05 * burnt)
    f = _numeric_ode(STUDY, models, EARTH, p)
    y, u = _states(acc), np.column_stack([acc.controls[n] for n in CONTROLS])
    thrust = max(f(y[i], u[i])[1]["thrust"] for i in range(0, len(y), 5))
    assert thrust <= p["max_thrust"] + 1e-6 and thrust > 0.95 * p["max_thrust"]
    assert {k: v for k, v in p.items() if k not in ("propellant_mass", "max_thrust", "max_load_factor",
                                                    "intake_area")} == {
        k: v for k, v in START.items() if k not in ("propellant_mass", "max_thrust", "max_load_factor",
                                                    "intake_area")}  # fmt: skip


def test_an_intake_too_small_for_the_transonic_drag_is_raised(models):
    small = {**START, "intake_area": 0.35}
    one = simulated_guess(STUDY, models, EARTH, small, GUIDANCE, intake_steps=1)
    assert not one.reached and one.parameters["intake_area"] == 0.35
    grown = simulated_guess(STUDY, models, EARTH, small, GUIDANCE)
    assert grown.reached
    k = round(np.log(grown.parameters["intake_area"] / 0.35) / np.log(1.2))
    assert k >= 1 and grown.parameters["intake_area"] == pytest.approx(0.35 * 1.2**k)


def test_case_2_flies_the_acceleration_wings_level(models):
    g = simulated_guess(replace(STUDY, case=2), models, EARTH, START, GUIDANCE)
    acc, ret = g.phases
    assert np.all(acc.controls["bank"] == 0.0) and acc.states["heading"][-1] == pytest.approx(STUDY.heading)
    assert np.max(np.abs(ret.controls["bank"])) > 0.1


def test_its_collocation_defects_are_far_below_the_analytic_guesses(models, flown):
    """On the NLP's mesh the simulated flight nearly satisfies the dynamics; the analytic profile, which
    is not a flight, does not."""
    study = replace(STUDY, intervals=(20, 20))

    def worst_defect(params, phases):
        names = {q.name for q in xv.parameters(study)}
        problem = xv.xv_problem(study, models, EARTH, {k: v for k, v in params.items() if k in names}, phases)
        tr = transcribe(problem)
        w, g, w0, *_ = tr.nlp.arrays()
        values = np.asarray(ca.Function("g", [w], [g])(w0)).ravel()
        rows = [i for i, n in enumerate(tr.nlp.names) if ".defect" in n]
        return np.max(np.abs(values[rows]))

    simulated = worst_defect(flown.parameters, flown.phases)
    analytic = worst_defect(START, initial_guess(study, EARTH, START))
    print(f"\nworst scaled defect: simulated {simulated:.3g}, analytic {analytic:.3g}")
    assert simulated < 0.1 * analytic


def test_solve_xv_refuses_an_unknown_initial_guess():
    with pytest.raises(InputError, match="initial"):
        xv_solve.solve_xv(STUDY, None, None, initial="flown")


def test_solve_xv_starts_from_the_flight_and_says_when_it_falls_short(monkeypatch):
    """The first step's problem gets the simulated flight's parameters and phases, its log line says so,
    and a guess that never reached the final Mach is warned about in one line."""
    from reentry.mdo.collocation.xv_simulated import SimulatedGuess

    phases = initial_guess(STUDY, EARTH, START)
    short = SimulatedGuess(phases, {**START, "intake_area": 0.7}, reached=False)
    monkeypatch.setattr(xv_solve, "simulated_guess", lambda *a, **k: short)
    seen = []

    def problem(st, models, planet, start, phase_guesses, **k):
        seen.append((start, phase_guesses))
        return st

    def solver(st, options):
        from reentry.mdo.collocation.result import CollocationResult, NLPSize

        size = NLPSize(1, 1, 1, 1)
        return CollocationResult(False, "s", "m", 3, 1.0, (), {}, (), size, 0.0, options.method)

    monkeypatch.setattr(xv_solve, "xv_problem", problem)
    monkeypatch.setattr(xv_solve, "solve", solver)
    with pytest.warns(UserWarning, match=r"does not reach Mach 5 within 1200 s.*0\.7 m2 intake"):
        _, log, _ = xv_solve.solve_xv(STUDY, None, EARTH)
    assert seen[0][0]["intake_area"] == 0.7 and seen[0][1] is phases
    assert log == [("design (from the simulated flight)", False, 3)]
