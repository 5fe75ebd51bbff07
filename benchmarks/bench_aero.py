"""Benchmark: the fused inclination kernel and the full Starship database of 002 (issue 14, items 3-4).

Rows, each printing target, measured, lean baseline of the same run and their ratio:
- inclination kernel, Starship (default mesh, ~16,900 panels) x 27 Mach x 181 alpha, one thread, every
  compression/expansion pair: target >= 3e8 panel-conditions/s; lean baseline a 20-line vectorized
  numpy modified Newtonian (below), the issue's 8.8e7;
- the full 002 database (examples/grids/starship_002.toml: front fin -90..90 and rear fin -60..120 deg in
  10 deg steps, alpha 0-180 deg in 1 deg steps, Mach 4-30), 2 workers: target < 10 s wall; baseline
  every combination meshed and evaluated whole (timed on 9 combinations, scaled to 361).
Run: python benchmarks/bench_aero.py [--skip-full]
"""

from __future__ import annotations

import itertools
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods
from reentry.aero.database import FamilyBuilder, Grid, build_database
from reentry.aero.database_build import _Job, evaluate_combos
from reentry.aero.gas import cp_max
from reentry.aero.inclination import pressure_sums
from reentry.aero.pressure import COMPRESSION, EXPANSION
from reentry.geometry import Reference, build_family

REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)
MACH = tuple(np.arange(4.0, 31.0, 1.0))
ALPHA = tuple(np.radians(np.arange(0.0, 181.0, 1.0)))
MN = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=())


def lean_modified_newtonian(mesh, cond: FlightConditions, moment_point) -> np.ndarray:
    """The lean baseline: modified Newtonian with a zero leeward C_p in plain vectorized numpy."""
    na = mesh.area_vectors
    basis = np.concatenate([na, np.cross(mesh.centroids - np.asarray(moment_point), na)], axis=1)
    out = np.empty((cond.size, 6))
    chunk = max(1, 4_000_000 // mesh.n_panels)
    for s in range(0, cond.size, chunk):
        sl = slice(s, s + chunk)
        a, b = cond.alpha[sl], cond.beta[sl]
        d = np.stack([np.cos(a) * np.cos(b), -np.sin(b), np.sin(a) * np.cos(b)], axis=1)
        sin_delta = -(d @ mesh.normals.T)
        cp = cp_max(cond.mach[sl])[:, None] * np.where(sin_delta > 0.0, sin_delta**2, 0.0)
        out[sl] = -(cp @ basis)
    return out


def best_of(fn, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def row(name: str, target: str, measured: str, baseline: str, ratio: float) -> None:
    print(
        f"  {name:<38} target {target:<10} measured {measured:<10} lean baseline {baseline:<10} x{ratio:5.1f}"
    )


def kernel_rows() -> None:
    ship = build_family("starship").with_reference(REF)
    cond = FlightConditions.grid(MACH, ALPHA)
    n = ship.n_panels * cond.size
    lean = n / best_of(lambda: lean_modified_newtonian(ship, cond, REF.moment_point))
    print(
        f"inclination kernel, Starship {ship.n_panels} panels x {len(MACH)} Mach x {len(ALPHA)} alpha, "
        "1 thread"
    )
    print("  (panel-conditions/s; C_p tables built before timing)")
    for comp, expn in itertools.product(COMPRESSION, EXPANSION):
        model = PressureModel(SurfaceMethods(comp, expn), base_tags=())
        pressure_sums(ship, cond, model, REF)  # compile, build the per-Mach C_p tables
        rate = n / best_of(lambda m=model: pressure_sums(ship, cond, m, REF))
        row(f"{comp} + {expn}", ">= 3e8", f"{rate:.3g}", f"{lean:.3g}", rate / lean)


def database_rows() -> None:
    full = Grid(
        MACH,
        ALPHA,
        controls={
            "front_fin_deg": tuple(np.arange(-90.0, 91.0, 10.0)),
            "rear_fin_deg": tuple(np.arange(-60.0, 121.0, 10.0)),
        },
    )
    builder = FamilyBuilder("starship", {}, REF)
    t0 = time.perf_counter()
    db = build_database(builder, full, MN, reference=REF, workers=2, progress=False)
    t_full = time.perf_counter() - t0
    meshes = len(full.combos())
    cells = meshes * len(MACH) * len(ALPHA)
    few = Grid(
        MACH, ALPHA, controls={"front_fin_deg": (-90.0, 0.0, 90.0), "rear_fin_deg": (-60.0, 0.0, 120.0)}
    )
    job = _Job(builder, few, MN, None, REF)
    t_serial = best_of(lambda: evaluate_combos(job, few.combos(), 1, None, False), repeat=1)
    baseline = t_serial / 9 * meshes / 2  # every combination meshed and evaluated whole, on 2 workers
    print(
        f"full 002 database ({meshes} fin pairs, {cells:,} coefficient sets), 2 workers [{db.attrs['build']}]"
    )
    row("build wall time", "< 10 s", f"{t_full:.1f} s", f"{baseline:.1f} s", baseline / t_full)


def main() -> None:
    kernel_rows()
    if "--skip-full" not in sys.argv:
        database_rows()


if __name__ == "__main__":
    main()
