"""Convective heating correlations and the panel heating of a vehicle along a trajectory.

Correlations of the form q = C ρ∞^N V∞^M (003 eq. 4.2, after Tauber / Anderson 1989), SI units:
- stagnation point: N = 0.5, M = 3, C = 1.83e-4 R_n^-1/2 (1 − h_w/h_0) (003 eq. 4.3);
- laminar flat plate: N = 0.5, M = 3.2, C = 2.53e-5 (cos φ)^1/2 sin φ x^-1/2 (1 − h_w/h_0) (003 eq. 4.4);
- turbulent flat plate: N = 0.8; V < 3962 m/s: M = 3.37, C = 3.89e-4 (cos φ)^1.78 (sin φ)^1.6 x_T^-0.2
  (T_w/556)^-1/2; V > 3962 m/s: M = 3.7, C = 2.2e-5 (cos φ)^2.08 (sin φ)^1.6 x_T^-0.2 (1 − 1.1 h_w/h_0)
  (as written in 003 §4(a));
- swept cylinder (leading edge of radius R, sweep Λ): q = q_stag(R)/√2 · cos^1.2 Λ (common engineering
  form, e.g. Tauber 1989);
- Sutton–Graves (:class:`.SuttonGraves`) for the stagnation point as an alternative.
φ is the local body angle to the freestream (the panel's impact angle), x the running length from the
stagnation point, x_T the length from the transition point, where the local Reynolds number behind an
oblique shock at the panel's inclination (γ = 1.4) reaches Re_tr (003 §4: 1e6), or, with
``transition_edge="normal_shock_entropy"``, that of the blunt-body edge state (the normal shock's
entropy at the oblique shock's surface pressure).
h_w/h_0 = c_p T_w / (c_p T∞ + V²/2) with c_p = 1004.5 J/(kg K).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit, prange, vectorize
from numpy.typing import ArrayLike, NDArray

from reentry.aero import gas
from reentry.aero.coefficients import FlightConditions
from reentry.arrays import kernel_arrays
from reentry.atmosphere.base import sutherland_viscosity
from reentry.constants import AIR_GAS_CONSTANT, CP_AIR, STEFAN_BOLTZMANN
from reentry.errors import MeshError, ParameterError
from reentry.thermal.names import CORRELATION_ALIASES, STAGNATION_CORRELATIONS
from reentry.thermal.stagnation import SUTTON_GRAVES_EARTH, fay_riddell

FloatArray = NDArray[np.float64]


def enthalpy_ratio(wall_temperature: ArrayLike, temperature: ArrayLike, speed: ArrayLike) -> FloatArray:
    """h_w / h_0 for a wall temperature, freestream temperature and speed."""
    return (
        CP_AIR
        * np.asarray(wall_temperature)
        / (CP_AIR * np.asarray(temperature) + 0.5 * np.asarray(speed) ** 2)
    )


def stagnation_heat_flux(density, speed, nose_radius, hw_h0=0.0) -> FloatArray:
    """Tauber's stagnation-point form as 003 eq. (4.3) writes it, C = 1.83e-4 R_n^-1/2 [W/m²]."""
    return 1.83e-4 / np.sqrt(nose_radius) * (1.0 - hw_h0) * np.sqrt(density) * np.asarray(speed) ** 3


def swept_cylinder_heat_flux(density, speed, radius, sweep, hw_h0=0.0) -> FloatArray:
    """Leading edge of radius R swept by Λ [rad]: q_stag(R)/√2 · cos^1.2 Λ [W/m²]."""
    return stagnation_heat_flux(density, speed, radius, hw_h0) / np.sqrt(2.0) * np.cos(sweep) ** 1.2


def _laminar(rho, v, phi, x, hw):
    phi = min(max(phi, 0.0), 0.5 * np.pi)
    c = 2.53e-5 * np.sqrt(np.cos(phi)) * np.sin(phi) / np.sqrt(max(x, 1e-3)) * (1.0 - hw)
    return c * np.sqrt(rho) * v**3.2


def _turbulent(rho, v, phi, x_t, tw, hw):
    phi = min(max(phi, 0.0), 0.5 * np.pi)
    xt = max(x_t, 1e-3) ** -0.2
    if v < 3962.0:
        c = 3.89e-4 * np.cos(phi) ** 1.78 * np.sin(phi) ** 1.6 * xt * (tw / 556.0) ** -0.5
        return c * v**3.37 * rho**0.8
    c = 2.2e-5 * np.cos(phi) ** 2.08 * np.sin(phi) ** 1.6 * xt * (1.0 - 1.1 * hw)
    return c * v**3.7 * rho**0.8


# one source for each correlation: scalar compiled form for the panel kernel, ufunc for array callers
_laminar_scalar = njit(cache=True)(_laminar)
_turbulent_scalar = njit(cache=True)(_turbulent)
_laminar_ufunc = vectorize(["float64(float64, float64, float64, float64, float64)"], cache=True)(_laminar)
_turbulent_ufunc = vectorize(["float64(float64, float64, float64, float64, float64, float64)"], cache=True)(
    _turbulent
)


def laminar_plate_heat_flux(density, speed, angle, x, hw_h0=0.0) -> FloatArray:
    """003 eq. (4.4), laminar [W/m²]; angle φ [rad], running length x [m]."""
    return _laminar_ufunc(density, speed, angle, x, hw_h0)


def turbulent_plate_heat_flux(density, speed, angle, x_t, wall_temperature, hw_h0=0.0) -> FloatArray:
    """003 §4(a) turbulent forms on either side of 3962 m/s [W/m²]; x_T from the transition point [m]."""
    return _turbulent_ufunc(density, speed, angle, x_t, wall_temperature, hw_h0)


#: boundary-layer edge states for the transition Reynolds number (see :func:`transition_length`)
TRANSITION_EDGES = ("oblique_shock", "normal_shock_entropy")


def transition_length(
    density, speed, temperature, angle, reynolds=1.0e6, gamma=1.4, edge="oblique_shock"
) -> FloatArray:
    """Running length where ρ1 V1 x / μ1 = Re_tr [m], the edge state ρ1, V1, μ1 (Sutherland) of a
    perfect gas of ratio γ over a flat surface at the inclination ``angle`` [rad]:

    - ``edge="oblique_shock"``: the state behind an oblique shock at that inclination (normal shock where
      it detaches), as 003 §4(a) writes it ("oblique shock theory (with γ = 1.4) based on the angle of
      attack of the flat lower surface");
    - ``edge="normal_shock_entropy"``: the blunt-body edge (the "normal-shock entropy" edge of
      engineering aeroheating codes such as MINIVER, against their "oblique-shock entropy"; normal-shock
      relations and Rayleigh's pitot formula as in NACA Report 1135): the air that reaches the surface
      behind a blunt nose has crossed the near-normal part of the bow shock, so the edge state is the
      normal shock's total pressure p0' expanded isentropically (total enthalpy kept) to the surface
      pressure of the oblique shock; hotter, thinner and slower than the oblique-shock state, its unit
      Reynolds number is 4–5 times lower at 2–3.5 km/s on 20–28° (perfect gas, γ = 1.4).
    """
    if edge not in TRANSITION_EDGES:
        raise ParameterError("transition_edge", f"must be one of {', '.join(TRANSITION_EDGES)}, got {edge!r}")
    t = np.asarray(temperature, float)
    v = np.asarray(speed, float)
    a = np.sqrt(gamma * AIR_GAS_CONSTANT * t)
    m = v / a
    phi = np.clip(np.asarray(angle, float), 1e-4, 0.5 * np.pi)
    beta = gas.oblique_shock_angle(np.maximum(m, 1.0001), phi, gamma)
    attached = np.isfinite(beta)
    beta = np.where(attached, beta, 0.5 * np.pi)
    mn = np.maximum(m * np.sin(beta), 1.0)
    rho_ratio = (gamma + 1.0) * mn**2 / ((gamma - 1.0) * mn**2 + 2.0)
    t_ratio = (
        (2.0 * gamma * mn**2 - (gamma - 1.0)) * ((gamma - 1.0) * mn**2 + 2.0) / ((gamma + 1.0) ** 2 * mn**2)
    )
    rho_inf = np.asarray(density, float)
    if edge == "normal_shock_entropy":
        # surface pressure of the oblique shock (of the normal shock where it detaches); the edge air
        # has the normal shock's total pressure (Rayleigh pitot formula) and the freestream total
        # enthalpy: isentropic from p0' down to that pressure
        mf = np.maximum(m, 1.0001)
        p_ratio = 1.0 + 2.0 * gamma / (gamma + 1.0) * (mn**2 - 1.0)
        pitot = gas.pitot_pressure_ratio(mf, gamma)
        cp = gamma / (gamma - 1.0) * AIR_GAS_CONSTANT
        total = t + 0.5 * v**2 / cp
        t1 = total * np.minimum(p_ratio / pitot, 1.0) ** ((gamma - 1.0) / gamma)
        v1 = np.sqrt(np.maximum(2.0 * cp * (total - t1), 0.0))
        rho1 = rho_inf * p_ratio * t / t1
    else:
        t1 = t * t_ratio
        delta = np.where(attached, phi, beta)
        # attached: tangential velocity conserved; detached: the normal-shock speed ratio ρ∞/ρ1
        v1 = np.where(attached, v * np.cos(beta) / np.cos(np.clip(beta - delta, -1.5, 1.5)), v / rho_ratio)
        rho1 = rho_inf * rho_ratio
    mu1 = sutherland_viscosity(t1)
    return reynolds * mu1 / np.maximum(rho1 * v1, 1e-30)


@dataclass(frozen=True)
class PanelHeating:
    """Per-panel convective heat flux along a trajectory: time (n_t,), heat_flux (n_t, P) [W/m²], and the
    stagnation-point flux (n_t,), at the wall temperature they were computed for; ``slope`` (n_t, P) and
    ``stagnation_slope`` (n_t,) are −∂q/∂T_w [W/(m² K)] there (the hot-wall dependence; for the
    low-speed turbulent form, (T_w/556)^-1/2, the chord to its radiative-equilibrium wall)."""

    time: FloatArray
    heat_flux: FloatArray
    stagnation: FloatArray
    windward: NDArray[np.bool_]
    slope: FloatArray | None = None
    stagnation_slope: FloatArray | None = None
    wall_temperature: float = float("nan")

    def hot_wall_intercept(self) -> tuple[FloatArray, FloatArray]:
        """The panel and stagnation fluxes written q₀ − s T_w: q₀ (the flux extrapolated to a 0 K wall)
        for :func:`.solve_conduction` with ``hot_wall_slope = slope``; exact for the forms with
        (1 − κ h_w/h_0). Needs the fluxes computed for one (scalar) wall temperature."""
        if not np.isfinite(self.wall_temperature) or self.slope is None:
            raise ValueError("the hot-wall intercept needs panel heating at one scalar wall temperature")
        return (
            self.heat_flux + self.slope * self.wall_temperature,
            self.stagnation + self.stagnation_slope * self.wall_temperature,
        )


def _check_options(mesh, nose_radius, leeward_fraction, stagnation, emissivity, turbulent_origin) -> str:
    """One-line errors naming a bad panel-heating option; the stagnation correlation's own name."""
    if turbulent_origin not in ("transition", "virtual"):
        raise ParameterError(
            "turbulent_origin", f"must be 'transition' or 'virtual', got {turbulent_origin!r}"
        )
    if not 0.0 < emissivity <= 1.0:
        raise ParameterError("emissivity", f"must be within (0, 1], got {emissivity}")
    stagnation = CORRELATION_ALIASES.get(stagnation, stagnation)
    if stagnation not in STAGNATION_CORRELATIONS:
        raise ParameterError(
            "stagnation_correlation",
            f"stagnation correlation must be one of {', '.join(STAGNATION_CORRELATIONS)}, got {stagnation!r}",
        )
    if not (np.isfinite(nose_radius) and nose_radius > 0.0):
        raise ParameterError("nose_radius", f"nose radius must be a positive length [m], got {nose_radius}")
    if not 0.0 <= leeward_fraction <= 1.0:
        raise ParameterError(
            "leeward_fraction", f"leeward_fraction must be within [0, 1], got {leeward_fraction}"
        )
    if mesh.n_panels == 0:
        raise MeshError("panel heating needs a mesh with panels")
    return stagnation


def panel_heating(
    mesh,
    trajectory,
    nose_radius: float,
    wall_temperature: float | FloatArray = 300.0,
    nose_region: float | None = None,
    leeward_fraction: float = 0.02,
    transition_reynolds: float = 1.0e6,
    every: int = 1,
    stagnation: str = "tauber",
    emissivity: float = 0.85,
    turbulent_origin: str = "transition",
    transition_edge: str = "oblique_shock",
) -> PanelHeating:
    """Heat flux on every panel of ``mesh`` along ``trajectory`` (its α, β = 0).

    Panels within ``nose_region`` [m] (default 2 R_n) of the stagnation point (the panel facing the flow
    most directly) get the stagnation value times sin^1.5 of their impact angle (the Lees-type fall-off
    cos^1.5 θ on a sphere); other windward panels the laminar or turbulent flat-plate value with their
    running length from the stagnation point; leeward panels ``leeward_fraction`` of the stagnation
    value (000 §3.5: a reduced flux). ``wall_temperature`` enters h_w/h_0 (cold wall by default).
    The freestream temperature and pressure are those the trajectory recorded from its own atmosphere
    (``trajectory.temperature``, ``.pressure``, ``.speed_of_sound``).
    ``stagnation``: the stagnation-point correlation — "tauber" (Tauber's form as 003 eq. 4.3 writes it,
    C = 1.83e-4; "003" is accepted for it), "sutton_graves"
    (k = 1.7415e-4, with the same 1 − h_w/h_0), or "fay_riddell" (equilibrium-air edge state; slow:
    about 4 ms per trajectory point). ``emissivity`` of the panels' surface sets the wall temperature
    about which the low-speed turbulent form's (T_w/556)^-1/2 is linearized (its radiative equilibrium).
    ``turbulent_origin``: x_T from the transition point (003 §4(a), "transition") or from a virtual
    origin ahead of it where the turbulent heating equals the laminar heating at transition ("virtual";
    003 notes the effective origin lies ahead).
    ``transition_edge``: the edge state of the transition Reynolds number (:func:`transition_length`):
    "oblique_shock" (003 §4(a)) or "normal_shock_entropy" (the blunt-body edge).
    """
    stagnation = _check_options(mesh, nose_radius, leeward_fraction, stagnation, emissivity, turbulent_origin)
    sel = slice(None, None, every)
    t = trajectory.time[sel]
    rho, v = trajectory.density[sel], trajectory.speed[sel]
    temp = trajectory.temperature[sel]
    air = (temp, trajectory.pressure[sel], trajectory.speed_of_sound[sel])
    cond = FlightConditions(np.maximum(trajectory.mach[sel], 1e-3), trajectory.alpha[sel], 0.0, np.nan)
    d = cond.flow_directions()
    tw = np.broadcast_to(np.asarray(wall_temperature, float), (mesh.n_panels,))
    tw_stag = wall_temperature if np.ndim(wall_temperature) == 0 else 300.0
    q_stag, s_stag = _stagnation(stagnation, rho, v, air, nose_radius, tw_stag)
    # the transition length depends on the panel only through φ at each time: evaluate it on a 0.25° grid
    # of φ per time and interpolate (the oblique-shock solve on every panel and time dominated the cost)
    grid = np.linspace(0.0, 0.5 * np.pi, 361)
    x_grid = transition_length(
        rho[:, None], v[:, None], temp[:, None], grid[None, :], transition_reynolds, edge=transition_edge
    )
    # every array writable, C-contiguous float64 (a mesh's arrays are read-only, so is np.broadcast_to's
    # view), so that the kernel is compiled for one signature
    arrays = (mesh.normals, mesh.centroids, d, rho, v, temp, q_stag, s_stag, tw, grid, x_grid)
    *flow, grid_k, x_grid_k = kernel_arrays(*(np.asarray(a) for a in arrays), dtype=np.float64)
    q, slope, windward = _panel_flux(
        *flow,
        float(nose_region if nose_region is not None else 2.0 * nose_radius),
        float(leeward_fraction),
        grid_k,
        x_grid_k,
        STEFAN_BOLTZMANN * float(emissivity),
        turbulent_origin == "virtual",
    )
    scalar_wall = float(wall_temperature) if np.ndim(wall_temperature) == 0 else float("nan")
    return PanelHeating(t, q, q_stag, windward, slope, s_stag, scalar_wall)


def _stagnation(kind, rho, v, air, nose_radius, wall_temperature):
    """Stagnation-point flux at the wall temperature and its slope −∂q/∂T_w [W/(m² K)];
    ``air`` = (T, p, a) of the freestream along the trajectory."""
    temp, pressure, sound = air
    if kind == "fay_riddell":
        fast = v > 1.2 * sound
        q = np.zeros_like(v)
        slope = np.zeros_like(v)
        if fast.any():
            fr = fay_riddell(pressure[fast], temp[fast], v[fast], nose_radius, wall_temperature)
            # q ∝ (h_0 − h_w) with h_w ≈ c_p T_w near the wall temperature
            q[fast] = fr.heat_flux
            slope[fast] = (
                fr.heat_flux * CP_AIR / np.maximum(fr.total_enthalpy - CP_AIR * wall_temperature, 1.0)
            )
        return q, slope
    if kind == "tauber":
        cold = stagnation_heat_flux(rho, v, nose_radius)
    else:
        cold = SUTTON_GRAVES_EARTH * np.sqrt(rho / nose_radius) * v**3
    h0 = CP_AIR * temp + 0.5 * v**2
    return cold * (1.0 - enthalpy_ratio(wall_temperature, temp, v)), cold * CP_AIR / h0


@njit(cache=True, parallel=True)
def _panel_flux(normals, centroids, d, rho, v, temp, q_stag, s_stag, tw, near, leeward, grid,
                x_grid, sig_eps, virtual_origin):  # fmt: skip
    n_t = d.shape[0]
    p = normals.shape[0]
    q = np.empty((n_t, p))
    slope = np.zeros((n_t, p))
    windward = np.empty((n_t, p), np.bool_)
    step = grid[1] - grid[0]
    for i in prange(n_t):
        phi = np.empty(p)
        best = 0
        for j in range(p):
            dn = d[i, 0] * normals[j, 0] + d[i, 1] * normals[j, 1] + d[i, 2] * normals[j, 2]
            phi[j] = np.arcsin(min(max(-dn, -1.0), 1.0))  # impact angle, + windward
            if phi[j] > phi[best]:
                best = j
        h0 = CP_AIR * temp[i] + 0.5 * v[i] ** 2
        for j in range(p):
            windward[i, j] = phi[j] > 0.0
            if not windward[i, j]:
                q[i, j] = leeward * q_stag[i]
                slope[i, j] = leeward * s_stag[i]
                continue
            dx = centroids[j, 0] - centroids[best, 0]
            dy = centroids[j, 1] - centroids[best, 1]
            dz = centroids[j, 2] - centroids[best, 2]
            x = np.sqrt(dx * dx + dy * dy + dz * dz)
            if x < near:
                fall = np.sin(phi[j]) ** 1.5
                q[i, j] = q_stag[i] * fall
                slope[i, j] = s_stag[i] * fall
                continue
            hw = CP_AIR * tw[j] / h0
            lam = _laminar_scalar(rho[i], v[i], phi[j], x, hw)
            # −∂q/∂T_w of each form: its cold-wall value × κ c_p / h_0 (κ = 1 laminar, 1.1 turbulent)
            plate_slope = _laminar_scalar(rho[i], v[i], phi[j], x, 0.0) * CP_AIR / h0
            k = min(int(phi[j] / step), grid.size - 2)
            w = (phi[j] - grid[k]) / step
            x_tr = (1.0 - w) * x_grid[i, k] + w * x_grid[i, k + 1]
            plate = lam
            if x > x_tr:
                x_t = x - x_tr
                if virtual_origin:
                    # the turbulent layer starts from a virtual origin ahead of the transition point,
                    # where its heating equals the laminar heating at transition (x_T^-0.2 matched)
                    unit = _turbulent_scalar(rho[i], v[i], phi[j], 1.0, tw[j], hw)
                    at_tr = _laminar_scalar(rho[i], v[i], phi[j], x_tr, hw)
                    if at_tr > 0.0 and unit > 0.0:
                        x_t += (unit / at_tr) ** 5.0
                turb = _turbulent_scalar(rho[i], v[i], phi[j], x_t, tw[j], hw)
                if turb > lam:
                    plate = turb
                    plate_slope = 0.0
                    if v[i] >= 3962.0:
                        cold = _turbulent_scalar(rho[i], v[i], phi[j], x_t, tw[j], 0.0)
                        plate_slope = 1.1 * cold * CP_AIR / h0
                    else:
                        # q = C (T_w/556)^-1/2: the chord from the wall temperature given to the
                        # radiative-equilibrium wall of this form (σεT⁴ = C (T/556)^-1/2, closed form),
                        # exact at both, where insulated walls sit
                        c_t = turb * np.sqrt(tw[j] / 556.0)
                        t_eq = (c_t * np.sqrt(556.0) / sig_eps) ** (1.0 / 4.5)
                        if t_eq > tw[j]:
                            plate_slope = (turb - c_t * np.sqrt(556.0 / t_eq)) / (t_eq - tw[j])
            # x_T is measured from the transition point (003 §4(a)); right behind it that form is
            # singular, so the plate flux is held to the stagnation value (the effective origin lies ahead)
            if plate > q_stag[i]:
                plate = q_stag[i]
                plate_slope = s_stag[i]
            if plate < 0.0:
                plate = 0.0
                plate_slope = 0.0
            q[i, j] = plate
            slope[i, j] = plate_slope
    return q, slope, windward
