"""Aerodynamic commands: ``aero``, ``aerodb``, ``trim``, ``trimdb``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from reentry.cli.budget import (
    add_force,
    check_aero,
    check_mesh,
    check_outputs,
    grid_combinations,
    grid_conditions,
)
from reentry.cli.common import (
    COEFFICIENT_NOISE,
    UserError,
    add_methods,
    add_set,
    case_mesh,
    label,
    load,
    load_vehicle,
    number,
    parse_overrides,
    parse_values,
    print_pairs,
    print_table,
)
from reentry.cli.progress import command_line, wanted, working
from reentry.cli.results import check_result


def register(sub) -> None:
    """Add the commands of this module to the ``reentry`` subparsers."""
    ae = sub.add_parser(
        "aero",
        help="aerodynamic coefficients of a vehicle: panel method, transonic blend, inclination methods",
    )
    ae.add_argument("vehicle", type=Path, help="vehicle file (TOML with a [vehicle] table)")
    ae.add_argument(
        "--mach", required=True, help="Mach number(s): value, list a,b,c or range start:stop:step"
    )
    ae.add_argument("--alpha", default="0", help="angle(s) of attack [deg]: value, list or start:stop:step")
    ae.add_argument("--beta", default="0", help="sideslip angle(s) [deg]")
    ae.add_argument("--altitude-km", default=None, help="altitude(s) [km] (needed with friction)")
    add_methods(
        ae,
        "auto: panel method below Mach 0.8, inclination above 1.2, C1 blend between (default: the "
        "vehicle file's [vehicle.aero] regime)",
    )
    ae.add_argument(
        "--friction",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="skin friction on/off (default: the vehicle file's choice)",
    )
    add_set(ae, "override a family parameter (repeatable)")
    ae.add_argument(
        "--xcg-m", type=float, default=None, help="report moments about x = XCG [m] (else the reference)"
    )
    ae.add_argument("--json", action="store_true", help="print JSON instead of a table")
    ae.add_argument("--plot", type=Path, metavar="FILE.png", help="coefficients against α")
    ae.add_argument(
        "--vtu", type=Path, metavar="FILE.vtu", help="mesh with the per-panel C_p of the first condition"
    )
    add_force(ae)

    adb = sub.add_parser("aerodb", help="build an aerodynamic database over a grid and save it (netCDF)")
    adb.add_argument("vehicle", type=Path, help="vehicle file")
    adb.add_argument("grid", type=Path, help="grid file (TOML with a [grid] table)")
    adb.add_argument("-o", "--output", type=Path, required=True, help="database file (.nc)")
    adb.add_argument("--csv", type=Path, help="also write the table as CSV")
    adb.add_argument("--workers", type=int, default=1, help="parallel processes (default 1)")
    adb.add_argument("--checkpoint", type=Path, help="folder for finished parts (resume after a kill)")
    add_set(adb, "override a family parameter (repeatable)")
    adb.add_argument("--json", action="store_true", help="print a JSON summary")
    add_force(adb)

    tr = sub.add_parser("trim", help="pitch equilibria and their stability for a centre of mass")
    tr.add_argument("vehicle", type=Path, help="vehicle file")
    tr.add_argument("--mach", type=float, required=True, help="Mach number")
    tr.add_argument("--xcg-m", type=float, required=True, help="centre of mass, x aft of the nose [m]")
    tr.add_argument(
        "--alpha",
        default="0:180:1",
        help="α range [deg] (default 0:180:1); one step beyond each end is also computed, so a trim at an "
        "end (α = 0 of a capsule) is found",
    )
    add_set(tr, "override a family parameter, e.g. front_fin_deg=-90 (repeatable)")
    add_methods(
        tr, "aerodynamic regime (default: the vehicle file's; auto uses the panel method below Mach 0.8)"
    )
    tr.add_argument("--json", action="store_true", help="print JSON")
    tr.add_argument("--plot", type=Path, metavar="FILE.png", help="C_m about the centre of mass against α")

    td = sub.add_parser(
        "trimdb", help="trim analysis from a database: stable α vs centre of mass, iso-trim families"
    )
    td.add_argument("database", type=Path, help="database file (.nc) from reentry aerodb")
    td.add_argument("--mach", type=float, required=True, help="Mach number")
    td.add_argument("--xcg-m", type=float, required=True, help="centre of mass, x aft of the nose [m]")
    td.add_argument("--controls", default=None, help="two control axes FIRST,SECOND for iso-trim families")
    td.add_argument("--alpha-trim", default="50:90:10", help="trim α values [deg] for the families")
    td.add_argument("--xcg-range", default=None, help="centre-of-mass sweep start:stop:step [m]")
    add_set(td, "fixed value of a control axis (repeatable)")
    td.add_argument("--plot-dir", type=Path, help="folder for the figures")
    td.add_argument("--json", action="store_true", help="print JSON")

    ae.set_defaults(func=_cmd_aero)
    adb.set_defaults(func=_cmd_aerodb)
    tr.set_defaults(func=_cmd_trim)
    td.set_defaults(func=_cmd_trimdb)


def _vehicle_and_models(args: argparse.Namespace):
    """The case, its ``--set`` overrides, mesh, pressure model (with --compression/--expansion) and
    friction model."""
    from reentry.cases.build import pressure_models

    case = load_vehicle(args.vehicle)
    overrides = parse_overrides(args.overrides)
    check_mesh(case, overrides, getattr(args, "force", False))
    mesh = case_mesh(case, str(args.vehicle), overrides)
    model, friction = pressure_models(case.vehicle.aero)
    model = model.overridden(getattr(args, "compression", None), getattr(args, "expansion", None))
    return case, overrides, mesh, model, friction


def _regimes_for(spec, mach, forced: str | None):
    """The case's regime options (``forced``: the --regime flag) when some Mach number needs more than the
    inclination methods, else ``None``."""
    from reentry.aero.regimes import regimes_needed
    from reentry.cases.build import regime_options

    options = regime_options(spec)
    return regimes_needed(mach, options.forced(forced) if forced else options)


def _cmd_aero(args: argparse.Namespace) -> int:
    import numpy as np

    from reentry.aero import FlightConditions, FrictionModel, inclination_coefficients
    from reentry.cases.build import regime_options

    check_outputs(("--vtu", args.vtu), ("--plot", args.plot))
    case, _, mesh, model, friction = _vehicle_and_models(args)
    if args.friction is True and friction is None:
        friction = FrictionModel(case.vehicle.aero.wall_temperature_K, case.vehicle.aero.transition_reynolds)
    elif args.friction is False:
        friction = None
    mach = parse_values(args.mach, "--mach")
    if min(mach) <= 0:
        raise UserError("--mach: Mach numbers must be positive")
    alpha = np.radians(parse_values(args.alpha, "--alpha"))
    beta = np.radians(parse_values(args.beta, "--beta"))
    alt = np.nan
    if args.altitude_km is not None:
        alt = np.array(parse_values(args.altitude_km, "--altitude-km")) * 1e3
    elif friction is not None:
        raise UserError("skin friction needs --altitude-km (or --no-friction)")
    n_alt = np.size(alt)
    check_aero(mesh.n_panels, len(mach) * alpha.size * beta.size * n_alt, args.force)
    cond = FlightConditions.grid(mach, alpha, beta, alt)
    from reentry.aero.regimes import MultiRegimeModel, point_query

    regimes = _regimes_for(case.vehicle.aero, mach, args.regime)
    if regimes is not None:
        regimes = point_query(mach, regimes)  # Göthert at exactly the asked Mach numbers
    # one model for the coefficients and the --vtu pressures: its panel-method solutions are built once
    multi = MultiRegimeModel(mesh, model, friction, regimes or regime_options(case.vehicle.aero))
    if regimes is None:
        coeffs = inclination_coefficients(mesh, cond, model, friction)
    else:
        from reentry.cases.progress import Counter, panel_coefficients

        what = f"{case.vehicle.name}: panel method on {mesh.n_panels} panels"
        with working(wanted(args.json), what) as step:
            # a bar over the factorizations (one, or one per Göthert body) and the coefficients
            coeffs = panel_coefficients(multi, cond, Counter(step, 0))
    if args.xcg_m is not None:
        p = coeffs.moment_point
        coeffs = coeffs.about((args.xcg_m, p[1], p[2]))
    rows = check_result(coeffs.records(), f"{args.vehicle}: aero")
    if args.vtu is not None:
        from reentry.geometry import write_mesh

        if args.vtu.suffix.lower() != ".vtu":
            raise UserError(f"--vtu {args.vtu}: expected a .vtu file")
        cp = multi.surface_cp(float(cond.mach[0]), float(cond.alpha[0]), float(cond.beta[0]))
        flight = {"mach": cond.mach[0], "alpha_rad": cond.alpha[0], "beta_rad": cond.beta[0]}
        write_mesh(mesh, args.vtu, fields={"cp": cp}, field_data=flight)
    if args.plot is not None:
        from reentry.report.aero_plot import plot_coefficients

        first = cond.mach == cond.mach[0]
        plot_coefficients(
            np.degrees(cond.alpha[first]),
            {k: getattr(coeffs, k)[first] for k in ("CL", "CD", "L_over_D", "Cm")},
            args.plot,
            f"{case.vehicle.name}, Mach {cond.mach[0]:g}",
        )
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    ref = coeffs.moment_point
    r = mesh.reference
    methods = "multi-regime (panel method, blend, inclination)" if regimes is not None else "inclination"
    d = model.default
    tags = "".join(f", {t}: {m.compression}/{m.expansion}" for t, m in model.per_tag.items())
    print(
        f"S_ref = {r.area:.4g} m², l_ref = {r.length:.4g} m, moment point ({ref[0]:.4g}, {ref[1]:.4g}, "
        f"{ref[2]:.4g}) m; regime: {methods}; windward/leeward: {d.compression}/{d.expansion}{tags}; "
        f"friction {'on' if friction is not None else 'off'}"
    )
    keys = list(rows[0])
    print_table(
        f"{case.vehicle.name}: aerodynamic coefficients",
        [label(k) for k in keys],
        [[number(row[k], noise=COEFFICIENT_NOISE) for k in keys] for row in rows],
        width=220,
    )
    return 0


def _cmd_aerodb(args: argparse.Namespace) -> int:
    from reentry.aero.database import ANGLE_DIMS_DEG, FamilyBuilder, build_database, file_hash
    from reentry.aero.database_build import FixedMesh
    from reentry.cases import build
    from reentry.cases.build import pressure_models
    from reentry.geometry import get_family
    from reentry.geometry.io import MESH_FAMILY

    check_outputs(("-o", args.output), ("--csv", args.csv))
    case = load_vehicle(args.vehicle)
    grid_case = load(args.grid)
    if grid_case.grid is None:
        raise UserError(f"{args.grid}: no [grid] table")
    from_file = case.vehicle.family == MESH_FAMILY
    names = () if from_file else get_family(case.vehicle.family).names()
    unknown = [k for k in grid_case.grid.controls if k not in names]
    if unknown:
        what = "a mesh-file vehicle has no controls" if from_file else "not a parameter of family"
        raise UserError(
            f"{args.grid}: grid.controls.{unknown[0]}: {what}"
            + ("" if from_file else f" {case.vehicle.family}")
        )
    params = {**case.vehicle.parameters, **parse_overrides(args.overrides)}
    check_mesh(case, parse_overrides(args.overrides), args.force)
    mesh = case_mesh(case, str(args.vehicle), parse_overrides(args.overrides))
    model, friction = pressure_models(case.vehicle.aero)
    grid = build.grid(grid_case.grid)
    check_aero(mesh.n_panels, grid_conditions(grid), args.force, grid_combinations(grid))
    regimes = _regimes_for(case.vehicle.aero, grid.mach, None)
    if (
        friction is not None
        and grid.altitude is None
        and max(grid.mach) > case.vehicle.aero.subsonic_mach_max
    ):
        raise UserError(f"{args.grid}: grid.altitude_m is needed because the vehicle has friction on")
    if args.workers < 1:
        raise UserError("--workers must be at least 1")
    meta = {
        "vehicle_file": str(args.vehicle),
        "vehicle_hash_sha256": file_hash(args.vehicle),
        "vehicle_family": case.vehicle.family,
        "vehicle_parameters": json.dumps(params),
    }
    builder = FixedMesh(mesh) if from_file else FamilyBuilder(case.vehicle.family, params, mesh.reference)
    db = build_database(
        builder,
        grid,
        model,
        friction,
        mesh.reference,
        meta,
        workers=args.workers,
        checkpoint=args.checkpoint,
        progress=wanted(args.json),
        regimes=regimes,
    )
    # axis sizes under the grid file's names (alpha_deg, beta_deg); the file itself holds radians
    dims = {ANGLE_DIMS_DEG.get(k, k): int(v) for k, v in db.dataset.sizes.items()}
    prov = {"history": command_line(), "grid_file": str(args.grid), "grid_hash_sha256": file_hash(args.grid)}
    out = {"database": str(db.save(args.output, prov)), "dims": dims}
    if args.csv is not None:
        out["csv"] = str(db.to_csv(args.csv))
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print_pairs(f"{case.vehicle.name}: aerodynamic database", {**out, "dims": None} | out["dims"])
    return 0


def _cmd_trim(args: argparse.Namespace) -> int:
    import numpy as np

    from reentry.aero import FlightConditions, inclination_coefficients
    from reentry.aero.trim import cm_about, sweep_equilibria

    case, overrides, mesh, model, _ = _vehicle_and_models(args)
    alpha_deg = np.array(parse_values(args.alpha, "--alpha"))
    if args.mach <= 0:
        raise UserError("--mach must be positive")
    # one step beyond each end, so that a trim at an end (α = 0 of a capsule) is a crossing
    step = float(np.min(np.diff(alpha_deg))) if alpha_deg.size > 1 else 1.0
    ext_deg = np.concatenate(([alpha_deg[0] - step], alpha_deg, [alpha_deg[-1] + step]))
    cond = FlightConditions.grid(args.mach, np.radians(ext_deg))
    regimes = _regimes_for(case.vehicle.aero, [args.mach], args.regime)
    if regimes is None:
        c = inclination_coefficients(mesh, cond, model)
    else:
        from reentry.aero.regimes import MultiRegimeModel

        c = MultiRegimeModel(mesh, model, None, regimes).coefficients(cond)
    ref = mesh.reference
    cm = cm_about(c.Cm, c.CN, c.CA, ref.moment_point[0], args.xcg_m, ref.length)
    eq = sweep_equilibria(np.radians(ext_deg), cm)
    a_ext = np.radians(ext_deg)
    rows = []
    for e in eq:
        cl, cd = float(np.interp(e.alpha, a_ext, c.CL)), float(np.interp(e.alpha, a_ext, c.CD))
        rows.append(
            {
                "alpha_deg": _clean(float(np.degrees(e.alpha))),
                "stable": e.stable,
                "dCm_dalpha_per_rad": e.slope,
                "CL": _clean(cl),
                "CD": cd,
                "L_over_D": _clean(cl / cd) if cd else float("nan"),
            }
        )
    result = {"mach": args.mach, "xcg_m": args.xcg_m, "controls": overrides, "equilibria": rows}
    if not eq:
        result["reason"] = (
            f"no trim: C_m about x = {args.xcg_m} m does not change sign over α {args.alpha} deg"
        )
    if args.plot is not None:
        from reentry.report.aero_plot import plot_pitch
        from reentry.report.seeds import starship_trims

        label = ", ".join(f"{k}={v:g}" for k, v in overrides.items()) or "as built"
        settings = {**case.vehicle.parameters, **overrides}
        published = [
            p
            for p in starship_trims(case.vehicle.family, settings, args.mach)
            if abs(p.x_cg_m - args.xcg_m) <= 0.05
        ]
        plot_pitch(
            alpha_deg,
            {label: cm[1:-1]},
            {label: [(r["alpha_deg"], r["stable"]) for r in rows]},
            args.plot,
            f"{case.vehicle.name}: Mach {args.mach:g}, x_cg {args.xcg_m:g} m",
            published,
        )
        result["plot"] = str(args.plot)
        result["published_trims"] = [{"alpha_deg": p.alpha_deg, "source": p.source} for p in published]
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    if not eq:
        print(result["reason"])
        return 0
    cols = ("alpha_deg", "stable", "CL", "CD", "L_over_D", "dCm_dalpha_per_rad")
    print_table(
        f"{case.vehicle.name}: pitch equilibria at Mach {args.mach:g}, x_cg = {args.xcg_m:g} m",
        ["α [°]", "stable", "C_L", "C_D", "L/D", "C_mα [1/rad]"],
        [[number(r[k], noise=COEFFICIENT_NOISE) for k in cols] for r in rows],
    )
    for p in result.get("published_trims", []):
        print(f"published: stable α {p['alpha_deg']:g}° ({p['source']})")
    if "plot" in result:
        print(f"plot: {result['plot']}")
    return 0


def _clean(v: float) -> float:
    """Round-off (|v| ≤ 1e-12: C_L at α = 0 of a symmetric body) as 0."""
    return 0.0 if abs(v) <= COEFFICIENT_NOISE else v


def _cmd_trimdb(args: argparse.Namespace) -> int:
    import numpy as np

    from reentry.aero.database import AeroDatabase
    from reentry.aero.trim import database_equilibria, iso_trim_family

    db = AeroDatabase.load(args.database)
    names = db.control_names
    fixed = {k: float(v) for k, v in parse_overrides(args.overrides).items()}
    unknown = [k for k in fixed if k not in names]
    if unknown:
        raise UserError(
            f"--set {unknown[0]}: not a control axis of the database ({', '.join(names) or 'none'})"
        )
    pair = [c.strip() for c in args.controls.split(",")] if args.controls else []
    if pair and (len(pair) != 2 or any(c not in names for c in pair)):
        raise UserError(f"--controls {args.controls!r}: expected two of the database's controls {names}")
    missing = [k for k in names if k not in fixed and k not in pair]
    controls = {**{k: float(db.dataset[k].values[len(db.dataset[k]) // 2]) for k in missing}, **fixed}
    result: dict = {"mach": args.mach, "xcg_m": args.xcg_m, "controls": controls}
    eq = database_equilibria(
        db, args.mach, args.xcg_m, {**controls, **{c: controls.get(c, 0.0) for c in pair}}
    )
    result["equilibria"] = [{"alpha_deg": float(np.degrees(e.alpha)), "stable": e.stable} for e in eq]
    if args.xcg_range:
        xs = parse_values(args.xcg_range, "--xcg-range")
        base = {**controls, **{c: controls.get(c, 0.0) for c in pair}}
        sweep = [
            [float(np.degrees(e.alpha)) for e in database_equilibria(db, args.mach, x, base) if e.stable]
            for x in xs
        ]
        result["stable_alpha_vs_xcg"] = [
            {"xcg_m": x, "stable_alpha_deg": a} for x, a in zip(xs, sweep, strict=True)
        ]
    fams = []
    if pair:
        for a in parse_values(args.alpha_trim, "--alpha-trim"):
            fam = iso_trim_family(db, args.mach, np.radians(a), args.xcg_m, pair[0], pair[1])
            fams.append(fam)
        result["iso_trim"] = [
            {
                "alpha_deg": float(np.degrees(f.alpha)),
                pair[0]: f.first_values.tolist(),
                pair[1]: [None if not np.isfinite(v) else float(v) for v in f.second_values],
                "CL_min_max": list(f.modulation()[:2]),
                "CD_min_max": list(f.modulation()[2:]),
            }
            for f in fams
        ]
    if args.plot_dir is not None:
        from reentry.report.aero_plot import plot_stable_alpha_vs_xcg, plot_trim_families

        args.plot_dir.mkdir(parents=True, exist_ok=True)
        files = []
        if "stable_alpha_vs_xcg" in result:
            from reentry.report.seeds import starship_trims

            base = {**controls, **{c: controls.get(c, 0.0) for c in pair}}
            published = starship_trims(db.attrs.get("vehicle_family"), base, args.mach)
            result["published_trims"] = [
                {"xcg_m": p.x_cg_m, "alpha_deg": p.alpha_deg, "source": p.source} for p in published
            ]
            setting = ", ".join(f"{k} {v:g}" for k, v in base.items())
            files.append(
                str(
                    plot_stable_alpha_vs_xcg(
                        [r["xcg_m"] for r in result["stable_alpha_vs_xcg"]],
                        [r["stable_alpha_deg"] for r in result["stable_alpha_vs_xcg"]],
                        args.plot_dir / "stable_alpha_vs_xcg.png",
                        f"stable trim α at Mach {args.mach:g}" + (f" ({setting})" if setting else ""),
                        published,
                    )
                )
            )
        if fams:
            files.append(str(plot_trim_families(fams, args.plot_dir / "iso_trim.png")))
        result["plots"] = files
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    _print_trimdb(result, pair)
    return 0


def _print_trimdb(result: dict, pair: list[str]) -> None:
    """trimdb's result as tables: the controls, the equilibria, the stable α sweep, the families."""
    print_pairs(f"Mach {result['mach']:g}, x_cg = {result['xcg_m']:g} m: controls", result["controls"])
    print_table(
        "pitch equilibria",
        ["α [°]", "stable"],
        [[number(e["alpha_deg"]), number(e["stable"])] for e in result["equilibria"]],
    )
    if "stable_alpha_vs_xcg" in result:
        rows = [[number(r["xcg_m"]), number(r["stable_alpha_deg"])] for r in result["stable_alpha_vs_xcg"]]
        print_table("stable α against centre of mass", ["x_cg [m]", "stable α [°]"], rows)
    for f in result.get("iso_trim", []):
        rows = [[number(a), number(b)] for a, b in zip(f[pair[0]], f[pair[1]], strict=True)]
        title = (
            f"iso-trim α = {f['alpha_deg']:g}°: C_L {number(f['CL_min_max'])}, C_D {number(f['CD_min_max'])}"
        )
        print_table(title, [label(pair[0]), label(pair[1])], rows)
    for p in result.get("published_trims", []):
        print(f"published: stable α {p['alpha_deg']:g}° at x_cg = {p['xcg_m']:g} m ({p['source']})")
    for p in result.get("plots", []):
        print(f"plot: {p}")
