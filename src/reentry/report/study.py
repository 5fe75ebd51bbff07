"""Study outputs: the recorded designs and the front as CSV, and the front figure."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from reentry.mdo.optimize import RunResult
from reentry.mdo.study import Study
from reentry.report.aero_plot import _save


def _rows(study: Study, records) -> tuple[list[str], list[list]]:
    head = [v.name for v in study.variables] + [o.name for o in study.objectives]
    head += [c.name for c in study.constraints] + ["feasible", "reason"]
    rows = [[*r.x, *r.objectives, *r.constraints, int(r.feasible), r.reason or ""] for r in records]
    return head, rows


def write_csv(path: Path, head: list[str], rows: list[list]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with tmp.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(head)
        for r in rows:
            w.writerow([f"{v:.9g}" if isinstance(v, float) else v for v in r])
    tmp.replace(path)  # a kill while writing leaves the previous file whole
    return path


def plot_front(study: Study, res: RunResult, path: Path) -> Path | None:
    """The first two objectives of every feasible design, the front highlighted (one objective: the
    objective against the evaluation number)."""
    names = [o.name for o in study.objectives]
    feas = [r for r in res.records if r.feasible and all(math.isfinite(v) for v in r.objectives)]
    fig, ax = plt.subplots(figsize=(7, 5))
    if len(names) >= 2:
        ax.plot(
            [r.objectives[0] for r in feas],
            [r.objectives[1] for r in feas],
            ".",
            color="0.7",
            label="feasible",
        )
        ax.plot(
            [r.objectives[0] for r in res.front], [r.objectives[1] for r in res.front], "o-", label="front"
        )
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
    else:
        ax.plot([r.objectives[0] for r in feas], ".", color="0.5", label="feasible")
        ax.set_xlabel("evaluation")
        ax.set_ylabel(names[0])
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(f"{study.name}: {len(res.records)} evaluations, {len(feas)} feasible")
    return _save(fig, path)


def write_front(study: Study, res: RunResult, out: Path) -> dict[str, str]:
    """``evaluations.csv``, ``front.csv`` and ``front.png`` under ``out``."""
    head, rows = _rows(study, res.records)
    files = {"evaluations_csv": str(write_csv(out / "evaluations.csv", head, rows))}
    head, rows = _rows(study, res.front)
    files["front_csv"] = str(write_csv(out / "front.csv", head, rows))
    files["front_png"] = str(plot_front(study, res, out / "front.png"))
    return files
