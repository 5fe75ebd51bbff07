"""``reentry trajopt PROBLEM.toml``: trajectory optimization of a case's entry by direct collocation
(its ``[trajopt]`` table), re-integrated by the simulator; outputs as ``simulate``'s (the re-integrated
trajectory as CSV) plus the solution summary JSON."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from reentry.cli.common import load


def register(sub) -> None:
    """Add ``trajopt`` to the ``reentry`` subparsers."""
    p = sub.add_parser("trajopt", help="optimal entry trajectory by direct collocation (IPOPT)")
    p.add_argument("problem", type=Path, help="case file with a [trajopt] table")
    p.add_argument("--nodes", type=int, help="mesh intervals (default: the case's)")
    p.add_argument("--transcription", choices=("hs", "trapezoid"), help="Hermite–Simpson or trapezoidal")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--verbose", action="store_true", help="stream IPOPT's iterations")
    p.add_argument("-o", "--output", type=Path, metavar="DIR", help="folder for trajectory CSVs and summary")
    p.set_defaults(func=_cmd_trajopt)


def _summary(run) -> dict:
    s = run.result.summary()
    s["crossrange_m"] = run.optimal_crossrange
    s["guided_crossrange_m"] = run.guided_crossrange
    s["heat_flux_limit_W_m2"] = run.heat_flux_limit
    if run.reintegration is not None:
        r = run.reintegration
        s["reintegration"] = {
            "position_defect_m": r.position_defect,
            "range_m": r.range,
            "relative_defect": r.relative_defect,
            "speed_defect_m_s": r.speed_defect,
        }
    return s


def _cmd_trajopt(args: argparse.Namespace) -> int:
    from reentry.cases.trajopt import run_trajopt
    from reentry.cli.common import UserError

    if args.nodes is not None and args.nodes < 2:
        raise UserError("--nodes must be at least 2")
    case = load(args.problem)
    run = run_trajopt(
        case, args.problem.parent, str(args.problem), args.nodes, args.transcription, 5 if args.verbose else 0
    )
    summary = _summary(run)
    if args.output is not None:
        args.output.mkdir(parents=True, exist_ok=True)
        if run.reintegration is not None:
            summary["trajectory"] = str(run.reintegration.trajectory.to_csv(args.output / "trajectory.csv"))
        summary["guided_trajectory"] = str(run.guided.to_csv(args.output / "guided.csv"))
        path = args.output / "solution.json"
        path.write_text(json.dumps(summary, indent=2))
        summary["summary"] = str(path)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{case.title or args.problem.name}: {run.result.message}")
        print(f"  crossrange_m: {run.optimal_crossrange:.6g} (guided {run.guided_crossrange:.6g})")
        for v in run.result.violations[:5]:
            print(f"  violation {v.name}: {v.amount:.3g}")
    return 0 if run.result.success else 1
