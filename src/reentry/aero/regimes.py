"""One aerodynamic model from Mach 0 to 30: the potential-flow panel method below ``subsonic_mach_max``,
the surface-inclination methods from ``supersonic_mach_min`` up, and a transonic blend between them
(001 §II.C: "transonic aerodynamic forces are interpolated from subsonic and supersonic forces").

The blend must not create the g-load spikes that 003 reports from a discontinuous model at regime
boundaries, so it is C¹ in Mach: the cubic Hermite polynomial in t = (M − M₁)/(M₂ − M₁) through each
regime's value and Mach derivative at its boundary (derivatives by central differences). So
coefficients and their Mach derivatives are continuous at M₁ and M₂. (Mixing the two regimes' tangent
lines with a smoothstep weight, tried first, is also C¹ but doubles the end slopes' weight mid-band and
overshot: the glider's C_L at α = 10° rose from 0.54 to 1.0 near Mach 0.9.)

Below M₁ the coefficients are the panel method's (pressure integration with the Trefftz-plane induced
drag by default, 001 eq. (1) base pressure on base panels) plus turbulent skin friction with a form factor
(:mod:`.lowspeed`); above M₂ the vehicle's inclination methods plus the same friction build-up, or
Eckert's reference-temperature friction (:mod:`.friction`) where the vehicle gives a friction model.
Friction is one switch (``RegimeOptions.low_speed_friction``, on by default) over both regimes, so the
blend joins two viscous models (with friction off, two inviscid ones); conditions without an altitude
take the air at ``friction_altitude`` in both.
Per-Mach-band overrides force one regime on a band (``potential`` needs M below its limit,
``inclination`` needs M > 1).
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.aero.coefficients import AeroCoefficients, FlightConditions, body_axes
from reentry.aero.gothert import GothertModel
from reentry.aero.inclination import inclination_coefficients, pressure_coefficients
from reentry.aero.lowspeed import friction_increments
from reentry.aero.model import FrictionModel, PressureModel
from reentry.aero.options import (
    BLEND_STEP,
    GOTHERT_BETA_NODES,
    GOTHERT_MACH_LIMIT,
    PotentialOptions,
    RegimeBand,
    RegimeOptions,
)
from reentry.aero.potential import PotentialSolver, compressible_cp, potential_coefficients
from reentry.aero.pressure import base_cp
from reentry.aero.semi_empirical import SemiEmpiricalModel
from reentry.errors import InputError, ParameterError
from reentry.geometry.mesh import Mesh, MeshError, Reference

FloatArray = NDArray[np.float64]
_KEYS = ("CA", "CY", "CN", "Cl", "Cm", "Cn")


def potential_mach_limit(options: PotentialOptions) -> float:
    """Highest Mach number the panel method accepts with these options (Göthert: its solved range)."""
    if options.compressibility == "gothert":
        return min(options.mach_limit, GOTHERT_MACH_LIMIT)
    return options.mach_limit


def select_regimes(mach: ArrayLike, options: RegimeOptions) -> NDArray[np.str_]:
    """The regime of each Mach number — ``"potential"``, ``"blend"`` or ``"inclination"`` — the one place
    where it is decided: panel method up to ``subsonic_mach_max``, inclination methods from
    ``supersonic_mach_min``, the blend between; then the band overrides, then ``only``.

    Raises :class:`ParameterError` (name ``regime``) where the chosen method cannot run: the panel method
    above its Mach limit, inclination methods at Mach <= 1."""
    m = np.atleast_1d(np.asarray(mach, float))
    o = options
    out = np.where(
        m <= o.subsonic_mach_max,
        "potential",
        np.where(m >= o.supersonic_mach_min, "inclination", "blend"),
    ).astype("<U11")
    for band in o.bands:
        out[(m >= band.mach_min) & (m <= band.mach_max)] = band.regime
    if o.only is not None:
        out[:] = o.only
    limit = potential_mach_limit(o.potential)
    bad = (out == "potential") & (m >= limit)
    if bad.any():
        raise ParameterError(
            "regime",
            f"the potential-flow method is subsonic: Mach {float(m[bad][0]):g} is above its limit "
            f"{limit:.3f}",
        )
    bad = (out == "inclination") & (m <= 1.0)
    if bad.any():
        raise ParameterError(
            "regime",
            f"inclination methods need supersonic flow (Mach > 1), got Mach {float(m[bad][0]):g}; "
            "use the auto or potential regime",
        )
    return out


def regimes_needed(mach: ArrayLike, options: RegimeOptions) -> RegimeOptions | None:
    """``options`` when some Mach number needs more than the inclination methods, else ``None`` (the
    inclination methods alone, the faster path)."""
    return None if np.all(select_regimes(mach, options) == "inclination") else options


def point_query(mach: ArrayLike, options: RegimeOptions) -> RegimeOptions:
    """``options`` for coefficients asked at these Mach numbers only (a query, not a model flown through
    a Mach range): Göthert's bodies solved at exactly the β = √(1 − M²) of each panel-method Mach number
    instead of at the interpolation nodes, when they are fewer than the nodes, Göthert's rule is the
    compressibility and no Mach number is in the transonic blend (which takes the panel method's Mach
    derivative at M₁). Exact Göthert at each asked Mach, one factorization (the other bodies by GMRES
    preconditioned with it) instead of four. A model flown through Mach (trajectories, databases) keeps
    the nodes, so that its coefficients are smooth in Mach; otherwise ``options`` unchanged."""
    m = np.unique(np.atleast_1d(np.asarray(mach, float)))
    which = select_regimes(m, options)
    asked = m[which == "potential"]
    nodes = options.gothert_nodes or GOTHERT_BETA_NODES
    if (
        options.potential.compressibility != "gothert"
        or options.semi_empirical is not None
        or np.any(which == "blend")
        or asked.size == 0
        or asked.size >= len(nodes)
    ):
        return options
    beta = []
    for mach_k in asked[::-1]:  # β decreasing, as the nodes (the largest is factorized)
        b = float(np.sqrt(1.0 - mach_k * mach_k))
        while np.sqrt(1.0 - b * b) < mach_k:  # the body's Mach limit √(1 − β²) must admit mach_k
            b = float(np.nextafter(b, 0.0))
        beta.append(b)
    return dataclasses.replace(options, gothert_nodes=tuple(beta))


class MultiRegimeModel:
    """Coefficients of one vehicle mesh at any Mach number; the panel-method solver is built on first use
    (one influence matrix for all subsonic conditions)."""

    def __init__(
        self,
        mesh: Mesh,
        pressure: PressureModel | None = None,
        friction: FrictionModel | None = None,
        options: RegimeOptions | None = None,
        reference: Reference | None = None,
    ) -> None:
        self.mesh = mesh
        self.pressure = pressure or PressureModel()
        self.options = options or RegimeOptions()
        # skin friction is one switch over every regime (``options.low_speed_friction``): the component
        # build-up of :mod:`.lowspeed` on both sides of the blend, or above M₂ the reference-temperature
        # friction of ``friction`` where the vehicle gives one
        if friction is not None and not self.options.low_speed_friction:
            raise InputError("friction", "a friction model was given with skin friction switched off")
        self.friction = friction
        self.reference = reference or mesh.reference
        if self.reference is None:
            raise MeshError("the mesh has no reference quantities; pass reference=Reference(...)")
        self._solver: PotentialSolver | GothertModel | None = None

    @property
    def solver(self) -> PotentialSolver | GothertModel:
        """The panel method: one solver (Prandtl–Glauert, Kármán–Tsien, none) or Göthert's four."""
        if self._solver is None:
            if self.options.potential.compressibility == "gothert":
                nodes = self.options.gothert_nodes or GOTHERT_BETA_NODES
                self._solver = GothertModel(self.mesh, self.options.potential, nodes)
            else:
                self._solver = PotentialSolver(self.mesh, self.options.potential)
        return self._solver

    @property
    def potential_mach_limit(self) -> float:
        return potential_mach_limit(self.options.potential)

    def regimes(self, mach: FloatArray) -> NDArray[np.str_]:
        """ "potential", "blend" or "inclination" for each Mach number (see :func:`select_regimes`)."""
        return select_regimes(mach, self.options)

    # ------------------------------------------------------------------------ the two regimes

    def _subsonic(self, c: FlightConditions) -> FloatArray:
        solver = self.solver
        if isinstance(solver, GothertModel):
            tags = self.pressure.base_tags
            raw = solver.coefficients_sums(c, self.reference, self.options.induced_drag, tags)
            solved = solver.mesh  # the mesh the panel method solved (coarsened above solve_panels)
            base = np.isin(solved.tags, list(tags))
            if base.any():
                na = solved.area_vectors[base]
                r = solver.collocation[base] - np.asarray(self.reference.moment_point)
                basis = np.concatenate([na, np.cross(r, na)], axis=1).sum(axis=0)
                raw = raw - base_cp(c.mach)[:, None] * basis[None, :]
            out = body_axes(raw, self.reference)
        else:
            coef = potential_coefficients(
                solver, c, self.reference, self.pressure.base_tags, self.options.induced_drag
            )
            out = np.stack([getattr(coef, k) for k in _KEYS], axis=1)
        if self.options.low_speed_friction:
            out += friction_increments(
                self.mesh, c, self.reference, self.pressure.base_tags, self.options.friction_altitude
            )
        return out

    def _supersonic(self, c: FlightConditions) -> FloatArray:
        if self.friction is not None and not np.all(np.isfinite(c.altitude)):
            # as the subsonic friction: conditions without an altitude take friction_altitude's air
            h = np.where(np.isfinite(c.altitude), c.altitude, self.options.friction_altitude)
            c = FlightConditions(c.mach, c.alpha, c.beta, h)
        coef = inclination_coefficients(self.mesh, c, self.pressure, self.friction, self.reference)
        out = np.stack([getattr(coef, k) for k in _KEYS], axis=1)
        if self.friction is None and self.options.low_speed_friction:
            out += friction_increments(
                self.mesh, c, self.reference, self.pressure.base_tags, self.options.friction_altitude
            )
        return out

    def _tangent(self, side, c: FlightConditions, at: float) -> tuple[FloatArray, FloatArray]:
        """Value and Mach derivative of one regime at Mach ``at`` for the (α, β, h) of ``c``."""
        n = c.size
        m = np.concatenate([np.full(n, at - BLEND_STEP), np.full(n, at), np.full(n, at + BLEND_STEP)])
        rep = FlightConditions(m, np.tile(c.alpha, 3), np.tile(c.beta, 3), np.tile(c.altitude, 3))
        v = side(rep)
        return v[n : 2 * n], (v[2 * n :] - v[:n]) / (2.0 * BLEND_STEP)

    def _blend(self, c: FlightConditions) -> FloatArray:
        m1, m2 = self.options.subsonic_mach_max, self.options.supersonic_mach_min
        v1, d1 = self._tangent(self._subsonic, c, m1)
        v2, d2 = self._tangent(self._supersonic, c, m2)
        span = m2 - m1
        t = ((c.mach - m1) / span)[:, None]
        # cubic Hermite: value and slope of each regime at its boundary
        h00 = (1.0 + 2.0 * t) * (1.0 - t) ** 2
        h10 = t * (1.0 - t) ** 2
        h01 = t * t * (3.0 - 2.0 * t)
        h11 = t * t * (t - 1.0)
        out = h00 * v1 + h10 * span * d1 + h01 * v2 + h11 * span * d2
        _check_blend(c, out, v1, v2, self.reference, (m1, m2))
        return out

    def surface_cp(self, mach: float, alpha: float, sideslip: float = 0.0) -> FloatArray:
        """Per-panel C_p (P,) at one flight condition in its regime (panel method or inclination); the
        transonic blend mixes forces, not pressures, so it has none."""
        which = str(self.regimes(np.array([mach]))[0])
        if which == "blend":
            raise InputError(
                "",
                f"no surface pressure at Mach {mach:g}: the transonic band "
                f"{self.options.subsonic_mach_max:g}–{self.options.supersonic_mach_min:g} blends forces",
            )
        if which == "inclination":
            cond = FlightConditions(np.array([mach]), np.array([alpha]), np.array([sideslip]), np.nan)
            return pressure_coefficients(self.mesh, cond, self.pressure)[0]
        solver = self.solver
        if isinstance(solver, GothertModel):
            cp = solver.surface_cp(mach, alpha, sideslip)
        else:
            d = FlightConditions(np.array([0.5]), np.array([alpha]), np.array([sideslip]), np.nan)
            cp0 = solver.on_source(solver.solve(d.flow_directions()).cp[0])
            cp = compressible_cp(cp0, mach, solver.options.compressibility)
        base = np.isin(self.mesh.tags, list(self.pressure.base_tags))
        cp[base] = base_cp(mach)
        return cp

    def coefficients(self, conditions: FlightConditions) -> AeroCoefficients:
        """Body-axis coefficients for every condition, each computed in its regime (or all by 003's
        semi-empirical model when the options name it)."""
        if self.options.semi_empirical is not None:
            model = SemiEmpiricalModel(
                self.mesh, self.options.semi_empirical, self.reference, self.pressure.gamma
            )
            return model.coefficients(conditions)
        which = self.regimes(conditions.mach)
        out = np.empty((conditions.size, 6))
        for name, fn in (
            ("potential", self._subsonic),
            ("inclination", self._supersonic),
            ("blend", self._blend),
        ):
            idx = np.nonzero(which == name)[0]
            if idx.size:
                sub = FlightConditions(
                    conditions.mach[idx],
                    conditions.alpha[idx],
                    conditions.beta[idx],
                    conditions.altitude[idx],
                )
                out[idx] = fn(sub)
        result = AeroCoefficients.from_body(conditions, out, self.reference)
        if self.mesh.is_closed:
            _check_drag(result, which)
        return result


def _check_drag(c: AeroCoefficients, regimes: NDArray[np.str_]) -> None:
    """Self-check: a closed body has positive drag in every regime; warn (one line) where it has not."""
    cd = c.CD
    bad = np.nonzero(np.isfinite(cd) & (cd <= 0.0))[0]
    if bad.size:
        k = int(bad[np.argmin(cd[bad])])
        warnings.warn(
            f"aero self-check: C_D = {cd[k]:.3g} <= 0 on a closed body at Mach {c.conditions.mach[k]:g}, "
            f"alpha {np.degrees(c.conditions.alpha[k]):.3g} deg ({regimes[k]} regime; "
            f"{bad.size} condition(s)): check the base model (base_wake / base_tags)",
            stacklevel=3,
        )


#: how far the blended L/D may leave the range of its two boundary values, as a fraction of the larger
#: boundary |L/D| (a C¹ cubic between two monotone ends overshoots a little; a spike is more)
BLEND_LD_OVERSHOOT = 0.25


def _check_blend(c: FlightConditions, out, v1, v2, reference: Reference, band) -> None:
    """Self-check of the transonic blend: the blended L/D stays near the range of the two regimes'
    boundary values (no spike between them); warn (one line) where it does not."""
    ld, ld1, ld2 = (AeroCoefficients.from_body(c, v, reference).L_over_D for v in (out, v1, v2))
    lo, hi = np.minimum(ld1, ld2), np.maximum(ld1, ld2)
    margin = BLEND_LD_OVERSHOOT * np.maximum(np.maximum(np.abs(ld1), np.abs(ld2)), 0.1)
    spike = np.isfinite(ld) & ((ld > hi + margin) | (ld < lo - margin))
    if spike.any():
        k = int(np.nonzero(spike)[0][0])
        warnings.warn(
            f"aero self-check: the transonic blend gives L/D {ld[k]:.3g} at Mach {c.mach[k]:g}, alpha "
            f"{np.degrees(c.alpha[k]):.3g} deg, outside its ends' {ld1[k]:.3g} (Mach {band[0]:g}) and "
            f"{ld2[k]:.3g} (Mach {band[1]:g}): the regimes disagree in slope",
            stacklevel=4,
        )


__all__ = [
    "MultiRegimeModel",
    "PotentialOptions",
    "RegimeBand",
    "RegimeOptions",
    "point_query",
    "potential_mach_limit",
    "regimes_needed",
    "select_regimes",
]
