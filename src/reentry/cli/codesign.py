"""``reentry trajopt STUDY.toml`` for a ``[codesign]`` file: seed 001's simultaneous vehicle-and-trajectory
design. Prints the vehicle found and its mass rows beside 001's, writes (``-o DIR``) the summary JSON,
the optimum at its collocation points (CSV), the re-integrated phases (CSV) and an HTML report."""

from __future__ import annotations

import argparse
import json
import math

from reentry.cli.common import warn
from reentry.cli.trajopt import REINTEGRATION_TOLERANCE, _collocation_csv, _html

#: 001 Tables 3 (case 1) and 4 (case 2): gross mass [kg] and l_f [m] of the two- and four-engine optima
TSUCHIYA_2009 = {
    (1, 2): (3744.0, 11.97),
    (1, 4): (5057.0, 12.39),
    (2, 2): (4419.0, 12.84),
    (2, 4): (5660.0, 13.09),
}


#: prefixes of the NLP's auxiliary parameters (surface coefficients and geometry values)
_AUX = ("aero_", "geo_")


def summary(run) -> dict:
    """The JSON summary: solution, vehicle, masses (NLP and the mesh's numeric model), 001's figures,
    the flight's features, re-integration."""
    from reentry.cases.codesign import last_converged

    s = run.result.summary()
    st = run.study
    s["vehicle"] = {k: float(v) for k, v in run.geometry.items()}
    s["masses_kg"] = run.masses
    s["mesh_masses_kg"] = run.mesh_masses
    paper = TSUCHIYA_2009.get((st.case, st.engine_count))
    if paper is not None:
        s["tsuchiya_2009"] = {"gross_mass_kg": paper[0], "fuselage_length_m": paper[1]}
    s["solves"] = [{"step": n, "success": ok, "iterations": it} for n, ok, it in run.steps]
    s["features"] = features(run.result)
    if run.converged is not None:
        c = run.converged
        s["converged_step"] = {
            "step": last_converged(run.steps),
            "gross_mass_kg": float(c.parameters["gross_mass"]),
            "parameters": {k: float(v) for k, v in c.parameters.items() if not k.startswith(_AUX)},
            "features": features(c),
            "reintegration": [
                {"phase": ph.name, "position_defect_m": r.position_defect, "path_length_m": r.range,
                 "relative_defect": r.relative_defect}
                for ph, r in zip(c.phases, run.converged_reintegration, strict=False)
            ],
        }  # fmt: skip
    if run.trim is not None:
        s["trim"] = run.trim
    s["reintegration"] = [
        {
            "phase": ph.name,
            "position_defect_m": r.position_defect,
            "path_length_m": r.range,
            "relative_defect": r.relative_defect,
            "within_tolerance": bool(r.relative_defect <= REINTEGRATION_TOLERANCE),
        }
        for ph, r in zip(run.result.phases, run.reintegration, strict=False)
    ]
    return s


def features(result) -> dict:
    """001 §III's features of a flight: full-throttle share of the acceleration, the peak dynamic pressure
    and the time spent within 2 % of the limit, the transonic dive (altitude lost while crossing Mach
    0.9-1.2), the return's mean throttle, the phases' durations."""
    import numpy as np

    out = {}
    for ph in result.phases:
        t = np.asarray(ph.time)
        q = np.asarray(ph.outputs["dynamic_pressure"])
        thr = np.asarray(ph.controls["throttle"])
        mach = np.asarray(ph.outputs["mach"])
        h = np.asarray(ph.outputs["altitude"])
        dt = np.gradient(t)
        f = {
            "duration_s": float(t[-1] - t[0]),
            "mean_throttle": float(np.sum(thr * dt) / np.sum(dt)),
            "full_throttle_share": float(np.sum(dt[thr > 0.98]) / np.sum(dt)),
            "max_dynamic_pressure_Pa": float(q.max()),
            "time_at_q_limit_s": float(np.sum(dt[q > 0.98 * q.max()])),
            "max_mach": float(mach.max()),
            "max_altitude_m": float(h.max()),
        }
        tr = (mach > 0.9) & (mach < 1.2)
        if tr.any():
            idx = np.nonzero(tr)[0]
            f["transonic_altitude_change_m"] = float(h[idx[-1]] - h[idx[0]])
        out[ph.name] = f
    return out


def codesign(case, args: argparse.Namespace) -> int:
    from reentry.cases.codesign import run_codesign
    from reentry.cli.progress import wanted, working

    with working(wanted(args.json), "response surfaces: sampled vehicles") as progress:
        run = run_codesign(
            case, args.problem.parent, str(args.problem), args.nodes, args.transcription,
            5 if args.verbose else 0, progress,
            None if args.output is None else args.output / "steps", args.resume,
        )  # fmt: skip
    s = summary(run)
    if args.output is not None:
        out = args.output
        out.mkdir(parents=True, exist_ok=True)
        s["collocation"] = str(_collocation_csv(run.result, out / "collocation.csv"))
        for ph, r in zip(run.result.phases, run.reintegration, strict=False):
            s[f"trajectory_{ph.name}"] = str(r.trajectory.to_csv(out / f"trajectory_{ph.name}.csv"))
        s["report"] = str(_html(out / "report.html", case.title or args.problem.name, _flat(s), []))
        path = out / "solution.json"
        path.write_text(json.dumps(s, indent=2))
        s["summary"] = str(path)
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        print(f"{case.title or args.problem.name}: {run.result.message}")
        p = run.result.parameters
        paper = s.get("tsuchiya_2009", {})
        gross, length = p.get("gross_mass", math.nan), p.get("length", math.nan)
        print(f"  gross mass {gross:.0f} kg (001: {paper.get('gross_mass_kg', '-')}), ")
        print(f"  l_f {length:.2f} m (001: {paper.get('fuselage_length_m', '-')})")
        for k, v in run.masses.items():
            print(f"  {k:<28} {v:8.1f} kg   mesh model {run.mesh_masses.get(k, math.nan):8.1f} kg")
        for r in s["reintegration"]:
            print(f"  re-integration {r['phase']}: {r['position_defect_m']:.4g} m off, "
                  f"{100 * r['relative_defect']:.3g} % of the path")  # fmt: skip
        c = s.get("converged_step")
        if c is not None:
            print(f"  last converged step, {c['step']}: gross mass {c['gross_mass_kg']:.0f} kg, "
                  f"l_f {c['parameters']['length']:.2f} m")  # fmt: skip
            for r in c["reintegration"]:
                print(f"    re-integration {r['phase']}: {r['position_defect_m']:.4g} m off, "
                      f"{100 * r['relative_defect']:.3g} % of the path")  # fmt: skip
        if run.trim is not None:
            print(f"  trim and stability along the flight of step '{run.trim['flight']}':")
            for line in run.trim["lines"]:
                print(f"    {line}")
    for r in s["reintegration"]:
        if not r["within_tolerance"]:
            pct = 100 * r["relative_defect"]
            warn(
                f"{args.problem}: phase {r['phase']} re-integrated ends {pct:.3g} % of its path away from "
                f"the optimum (> {100 * REINTEGRATION_TOLERANCE:g} %): raise --nodes"
            )
    return 0 if run.result.success else 1


def _flat(s: dict) -> dict:
    """The summary with the tables the HTML page shows as rows."""
    out = dict(s)
    out["parameters"] = {
        **s.get("parameters", {}),
        **{f"mass {k} [kg]": round(v, 1) for k, v in s["masses_kg"].items()},
    }
    # the page's re-integration table is one mapping: a row per phase and figure
    rei = {f"{r['phase']} {k}": v for r in s.get("reintegration", []) for k, v in r.items() if k != "phase"}
    c = s.get("converged_step")
    if c is not None:  # the design of the last step that converged, beside the failed step's violations
        tag = f"last converged step ({c['step']})"
        out["parameters"] |= {f"{tag} {k}": round(v, 4) for k, v in c["parameters"].items()}
        for r in c["reintegration"]:
            rei |= {f"{tag} {r['phase']} {k}": v for k, v in r.items() if k != "phase"}
    if rei:
        out["reintegration"] = rei
    else:
        out.pop("reintegration", None)
    return out
