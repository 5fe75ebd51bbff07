"""Benchmark (issue 14, the test suite's CPU): numba compile time of the compiled trajectory paths on a
cold cache (a clean clone, as CI runs) and their start on a warm one.

Each path runs in its own Python process with ``NUMBA_CACHE_DIR`` pointed at a fresh directory under
one temporary directory (removed at the end; the repository's own caches are neither read nor
touched): first cold (everything it needs compiled), then again on the cache that run wrote (warm).
A last process runs every path in turn on one cold cache (the kernels the paths share compiled once).
The seconds are those of the path's first call (imports excluded), wall and CPU of the process.

Paths: ``simulate`` of ``entry_003_guided.toml`` (DOP853, drag tracking) and ``entry_002_alpha50.toml``
(DOP853, planar schedule); ``fast_simulate`` of the 003 vehicle and law (RK4, recorded); the Monte
Carlo helper on the compiled batch (prange, 4 runs); the law kernel ``kernels.command`` of the tests.

Run: python benchmarks/bench_compile.py [--paths a,b,...] [--no-warm] [--all-only] [--keep DIR]
(``--all-only``: only the last process, every path on one cold cache; ``--keep DIR``: that process's
cache, written cold, copied into DIR afterwards: ``make bench`` runs this benchmark first and the others
on DIR, so that a clean clone's benchmarks compile the trajectory paths once, here, and not again)
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "examples" / "cases"
PATHS = ("dop853_003", "dop853_002", "rk4_003", "montecarlo_003", "law_command")


def _flight(name: str):
    from reentry.cases.flight import flight_setup
    from reentry.config import load_case

    case = load_case(CASES / name)
    return flight_setup(case, CASES, name)[2]


def _run_path(path: str) -> None:
    """the path's first call (what it compiles or loads)"""
    import math

    import numpy as np

    from reentry.trajectory import simulate
    from reentry.trajectory.fast import compiled_inputs, fast_simulate
    from reentry.trajectory.montecarlo import Dispersions, monte_carlo

    fi = _flight("entry_002_alpha50.toml" if path == "dop853_002" else "entry_003_guided.toml")
    o = fi.options
    if path in ("dop853_003", "dop853_002"):
        simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, o, fi.heating, True)
    elif path == "rk4_003":
        fast_simulate(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, 1.0, o.gravity)
    elif path == "montecarlo_003":
        disp = Dispersions(speed=5.0, flight_path_angle=math.radians(0.05), drag=0.05, density=0.15)
        monte_carlo(
            fi.model, fi.initial, fi.guidance, 4, disp, 1, fi.planet, fi.atmosphere, fi.stop, 1.0,
            o.gravity, o.rotation, fi.heating,
        )  # fmt: skip
    elif path == "law_command":
        from reentry.trajectory import kernels as kn
        from reentry.trajectory.dynamics import dynamics_for

        dyn = dynamics_for(fi.planet, o.gravity, o.rotation, o.planar)
        y0, d, _ = compiled_inputs(fi.model, fi.initial, fi.guidance, fi.planet, fi.atmosphere, fi.stop, dyn)
        w = kn.law_state(d)[:6].copy()
        r, v = float(y0[0]), float(y0[3])
        kn.command(d, w, r, 0.1, 0.2, v, -0.02, 0.5, 9000.0, r - fi.planet.radius, 1e-4, 25.0)
        np.asarray(w)
    else:
        raise ValueError(f"unknown path {path!r}; one of {', '.join(PATHS)}")


def _child(paths: list[str]) -> None:
    # imports outside the timed calls
    import reentry.trajectory.fast
    import reentry.trajectory.montecarlo  # noqa: F401

    out = {}
    for p in paths:
        t0, c0 = time.perf_counter(), time.process_time()
        _run_path(p)
        out[p] = (time.perf_counter() - t0, time.process_time() - c0)
    print("RESULT " + json.dumps(out))


def _spawn(paths: list[str], cache: Path) -> dict:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), NUMBA_NUM_THREADS="2")
    cmd = [sys.executable, __file__, "--child", ",".join(paths)]
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=ROOT, check=False)
    line = [s for s in res.stdout.splitlines() if s.startswith("RESULT ")]
    if res.returncode != 0 or not line:
        raise RuntimeError(f"{' '.join(paths)} failed:\n{res.stdout[-2000:]}\n{res.stderr[-4000:]}")
    return json.loads(line[-1][7:])


def main() -> None:
    args = sys.argv[1:]
    if args and args[0] == "--child":
        _child(args[1].split(","))
        return
    paths = args[args.index("--paths") + 1].split(",") if "--paths" in args else list(PATHS)
    warm = "--no-warm" not in args
    alone = "--all-only" not in args
    keep = Path(args[args.index("--keep") + 1]) if "--keep" in args else None
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    cores = os.cpu_count()
    print(f"numba compile of the trajectory paths (issue 14); load average {load:.2f} on {cores} cores")
    print(f"  {'path':16s} {'cold wall s':>11s} {'cold CPU s':>10s} {'warm wall s':>11s} {'warm CPU s':>10s}")
    with tempfile.TemporaryDirectory(prefix="bench_compile_") as tmp:
        total = [0.0, 0.0]
        for p in paths if alone else ():
            cache = Path(tmp) / p
            cold = _spawn([p], cache)[p]
            hot = _spawn([p], cache)[p] if warm else (float("nan"), float("nan"))
            total[0], total[1] = total[0] + cold[0], total[1] + cold[1]
            print(f"  {p:16s} {cold[0]:11.2f} {cold[1]:10.2f} {hot[0]:11.2f} {hot[1]:10.2f}", flush=True)
        if alone:
            print(f"  {'sum of the above':16s} {total[0]:11.2f} {total[1]:10.2f}")
        if len(paths) > 1:
            seq = _spawn(paths, Path(tmp) / "all")
            wall, cpu = sum(v[0] for v in seq.values()), sum(v[1] for v in seq.values())
            parts = ", ".join(f"{k} {v[0]:.1f}" for k, v in seq.items())
            print(f"  all in one process, one cold cache: {wall:.2f} s wall, {cpu:.2f} CPU-s ({parts})")
            if keep is not None:
                shutil.copytree(Path(tmp) / "all", keep, dirs_exist_ok=True)
                print(f"  that cache copied into {keep}")
    if hasattr(os, "getloadavg"):
        print(f"load average at the end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
