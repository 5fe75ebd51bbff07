"""One-dimensional transient conduction through a multi-layer stack, vectorized over many panels.

Finite volumes across the stack (outer surface first), backward Euler or Crank–Nicolson in time (both
unconditionally stable; the θ-scheme),
properties at each cell's previous temperature (lagged), optional contact resistance between layers.
Outer boundary: the surface energy balance q_cond = q_conv − σ ε T_s⁴ (003 eq. 4.1) with the surface
temperature eliminated through the half-cell conductance and σ ε T_s⁴ linearized about the last iterate
(Newton to convergence, at most ``newton_iterations`` per step, bounded above by the
radiative-equilibrium temperature); or a given surface flux; or a given surface temperature. Inner
boundary: adiabatic, a heat sink at a fixed temperature, or convection to a fixed temperature.
Compiled (numba): blocks of panels in parallel, each block marched together (Thomas algorithm per step,
the recurrences over the cells with the block's panels in the inner loop).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit, prange
from numpy.typing import ArrayLike, NDArray

from reentry.arrays import kernel_arrays
from reentry.constants import STEFAN_BOLTZMANN
from reentry.thermal.materials import Material
from reentry.thermal.names import CONDUCTION_SCHEMES

FloatArray = NDArray[np.float64]
#: θ of the θ-scheme for each scheme name
SCHEMES = dict(zip(CONDUCTION_SCHEMES, (1.0, 0.5), strict=True))


@dataclass(frozen=True)
class Layer:
    """A layer: material, thickness [m] (scalar or one per panel), number of cells."""

    material: Material
    thickness: float | FloatArray
    cells: int = 10

    def __post_init__(self) -> None:
        t = np.asarray(self.thickness, float)
        if not np.all(np.isfinite(t)) or np.any(t <= 0):
            raise ValueError(f"layer {self.material.name}: thickness must be positive, got {self.thickness}")
        if self.cells < 1:
            raise ValueError(f"layer {self.material.name}: at least one cell")


@dataclass(frozen=True)
class Stack:
    """Layers from the outer surface inwards; emissivity of the outer surface (default: first layer's);
    contact resistance [m² K / W] at each interface (one value for all)."""

    layers: Sequence[Layer]
    emissivity: float | None = None
    contact_resistance: float = 0.0

    @property
    def surface_emissivity(self) -> float:
        return self.layers[0].material.emissivity if self.emissivity is None else self.emissivity

    @property
    def constant(self) -> bool:
        """All layers with temperature-independent properties."""
        return all(layer.material.constant for layer in self.layers)


@dataclass(frozen=True)
class ConductionResult:
    """time (n_t,); surface (outer) and back-face (inner) temperatures (n_t, P) [K]; final cell
    temperatures (P, n_cells); surface conducted flux (n_t, P) [W/m²]; the energy audit (stored energy
    change and net energy in [J/m²], per panel)."""

    time: FloatArray
    surface_temperature: FloatArray
    back_temperature: FloatArray
    final_temperature: FloatArray
    surface_flux: FloatArray
    stored_energy: FloatArray
    energy_in: FloatArray

    @property
    def max_back_temperature(self) -> FloatArray:
        return self.back_temperature.max(axis=0)

    @property
    def max_surface_temperature(self) -> FloatArray:
        return self.surface_temperature.max(axis=0)


def _cells(stack: Stack, n_panels: int):
    dx, lay = [], []
    for k, layer in enumerate(stack.layers):
        t = np.broadcast_to(np.asarray(layer.thickness, float), (n_panels,))
        for _ in range(layer.cells):
            dx.append(t / layer.cells)
            lay.append(k)
    return np.stack(dx, axis=1), np.asarray(lay)


def _tables(stack: Stack):
    """Per-layer property tables padded to one width, for the compiled march."""
    layers = stack.layers
    width = max(
        max(len(m.material.conductivity_table[0]), len(m.material.specific_heat_table[0])) for m in layers
    )
    out = []
    for which in ("conductivity_table", "specific_heat_table"):
        temps = np.zeros((len(layers), width))
        vals = np.zeros((len(layers), width))
        count = np.zeros(len(layers), np.int64)
        for j, layer in enumerate(layers):
            tt, vv = getattr(layer.material, which)
            count[j] = len(tt)
            temps[j, : len(tt)] = tt
            vals[j, : len(tt)] = vv
        out += [temps, vals, count]
    dens = np.array([layer.material.density for layer in layers])
    return dens, *out


@njit(cache=True)
def _lookup(temps, vals, count, j, x):
    """Linear in the table, held beyond its ends (as ``np.interp``)."""
    m = count[j]
    if m == 1 or x <= temps[j, 0]:
        return vals[j, 0]
    if x >= temps[j, m - 1]:
        return vals[j, m - 1]
    i = 1
    while temps[j, i] < x:
        i += 1
    w = (x - temps[j, i - 1]) / (temps[j, i] - temps[j, i - 1])
    return vals[j, i - 1] + w * (vals[j, i] - vals[j, i - 1])


@njit(cache=True, inline="always")
def _lookup_near(temps, vals, count, j, x, at, cell):
    """:func:`_lookup` starting from the interval ``at[cell]`` found at the last step (temperatures move
    little per step, so the search is a step or two, not a scan of the table); updates ``at[cell]``.
    The same arithmetic as :func:`_lookup`, so the same value to the last bit."""
    m = count[j]
    if m == 1 or x <= temps[j, 0]:
        return vals[j, 0]
    if x >= temps[j, m - 1]:
        return vals[j, m - 1]
    # the interval i − 1 .. i with temps[i − 1] < x <= temps[i] (the first i with temps[i] >= x)
    i = min(max(at[cell], 1), m - 1)
    while temps[j, i] < x:
        i += 1
    while i > 1 and temps[j, i - 1] >= x:
        i -= 1
    at[cell] = i
    w = (x - temps[j, i - 1]) / (temps[j, i] - temps[j, i - 1])
    return vals[j, i - 1] + w * (vals[j, i] - vals[j, i - 1])


@njit(cache=True, inline="always")
def _properties(j0, temp, dx, layer_of, dens, kt, kv, kn, ct, cv, cn, interface, inner_mode, h_in, k, rc, g,
                g_in, at_k, at_c):  # fmt: skip
    """Cell conductivities k, volumetric heat capacities ρc, conductances g between cells (into ``k``,
    ``rc``, ``g``, (cell, panel)) at the cells' temperatures, and the inner face's conductance (into
    ``g_in``), for a block's panels j0 … (the loop over panels innermost: the block's rows are contiguous).
    ``at_k``, ``at_c``: each cell's table interval of the last step (updated)."""
    n, m = temp.shape
    for i in range(n):
        lay = layer_of[i]
        for p in range(m):
            k[i, p] = _lookup_near(kt, kv, kn, lay, temp[i, p], at_k[i], p)
            rc[i, p] = dens[lay] * _lookup_near(ct, cv, cn, lay, temp[i, p], at_c[i], p)
    for i in range(n - 1):
        for p in range(m):
            j = j0 + p
            g[i, p] = 1.0 / (0.5 * dx[j, i] / k[i, p] + 0.5 * dx[j, i + 1] / k[i + 1, p] + interface[i])
    for p in range(m):
        j = j0 + p
        if inner_mode == 1:
            g_in[p] = 2.0 * k[n - 1, p] / dx[j, n - 1]
        elif inner_mode == 2:
            g_in[p] = 1.0 / (0.5 * dx[j, n - 1] / k[n - 1, p] + 1.0 / max(h_in, 1e-300))
        else:
            g_in[p] = 0.0


@njit(cache=True, inline="always")
def _eliminate(j0, dx, rc, g, g_in, dt, theta, cap, b, c, inv_m, beta, b_surf):
    """θ-scheme matrix (θ = 1 backward Euler, θ = 1/2 Crank–Nicolson) eliminated from the inner face
    outwards: new[i] = alpha[i] + beta[i] new[i-1], so the surface cell is a scalar equation and the Newton
    iterations on σεT⁴ cost O(1) each; the surface cells' diagonals after elimination into ``b_surf``. A
    block's panels j0 … side by side (arrays (cell, panel), the loop over panels innermost)."""
    n, m = cap.shape
    for i in range(n):
        for p in range(m):
            cap[i, p] = rc[i, p] * dx[j0 + p, i] / dt
            b[i, p] = cap[i, p]
            c[i, p] = 0.0
            if i > 0:
                b[i, p] += theta * g[i - 1, p]
            if i < n - 1:
                c[i, p] = -theta * g[i, p]
                b[i, p] += theta * g[i, p]
    for p in range(m):
        b[n - 1, p] += theta * g_in[p]
        inv_m[n - 1, p] = 1.0 / b[n - 1, p]
        # −a_i inv_m with the sub-diagonal a_i = −θ g_(i−1) (0 for the surface cell, whose β is not used)
        beta[n - 1, p] = theta * g[n - 2, p] * inv_m[n - 1, p] if n > 1 else 0.0
    for i in range(n - 2, 0, -1):
        for p in range(m):
            inv_m[i, p] = 1.0 / (b[i, p] + c[i, p] * beta[i + 1, p])
            beta[i, p] = theta * g[i - 1, p] * inv_m[i, p]
    for p in range(m):
        b_surf[p] = b[0, p] + c[0, p] * beta[1, p] if n > 1 else b[0, p]


@njit(cache=True)
def _rhs_cell(i, p, n, temp, cap, g, g_in, t_in, flux_old, theta):
    """Cell i's right-hand side in panel column p of a block: stored heat and the explicit part of the
    fluxes between cells, the inner face's (i = n − 1) and the surface's (i = 0). Backward Euler (θ = 1)
    has no explicit part: adding its zero terms would change no bit, so they are skipped."""
    r = cap[i, p] * temp[i, p]
    explicit = theta != 1.0
    if explicit and i > 0:
        r += (1.0 - theta) * g[i - 1, p] * (temp[i - 1, p] - temp[i, p])
    if explicit and i < n - 1:
        r += (1.0 - theta) * g[i, p] * (temp[i + 1, p] - temp[i, p])
    if i == n - 1:
        r += theta * g_in[p] * t_in - (1.0 - theta) * g_in[p] * (temp[n - 1, p] - t_in)
    if explicit and i == 0:
        r += (1.0 - theta) * flux_old[p]
    return r


@njit(cache=True, inline="always")
def _reduce_to_surface(temp, cap, g, g_in, t_in, flux_old, theta, c, inv_m, alpha, r_surf):
    """The right-hand side and the elimination's α (into ``alpha``) in one pass from the inner face
    outwards, every panel of the block at once (the inner loop over panels carries no dependence); the
    surface cells' right-hand sides into ``r_surf``."""
    n, m = temp.shape
    if n == 1:
        for p in range(m):
            r_surf[p] = _rhs_cell(0, p, n, temp, cap, g, g_in, t_in, flux_old, theta)
        return
    w = 1.0 - theta
    e = n - 1  # the inner cell's _rhs_cell (n > 1)
    for p in range(m):
        r = cap[e, p] * temp[e, p]
        if theta != 1.0:
            r += w * g[e - 1, p] * (temp[e - 1, p] - temp[e, p])
        r += theta * g_in[p] * t_in - w * g_in[p] * (temp[e, p] - t_in)
        alpha[e, p] = r * inv_m[e, p]
    for i in range(n - 2, 0, -1):
        # the interior cells' _rhs_cell, its branches taken out of the loop over panels
        if theta != 1.0:
            for p in range(m):
                r = cap[i, p] * temp[i, p]
                r += w * g[i - 1, p] * (temp[i - 1, p] - temp[i, p])
                r += w * g[i, p] * (temp[i + 1, p] - temp[i, p])
                alpha[i, p] = (r - c[i, p] * alpha[i + 1, p]) * inv_m[i, p]
        else:
            for p in range(m):
                alpha[i, p] = (cap[i, p] * temp[i, p] - c[i, p] * alpha[i + 1, p]) * inv_m[i, p]
    # the surface cell's _rhs_cell (n > 1)
    if theta != 1.0:
        for p in range(m):
            r = cap[0, p] * temp[0, p]
            r += w * g[0, p] * (temp[1, p] - temp[0, p])
            r += w * flux_old[p]
            r_surf[p] = r - c[0, p] * alpha[1, p]
    else:
        for p in range(m):
            r_surf[p] = cap[0, p] * temp[0, p] - c[0, p] * alpha[1, p]


@njit(cache=True, inline="always")
def _back_substitute(new0, alpha, beta, temp, hottest):
    """new[i] = α[i] + β[i] new[i − 1] from the surface cells inwards, every panel of the block at once,
    written into ``temp``; the hottest new cell temperature of each panel into ``hottest``."""
    n, m = temp.shape
    for p in range(m):
        temp[0, p] = new0[p]
        hottest[p] = new0[p]
    for i in range(1, n):
        for p in range(m):
            temp[i, p] = alpha[i, p] + beta[i, p] * temp[i - 1, p]
            hottest[p] = max(hottest[p], temp[i, p])


@njit(cache=True, inline="always")
def _surface_nodes(r_surf, b_surf, g_s, theta, q, s_w, flux_bc, sig_eps, t_amb, bound, iterations, new0, t_s):
    """The surface cells' new temperatures (into ``new0``) and the surface temperatures (``t_s``: the
    last ones in, the new ones out) of a block's panels. With a given surface temperature (``flux_bc``
    false) the wall is held at ``q``; else heating q − s T_s, exactly linear, and re-radiation linearized
    about the last iterate, g_s (T_s − T_0) = lin − rad T_s with rad = 4σεT*³ + s: Newton until
    |ΔT| <= 1e-10 T per panel, the block's panels iterated side by side (each with its own sequence of
    iterates and its own stop, as alone)."""
    m = r_surf.size
    if not flux_bc:
        for p in range(m):
            t_s[p] = q[p]
            new0[p] = (r_surf[p] + theta * g_s[p] * q[p]) / (b_surf[p] + theta * g_s[p])
        return
    amb = sig_eps * t_amb**4
    active = np.empty(m, np.bool_)
    for p in range(m):
        active[p] = not (sig_eps == 0.0 and s_w[p] == 0.0)
        if not active[p]:
            new0[p] = (r_surf[p] + theta * q[p]) / b_surf[p]
            t_s[p] = new0[p] + q[p] / g_s[p]
    newton = active.copy()
    for _it in range(iterations):
        left = 0
        for p in range(m):
            if active[p]:
                t_star, g = t_s[p], g_s[p]
                rad = 4.0 * sig_eps * t_star**3 + s_w[p]
                lin = q[p] + 3.0 * sig_eps * t_star**4 + amb
                n0 = (r_surf[p] + theta * g * lin / (g + rad)) / (b_surf[p] + theta * g * rad / (g + rad))
                nxt = min((lin + g * n0) / (g + rad), bound[p])
                active[p] = not abs(nxt - t_star) <= 1e-10 * nxt
                t_s[p] = nxt
                left += active[p]
        if left == 0:
            break
    # the cells consistent with the final surface temperatures
    for p in range(m):
        if newton[p]:
            t_star, g = t_s[p], g_s[p]
            rad = 4.0 * sig_eps * t_star**3 + s_w[p]
            lin = q[p] + 3.0 * sig_eps * t_star**4 + amb
            new0[p] = (r_surf[p] + theta * g * lin / (g + rad)) / (b_surf[p] + theta * g * rad / (g + rad))


#: panels marched together by one thread: the recurrences across the cells run over the block's panels
#: in the inner loop (independent, so they pipeline and vectorize), and the block's arrays stay in cache
BLOCK = 256


@njit(cache=True)
def _march_block(j0, m, t, bc, slope, flux_bc, dx, layer_of, dens, kt, kv, kn, ct, cv, cn, interface,
                 inner_mode, t_in, h_in, sig_eps, t_amb, iterations, t0, theta, constant, ts, tb, qs, final,
                 e_in):  # fmt: skip
    """March panels j0 … j0 + m − 1 through every step (into their columns of ``ts``, ``tb``, ``qs`` and
    rows of ``final``, ``e_in``). Each panel's arithmetic is that of a panel marched alone; the block's
    cell arrays are (cell, panel)."""
    n_t = bc.shape[0]
    n = dx.shape[1]
    temp = np.empty((n, m))
    for p in range(m):  # loops, not slices: see :func:`reentry.aero.inclination_kernel._tabulated_sums`
        for i in range(n):
            temp[i, p] = t0[j0 + p]
    # k, ρc, the tridiagonal c, elimination α β, capacity, 1/m per cell and panel; b scratch (the diagonal)
    k, rc, c, alpha, beta, cap, inv_m, b = np.empty((8, n, m))
    g = np.empty((max(n - 1, 1), m))
    at_k = np.ones((n, m), np.int64)  # each cell's table interval at the last step
    at_c = np.ones((n, m), np.int64)
    g_in, b_surf, hottest, flux_old = np.zeros(m), np.zeros(m), np.empty(m), np.empty(m)
    t_s, r_surf, new0, old_back = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    g_s, q, s_w, bound = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    amb4 = sig_eps * t_amb**4
    for p in range(m):
        j = j0 + p
        t_s[p] = temp[0, p] if flux_bc else bc[0, j]
        ts[0, j] = t_s[p]
        tb[0, j] = temp[n - 1, p]
        # conducted surface flux at the start: the surface node has no capacity, so with a given flux it
        # is the net of heating (less the hot-wall term s T) and re-radiation at the initial temperature
        f0 = bc[0, j] - slope[0, j] * temp[0, p] - sig_eps * (temp[0, p] ** 4 - t_amb**4)
        if not flux_bc:
            f0 = 2.0 * _lookup(kt, kv, kn, layer_of[0], temp[0, p]) / dx[j, 0] * (t_s[p] - temp[0, p])
        flux_old[p] = f0
        qs[0, j] = f0
        hottest[p] = temp[0, p]
    last_dt = -1.0
    for step in range(1, n_t):
        dt = t[step] - t[step - 1]
        # with constant properties and an unchanged step the matrix, its elimination factors (β, 1/m)
        # and the conductances are those of the last step: only the right-hand side changes
        if not constant or abs(dt - last_dt) > 1e-12 * dt:  # linspace steps differ in the last bits
            if not constant or last_dt < 0.0:
                _properties(j0, temp, dx, layer_of, dens, kt, kv, kn, ct, cv, cn, interface, inner_mode, h_in,
                            k, rc, g, g_in, at_k, at_c)  # fmt: skip
            _eliminate(j0, dx, rc, g, g_in, dt, theta, cap, b, c, inv_m, beta, b_surf)
            for p in range(m):
                g_s[p] = 2.0 * k[0, p] / dx[j0 + p, 0]
            last_dt = dt
        for p in range(m):
            old_back[p] = temp[n - 1, p]
        _reduce_to_surface(temp, cap, g, g_in, t_in, flux_old, theta, c, inv_m, alpha, r_surf)
        for p in range(m):
            j = j0 + p
            q[p], s_w[p] = bc[step, j], slope[step, j]
            # the surface can be no hotter than the larger of the radiative-equilibrium temperature and
            # the hottest cell: a bound that keeps the first Newton steps from overshooting
            t_eq = math.sqrt(math.sqrt((q[p] + amb4) / sig_eps)) if sig_eps > 0.0 else np.inf
            bound[p] = max(t_eq, hottest[p])
        _surface_nodes(
            r_surf, b_surf, g_s, theta, q, s_w, flux_bc, sig_eps, t_amb, bound, iterations, new0, t_s
        )
        _back_substitute(new0, alpha, beta, temp, hottest)
        for p in range(m):
            j = j0 + p
            flux = g_s[p] * (t_s[p] - new0[p])
            inner_new = g_in[p] * (temp[n - 1, p] - t_in)
            inner_old = g_in[p] * (old_back[p] - t_in)
            e_in[j] += (theta * (flux - inner_new) + (1.0 - theta) * (flux_old[p] - inner_old)) * dt
            flux_old[p] = flux
            ts[step, j] = t_s[p]
            tb[step, j] = temp[n - 1, p]
            qs[step, j] = flux
    for p in range(m):
        for i in range(n):
            final[j0 + p, i] = temp[i, p]


@njit(cache=True, parallel=True)
def _march(t, bc, slope, flux_bc, dx, layer_of, dens, kt, kv, kn, ct, cv, cn, interface, inner_mode, t_in,
           h_in, sig_eps, t_amb, iterations, t0, theta, constant):  # fmt: skip
    """Every panel marched by :func:`_march_block`, blocks of :data:`BLOCK` panels in parallel;
    histories (n_t, P)."""
    n_t, p = bc.shape
    n = dx.shape[1]
    ts = np.empty((n_t, p))
    tb = np.empty((n_t, p))
    qs = np.zeros((n_t, p))
    final = np.empty((p, n))
    e_in = np.zeros(p)
    n_blocks = (p + BLOCK - 1) // BLOCK
    for blk in prange(n_blocks):
        j0 = blk * BLOCK
        _march_block(j0, min(BLOCK, p - j0), t, bc, slope, flux_bc, dx, layer_of, dens, kt, kv, kn, ct, cv,
                     cn, interface, inner_mode, t_in, h_in, sig_eps, t_amb, iterations, t0, theta, constant,
                     ts, tb, qs, final, e_in)  # fmt: skip
    return ts, tb, qs, final, e_in


def _props(stack: Stack, layer_of_cell, temp):
    k = np.empty_like(temp)
    rc = np.empty_like(temp)
    for j, layer in enumerate(stack.layers):
        sel = layer_of_cell == j
        m = layer.material
        k[:, sel] = m.conductivity(temp[:, sel])
        rc[:, sel] = m.density * m.specific_heat(temp[:, sel])
    return k, rc


def _hot_wall_slope(hot_wall_slope, flux_given: bool, bc: FloatArray, n_t: int) -> FloatArray:
    """The hot-wall slope broadcast to the boundary history's shape (zeros when not given)."""
    if hot_wall_slope is None:
        return np.zeros_like(bc)
    if not flux_given:
        raise ValueError("hot_wall_slope needs surface_heat_flux")
    slope = np.asarray(hot_wall_slope, float)
    slope = slope[:, None] if slope.ndim == 1 else slope
    if slope.shape[0] != n_t or slope.shape[1] not in (1, bc.shape[1]):
        raise ValueError(f"hot_wall_slope must have the shape of the heat flux {bc.shape}, got {slope.shape}")
    slope = np.broadcast_to(slope, bc.shape)
    if not np.all(np.isfinite(slope)) or np.any(slope < 0):
        raise ValueError("hot_wall_slope must be finite and non-negative [W/(m² K)]")
    return slope


def solve_conduction(
    stack: Stack,
    time: ArrayLike,
    surface_heat_flux: ArrayLike | None = None,
    surface_temperature: ArrayLike | None = None,
    initial_temperature: float | ArrayLike = 300.0,
    inner: str = "adiabatic",
    inner_temperature: float = 300.0,
    inner_h: float = 0.0,
    radiation: bool = True,
    ambient_temperature: float = 0.0,
    newton_iterations: int = 30,
    scheme: str = "backward_euler",
    hot_wall_slope: ArrayLike | None = None,
) -> ConductionResult:
    """March the stack through ``time`` (n_t,) [s] for P panels.

    Outer boundary: ``surface_heat_flux`` (n_t, P) [W/m²] of convective heating (with ``radiation`` the
    surface re-radiates σ ε (T_s⁴ − T_amb⁴)), or ``surface_temperature`` (n_t, P) [K] prescribed. With
    ``hot_wall_slope`` s (n_t, P) [W/(m² K)] the heating falls with the wall temperature, q − s T_s: the
    (1 − h_w/h_0) factor of the correlations, s = q c_p / h_0 with q the flux to a wall at 0 K.
    ``inner``: "adiabatic", "sink" (fixed inner_temperature at the back face), "convective" (h to
    inner_temperature). ``scheme``: "backward_euler" (first order, monotone: no oscillation after a jump
    in the boundary condition) or "crank_nicolson" (second order in time).
    """
    t = np.asarray(time, float)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError("time must be strictly increasing with at least two points")
    if (surface_heat_flux is None) == (surface_temperature is None):
        raise ValueError("give either surface_heat_flux or surface_temperature")
    bc = np.asarray(surface_heat_flux if surface_heat_flux is not None else surface_temperature, float)
    if bc.ndim == 1:
        bc = bc[:, None]
    if bc.shape[0] != t.size or not np.all(np.isfinite(bc)):
        raise ValueError(f"boundary history must be finite with one row per time ({t.size}), got {bc.shape}")
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {', '.join(SCHEMES)}, got {scheme!r}")
    if inner not in ("adiabatic", "sink", "convective"):
        raise ValueError(f"inner boundary must be adiabatic, sink or convective, got {inner!r}")
    p = bc.shape[1]
    slope = _hot_wall_slope(hot_wall_slope, surface_heat_flux is not None, bc, t.size)
    dx, layer_of = _cells(stack, p)
    n = dx.shape[1]
    t0 = np.ascontiguousarray(np.broadcast_to(np.asarray(initial_temperature, float), (p,)))
    temp0 = t0[:, None] * np.ones((1, n))
    eps = stack.surface_emissivity if radiation and surface_heat_flux is not None else 0.0
    interface = np.zeros(max(n - 1, 1))
    interface[np.nonzero(np.diff(layer_of))[0]] = stack.contact_resistance
    _, rc = _props(stack, layer_of, temp0)
    e0 = (rc * dx * temp0).sum(axis=1)
    # every array writable and C-contiguous (a copy only of one that is not: np.broadcast_to's views and
    # a caller's read-only arrays), so that the march is compiled for one signature, not again for each
    args = (
        t,
        bc,
        slope,
        surface_heat_flux is not None,
        dx,
        layer_of.astype(np.int64),
        *_tables(stack),
        interface,
        {"adiabatic": 0, "sink": 1, "convective": 2}[inner],
        float(inner_temperature),
        float(inner_h),
        STEFAN_BOLTZMANN * eps,
        float(ambient_temperature),
        max(1, int(newton_iterations)),
        t0,
        SCHEMES[scheme],
        stack.constant,
    )
    ts, tb, qs, temp, e_in = _march(*kernel_arrays(*args))
    _, rc = _props(stack, layer_of, temp)
    stored = (rc * dx * temp).sum(axis=1) - e0
    return ConductionResult(t, ts, tb, temp, qs, stored, e_in)


def radiative_equilibrium_temperature(
    heat_flux: ArrayLike, emissivity: float, ambient: float = 0.0, hot_wall_slope: ArrayLike = 0.0
) -> FloatArray:
    """T_w with q − s T_w = σ ε (T_w⁴ − T_amb⁴) (000 §3.5): the wall that re-radiates all its convective
    heating; with the hot-wall slope s [W/(m² K)] (see :func:`solve_conduction`) q is the flux to a 0 K
    wall. Newton from the s = 0 root, which bounds it from above (the residual is convex, increasing)."""
    q = np.maximum(np.asarray(heat_flux, float), 0.0)
    if emissivity <= 0:
        raise ValueError(f"emissivity must be positive, got {emissivity}")
    se = STEFAN_BOLTZMANN * emissivity
    temp = (q / se + ambient**4) ** 0.25
    s = np.asarray(hot_wall_slope, float)
    if not np.any(s):
        return temp
    if np.any(s < 0) or not np.all(np.isfinite(s)):
        raise ValueError("hot_wall_slope must be finite and non-negative [W/(m² K)]")
    floor = np.full_like(temp, float(ambient))
    for _ in range(60):
        f = se * (temp**4 - ambient**4) + s * temp - q
        step = f / np.maximum(4.0 * se * temp**3 + s, 1e-300)
        temp = np.maximum(temp - step, floor)
        if np.all(np.abs(step) <= 1e-12 * np.maximum(temp, 1.0)):
            break
    return temp
