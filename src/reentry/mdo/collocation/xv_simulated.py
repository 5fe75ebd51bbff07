"""The initial guess of seed 001's problem from a simulated flight (issue 19, item 4): the vehicle of the
starting parameters flown by the NLP's own phase dynamics (:func:`.xv.xv_ode`, evaluated at numbers),
under a simple closed-loop guidance, by fixed-step RK4.

- **Acceleration**, full throttle from lift-off (the take-off model's speed, on the ground), as 001
  §III.A describes its optimal flights: low and accelerating to ``climb_mach``, then a climb at the
  angle that keeps a small acceleration (``climb_acceleration`` of g of excess thrust left) up to
  ``dive_altitude``, a dive at ``dive_angle`` through the transonic drag rise until ``dive_exit_mach``
  or the dynamic-pressure limit, then along ``q_fraction`` of that limit to the study's final Mach
  number (or the phase's longest duration). The flight-path command closes the altitude error in
  ``altitude_time``, with the climb that keeps to the constant-pressure line as the speed grows; the
  lift turns the path to it in ``path_time`` and α is the one that gives that lift (0 to the study's α
  limit, on a 0.1° grid of the surfaces). The bank turns the heading at the mean rate of its whole
  change over ``expected_duration`` (case 1; zero in case 2, as 001 asks).
- **Return**, engines off: the same lift law with the dynamic pressure falling linearly with the
  kinetic energy to the approach's, the bank turning the heading to the take-off point (at most
  ``bank_max``). It ends at the approach speed or altitude, or at the phase's longest duration.
- The elevon zeroes the pitching moment about the c.g. (:func:`.xv.pitching_moment`, linear in δ_e in the
  surfaces) within its limits when the study asks for trim, α then the one that gives the lift at that
  elevon; else it stays at 0.

The guess is a trajectory of the NLP's equations; on the NLP's mesh its defects come only from the
transcription's interpolation of it (the controls are held over each RK4 step): on the test surfaces,
20 intervals a phase, the worst scaled defect is 3.6 against 67 for the analytic guess
(:func:`.xv_guess.initial_guess`, whose states are not a flight). It is not closed (the return does not
end over the take-off point) and its constraints are not all met: IPOPT does that. The return's
longest flight is the return phase's longest duration (:data:`.xv.RETURN_DURATION`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import casadi as ca
import numpy as np

from reentry.constants import G0
from reentry.mdo.collocation.problem import Guess
from reentry.mdo.collocation.xv import (
    RETURN_DURATION,
    XVModels,
    XVStudy,
    centre_of_gravity,
    derived,
    pitching_moment,
    takeoff,
    xv_ode,
)
from reentry.planet import Planet, initial_heading
from reentry.trajectory.dynamics import SphericalRotating
from reentry.trajectory.eom import STATE_NAMES
from reentry.units import wrap_pi

CONTROLS = ("alpha", "bank", "throttle", "elevon")


@dataclass(frozen=True)
class FlightGuidance:
    """The guess's guidance (module docstring). ``step`` [s]: RK4 step; ``q_fraction``: the acceleration's
    dynamic pressure as a share of the limit; ``climb_floor`` [m]; ``path_time`` [s]: the time in which
    the lift turns the flight path to its command; ``altitude_time`` [s]: the time in which that command
    closes the altitude error (γ = Δh / (V t), at most ``path_max`` [rad]); ``expected_duration`` [s]: the
    whole flight, for case 1's turn rate; the acceleration's climb and dive (module docstring):
    ``climb_mach``, ``dive_altitude`` [m], ``dive_angle`` [rad], ``dive_exit_mach``, and
    ``climb_acceleration``, the excess thrust over weight the climb keeps (the dive starts below half of
    it)."""

    step: float = 1.0
    q_fraction: float = 1.0
    climb_floor: float = 300.0
    path_time: float = 8.0
    altitude_time: float = 20.0
    path_max: float = 0.25
    expected_duration: float = 2400.0
    climb_mach: float = 0.75
    dive_altitude: float = 13_000.0
    dive_angle: float = 15.0 * math.pi / 180.0
    dive_exit_mach: float = 1.5
    climb_acceleration: float = 0.005


def _numeric_ode(study: XVStudy, models: XVModels, planet: Planet, p: Mapping):
    """The phase ode at numbers: f(x[7], u[4]) -> (derivatives[7], outputs) with ``p`` held."""
    dyn = SphericalRotating.of(planet, "point_mass", rotation=True)
    ode = xv_ode(study, models, dyn)
    x = ca.SX.sym("x", len(STATE_NAMES))
    u = ca.SX.sym("u", len(CONTROLS))
    ps = ca.SX.sym("p", len(p))
    deriv, out = ode(
        {n: x[i] for i, n in enumerate(STATE_NAMES)},
        {n: u[i] for i, n in enumerate(CONTROLS)},
        {n: ps[i] for i, n in enumerate(p)},
    )
    names = list(out)
    f = ca.Function("xv_flight", [x, u, ps], [ca.vertcat(*deriv), ca.vertcat(*out.values())])
    values = np.array([float(v) for v in p.values()])

    def call(y, c):
        d, o = f(y, c, values)
        return np.asarray(d, float).ravel(), dict(zip(names, np.asarray(o, float).ravel(), strict=True))

    return call


class _Pilot:
    """The guidance's α, bank and elevon at a state (module docstring)."""

    def __init__(self, study: XVStudy, models: XVModels, planet: Planet, p: Mapping, g: FlightGuidance):
        self.study, self.models, self.planet, self.p, self.g = study, models, planet, dict(p), g
        self.coef, _ = derived(models, p, np)
        self.alphas = np.radians(np.arange(0.0, math.degrees(study.alpha[1]) + 1e-9, 0.1))
        air = models.atmosphere  # the NLP's splines, tabulated every 50 m for the guidance's lookups
        self.h = np.arange(-1000.0, 40_000.0 + 1.0, 50.0)
        self.log_rho = np.array([float(air.log_density(h)) for h in self.h])
        self.sound = np.array([float(air.speed_of_sound(h)) for h in self.h])

    def density(self, h: float) -> float:
        return math.exp(float(np.interp(h, self.h, self.log_rho)))

    def mach(self, h: float, v: float) -> float:
        return v / float(np.interp(h, self.h, self.sound))

    def _altitude_at(self, q: float, v: float) -> float:
        """The altitude [m] where the dynamic pressure at speed v is q (ln ρ decreases with h)."""
        return float(np.interp(-math.log(2.0 * q / (v * v)), -self.log_rho, self.h))

    def path_to(self, y: np.ndarray, q_target: float, acceleration: float) -> float:
        """The flight-path command [rad] toward the altitude where the dynamic pressure is ``q_target``
        (no lower than the climb floor), with the climb that keeps to it as the speed changes at
        ``acceleration`` [m/s²] (dh/dV = 2 H / V on that line, H the density's local scale height)."""
        v = max(y[3], 1.0)
        h_t = self._altitude_at(q_target, v)
        if h_t < self.g.climb_floor:
            return self.climb_to(y, self.g.climb_floor)
        scale = -1.0 / float(np.interp(h_t, self.h[1:], np.diff(self.log_rho) / np.diff(self.h)))
        ahead = 2.0 * scale * acceleration / (v * v)
        return float(np.clip(self.climb_to(y, h_t) + ahead, -self.g.path_max, self.g.path_max))

    def climb_to(self, y: np.ndarray, h_target: float) -> float:
        h, v, g = y[0] - self.planet.radius, y[3], self.g
        return float(np.clip((h_target - h) / (g.altitude_time * max(v, 1.0)), -g.path_max, g.path_max))

    def excess(self, y: np.ndarray, alpha: float, throttle: float = 1.0) -> float:
        """(thrust − drag) / weight at the state and α (elevon 0)."""
        h, v, mass = y[0] - self.planet.radius, y[3], y[6]
        mach = self.mach(h, v)
        f_a, _ = self.models.propulsion.numpy(mach, h)
        _, dq, _ = self.models.aero.forces_from(self.coef, mach, alpha, 0.0, np)
        drag = 0.5 * self.density(h) * v * v * float(dq)
        return (throttle * float(f_a) * self.p["intake_area"] - drag) / (mass * G0)

    def controls(self, y: np.ndarray, gam_cmd: float, bank: float, throttle: float) -> np.ndarray:
        """α (and the trimming elevon) whose lift turns the flight path to ``gam_cmd`` in ``path_time``."""
        r, _, _, v, gam, _, mass = y
        h = r - self.planet.radius
        gravity = self.planet.mu / r**2 - v * v / r
        lift = mass * (gravity * math.cos(gam) + v * (gam_cmd - gam) / self.g.path_time) / math.cos(bank)
        q = 0.5 * self.density(h) * v * v
        mach = self.mach(h, v)
        elevon = 0.0
        for _ in range(3 if self.study.trim else 1):  # α for the lift at the elevon that trims it
            lq, _, _ = self.models.aero.forces_from(self.coef, mach, self.alphas, elevon, np)
            alpha = float(self.alphas[np.argmin(np.abs(q * np.asarray(lq) - lift))])
            if self.study.trim:
                elevon = self._trim(mach, alpha, mass)
        return np.array([alpha, bank, throttle, elevon])

    def _trim(self, mach: float, alpha: float, mass: float) -> float:
        """The elevon that zeroes the moment about the c.g. (linear in δ_e), within its limits."""
        x_cg = float(centre_of_gravity(self.study, self.models, self.p, mass, np))
        lo, hi = self.study.elevon
        m = []
        for d in (0.0, hi):
            lq, dq, mq = self.models.aero.forces_from(self.coef, mach, alpha, d, np)
            m.append(float(pitching_moment(lq, dq, mq, alpha, x_cg, self.p["length"], np)))
        slope = (m[1] - m[0]) / hi
        return float(np.clip(-m[0] / slope, lo, hi)) if slope != 0.0 else 0.0


def _fly(f, pilot: _Pilot, y0: np.ndarray, t_max: float, law, done) -> tuple:
    """RK4 with the controls held over each step (as the law gives them at its start): times, states,
    controls and the ode's outputs at each time."""
    h = pilot.g.step
    ts, ys, us, outs = [0.0], [y0], [], []
    y = y0
    while True:
        u = law(y)
        k1, out = f(y, u)
        us.append(u)
        outs.append(out)
        if done(y) or ts[-1] >= t_max:
            break
        k2, _ = f(y + 0.5 * h * k1, u)
        k3, _ = f(y + 0.5 * h * k2, u)
        k4, _ = f(y + h * k3, u)
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        ts.append(ts[-1] + h)
        ys.append(y)
    return np.array(ts), np.array(ys), np.array(us), {k: np.array([o[k] for o in outs]) for k in outs[0]}


def _guess(t: np.ndarray, ys: np.ndarray, us: np.ndarray) -> Guess:
    return Guess(
        t,
        {n: ys[:, i] for i, n in enumerate(STATE_NAMES)},
        {n: us[:, i] for i, n in enumerate(CONTROLS)},
    )


@dataclass(frozen=True)
class SimulatedGuess:
    """The guess of both phases (the return's times continue the acceleration's), the parameters it was
    flown with (``parameters``: the start's, with the intake that reached the final Mach, the
    propellant the flight burnt plus the study's margin, and its largest thrust and load factor as
    T_max and n_max), and whether the acceleration reached the final
    Mach number (``reached``; if no intake tried did, the last one's flight)."""

    phases: tuple[Guess, Guess]
    parameters: dict
    reached: bool


def simulated_guess(
    study: XVStudy,
    models: XVModels,
    planet: Planet,
    p: Mapping,
    guidance: FlightGuidance | None = None,
    intake_steps: int = 5,
) -> SimulatedGuess:
    """The flight of the vehicle of the parameters ``p`` (module docstring). A vehicle that cannot
    accelerate through the transonic drag rise (its excess thrust under the dynamic-pressure limit is
    negative there: START's 0.5 m² intake at −0.08 of its weight from Mach 1.1 to 1.3) is flown again with
    the intake 1.2 times larger, up to ``intake_steps`` flights in all."""
    params = dict(p)
    for attempt in range(intake_steps):
        if attempt:
            params["intake_area"] = 1.2 * params["intake_area"]
        phases, reached, peaks = _flight(study, models, planet, params, guidance or FlightGuidance())
        if reached:
            break
    burnt = float(phases[0].states["mass"][0] - phases[1].states["mass"][-1])
    params["propellant_mass"] = max((1.0 + study.propellant_margin) * burnt, 1.0)
    params["max_thrust"] = peaks["thrust"]
    params["max_load_factor"] = peaks["load_factor"]
    return SimulatedGuess(phases, params, reached)


def _flight(study, models, planet, p: Mapping, g: FlightGuidance) -> tuple:
    """Both phases flown (module docstring), whether the acceleration reached the final Mach, and the
    flight's largest thrust [N] and load factor."""
    f = _numeric_ode(study, models, planet, p)
    pilot = _Pilot(study, models, planet, p, g)
    r0 = planet.radius
    v_lo = float(takeoff(study, models, p, ca)["speed"])
    y0 = np.array([r0, 0.0, 0.0, v_lo, 0.02, study.heading, p["gross_mass"]])
    q_max = study.dynamic_pressure_max
    q_acc = g.q_fraction * q_max
    turn_rate = 0.0 if study.case == 2 else study.heading_change / g.expected_duration

    def bank_for(y, rate):
        r, _, _, v, gam, _, mass = y
        weight = mass * (planet.mu / r**2 - v * v / r) * math.cos(gam)
        s = np.clip(rate * mass * v * math.cos(gam) / max(weight, 1.0), -0.8, 0.8)
        return float(math.atan(s))  # level-turn bank: tan σ = V ψ' / g

    mode = ["low"]  # the acceleration's law state: low, climb, dive, supersonic
    last = [0.0]  # the last α flown

    def accelerate(y):
        h, mach = y[0] - r0, pilot.mach(y[0] - r0, y[3])
        excess = pilot.excess(y, last[0])
        if mode[0] == "low" and mach >= g.climb_mach:
            mode[0] = "climb"
        if mode[0] == "climb" and (h >= g.dive_altitude or excess < 0.5 * g.climb_acceleration):
            mode[0] = "dive"
        if mode[0] == "dive" and (mach >= g.dive_exit_mach or 0.5 * pilot.density(h) * y[3] ** 2 >= q_max):
            mode[0] = "supersonic"
        if mode[0] == "climb":  # at the climb angle that keeps a small acceleration, up to the dive's top
            hold = math.asin(float(np.clip(excess - g.climb_acceleration, -g.path_max, g.path_max)))
            gam_cmd = min(pilot.climb_to(y, g.dive_altitude), hold)
        elif mode[0] == "dive":
            gam_cmd = -g.dive_angle
        else:
            gam_cmd = pilot.path_to(y, q_acc, G0 * (excess - math.sin(y[4])))
        c = pilot.controls(y, gam_cmd, bank_for(y, turn_rate), 1.0)
        last[0] = float(c[0])
        return c

    t1, y1, u1, o1 = _fly(f, pilot, y0, study.acceleration_duration[1], accelerate,
                      lambda y: pilot.mach(y[0] - r0, y[3]) >= study.final_mach)  # fmt: skip
    top, v_end = y1[-1], study.approach[1]
    e_top = top[3] ** 2 - v_end**2
    q_end = 0.5 * pilot.density(0.5 * study.approach[0]) * v_end**2

    def glide(y):
        share = float(np.clip((y[3] ** 2 - v_end**2) / e_top, 0.0, 1.0))
        q_t = q_end + share * (q_acc - q_end)
        err = float(wrap_pi(float(initial_heading(y[1], y[2], 0.0, 0.0)) - y[5]))  # to the take-off point
        bank = float(np.clip(2.0 * err, -study.bank_max, study.bank_max))
        slowing = G0 * (pilot.excess(y, last[0], 0.0) - math.sin(y[4]))
        c = pilot.controls(y, pilot.path_to(y, q_t, slowing), bank, 0.0)
        last[0] = float(c[0])
        return c

    def landed(y):
        return y[3] <= v_end or y[0] - r0 <= study.approach[0]

    t2, y2, u2, o2 = _fly(f, pilot, top, RETURN_DURATION[1], glide, landed)
    peaks = {k: max(float(np.max(o1[k])), float(np.max(o2[k]))) for k in ("thrust", "load_factor")}
    phases = (_guess(t1, y1, u1), _guess(t1[-1] + t2, y2, u2))
    return phases, bool(pilot.mach(top[0] - r0, top[3]) >= study.final_mach), peaks
