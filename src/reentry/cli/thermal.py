"""Thermal commands: ``heating``, ``corridor``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from reentry.cli.common import UserError, add_set, load, parse_overrides


def register(sub) -> None:
    """Add the commands of this module to the ``reentry`` subparsers."""
    he = sub.add_parser(
        "heating", help="aeroheating of a case's entry: panel fluxes, TPS temperatures, sizing"
    )
    he.add_argument("case", type=Path, help="case file with [vehicle], [mission] and [thermal] tables")
    he.add_argument("--vtu", type=Path, metavar="FILE.vtu", help="mesh with per-panel heating fields")
    he.add_argument(
        "--plot",
        type=Path,
        metavar="FILE.png",
        help="stagnation and cabin temperature histories; the panel fields on the vehicle beside it",
    )
    he.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_set(he, "override a family parameter (repeatable), e.g. --set nose_radius_m=0.5")

    co = sub.add_parser("corridor", help="entry corridor of a case's vehicle along its α(V) schedule")
    co.add_argument("case", type=Path, help="case file with [vehicle], [mission] and [thermal] limits")
    co.add_argument("--plot", type=Path, metavar="FILE.png", help="altitude/drag–speed figure")
    co.add_argument("--fraction", type=float, default=0.8, help="reference drag position in the band (0..1)")
    co.add_argument("--json", action="store_true", help="print the summary as JSON")

    he.set_defaults(func=_cmd_heating)
    co.set_defaults(func=_cmd_corridor)


def _cmd_heating(args: argparse.Namespace) -> int:
    from reentry.cases.heating import run_heating

    case = load(args.case)
    if args.vtu is not None and args.vtu.suffix.lower() != ".vtu":
        raise UserError(f"--vtu {args.vtu}: expected a .vtu file")
    h = run_heating(case, args.case.parent, str(args.case), parse_overrides(args.overrides))
    summary = h.summary()
    if args.vtu is not None:
        from reentry.geometry.io import write_mesh

        summary["vtu"] = str(write_mesh(h.mesh, args.vtu, fields=h.fields))
    if args.plot is not None:
        from reentry.report.heating_plot import plot_heating, plot_heating_fields

        name = case.mission.name
        summary["plot"] = str(plot_heating(h.tps, args.plot, name))
        summary["field_plots"] = [str(f) for f in plot_heating_fields(h.mesh, h.tps, args.plot, name)]
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"{case.mission.name}: heating along the entry (stopped on {summary['stop_reason']})")
    for k, v in summary.items():
        if k != "stop_reason":
            print(f"  {k}: {v:.6g}" if isinstance(v, float) else f"  {k}: {v}")
    return 0


def _cmd_corridor(args: argparse.Namespace) -> int:
    import numpy as np

    from reentry.cases.heating import run_corridor

    if not 0.0 <= args.fraction <= 1.0:
        raise UserError(f"--fraction {args.fraction}: expected a number within [0, 1]")
    case = load(args.case)
    c = run_corridor(case, args.case.parent, str(args.case))
    closed = c.infeasible_speeds
    summary = {
        "boundaries": [b.label for b in c.drag],
        "speed_range_m_s": [float(c.speed[0]), float(c.speed[-1])],
        "feasible_fraction": float(c.feasible.mean()),
        "infeasible_speed_range_m_s": [float(closed.min()), float(closed.max())] if closed.size else None,
        "limiting_boundaries": sorted({b.label for b in c.limiting}),
        "min_band_ratio": float(np.min(c.upper_drag / c.lower_drag)),
    }
    if closed.size:
        summary["reason"] = (
            "the limit drag falls below the equilibrium-glide drag: no altitude satisfies all limits there"
        )
    if args.plot is not None:
        from reentry.report.corridor_plot import plot_corridor

        summary["plot"] = str(plot_corridor(c, args.plot, case.title or "", args.fraction))
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    state = "closed" if closed.size else "open"
    print(
        f"corridor {state} over {summary['speed_range_m_s'][0]:.0f}–{summary['speed_range_m_s'][1]:.0f} m/s"
    )
    for k, v in summary.items():
        print(f"  {k}: {v}")
    return 0
