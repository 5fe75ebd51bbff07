"""Benchmark: the subsonic panel method (issue 14, row "subsonic panel method").

Part 1, the solver on the 000 glider at 0.13 m panels (6,048 panels, 42 trailing-edge edges): influence
rows, factorization and unit solves (target < 20 s on 2 cores), each further α/β solve (< 50 ms), and
Göthert's rule (four compressed bodies, the multi-regime default). Baselines in the same run: a
pure-Python influence loop (a slice of rows, scaled), a fresh dense solve per condition, and the
previous algorithm (the full system, ``symmetry=False``, and four factorizations for Göthert's rule).

Part 2, every shipped vehicle's default file as ``reentry aero FILE --mach 0.5`` runs it, in a fresh
process each (target < 10 s, no panel-limit error), wall and CPU seconds, beside the same command with
Göthert's four interpolation nodes (as before the point query solved Mach 0.5's own β; with ``--nodes``
only: 75 of the part's 130 s); for the glider also the previous algorithm in the same run (the meshes
above 12,000 panels were refused by it). Timings on a loaded machine are inflated: compare the ratios,
and CPU seconds over wall seconds.

Part 3 (``--split FILE ...``): where the seconds of ``reentry aero FILE --mach 0.5`` go, in a fresh
process each: imports (with numba's cache loads), influence rows (with the wake's Kutta terms), LU
factorizations, the first body's refined solves, the other bodies' GMRES (with its preconditioner setup),
gradient operators, and the rest (mesh, coefficients, output), wall and CPU seconds.

Part 3 with ``--beta B`` (degrees, a CLI list such as 0,2): ``reentry aero FILE --mach 0.5 --beta B``,
e.g. the odd part built again after the progress bar's factorizations built the even part alone.

Run: python benchmarks/bench_potential.py [--vehicles-only | --solver-only | --split FILE ... [--beta B]]
[--nodes]
"""

from __future__ import annotations

import glob
import math
import resource
import subprocess
import sys
import time

import numpy as np

import reentry.aero.gothert as gothert
import reentry.aero.mirror as mirror
from reentry.aero import FlightConditions
from reentry.aero.gothert import GothertModel
from reentry.aero.options import PotentialOptions
from reentry.aero.panel_kernels import _flat_panels
from reentry.aero.potential import PotentialSolver, potential_coefficients
from reentry.config import load_case
from reentry.geometry import vehicle_mesh

TARGET_S = 10.0


def python_row(mesh, corners, i):
    """One row of the doublet matrix in plain Python: the naive baseline (point-doublet far field only)."""
    p = mesh.centroids[i]
    row = []
    for j in range(mesh.n_panels):
        d = p - mesh.centroids[j]
        r = math.sqrt(float(d @ d)) or 1.0
        row.append(mesh.areas[j] * float(d @ mesh.normals[j]) / (4.0 * math.pi * r**3))
    return row


def _timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def _previous_gothert(mesh, cond):
    """The previous algorithm: the full system (no mirror reduction), every Göthert body factorized."""
    saved = mirror.solve_preconditioned
    mirror.solve_preconditioned = lambda d, rhs, lu, **_: mirror.solve_dense(d, rhs)
    try:
        gothert.clear_solver_cache()
        return GothertModel(
            mesh, PotentialOptions(compressibility="gothert", symmetry=False)
        ).coefficients_sums(cond, mesh.reference)
    finally:
        mirror.solve_preconditioned = saved
        gothert.clear_solver_cache()


def solver_part() -> None:
    case = load_case("examples/vehicles/glider.toml")
    params = dict(case.vehicle.parameters)
    mesh = vehicle_mesh("glider", {**params, "panel_size_m": 0.13})
    PotentialSolver(vehicle_mesh("glider", {**params, "panel_size_m": 0.6}))  # compile the kernels
    # both parts at construction, as the full system solves them (by default the odd part waits for a
    # condition with sideslip: the even part alone below)
    solver, build, build_cpu = _timed(lambda: PotentialSolver(mesh, sideslip=True))
    _, even, even_cpu = _timed(lambda: PotentialSolver(mesh))
    _, full, full_cpu = _timed(lambda: PotentialSolver(mesh, PotentialOptions(symmetry=False)))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    cond = FlightConditions.grid(0.3, np.radians(np.arange(0.0, 20.0, 1.0)), 0.0, np.nan)
    coeffs, t, _ = _timed(lambda: potential_coefficients(solver, cond, induced_drag="trefftz"))
    per_solve = t / cond.size
    single = FlightConditions.grid(0.3, np.radians(7.3), np.radians(2.0), np.nan)
    _, one, _ = _timed(lambda: potential_coefficients(solver, single))

    corners = _flat_panels(mesh)[0]
    rows = 20
    t0 = time.perf_counter()
    for i in range(rows):
        python_row(mesh, corners, i)
    naive_matrix = (time.perf_counter() - t0) / rows * mesh.n_panels
    n = mesh.n_panels
    dense = np.random.default_rng(1).standard_normal((n, n)) + n * np.eye(n)
    t0 = time.perf_counter()
    np.linalg.solve(dense, np.ones(n))
    naive_solve = time.perf_counter() - t0
    del dense

    print(
        f"mesh: {n} panels, {solver.edges.count} trailing-edge edges, "
        f"mirror group of order {solver.mirrors.order}"
    )
    print("row | target | measured | baseline | ratio")
    print(
        f"influence + factorization + unit solves | < 20 s | {build:.2f} s ({build_cpu:.1f} CPU-s) | "
        f"full system {full:.2f} s ({full_cpu:.1f} CPU-s) | {full / build:.1f}x"
    )
    print(f"  (the even part alone, no sideslip: {even:.2f} s ({even_cpu:.1f} CPU-s))")
    print(
        f"  (naive pure-Python influence loop, point doublets only: ~{naive_matrix:.0f} s scaled, "
        f"{naive_matrix / build:.0f}x)"
    )
    print(
        f"per α/β solve, 20 conditions in one call | < 50 ms | {per_solve * 1e3:.2f} ms | "
        f"fresh dense solve {naive_solve * 1e3:.0f} ms | {naive_solve / per_solve:.0f}x"
    )
    print(f"one further condition (α 7.3°, β 2°): {one * 1e3:.2f} ms")
    print(
        f"memory: dense matrices {solver.matrix_bytes / 2**20:.0f} MiB during the build, "
        f"peak RSS {rss:.0f} MiB; kept: {solver.unit_doublets.nbytes / 2**20:.2f} MiB + gradient operator "
        f"{(solver.gradient.data.nbytes + solver.gradient.indices.nbytes) / 2**20:.1f} MiB"
    )
    gothert.clear_solver_cache()
    new, g_new, g_new_cpu = _timed(lambda: GothertModel(mesh).coefficients_sums(cond, mesh.reference))
    old, g_old, g_old_cpu = _timed(lambda: _previous_gothert(mesh, cond))
    print(
        f"Göthert's rule, four bodies | — | {g_new:.1f} s ({g_new_cpu:.1f} CPU-s) | previous "
        f"{g_old:.1f} s ({g_old_cpu:.1f} CPU-s) | {g_old / g_new:.1f}x; "
        f"coefficients differ by {np.abs(new - old).max() / np.abs(old).max():.1e} (relative)"
    )
    print(
        f"glider at Mach 0.3: C_L(0°) {coeffs.CL[0]:.3f}, C_L(10°) {coeffs.CL[10]:.3f}, "
        f"L/D(10°) {coeffs.L_over_D[10]:.2f} (inviscid, Trefftz induced drag)"
    )


def _cli(path: str, previous: bool = False, nodes: bool = False) -> tuple[int, float, float, str]:
    """(exit status, wall s, CPU s, last stderr line) of ``reentry aero PATH --mach 0.5`` in a fresh
    process; ``previous``: with the full system and four factorizations (the algorithm before);
    ``nodes`` (implied by ``previous``): Göthert's four interpolation nodes instead of the point query's
    one body at Mach 0.5's own β."""
    code = (
        "import sys, reentry.aero.potential as p, reentry.aero.options as o, dataclasses\n"
        "from reentry.cli.main import main\n"
    )
    if previous or nodes:
        code += "import reentry.aero.regimes as r\nr.point_query = lambda mach, options: options\n"
    if previous:
        code += (
            "import reentry.aero.mirror as m\n"
            "m.solve_preconditioned = lambda d, rhs, lu, **_: m.solve_dense(d, rhs)\n"
            "o.PotentialOptions.__post_init__ = (lambda f: lambda self: "
            "(object.__setattr__(self, 'symmetry', False), f(self)))(o.PotentialOptions.__post_init__)\n"
        )
    code += "sys.exit(main(['aero', sys.argv[1], '--mach', '0.5', '--json']))\n"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    run = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    err = run.stderr.strip().splitlines()
    return run.returncode, wall, cpu, err[-1] if err else ""


def vehicles_part() -> None:
    """Every default vehicle file at Mach 0.5 as ``reentry aero VEHICLE --mach 0.5`` runs it."""
    print(
        "vehicle | panels | target | measured wall (CPU) | four Göthert nodes wall (CPU) | ratio | "
        "glider: previous algorithm | ratio"
    )
    for path in sorted(glob.glob("examples/vehicles/*.toml")):
        case = load_case(path)
        panels = vehicle_mesh(case.vehicle.family, dict(case.vehicle.parameters)).n_panels
        rc, wall, cpu, err = _cli(path)
        status = "" if rc == 0 else f"  FAILED rc={rc}: {err}"
        line = f"{path} | {panels} | < {TARGET_S:.0f} s | {wall:.1f} s ({cpu:.1f} CPU-s)"
        if "--nodes" in sys.argv:
            _, wall4, cpu4, _ = _cli(path, nodes=True)
            line += f" | {wall4:.1f} s ({cpu4:.1f} CPU-s) | {wall4 / wall:.1f}x"
        else:
            line += " | (--nodes) | —"
        if path.endswith("glider.toml"):
            _, wall0, cpu0, _ = _cli(path, previous=True)
            line += f" | previous {wall0:.1f} s ({cpu0:.1f} CPU-s) | {wall0 / wall:.1f}x"
        else:
            line += " | — | —"
        print(line + status, flush=True)


_SPLIT_CHILD = """
import sys, time
w0, c0 = time.perf_counter(), time.process_time()
from reentry.cli.main import main
import reentry.aero.mirror as m, reentry.aero.panel_kernels as k, reentry.aero.potential as p
phases = {"imports": [time.perf_counter() - w0, time.process_time() - c0]}
def timed(module, name, label):
    f = getattr(module, name)
    def g(*a, **kw):
        w, c = time.perf_counter(), time.process_time()
        try:
            return f(*a, **kw)
        finally:
            e = phases.setdefault(label, [0.0, 0.0])
            e[0] += time.perf_counter() - w
            e[1] += time.process_time() - c
    setattr(module, name, g)
timed(p, "_collocation_system", "influence rows")
timed(m, "lu_single", "LU factorizations")
timed(m, "solve_dense", "first body's refined solves")
timed(m, "solve_preconditioned", "other bodies' GMRES")
timed(p, "_gradient_operator", "gradient operators")
w, c = time.perf_counter(), time.process_time()
main(["aero", sys.argv[1], "--mach", "0.5", "--json", *sys.argv[2:]])
total = [time.perf_counter() - w, time.process_time() - c]
phases["rest (mesh, coefficients, output)"] = [t - sum(v[i] for n, v in phases.items() if n != "imports")
                                              for i, t in enumerate(total)]
for name, (wall, cpu) in phases.items():
    print(f"  {name} | {wall:.2f} s | {cpu:.2f} CPU-s", file=sys.stderr)
print(f"  total | {total[0] + phases['imports'][0]:.2f} s | {total[1] + phases['imports'][1]:.2f} CPU-s",
      file=sys.stderr)
"""


def split_part(paths: list[str], extra: list[str] = ()) -> None:
    """Part 3: the wall and CPU split of ``reentry aero PATH --mach 0.5`` (plus the options ``extra``) by
    phase, a fresh process each."""
    for path in paths:
        run = subprocess.run(
            [sys.executable, "-c", _SPLIT_CHILD, path, *extra], capture_output=True, text=True
        )
        print(f"{path} {' '.join(extra)}: phase | wall | CPU")
        print("\n".join(line for line in run.stderr.splitlines() if line.startswith("  ")), flush=True)


if __name__ == "__main__":
    if "--split" in sys.argv:
        args = sys.argv[sys.argv.index("--split") + 1 :]
        extra = args[args.index("--beta") :][:2] if "--beta" in args else []
        split_part([a for a in args if a not in extra], extra)
        sys.exit(0)
    if "--vehicles-only" not in sys.argv:
        solver_part()
    if "--solver-only" not in sys.argv:
        vehicles_part()
