"""Benchmark: the subsonic panel method on a 6,000-panel closed mesh (the 000 glider at 0.13 m panels,
6,048 panels, 42 trailing-edge edges). Targets: influence matrix and factorization < 20 s on 2 cores, then
each further α/β solve < 50 ms; memory reported. Baselines in the same run: a pure-Python influence loop
(timed on a slice of rows and scaled) and a fresh dense solve (numpy.linalg.solve) for every condition.
Also times Göthert's rule (four factorizations). Run: python benchmarks/bench_potential.py
"""

from __future__ import annotations

import math
import resource
import time

import numpy as np

from reentry.aero import FlightConditions
from reentry.aero.potential import PotentialSolver, _flat_panels, potential_coefficients
from reentry.config import load_case
from reentry.geometry import vehicle_mesh


def python_row(mesh, corners, i):
    """One row of the doublet matrix in plain Python: the naive baseline (point-doublet far field only)."""
    p = mesh.centroids[i]
    row = []
    for j in range(mesh.n_panels):
        d = p - mesh.centroids[j]
        r = math.sqrt(float(d @ d)) or 1.0
        row.append(mesh.areas[j] * float(d @ mesh.normals[j]) / (4.0 * math.pi * r**3))
    return row


def main() -> None:
    case = load_case("examples/vehicles/glider.toml")
    params = dict(case.vehicle.parameters)
    mesh = vehicle_mesh("glider", {**params, "panel_size_m": 0.13})
    PotentialSolver(vehicle_mesh("glider", {**params, "panel_size_m": 0.6}))  # compile the kernels
    t0 = time.perf_counter()
    solver = PotentialSolver(mesh)
    build = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    cond = FlightConditions.grid(0.3, np.radians(np.arange(0.0, 20.0, 1.0)), 0.0, np.nan)
    t0 = time.perf_counter()
    coeffs = potential_coefficients(solver, cond, induced_drag="trefftz")
    per_solve = (time.perf_counter() - t0) / cond.size
    single = FlightConditions.grid(0.3, np.radians(7.3), np.radians(2.0), np.nan)
    t0 = time.perf_counter()
    potential_coefficients(solver, single)
    one = time.perf_counter() - t0

    corners = _flat_panels(mesh)[0]
    rows = 20
    t0 = time.perf_counter()
    for i in range(rows):
        python_row(mesh, corners, i)
    naive_matrix = (time.perf_counter() - t0) / rows * mesh.n_panels
    dense = np.random.default_rng(1).standard_normal((mesh.n_panels, mesh.n_panels)) + mesh.n_panels * np.eye(
        mesh.n_panels
    )
    t0 = time.perf_counter()
    np.linalg.solve(dense, np.ones(mesh.n_panels))
    naive_solve = time.perf_counter() - t0

    print(
        f"mesh: {mesh.n_panels} panels, {solver.edges.count} trailing-edge edges (closed: {mesh.is_closed})"
    )
    print(f"influence + LU factorization + unit solves: {build:.2f} s   (target < 20 s)")
    print(
        f"  naive pure-Python influence loop (point doublets only): ~{naive_matrix:.0f} s scaled "
        f"({naive_matrix / build:.0f}x)"
    )
    print(f"per α/β solve, 20 conditions in one call: {per_solve * 1e3:.2f} ms   (target < 50 ms)")
    print(f"one further condition (α 7.3°, β 2°): {one * 1e3:.2f} ms")
    print(f"  naive: a fresh dense solve per condition {naive_solve * 1e3:.0f} ms")
    print(
        f"memory: dense matrices {solver.matrix_bytes / 2**20:.0f} MiB during the build, "
        f"peak RSS {rss:.0f} MiB; "
        f"kept after the build: {solver.unit_doublets.nbytes / 2**20:.2f} MiB + gradient operator "
        f"{(solver.gradient.data.nbytes + solver.gradient.indices.nbytes) / 2**20:.1f} MiB"
    )
    from reentry.aero.potential import GothertModel

    t0 = time.perf_counter()
    GothertModel(mesh).coefficients_sums(cond, mesh.reference)
    gothert = time.perf_counter() - t0
    print(f"Göthert's rule (four compressed-body factorizations, the multi-regime default): {gothert:.1f} s")
    print(
        f"glider at Mach 0.3: C_L(0°) {coeffs.CL[0]:.3f}, C_L(10°) {coeffs.CL[10]:.3f}, "
        f"L/D(10°) {coeffs.L_over_D[10]:.2f} (inviscid, Trefftz induced drag)"
    )


def shipped_vehicles() -> None:
    """Every default vehicle file at Mach 0.5, α 5° as ``reentry aero VEHICLE --mach 0.5 --alpha 5`` runs
    it (target < 10 s each; the lean baseline before solve_panels: refused above 12,000 panels, dense
    double-precision LU per Göthert node)."""
    import glob

    from reentry.cli.main import main as cli

    for path in sorted(glob.glob("examples/vehicles/*.toml")):
        t0 = time.perf_counter()
        cli(["aero", path, "--mach", "0.5", "--alpha", "5", "--json"])
        print(f"  {path}: {time.perf_counter() - t0:.1f} s   (target < 10 s)")


if __name__ == "__main__":
    main()
    shipped_vehicles()
