"""Compressible flat-plate skin friction from local edge conditions (Eckert's reference temperature).

Edge state of a panel: pressure from its C_p; total enthalpy of the freestream; entropy of the
normal-shock stagnation streamline on windward panels (total pressure p02, the pitot pressure) and of the
freestream on leeward ones, so that M_e follows isentropically from p_e/p0. Reference temperature
(Eckert 1955, *J. Aero. Sci.* 22): T* = T_e [1 + 0.032 M_e² + 0.58 (T_w/T_e − 1)], with ρ*, μ* at T*.
Local friction on the running length x: laminar c_f* = 0.664 / sqrt(Re*_x) (Blasius), turbulent
c_f* = 0.0592 / (Re*_x)^0.2 (Schultz-Grunow), τ_w = c_f* ρ* V_e² / 2; turbulent where the edge Reynolds
number ρ_e V_e x / μ_e reaches the transition value (003 §4: 1e6).

Running length: the straight distance from the stagnation point (the panel facing the flow most
directly) to the panel centroid, at least 1 % of the reference length — an approximation of the length
along the surface streamlines that holds on convex bodies.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from reentry.aero import gas
from reentry.aero.model import FrictionModel
from reentry.atmosphere.base import sutherland_viscosity
from reentry.constants import AIR_GAS_CONSTANT as R_AIR

FloatArray = NDArray[np.float64]


def wall_shear(
    cp: FloatArray,
    windward: NDArray[np.bool_],
    running_length: FloatArray,
    mach: FloatArray,
    pressure: FloatArray,
    temperature: FloatArray,
    model: FrictionModel,
    gamma: float = 1.4,
) -> FloatArray:
    """Wall shear stress over freestream dynamic pressure, τ_w / q∞, shape (n_cond, n_panels).

    cp, windward, running_length: (n_cond, n_panels); mach, pressure [Pa], temperature [K]: (n_cond,).
    """
    g = gamma
    m = mach[:, None]
    p_inf = pressure[:, None]
    t0 = temperature[:, None] * (1.0 + 0.5 * (g - 1.0) * m**2)
    q = 0.5 * g * p_inf * m**2
    p_e = np.maximum(p_inf + q * cp, 1e-12 * p_inf)
    p0 = np.where(
        windward, gas.pitot_pressure_ratio(m, g) * p_inf, gas.stagnation_pressure_ratio(m, g) * p_inf
    )
    me2 = np.maximum(2.0 / (g - 1.0) * ((p0 / p_e) ** ((g - 1.0) / g) - 1.0), 0.0)
    t_e = t0 / (1.0 + 0.5 * (g - 1.0) * me2)
    v_e = np.sqrt(me2 * g * R_AIR * t_e)
    rho_e = p_e / (R_AIR * t_e)
    t_star = t_e * (1.0 + 0.032 * me2 + 0.58 * (model.wall_temperature / t_e - 1.0))
    t_star = np.maximum(t_star, 0.1 * t_e)
    rho_s = p_e / (R_AIR * t_star)
    mu_s = sutherland_viscosity(t_star)
    x = running_length
    re_s = np.maximum(rho_s * v_e * x / mu_s, 1e-30)
    lam = 0.664 / np.sqrt(re_s)
    turb = 0.0592 * re_s**-0.2
    if model.state == "laminar":
        cf = lam
    elif model.state == "turbulent":
        cf = turb
    else:
        re_e = rho_e * v_e * x / sutherland_viscosity(t_e)
        cf = np.where(re_e >= model.transition_reynolds, turb, lam)
    return cf * 0.5 * rho_s * v_e**2 / q
