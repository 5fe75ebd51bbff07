"""``reentry trajopt PROBLEM.toml``: trajectory optimization of a case's entry by direct collocation
(its ``[trajopt]`` table), re-integrated by the simulator; outputs as ``simulate``'s (the re-integrated
trajectory as CSV, its plots) plus the solution summary JSON with the parameters found, the optimum at
its collocation points (CSV) and an HTML report. A failed NLP exits 1 with its worst violations."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from reentry.cli.common import load, warn

#: re-integration miss (fraction of the range) above which the optimum is flagged as under-resolved
REINTEGRATION_TOLERANCE = 1e-3


def register(sub) -> None:
    """Add ``trajopt`` to the ``reentry`` subparsers."""
    p = sub.add_parser("trajopt", help="optimal entry trajectory by direct collocation (IPOPT)")
    p.add_argument("problem", type=Path, help="case file with a [trajopt] or [codesign] table")
    p.add_argument("--nodes", type=int, help="mesh intervals (default: the case's)")
    p.add_argument(
        "--transcription",
        choices=("hs", "trapezoid", "radau"),
        help="Hermite–Simpson, trapezoidal or Legendre–Gauss–Radau",
    )
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--verbose", action="store_true", help="stream IPOPT's iterations")
    p.add_argument("-o", "--output", type=Path, metavar="DIR", help="folder for trajectory CSVs and summary")
    p.add_argument(
        "--resume",
        action="store_true",
        help="[codesign]: read back the steps already solved under DIR/steps instead of solving them again",
    )
    p.set_defaults(func=_cmd_trajopt)


def _summary(run) -> dict:
    s = run.result.summary()
    s["crossrange_m"] = run.optimal_crossrange
    s["guided_crossrange_m"] = run.guided_crossrange
    s["heat_flux_limit_W_m2"] = run.heat_flux_limit
    s["stagnation_limit"] = (
        "corridor boundary" if run.heat_flux_boundary is not None else "radiative equilibrium"
    )
    s["continuation"] = [{"factor": f, "success": ok, "iterations": it} for f, ok, it in run.continuation]
    s["refinement"] = [{"intervals": n, "largest_error": e} for n, e in run.refinement]
    if run.reintegration is not None:
        r = run.reintegration
        s["reintegration"] = {
            "position_defect_m": r.position_defect,
            "range_m": r.range,
            "relative_defect": r.relative_defect,
            "speed_defect_m_s": r.speed_defect,
            "tolerance": REINTEGRATION_TOLERANCE,
            "within_tolerance": bool(r.relative_defect <= REINTEGRATION_TOLERANCE),
        }
    return s


def _cmd_trajopt(args: argparse.Namespace) -> int:
    from reentry.cases.trajopt import run_trajopt
    from reentry.cli.common import UserError

    if args.nodes is not None and args.nodes < 2:
        raise UserError("--nodes must be at least 2")
    if args.resume and args.output is None:
        raise UserError("--resume needs -o DIR (the folder whose finished steps are read back)")
    case = load(args.problem)
    if args.resume and case.codesign is None:
        raise UserError("--resume: only a [codesign] case is solved in steps that can be resumed")
    if case.codesign is not None:
        from reentry.cli.codesign import codesign

        return codesign(case, args)
    run = run_trajopt(
        case, args.problem.parent, str(args.problem), args.nodes, args.transcription, 5 if args.verbose else 0
    )
    summary = _summary(run)
    if args.output is not None:
        out = args.output
        out.mkdir(parents=True, exist_ok=True)
        if run.reintegration is not None:
            summary["trajectory"] = str(run.reintegration.trajectory.to_csv(out / "trajectory.csv"))
        summary["guided_trajectory"] = str(run.guided.to_csv(out / "guided.csv"))
        summary["collocation"] = str(_collocation_csv(run.result, out / "collocation.csv"))
        plots = []
        if run.reintegration is not None:
            from reentry.report.trajectory_plot import plot_trajectory

            plots = plot_trajectory(run.reintegration.trajectory, out / "plots", case.title or "trajopt")
            summary["plots"] = [str(p) for p in plots]
        summary["report"] = str(_html(out / "report.html", case.title or args.problem.name, summary, plots))
        path = out / "solution.json"
        path.write_text(json.dumps(summary, indent=2))
        summary["summary"] = str(path)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{case.title or args.problem.name}: {run.result.message}")
        print(f"  crossrange_m: {run.optimal_crossrange:.6g} (guided {run.guided_crossrange:.6g})")
        for v in run.result.violations[:5]:
            print(f"  violation {v.name}: {v.amount:.3g}")
        if run.reintegration is not None:
            r = run.reintegration
            pct = 100 * r.relative_defect
            print(f"  re-integration: final position {r.position_defect:.4g} m off, {pct:.3g} % of range")
    if run.reintegration is not None and run.reintegration.relative_defect > REINTEGRATION_TOLERANCE:
        warn(
            f"{args.problem}: the simulator flying the optimal controls ends "
            f"{100 * run.reintegration.relative_defect:.3g} % of the range away from the optimum "
            f"(> {100 * REINTEGRATION_TOLERANCE:g} %): the mesh is too coarse, raise --nodes"
        )
    return 0 if run.result.success else 1


def _collocation_csv(result, path: Path) -> Path:
    """The optimum at its collocation points: phase, time, states, controls, outputs (SI, radians)."""
    rows, head = [], None
    for ph in result.phases:
        cols = {"time_s": ph.time, **ph.states, **ph.controls, **ph.outputs}
        if head is None:
            head = ["phase", *cols]
        for k in range(ph.time.size):
            rows.append(",".join([ph.name, *(f"{float(cols[c][k]):.10g}" for c in head[1:] if c in cols)]))
    path.write_text(",".join(head or ["phase"]) + "\n" + "\n".join(rows) + "\n")
    return path


def _html(path: Path, title: str, summary: dict, plots) -> Path:
    """One self-contained page: the status, the figures of the summary, violations, the plots."""
    import base64
    import html

    def table(pairs) -> str:
        cells = "".join(
            f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>" for k, v in pairs
        )
        return f"<table>{cells}</table>"

    keys = ("message", "method", "iterations", "objective", "solve_time_s", "crossrange_m")
    keys += ("guided_crossrange_m", "max_violation", "stagnation_limit")
    top = [(k, summary[k]) for k in keys if k in summary]
    parts = [f"<h1>{html.escape(title)}</h1>", table(top)]
    if summary.get("parameters"):
        parts += ["<h2>Parameters found</h2>", table(summary["parameters"].items())]
    if "reintegration" in summary:
        parts += ["<h2>Re-integration by the simulator</h2>", table(summary["reintegration"].items())]
    if summary.get("violations"):
        worst = [(v["name"], f"{v['amount']:.3g}") for v in summary["violations"]]
        parts += ["<h2>Worst constraint violations</h2>", table(worst)]
    if summary.get("trim"):  # the co-design's trim and stability check of the flight reported
        t = summary["trim"]
        rows = [(d["phase"], line) for d, line in zip(t["phases"], t["lines"], strict=True)]
        parts += [f"<h2>Trim and stability along step {html.escape(t['flight'])}</h2>", table(rows)]
    for ph, info in summary.get("phases", {}).items():
        rows = [("duration_s", info["duration_s"]), *info["final_states"].items()]
        parts += [f"<h2>Phase {html.escape(ph)}</h2>", table(rows)]
    for p in plots:
        data = base64.b64encode(Path(p).read_bytes()).decode()
        parts.append(f'<img alt="{html.escape(Path(p).stem)}" src="data:image/png;base64,{data}">')
    style = "body{font-family:sans-serif;max-width:60em}td,th{padding:2px 8px;text-align:left}img{width:100%}"
    head = f"<meta charset='utf-8'><title>{html.escape(title)}</title><style>{style}</style>"
    path.write_text(f"<!doctype html><html><head>{head}</head><body>{''.join(parts)}</body></html>\n")
    return path
