"""Guidance and control laws, pure functions of the flight state and an explicit law state.

Every law is a :class:`~reentry.trajectory.law.GuidanceLaw`: ``initial_law_state(n)`` gives its state for
a batch of n trajectories and ``command(state, law_state) -> (Controls, new_law_state)`` mutates nothing;
the integrator carries the law state (advanced once per accepted step). The laws without state
(:class:`ConstantAttitude`, :class:`Schedule`, and :class:`TrimmedGuidance` around one) are also plain
callables ``law(state) -> Controls``.

- :class:`ConstantAttitude`: fixed α and bank (002 §6, 000 §3.5 constant bank).
- :class:`Schedule`: α and bank interpolated on speed, Mach or altitude (000 Table 1 waypoints, 003 Fig. 2).
- :class:`DragTracking`: 003 §6(c) drag-acceleration tracking by bank modulation,
  (L/D)_v,cmd = (L/D)_v,ref + k_d (a_d − a_d,ref) − k_h (ḣ − ḣ_ref), α_cmd = α_ref + k_α (a_d − a_d,ref),
  σ = ± arccos((L/D)_v,cmd / (L/D)). The flight-path-angle-rate term of 003 is applied through the
  altitude rate ḣ = V sin γ, whose reference follows from the reference drag profile in an exponential
  atmosphere (ḣ_ref = −H (d ln a_ref/dV · V̇ − 2 V̇ / V), V̇ = −a_ref), as in the Space Shuttle's drag
  tracker (Harpold & Graves, J. Astronaut. Sci. 27, 1979). (L/D)_v,ref = g_eff / a_d,ref, with 003's
  effective weight W'/m = g_eff of :func:`reentry.planet.glide_gravity` (Coriolis and centrifugal terms
  included where ``rotation_rate`` is given). From the interface until the drag reaches ``entry_drag``
  (0.05 g) and the pull-out has brought the sink rate up to the reference's, the roll is zero; below the
  reference's lowest speed (where the profile ends) the vehicle glides wings level. The bank sign comes
  from :class:`LateralLogic` (roll reversals in a crossrange dead-band, or all one side for maximum
  crossrange).
- :class:`TrimmedGuidance`: adds the control deflection that trims C_m about the centre of mass, from an
  aerodynamic database (001 elevon trim, 002 fin settings), flagging where no trim exists. The
  deflection is in the database's control unit, which its name states (``elevon_deg``: degrees, a
  vehicle-family parameter); see :class:`~reentry.trajectory.Controls`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.aero.trim import cm_about
from reentry.constants import G0
from reentry.planet import downrange_crossrange, glide_gravity
from reentry.planet.coordinates import enu_to_ecef_matrix, spherical_to_ecef
from reentry.trajectory import Controls, FlightState, VehicleModel, as_law
from reentry.trajectory.kernels import (
    DRAG_TRACKING,
    LATERAL_DEADBAND,
    LATERAL_NONE,
    LATERAL_ONE_SIDE,
    CompiledLaw,
)
from reentry.trajectory.packing import aero_pack, schedule_law

FloatArray = NDArray[np.float64]


class _Stateless:
    """A law of the flight state alone: its law state is ``()``."""

    def initial_law_state(self, n: int) -> tuple:
        return ()

    def command(self, s: FlightState, law_state: tuple) -> tuple[Controls, tuple]:
        return self(s), law_state


@dataclass(frozen=True)
class ConstantAttitude(_Stateless):
    """Fixed α, bank [rad], throttle and deflections."""

    alpha: float
    bank: float = 0.0
    throttle: float = 0.0
    deflections: Mapping[str, float] = field(default_factory=dict)

    def __call__(self, s: FlightState) -> Controls:
        return Controls(self.alpha, self.bank, self.throttle, dict(self.deflections))

    def compiled_law(self) -> CompiledLaw:
        """The law for the compiled path (unpowered, no deflections; TypeError otherwise)."""
        if self.deflections or self.throttle:
            raise TypeError("the compiled path takes constant attitude without throttle or deflections")
        return schedule_law("speed", (0.0,), (self.alpha,), (self.bank,))


@dataclass(frozen=True)
class Schedule(_Stateless):
    """α(x), bank(x) piecewise linear in x = speed [m/s], Mach or altitude [m] (held beyond the ends)."""

    variable: str
    points: tuple[float, ...]
    alpha: tuple[float, ...]
    bank: tuple[float, ...] | None = None
    deflections: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.variable not in ("speed", "mach", "altitude"):
            raise ValueError(f"schedule variable must be speed, mach or altitude, got {self.variable!r}")
        p = np.asarray(self.points, float)
        if p.size < 1 or np.any(np.diff(p) <= 0):
            raise ValueError("schedule points must be strictly increasing")
        if len(self.alpha) != p.size or (self.bank is not None and len(self.bank) != p.size):
            raise ValueError("schedule alpha (and bank) need one value per point")

    def __call__(self, s: FlightState) -> Controls:
        x = {"speed": s.speed, "mach": s.mach, "altitude": s.altitude}[self.variable]
        a = np.interp(x, self.points, self.alpha)
        b = 0.0 if self.bank is None else np.interp(x, self.points, self.bank)
        return Controls(a, b, 0.0, dict(self.deflections))

    def compiled_law(self) -> CompiledLaw:
        """The law for the compiled path (no deflections; TypeError otherwise)."""
        if self.deflections:
            raise TypeError("the compiled path takes schedules without deflections")
        return schedule_law(self.variable, self.points, self.alpha, self.bank)


def waypoints_000(alpha_hypersonic_deg: float = 40.0, bank_deg: float = 0.0) -> Schedule:
    """000 Table 1 on Mach: α 35–50° (chosen value) above Mach 3.6, 19° at 3.6, 14° at 2, 10° at 0.3; bank
    constant over waypoints 1–3 and 0 at waypoint 4 (landing). Linear between the waypoint Mach numbers."""
    r = np.radians
    return Schedule(
        "mach",
        (0.3, 2.0, 3.6, 5.0, 23.0),
        tuple(r([10.0, 14.0, 19.0, alpha_hypersonic_deg, alpha_hypersonic_deg])),
        tuple(r([0.0, bank_deg, bank_deg, bank_deg, bank_deg])),
    )


@dataclass(frozen=True)
class LateralState:
    """Bank side (±1) and number of roll reversals so far, arrays over the batch."""

    side: FloatArray
    reversals: NDArray[np.int64]


@dataclass(frozen=True)
class LateralLogic:
    """Bank-sign logic: reverse when the crossrange error leaves a dead-band that narrows as speed falls
    (half-width ``deadband`` [m] at ``speed_ref`` scaled by V / speed_ref), or keep one side
    (``max_crossrange``: all reversals one side). ``target`` crossrange [m] is relative to the initial plane
    (positive left, as :func:`reentry.planet.downrange_crossrange`). ``side`` and ``reversals`` are the
    initial bank side and count; their current values are the law state (:class:`LateralState`), one per
    trajectory of the batch."""

    lon0: float
    lat0: float
    heading0: float
    radius: float
    target: float = 0.0
    deadband: float = 50e3
    speed_ref: float = 7500.0
    max_crossrange: bool = False
    side: float = 1.0
    reversals: int = 0

    def initial_law_state(self, n: int) -> LateralState:
        return LateralState(np.full(n, float(self.side)), np.full(n, int(self.reversals), np.int64))

    def sign(self, s: FlightState, law_state: LateralState) -> tuple[FloatArray, LateralState]:
        """Bank sign for the state and the new law state."""
        if self.max_crossrange:
            return np.broadcast_to(law_state.side, np.shape(s.speed)).astype(float), law_state
        _, cross = downrange_crossrange(
            self.lon0, self.lat0, self.heading0, s.longitude, s.latitude, self.radius
        )
        err = cross - self.target
        band = self.deadband * np.asarray(s.speed, float) / self.speed_ref
        side = law_state.side
        # bank right (sign +1) decreases crossrange; reverse when the error grows past the band
        to_right = (err > band) & (side < 0)
        to_left = (err < -band) & (side > 0)
        new_side = np.where(to_right, 1.0, np.where(to_left, -1.0, side))
        reversals = law_state.reversals + (to_right | to_left)
        new = LateralState(new_side, reversals)
        return np.broadcast_to(new_side, np.shape(s.speed)).astype(float), new

    def compiled(self) -> tuple[float, tuple[float, ...], FloatArray]:
        """(lateral mode, (target, dead-band, speed_ref, radius), reference-plane normal) of the
        compiled law (:func:`reentry.planet.downrange_crossrange`'s plane)."""
        if self.max_crossrange:
            return LATERAL_ONE_SIDE, (self.target, self.deadband, self.speed_ref, self.radius), np.zeros(3)
        r0 = spherical_to_ecef(1.0, self.lon0, self.lat0)
        m = enu_to_ecef_matrix(self.lon0, self.lat0)
        t0 = m[:, 0] * np.sin(self.heading0) + m[:, 1] * np.cos(self.heading0)
        normal = np.cross(r0, t0)
        return LATERAL_DEADBAND, (self.target, self.deadband, self.speed_ref, self.radius), normal


@dataclass(frozen=True)
class DragTrackingState:
    """Per trajectory: whether the pull-out is over and the drag is tracked (latched), the lateral
    logic's state and the α reference law's state."""

    tracking: NDArray[np.bool_]
    lateral: LateralState | None
    reference: object


@dataclass(frozen=True)
class DragTracking:
    """003 §6(c) drag-acceleration tracking (see the module docstring).

    reference: (speed [m/s], drag acceleration [m/s^2]) table, speed increasing; alpha_ref: a law or a
    callable state -> Controls giving α_ref [rad] (e.g. a :class:`Schedule`); vehicle: its aerodynamics
    give L/D and the sensed drag.
    """

    vehicle: VehicleModel
    reference_speed: FloatArray
    reference_drag: FloatArray
    alpha_ref: Callable[[FlightState], Controls]
    lateral: LateralLogic | None = None
    k_d: float = 0.5
    k_hdot: float = 0.005
    k_alpha: float = 0.0
    scale_height: float = 7200.0
    mu: float = 3.986004418e14
    rotation_rate: float = 0.0
    entry_drag: float = 0.05 * G0
    """pre-entry and pull-out phase: the roll angle is held at zero, lift up, from the atmospheric
    interface (003 §6(a): "the normally zero roll angle at this position") until the sensed drag has
    reached this [m/s²] and the sink rate has come up to the reference's (ḣ ≥ ḣ_ref); from then on the
    drag is tracked. Before that the air cannot give the forces to follow the reference (003 §7(a)), and
    near orbital speed, where the reference L/D g_eff/a_ref is small or negative, the tracking law would
    roll the lift down and deepen the plunge into the pull-out. Latched per trajectory of the batch, in
    the law state (:class:`DragTrackingState`)."""
    _log_slope: FloatArray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # d ln a_ref / dV on the reference's own speeds, once (the law is called at every step)
        slope = np.gradient(np.log(self.reference_drag), self.reference_speed)
        object.__setattr__(self, "_log_slope", slope)

    def reference(self, speed: ArrayLike) -> tuple[FloatArray, FloatArray]:
        v = np.asarray(speed, float)
        a = np.interp(v, self.reference_speed, self.reference_drag)
        return a, np.interp(v, self.reference_speed, self._log_slope)

    def initial_law_state(self, n: int) -> DragTrackingState:
        lateral = self.lateral.initial_law_state(n) if self.lateral is not None else None
        return DragTrackingState(np.zeros(n, bool), lateral, as_law(self.alpha_ref).initial_law_state(n))

    def compiled_law(self) -> CompiledLaw:
        """The law for the compiled path: α_ref must itself compile (a schedule or constant attitude),
        the law's vehicle have table or constant aerodynamics; TypeError otherwise."""
        make = getattr(self.alpha_ref, "compiled_law", None)
        if make is None:
            raise TypeError("the compiled path takes drag tracking with a schedule or constant α_ref")
        base = make()
        if self.lateral is None:
            mode, lat, normal, side, rev = LATERAL_NONE, (0.0, 1.0, 1.0, 1.0), np.zeros(3), 1.0, 0.0
        else:
            mode, lat, normal = self.lateral.compiled()
            side, rev = float(self.lateral.side), float(self.lateral.reversals)
        gains = (
            self.k_d, self.k_hdot, self.k_alpha, self.scale_height, self.mu, self.rotation_rate,
            self.entry_drag, float(self.vehicle.reference_area), float(mode), *lat,
        )  # fmt: skip
        ref = np.stack([self.reference_speed, self.reference_drag, self._log_slope]).astype(float)
        return CompiledLaw(
            DRAG_TRACKING, base.variable, base.points, base.alpha, base.bank, np.ascontiguousarray(ref),
            np.array(gains, float), np.asarray(normal, float), aero_pack(self.vehicle.aero),
            np.array([0.0, side, rev]),
        )  # fmt: skip

    def command(self, s: FlightState, law_state: DragTrackingState) -> tuple[Controls, DragTrackingState]:
        base, ref_state = as_law(self.alpha_ref).command(s, law_state.reference)
        alpha0 = np.asarray(base.alpha, float)
        cl, cd, _ = self.vehicle.aero(s.mach, alpha0, dict(base.deflections))
        qs_m = s.dynamic_pressure * self.vehicle.reference_area / s.mass
        a_d = cd * qs_m
        a_ref, dln = self.reference(s.speed)
        g_eff = glide_gravity(self.mu, s.radius, s.speed, s.latitude, s.heading, self.rotation_rate)
        ld = np.where(cd > 0, cl / np.where(cd > 0, cd, 1.0), 0.0)
        ldv_ref = g_eff / np.maximum(a_ref, 1e-9)
        vdot = -a_ref  # flying along the reference: its own deceleration
        hdot_ref = -self.scale_height * (dln * vdot - 2.0 * vdot / s.speed)
        hdot = s.speed * np.sin(s.flight_path_angle)
        # too much drag: more vertical lift; climbing faster than the reference: less (damping)
        ldv_cmd = ldv_ref + self.k_d * (a_d - a_ref) - self.k_hdot * (hdot - hdot_ref)
        alpha = alpha0 + self.k_alpha * (a_d - a_ref)
        ratio = np.clip(ldv_cmd / np.where(ld > 0, ld, 1e-9), -1.0, 1.0)
        tracking = law_state.tracking | ((a_d >= self.entry_drag) & (hdot >= hdot_ref))
        bank = np.where(tracking & (s.speed >= self.reference_speed[0]), np.arccos(ratio), 0.0)
        lateral = law_state.lateral
        if self.lateral is not None:
            sign, lateral = self.lateral.sign(s, lateral)
            bank = bank * sign
        new = DragTrackingState(tracking, lateral, ref_state)
        return Controls(alpha, bank, base.throttle, dict(base.deflections)), new


@dataclass(frozen=True)
class TrimmedGuidance:
    """Wraps a guidance law and sets ``control`` to the value trimming C_m about x_cg at the current Mach
    number and commanded α, found on a fine sweep of the control's database range (the database's own
    interpolation, so the trim is exact for it). Where no value trims, the control is held at the value
    with the smallest |C_m| and the deflection ``trimmed`` is 0 (else 1), so the trajectory records where
    the vehicle flew untrimmed."""

    inner: Callable[[FlightState], Controls]
    database: object
    x_cg: float
    control: str
    others: Mapping[str, float] = field(default_factory=dict)
    samples: int = 161

    def initial_law_state(self, n: int):
        return as_law(self.inner).initial_law_state(n)

    def command(self, s: FlightState, law_state) -> tuple[Controls, object]:
        c, new = as_law(self.inner).command(s, law_state)
        return self.trim(s, c), new

    def __call__(self, s: FlightState) -> Controls:
        """Trimmed controls of a stateless inner law."""
        return self.trim(s, self.inner(s))

    def trim(self, s: FlightState, c: Controls) -> Controls:
        """``c`` with the trimming value of ``control`` (in the database's unit) and the flag."""
        db = self.database
        values = np.asarray(db.dataset[self.control].values, float)
        fine = np.linspace(values[0], values[-1], self.samples)
        mach = np.atleast_1d(np.asarray(s.mach, float))
        alpha = np.broadcast_to(np.asarray(c.alpha, float), mach.shape)
        m, a, d = (
            np.broadcast_to(x, (mach.size, fine.size)) for x in (mach[:, None], alpha[:, None], fine[None, :])
        )
        r = db.interpolate(
            m, a, 0.0, {**self.others, self.control: d}, extrapolation="clamp", variables=("CA", "CN", "Cm")
        )
        ref = db.reference
        cm = cm_about(r["Cm"], r["CN"], r["CA"], ref.moment_point[0], self.x_cg, ref.length)
        value = fine[np.argmin(np.abs(cm), axis=1)]
        trimmed = np.zeros(mach.size)
        for i in range(mach.size):
            k = np.nonzero(np.sign(cm[i, :-1]) != np.sign(cm[i, 1:]))[0]
            if k.size:
                j = k[np.argmin(np.abs(fine[k] - value[i]))]
                w = cm[i, j] / (cm[i, j] - cm[i, j + 1])
                value[i] = fine[j] + w * (fine[j + 1] - fine[j])
                trimmed[i] = 1.0
        shape = np.shape(s.mach)
        return Controls(
            c.alpha,
            c.bank,
            c.throttle,
            {
                **c.deflections,
                **self.others,
                self.control: value.reshape(shape),
                "trimmed": trimmed.reshape(shape),
            },
        )
