"""Benchmark (issue 14, rows 1-3): guided entry ``entry_003_guided.toml`` (drag tracking) and
``entry_002_alpha50.toml`` on the compiled path of ``simulate()``, against a lean baseline in the same
run: plain ``scipy.integrate.solve_ivp(DOP853)`` with a ``math``-based Python right-hand side of the
same equations (same guidance law, same tables, same tolerances); Monte Carlo of 10,000 dispersed
guided entries on the compiled path, 2 threads, at RK4 1 s and at ``CONVERGED_STEP`` (2 s, whose
statistics a test holds to a 0.25 s step's within 0.5 %). Each row prints target, measured, baseline,
ratio.

Run: python benchmarks/bench_trajectory.py [--skip-mc] [--mc N]
"""

from __future__ import annotations

import bisect
import math
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numba
import numpy as np
from scipy.integrate import solve_ivp

from reentry.cases.flight import flight_setup
from reentry.config import load_case
from reentry.trajectory import adaptive, simulate
from reentry.trajectory import kernels as kn
from reentry.trajectory.adaptive import fly
from reentry.trajectory.dynamics import dynamics_for
from reentry.trajectory.fast import _tableau, compiled_inputs
from reentry.trajectory.montecarlo import CONVERGED_STEP, Dispersions, monte_carlo

CASES = Path(__file__).resolve().parents[1] / "examples" / "cases"


def _best(f, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


class PlainFlight:
    """The lean baseline: the compiled path's equations, tables and law written with ``math`` and
    ``bisect`` for one state at a time, the law's capture latch and bank side kept in the object."""

    def __init__(self, d: np.ndarray):
        g = lambda i: float(d[i])  # noqa: E731
        self.mu, self.rad, self.j2, self.om, self.s_ref = (
            g(kn.MU),
            g(kn.RADIUS),
            g(kn.J2),
            g(kn.OMEGA),
            g(kn.S_REF),
        )
        self.planar = d[kn.PLANAR] != 0.0
        n, o = int(d[kn.ATM_N]), int(d[kn.ATM_LOG_RHO])
        self.h0, self.dh = g(kn.ATM_H0), g(kn.ATM_DH)
        self.log_rho = d[o : o + n].tolist()
        self.sound = d[int(d[kn.ATM_SOUND]) : int(d[kn.ATM_SOUND]) + n].tolist()
        self.aero = self._table(d, int(d[kn.AERO_AT]), int(d[kn.AERO_NM]), int(d[kn.AERO_NA]))
        lo = int(d[kn.LAW_AT])
        np_, nr = int(d[lo + kn.L_NP]), int(d[lo + kn.L_NR])
        p = lo + kn.L_DATA
        self.kind, self.var = d[lo + kn.L_KIND], d[lo + kn.L_VAR]
        self.pts, self.alpha, self.bank = (d[p + i * np_ : p + (i + 1) * np_].tolist() for i in range(3))
        r0 = p + 3 * np_
        self.ref = [d[r0 + i * nr : r0 + (i + 1) * nr].tolist() for i in range(3)]
        self.law_aero = self._table(d, r0 + 3 * nr, int(d[lo + kn.L_NM]), int(d[lo + kn.L_NA]))
        self.gains = d[lo + kn.L_GAINS : lo + kn.L_NORMAL].tolist()
        self.tracking, self.side = False, float(d[lo + kn.L_STATE0 + 1])

    @staticmethod
    def _table(d, o, nm, na):
        m, a = d[o : o + nm].tolist(), d[o + nm : o + nm + na].tolist()
        cl = d[o + nm + na : o + nm + na + nm * na].reshape(nm, na).tolist()
        cd = d[o + nm + na + nm * na : o + nm + na + 2 * nm * na].reshape(nm, na).tolist()
        return m, a, cl, cd

    @staticmethod
    def interp(x, xs, ys):
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        i = bisect.bisect_right(xs, x) - 1
        return ys[i] + (x - xs[i]) * (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i])

    @staticmethod
    def coefficients(mach, alpha, table):
        m, a, cl, cd = table
        x, y = min(max(mach, m[0]), m[-1]), min(max(alpha, a[0]), a[-1])
        i = min(max(bisect.bisect_left(m, x) - 1, 0), len(m) - 2)
        j = min(max(bisect.bisect_left(a, y) - 1, 0), len(a) - 2)
        u, v = (x - m[i]) / (m[i + 1] - m[i]), (y - a[j]) / (a[j + 1] - a[j])

        def bil(t):
            return (t[i][j] * (1 - u) + t[i + 1][j] * u) * (1 - v) + (
                t[i][j + 1] * (1 - u) + t[i + 1][j + 1] * u
            ) * v

        return bil(cl), bil(cd)

    def air(self, h):
        s = min(max((h - self.h0) / self.dh, 0.0), len(self.log_rho) - 1.0)
        i = min(int(s), len(self.log_rho) - 2)
        f = s - i
        lr, a = self.log_rho, self.sound
        return math.exp(lr[i] + f * (lr[i + 1] - lr[i])), a[i] + f * (a[i + 1] - a[i])

    def command(self, r, lat, v, gam, psi, m, h, rho, mach):
        x = v if self.var == 0 else (mach if self.var == 1 else h)
        alpha0 = self.interp(x, self.pts, self.alpha)
        if self.kind == kn.SCHEDULE:
            return alpha0, self.interp(x, self.pts, self.bank)
        k_d, k_h, k_a, hs, mu, om, entry, s_ref = self.gains[:8]
        cl, cd = self.coefficients(mach, alpha0, self.law_aero)
        a_d = cd * 0.5 * rho * v * v * s_ref / m
        a_ref, dln = self.interp(v, self.ref[0], self.ref[1]), self.interp(v, self.ref[0], self.ref[2])
        c = math.cos(lat)
        g_eff = mu / r**2 - v**2 / r - 2 * om * v * c * math.sin(psi) - om**2 * r * c * c
        hdot_ref = -hs * (dln * -a_ref + 2.0 * a_ref / v)
        hdot = v * math.sin(gam)
        ld_cmd = g_eff / max(a_ref, 1e-9) + k_d * (a_d - a_ref) - k_h * (hdot - hdot_ref)
        ld = cl / cd if cd > 0 else 0.0
        self.tracking = self.tracking or (a_d >= entry and hdot >= hdot_ref)
        on = self.tracking and v >= self.ref[0][0]
        bank = math.acos(min(max(ld_cmd / (ld if ld > 0 else 1e-9), -1.0), 1.0)) if on else 0.0
        return alpha0 + k_a * (a_d - a_ref), bank * self.side

    def rhs(self, t, y):
        if self.planar:
            _, h, v, gam, m = y
            r, lat, psi = self.rad + h, 0.0, 0.5 * math.pi
        else:
            r, _, lat, v, gam, psi, m = y
            h = r - self.rad
        rho, a = self.air(h)
        alpha, bank = self.command(r, lat, v, gam, psi, m, h, rho, v / a)
        cl, cd = self.coefficients(v / a, alpha, self.aero)
        q = 0.5 * rho * v * v * self.s_ref / m
        lift, drag = cl * q, cd * q
        sg, cg = math.sin(gam), math.cos(gam)
        if self.planar:
            ga = self.mu / r**2 - (v * cg) ** 2 / r
            return [v * cg, v * sg, -drag - ga * sg, (lift - ga * cg) / v, 0.0]
        g = self.mu / r**2
        k = self.j2 * (self.rad / r) ** 2
        sl, cl_ = math.sin(lat), math.cos(lat)
        g_r, g_n = g * (1 - 1.5 * k * (3 * sl * sl - 1)), -3 * g * k * sl * cl_
        sp, cp, sb, cb, w = math.sin(psi), math.cos(psi), math.sin(bank), math.cos(bank), self.om
        dv = -drag - g_r * sg + g_n * cg * cp + w * w * r * cl_ * (sg * cl_ - cg * sl * cp)
        vg = lift * cb - g_r * cg - g_n * sg * cp + v * v * cg / r + 2 * w * v * cl_ * sp
        vg += w * w * r * cl_ * (cg * cl_ + sg * cp * sl)
        vc = lift * sb - g_n * sp + v * v * cg * cg * sp * math.tan(lat) / r
        vc += -2 * w * v * cg * (math.tan(gam) * cp * cl_ - sl) + w * w * r * sp * sl * cl_
        return [v * sg, v * cg * sp / (r * cl_), v * cg * cp / r, dv, vg / v, vc / (v * cg), 0.0]


def _stop_event(plain: PlainFlight, limits):
    alt_min, _, _, mach_min = limits

    def ev(t, y):
        h = y[1] if plain.planar else y[0] - plain.rad
        v = y[2] if plain.planar else y[3]
        g = h - alt_min
        return min(g, v / plain.air(h)[1] - mach_min) if mach_min > -np.inf else g

    ev.terminal, ev.direction = True, -1
    return ev


def row_entry(name: str, target_ms: float | None) -> None:
    case = load_case(CASES / name)
    _, _, fi = flight_setup(case, CASES, name)
    o = fi.options
    args = (fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, o, fi.heating)
    simulate(*args)  # compile (cached on disk afterwards)
    t_sim = _best(lambda: simulate(*args), 5)
    dyn = dynamics_for(fi.planet, o.gravity, o.rotation, o.planar)
    y0, d, limits = compiled_inputs(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, dyn)
    tab = _tableau()
    run = fly(y0, fi.stop.time_max, o.output_step, o.rtol, o.atol, d, (1.0, 1.0, 1.0), limits, tab)
    t_kernel = _best(
        lambda: fly(y0, fi.stop.time_max, o.output_step, o.rtol, o.atol, d, (1.0, 1.0, 1.0), limits, tab), 10
    )
    # the same flight with no outputs but its end: the share of the outputs every output_step
    t_quiet = _best(
        lambda: fly(y0, fi.stop.time_max, fi.stop.time_max, o.rtol, o.atol, d, (1.0, 1.0, 1.0), limits, tab),
        10,
    )
    plain = PlainFlight(d)
    t0 = time.perf_counter()
    base = solve_ivp(
        plain.rhs,
        (0.0, fi.stop.time_max),
        y0,
        "DOP853",
        rtol=o.rtol,
        atol=o.atol,
        events=_stop_event(plain, limits),
    )
    t_base = time.perf_counter() - t0
    y_end, y_base = run[1][:, -1], base.y[:, -1]
    agree = np.max(np.abs(y_end - y_base) / np.maximum(np.abs(y_base), 1.0))
    print(f"\n{name} ({type(fi.guidance).__name__}, {run[0][-1]:.0f} s of flight, rtol {o.rtol:g})")
    target = f"<= {target_ms:g} ms, " if target_ms else ""
    print(f"  target               {target}>= 20x the baseline")
    print(f"  compiled kernel      {t_kernel * 1e3:8.2f} ms  ({run[4]} RHS calls)")
    print(f"  kernel, no outputs   {t_quiet * 1e3:8.2f} ms  (outputs every {o.output_step:g} s: the rest)")
    print(f"  simulate() compiled  {t_sim * 1e3:8.2f} ms  (with the Trajectory's derived quantities)")
    print(f"  baseline solve_ivp   {t_base * 1e3:8.2f} ms  ({base.nfev} RHS calls, math RHS)")
    print(f"  ratio baseline/kernel {t_base / t_kernel:7.1f}x, baseline/simulate() {t_base / t_sim:7.1f}x")
    print(f"  final states agree to {agree:.1e} (relative)")
    acc, rej, _ = adaptive.step_profile(y0, d, limits, fi.stop.time_max, o.rtol, o.atol)
    print(
        f"  profile: {acc} accepted + {rej} rejected steps x 12 stages; {t_kernel / run[4] * 1e9:.0f} ns"
        " per RHS call (air data, law with its tables, forces, equations)"
    )
    loose = fly(y0, fi.stop.time_max, o.output_step, 1e-8, 1e-8, d, (1.0, 1.0, 1.0), limits, tab)
    t_loose = _best(
        lambda: fly(y0, fi.stop.time_max, o.output_step, 1e-8, 1e-8, d, (1.0, 1.0, 1.0), limits, tab), 5
    )
    print(f"  at rtol = atol = 1e-8: {t_loose * 1e3:.2f} ms, {loose[4]} RHS calls")


def row_monte_carlo(n: int) -> None:
    name = "entry_003_guided.toml"
    case = load_case(CASES / name)
    _, _, fi = flight_setup(case, CASES, name)
    disp = Dispersions(
        speed=5.0,
        flight_path_angle=math.radians(0.05),
        heading=math.radians(0.1),
        mass=0.03,
        drag=0.05,
        density=0.15,
    )
    kw = {
        "planet": fi.planet, "atmosphere": fi.atmosphere, "stop": fi.stop, "gravity": fi.options.gravity,
        "rotation": fi.options.rotation, "heating": fi.heating, "step": 1.0,
    }  # fmt: skip
    args = (fi.model, fi.initial, fi.guidance)
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    monte_carlo(*args, 4, disp, 1, **kw)  # compile
    t0, c0 = time.perf_counter(), time.process_time()
    res = monte_carlo(*args, n, disp, 1, **kw)
    t_mc, c_mc = time.perf_counter() - t0, time.process_time() - c0
    n_np = 100
    t0 = time.perf_counter()
    monte_carlo(*args, n_np, disp, 1, compiled=False, **kw)
    t_np = (time.perf_counter() - t0) * n / n_np
    s = res.statistics()
    print(
        f"\nMonte Carlo, {n:,} dispersed guided entries ({name}, RK4 1 s), {numba.get_num_threads()} threads"
    )
    print(f"  target               < {5.0 * n / 10_000:g} s")
    print(f"  compiled (prange)    {t_mc:8.2f} s  ({c_mc:.2f} CPU-s, {c_mc / n * 1e3:.2f} CPU-ms per entry)")
    print(f"  numpy lockstep       {t_np:8.2f} s  ({n_np} runs, scaled)")
    print(f"  ratio                {t_np / t_mc:8.1f}x")
    g = s["peak_load_factor_g"]
    print(f"  peak g mean {g['mean']:.3f}, p99 {g['p99']:.3f}; stops {s['stop_reasons']}")
    # the same campaign at the RK4 step whose statistics stay within 0.5 % of a 0.25 s step's
    # (tests/trajectory/test_montecarlo_convergence.py)
    kw["step"] = CONVERGED_STEP
    t0, c0 = time.perf_counter(), time.process_time()
    res2 = monte_carlo(*args, n, disp, 1, **kw)
    t_2, c_2 = time.perf_counter() - t0, time.process_time() - c0
    s2 = res2.statistics()
    g2 = s2["peak_load_factor_g"]
    per = c_2 / n * 1e3
    print(f"  at RK4 {CONVERGED_STEP:g} s        {t_2:8.2f} s  ({c_2:.2f} CPU-s, {per:.2f} CPU-ms per entry)")
    print(f"  peak g mean {g2['mean']:.3f}, p99 {g2['p99']:.3f}; stops {s2['stop_reasons']}")


def main() -> None:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"trajectory benchmarks (issue 14 rows 1-3); load average {load:.2f} on {os.cpu_count()} cores")
    row_entry("entry_003_guided.toml", 1.0)
    row_entry("entry_002_alpha50.toml", None)
    if "--skip-mc" not in sys.argv:
        n = int(sys.argv[sys.argv.index("--mc") + 1]) if "--mc" in sys.argv else 10_000
        row_monte_carlo(n)
    if hasattr(os, "getloadavg"):
        print(f"\nload average at the end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
