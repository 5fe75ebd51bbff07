"""Benchmark: one guided 3DoF entry from orbital speed to Mach 2 (target < 20 ms wall), against
scipy.integrate.solve_ivp with a pure-Python right-hand side in the same run; Monte Carlo of 10,000
dispersed entries (target < 60 s on 2 cores).
Run: python benchmarks/bench_trajectory.py [--skip-mc]
"""

from __future__ import annotations

import math
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from reentry.guidance import Schedule
from reentry.trajectory import EntryState, StopConditions, TableAero, VehicleModel, simulate
from reentry.trajectory.fast import atmosphere_table, fast_simulate
from reentry.trajectory.montecarlo import Dispersions, monte_carlo

AERO = TableAero(
    np.array([2.0, 10.0, 30.0]),
    np.radians([0.0, 20.0, 45.0]),
    np.array([[0.0, 0.4, 0.7], [0.0, 0.35, 0.6], [0.0, 0.3, 0.55]]),
    np.array([[0.08, 0.2, 0.6], [0.07, 0.18, 0.55], [0.06, 0.17, 0.5]]),
)
VEH = VehicleModel(7000.0, 20.0, AERO)
INIT = EntryState(120e3, 7600.0, math.radians(-1.5), math.radians(51.6), 0.0, 0.0)
LAW = Schedule(
    "speed",
    (1000.0, 3000.0, 5000.0, 8000.0),
    tuple(np.radians([15.0, 25.0, 40.0, 40.0])),
    tuple(np.radians([0.0, 50.0, 55.0, 55.0])),
)
STOP = StopConditions(mach_min=2.0)


def main() -> None:
    tables = atmosphere_table()
    fast_simulate(VEH, INIT, LAW, stop=STOP, tables=tables)  # compile (cached on disk afterwards)
    times = []
    for _ in range(20):
        t0 = time.perf_counter()
        tr = fast_simulate(VEH, INIT, LAW, stop=STOP, tables=tables)
        times.append(time.perf_counter() - t0)
    t_fast = min(times)
    t0 = time.perf_counter()
    ref = simulate(VEH, INIT, LAW, stop=STOP)
    t_ref = time.perf_counter() - t0
    print("trajectory benchmarks")
    print(f"  guided entry, {tr.time[-1]:.0f} s of flight, stop: {tr.stop_reason}")
    print(f"  compiled RK4 (1 s step):                        {t_fast * 1e3:7.1f} ms  (target < 20 ms)")
    slower = t_ref / t_fast
    print(f"  solve_ivp DOP853 + pure-Python RHS (baseline): {t_ref * 1e3:7.1f} ms  ({slower:.0f}x slower)")
    g1, g2 = tr.load_factor.max(), ref.load_factor.max()
    print(
        f"  agreement: peak g {g1:.4f} vs {g2:.4f}, downrange {tr.downrange[-1] / 1e3:.2f} vs "
        f"{ref.downrange[-1] / 1e3:.2f} km"
    )
    if "--skip-mc" in sys.argv:
        return
    disp = Dispersions(
        speed=5.0, flight_path_angle=math.radians(0.05), mass=0.02, lift=0.05, drag=0.05, density=0.1
    )
    monte_carlo(VEH, INIT, LAW, 4, disp, seed=1, stop=STOP, step=1.0)  # compile
    t0 = time.perf_counter()
    res = monte_carlo(VEH, INIT, LAW, 10_000, disp, seed=1, stop=STOP, step=1.0)
    t_mc = time.perf_counter() - t0
    s = res.statistics()
    print(f"  Monte Carlo, 10,000 dispersed entries, compiled, 2 threads: {t_mc:6.1f} s  (target < 60 s)")
    print(
        f"    peak g mean {s['peak_load_factor_g']['mean']:.3f}, 99% {s['peak_load_factor_g']['p99']:.3f}; "
        f"stops {s['stop_reasons']}"
    )
    t0 = time.perf_counter()
    monte_carlo(VEH, INIT, LAW, 1000, disp, seed=1, stop=STOP, step=1.0, compiled=False)
    t_np = (time.perf_counter() - t0) * 10
    print(f"  numpy lockstep baseline (1,000 runs, scaled to 10,000):    {t_np:6.1f} s")


if __name__ == "__main__":
    main()
