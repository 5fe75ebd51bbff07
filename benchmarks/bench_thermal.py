"""Benchmarks:
- issue 14 row "TPS conduction": 6,000 panels x 2,000 steps x 20 nodes (17 in 0.05 m of HRSI over 3 in
  4 mm of aluminium), hot-wall heating, target < 1 CPU-s (numba's threads together, process CPU time);
- heating and conduction for every panel of the 000 glider over a 2,000 s entry (2,000 time steps, the
  same stack), target < 5 s on 2 cores; the conduction couples the heating's hot-wall term (q₀ − s T_w)
  as the heating job does.
Baseline in the same run: scipy.linalg.solve_banded panel by panel (fixed flux), timed on a subset and
scaled. Each row prints target, measured, baseline, ratio.
Run: python benchmarks/bench_thermal.py
"""

from __future__ import annotations

import time
from types import SimpleNamespace

import numba
import numpy as np
from scipy.linalg import solve_banded

from reentry.atmosphere import US76_ATMOSPHERE
from reentry.constants import STEFAN_BOLTZMANN
from reentry.geometry import vehicle_mesh
from reentry.thermal.conduction import Layer, Stack, _cells, _props, solve_conduction
from reentry.thermal.heating import panel_heating
from reentry.thermal.materials import material

N_T = 2000


def trajectory():
    """A gliding entry: 7.4 → 1.5 km/s from 85 to 35 km in 2,000 s at α = 30°."""
    t = np.linspace(0.0, 2000.0, N_T)
    s = t / t[-1]
    h = 85e3 - 50e3 * s
    v = 7400.0 - 5900.0 * s**1.3
    atm = US76_ATMOSPHERE(h)
    return SimpleNamespace(
        time=t,
        altitude=h,
        speed=v,
        density=atm.density,
        mach=v / atm.speed_of_sound,
        alpha=np.full(N_T, 0.52),
        temperature=atm.temperature,
        pressure=atm.pressure,
        speed_of_sound=atm.speed_of_sound,
    )


def stack():
    return Stack([Layer(material("HRSI"), 0.05, 17), Layer(material("aluminium_2024"), 0.004, 3)])


def banded_baseline(st, t, q):
    """Backward Euler with the same discretization and bounded Newton iteration on the surface balance, one
    banded solve per panel, step and Newton pass."""
    p = q.shape[1]
    dx, lay = _cells(st, p)
    sig_eps = STEFAN_BOLTZMANN * st.surface_emissivity
    n = dx.shape[1]
    peak = np.zeros(p)
    for j in range(p):
        temp = np.full((1, n), 300.0)
        ts = 300.0
        for i in range(1, t.size):
            dt = t[i] - t[i - 1]
            k, rc = _props(st, lay, temp)
            k, rc, d = k[0], rc[0], dx[j]
            g = 1.0 / (0.5 * d[:-1] / k[:-1] + 0.5 * d[1:] / k[1:])
            cap = rc * d / dt
            g_s = 2.0 * k[0] / d[0]
            t_eq = (q[i, j] / sig_eps) ** 0.25
            bound = max(t_eq, temp.max())
            for _ in range(30):
                rad = 4.0 * sig_eps * ts**3
                lin = q[i, j] + 3.0 * sig_eps * ts**4
                ab = np.zeros((3, n))
                ab[0, 1:] = -g
                ab[2, :-1] = -g
                ab[1] = cap
                ab[1, 1:] += g
                ab[1, :-1] += g
                ab[1, 0] += g_s * rad / (g_s + rad)
                rhs = cap * temp[0]
                rhs[0] += g_s * lin / (g_s + rad)
                new = solve_banded((1, 1), ab, rhs)
                nxt = min((lin + g_s * new[0]) / (g_s + rad), bound)
                done = abs(nxt - ts) <= 1e-10 * nxt
                ts = nxt
                if done:
                    break
            temp = new[None, :]
            peak[j] = max(peak[j], ts)
    return peak


def row_conduction(panels: int = 6000) -> None:
    """issue 14: the conduction kernel alone at 6,000 x 2,000 x 20, CPU seconds"""
    st = stack()
    t = np.linspace(0.0, 2000.0, N_T)
    q0 = 3e5 * np.sin(np.pi * t / t[-1])[:, None] ** 2 * np.linspace(0.2, 1.0, panels)[None, :]
    slope = q0 / 3000.0  # the hot-wall term of a flux to a 0 K wall over h_0 / c_p = 3000 K
    solve_conduction(st, t[:3], surface_heat_flux=q0[:3, :2], hot_wall_slope=slope[:3, :2])  # compile
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    best = (np.inf, np.inf)
    for _ in range(2):
        c0, w0 = time.process_time(), time.perf_counter()
        res = solve_conduction(st, t, surface_heat_flux=q0, hot_wall_slope=slope)
        best = min(best, (time.process_time() - c0, time.perf_counter() - w0))
    sub = [0, panels // 2, panels - 1]
    c0 = time.process_time()
    base_peak = banded_baseline(st, t, q0[:, sub])
    t_base = (time.process_time() - c0) / len(sub) * panels
    cold = solve_conduction(st, t, surface_heat_flux=q0[:, sub])
    diff = np.abs(base_peak - cold.max_surface_temperature).max()
    cells = res.final_temperature.shape[1]
    threads = numba.get_num_threads()
    print(f"\nTPS conduction, {panels} panels x {N_T} steps x {cells} nodes (hot wall), {threads} threads")
    print("  target               < 1 CPU-s")
    print(f"  compiled blocks      {best[0]:8.2f} CPU-s  ({best[1]:.2f} s wall)")
    print(f"  baseline solve_banded per panel {t_base:8.1f} CPU-s  (from {len(sub)} panels, scaled)")
    print(f"  ratio                {t_base / best[0]:8.0f}x")
    print(f"  peak surface temperature, compiled vs baseline (fixed flux): max difference {diff:.2e} K")
    # the same with temperature-dependent tables (LI900's 13 points for k and c_p; HRSI's are constants),
    # so the property lookups of every cell and step are timed too
    var = Stack([Layer(material("LI900"), 0.05, 17), Layer(material("aluminium_2024"), 0.004, 3)])
    solve_conduction(var, t[:3], surface_heat_flux=q0[:3, :2], hot_wall_slope=slope[:3, :2])  # compile
    c0, w0 = time.process_time(), time.perf_counter()
    solve_conduction(var, t, surface_heat_flux=q0, hot_wall_slope=slope)
    c1, w1 = time.process_time() - c0, time.perf_counter() - w0
    print(
        f"  the same with LI900's temperature-dependent k, c_p: {c1:.2f} CPU-s ({w1:.2f} s wall; "
        "not the row's stack)"
    )


def main() -> None:
    row_conduction()
    mesh = vehicle_mesh("glider")
    tr = trajectory()
    st = stack()
    solve_conduction(st, tr.time[:3], surface_heat_flux=np.ones((3, 2)))  # compile (cached afterwards)
    panel_heating(mesh, tr, 0.1, every=700)
    t0 = time.perf_counter()
    heat = panel_heating(mesh, tr, 0.1)
    t_heat = time.perf_counter() - t0
    # the heating job's default: heating q₀ − s T_w coupled to the wall temperature (hot wall)
    q0, _ = heat.hot_wall_intercept()
    t0 = time.perf_counter()
    res = solve_conduction(st, heat.time, surface_heat_flux=q0, hot_wall_slope=heat.slope)
    t_cond = time.perf_counter() - t0
    sub = np.argsort(heat.heat_flux.max(axis=0))[-8:]
    t0 = time.perf_counter()
    base_peak = banded_baseline(st, heat.time, heat.heat_flux[:, sub])
    t_base = (time.perf_counter() - t0) / sub.size * mesh.n_panels
    # the baseline has the fixed (300 K wall) flux: compare with the compiled march of the same flux
    cold = solve_conduction(st, heat.time, surface_heat_flux=heat.heat_flux[:, sub])
    diff = np.abs(base_peak - cold.max_surface_temperature).max()
    total = t_heat + t_cond
    print("\nthermal benchmarks: glider heating and conduction")
    print(f"  glider: {mesh.n_panels} panels, {N_T} steps, {res.final_temperature.shape[1]} nodes per stack")
    print(f"  panel heating (all panels, all steps):   {t_heat:6.2f} s")
    print(f"  conduction, hot wall (compiled, panels parallel): {t_cond:6.2f} s")
    print(f"  heating + conduction:                   {total:6.2f} s  (target < 5 s)")
    print(f"  baseline solve_banded per panel (from {sub.size}): {t_base:8.1f} s  ({t_base / t_cond:.0f}x)")
    print(f"  peak surface temperature, compiled vs baseline: max difference {diff:.2e} K")
    print(
        f"  hottest panel {res.max_surface_temperature.max():.0f} K,"
        f" structure max {res.max_back_temperature.max():.0f} K"
    )


if __name__ == "__main__":
    main()
