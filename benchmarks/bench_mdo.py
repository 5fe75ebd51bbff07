"""Design-study benchmarks (issue 18): one full flagship evaluation (mesh → aero → guided entry → heating
→ TPS → mass → landing) on one core, the full 5,000-evaluation study's projected time on 2 cores, and the
Dask efficiency from 1 to 2 workers; with what dominates an evaluation.

Targets: one evaluation ≤ 0.2 s; the full study < 10 minutes on 2 cores; efficiency ≥ 0.85.
"""

from __future__ import annotations

import cProfile
import pstats
import tempfile
import time
from pathlib import Path

from reentry.cases import build
from reentry.config import load_case
from reentry.mdo.optimize import OptimizerSettings, optimize

STUDY = Path(__file__).resolve().parents[1] / "examples" / "studies" / "glider_pareto.toml"
B = (9.252, 8.6, 0.469, 40.0, 0.38, 30.0, 0.05)  # 000 Table 3 configuration B, bank 30°, nose TPS 5 cm


def _study():
    case = load_case(STUDY)
    return build.study(case, STUDY.parent, str(STUDY))


def one_evaluation(study) -> float:
    study.evaluate(B)  # compile and warm the caches
    t = []
    for _ in range(3):
        t0 = time.perf_counter()
        study.evaluate(B)
        t.append(time.perf_counter() - t0)
    return min(t)


def dominated_by(study) -> list[tuple[str, float]]:
    prof = cProfile.Profile()
    prof.enable()
    study.evaluate(B)
    prof.disable()
    stats = pstats.Stats(prof).stats
    names = {
        "flight table (inclination)": "flight_aero",
        "trajectory": "simulate",
        "panel heating": "panel_heating",
        "TPS conduction": "design_tps",
        "landing check (panel method)": "landing",
        "mass model": "_model_mass",
        "mesh": "build_vehicle",
    }
    out = []
    for label, fn in names.items():
        cum = sum(v[3] for k, v in stats.items() if k[2] == fn)
        out.append((label, cum))
    return sorted(out, key=lambda x: -x[1])


def dask_efficiency(study, evaluations: int = 24) -> tuple[float, float, float]:
    from distributed import Client, LocalCluster

    settings = OptimizerSettings("nsga2", evaluations, 1, 7)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        optimize(study, settings, Path(d) / "serial.sqlite")
        serial = time.perf_counter() - t0
        with (
            LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as c,
            Client(c) as client,
        ):
            client.run(lambda: __import__("reentry.mdo"))
            optimize(study, OptimizerSettings("nsga2", 4, 1, 8), Path(d) / "warm.sqlite", client=client)
            t0 = time.perf_counter()
            optimize(study, settings, Path(d) / "dask.sqlite", client=client)
            parallel = time.perf_counter() - t0
    return serial, parallel, serial / (2.0 * parallel)


def main() -> None:
    study = _study()
    t = one_evaluation(study)
    print("design-study benchmarks (flagship: examples/studies/glider_pareto.toml)")
    print(f"  one evaluation, configuration B, 1 core: {t:.3f} s  (target <= 0.2 s)")
    for label, cum in dominated_by(study):
        print(f"    {label:32s} {cum:.3f} s")
    serial, parallel, eff = dask_efficiency(study)
    print(f"  24 evaluations: serial {serial:.1f} s, 2 Dask workers {parallel:.1f} s, efficiency {eff:.2f}"
          "  (target >= 0.85)")  # fmt: skip
    per_eval_2 = parallel / 24
    minutes = 5000 * per_eval_2 / 60
    print(f"  full study 5,000 evaluations on 2 cores, projected: {minutes:.1f} min  (target < 10)")


if __name__ == "__main__":
    main()
