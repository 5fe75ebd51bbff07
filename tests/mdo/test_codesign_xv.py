"""Seed 001's simultaneous vehicle-and-trajectory design (reentry.mdo.collocation.xv): the pieces the NLP
is built from, checked against the numeric models they stand for."""

import math
from dataclasses import replace
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from reentry.errors import InputError
from reentry.mdo.collocation import xv, xv_solve
from reentry.mdo.surrogates import latin_hypercube

STUDY_FILE = Path(__file__).resolve().parents[2] / "examples" / "studies" / "hypersonic_xv.toml"

#: 001 Tables 3-4: (total intake area [m²], engines, PCTJ mass [kg])
TSUCHIYA_ENGINES = [(0.393, 2, 1751.0), (0.528, 4, 2647.0), (0.475, 2, 2010.0), (0.609, 4, 2926.0)]


@pytest.mark.parametrize(("area", "engines", "paper"), TSUCHIYA_ENGINES)
def test_engine_mass_relation_reproduces_001s_four_rows(area, engines, paper):
    assert xv.engine_mass(area, engines) == pytest.approx(paper, rel=0.015)


@pytest.fixture(scope="module")
def geometry():
    shapes = latin_hypercube(20, xv.SAMPLE_LOWER, xv.SAMPLE_UPPER, seed=1)
    fixed = {"engine_intake_area_m2": 0.393 * (10 / 11.97) ** 2 / 2}  # the study's engines (codesign._fixed)
    return xv.GeometryModel.fit(shapes, xv.geometry_samples(shapes, 2, fixed))


class _Models:
    def __init__(self, geometry):
        self.geometry = geometry


def _table3(**over):
    return {**xv.TABLE3_TWO_ENGINE, "max_load_factor": 4.0, **over}


def test_mass_rows_in_the_nlp_equal_the_numbers(geometry):
    """The rows written with CasADi symbols evaluate to the numeric rows (one source: mass.hasa)."""
    study, models = xv.XVStudy(), _Models(geometry)
    p0 = _table3()
    sym = {k: ca.SX.sym(k) for k in p0}
    rows, xs = xv.masses(study, models, sym, ca)
    f = ca.Function("m", list(sym.values()), [ca.vertcat(*rows.values(), *xs.values())])
    got = np.asarray(f(*p0.values())).ravel()
    num, xnum = xv.masses(study, models, p0, np)
    assert got == pytest.approx(np.array([*num.values(), *xnum.values()], float), rel=1e-12)


def test_mass_rows_match_the_numeric_model_on_the_vehicles_mesh(geometry):
    """The geometry surfaces stand for the family's mesh: the NLP's rows of 001 Table 3's two-engine
    vehicle within 3 % of reentry.mass.hypersonic on its own mesh (the mesh model places the engines and
    thrust structure by the mesh's engine boxes; rows compared by mass)."""
    from reentry.cases.codesign import mesh_masses

    study, models = xv.XVStudy(), _Models(geometry)
    p = _table3()
    nlp, _ = xv.masses(study, models, p, np)
    mesh = mesh_masses(study, p)
    for name in (
        "fuselage",
        "wing",
        "vertical tail",
        "thrust structure",
        "tank",
        "thermal protection system",
    ):
        assert nlp[name] == pytest.approx(mesh[name], rel=0.03), name
    assert sum(nlp.values()) == pytest.approx(sum(mesh.values()), rel=0.01)


def test_geometry_surfaces_scale_by_similarity(geometry):
    shape = [1.6, 0.35, 3.0, 2.7, 52.0]
    a, b = geometry.values(shape, 10.0), geometry.values(shape, 13.0)
    assert b["body_area"] == pytest.approx(a["body_area"] * 1.69, rel=1e-12)
    assert b["fuselage_volume"] == pytest.approx(a["fuselage_volume"] * 1.3**3, rel=1e-12)
    assert b["x_wing"] == pytest.approx(a["x_wing"] * 1.3, rel=1e-12)


def test_study_refuses_a_case_it_does_not_know():
    from reentry.errors import InputError

    with pytest.raises(InputError, match="case"):
        xv.XVStudy(case=3)
    assert xv.XVStudy(case=1).heading_change == pytest.approx(2 * math.pi)
    assert xv.XVStudy(case=2).heading_change == pytest.approx(math.pi)


def _numeric(ode, x, u, p):
    """The phase ode (written for CasADi symbols) evaluated at numbers: derivatives and outputs."""
    sx = {k: ca.SX.sym(k) for k in (*x, *u, *p)}
    deriv, out = ode({k: sx[k] for k in x}, {k: sx[k] for k in u}, {k: sx[k] for k in p})
    f = ca.Function("f", list(sx.values()), [ca.vertcat(*deriv), ca.vertcat(*out.values())])
    d, o = f(*[{**x, **u, **p}[k] for k in sx])
    return np.asarray(d).ravel(), dict(zip(out, np.asarray(o).ravel(), strict=True))


def test_the_fit_keeps_every_analysed_point_interpolated_or_smoothed_by_leave_one_out(models, samples):
    """fit_surfaces (FIT_VERSION 3) fits each sampled vehicle's analysed forces at every Mach and (α, δ_e)
    point, α = 8° below Mach 1.1 included: above Mach 1.1 (the inclination methods) every surface
    interpolates them; up to it (the panel method's scattered forces) a surface interpolates where
    leave-one-out chose λ = 0, and where it chose a ridge its leave-one-out error is below the
    interpolating fit's on the same ε grid. Until version 2 the α = 8° points were replaced by the
    extension of the 0° and 4° points (drag parabolic through them), which misses these samples' analysed
    α = 8° drag at Mach 0.3 by more than 10 % (18 % here; the ridge-fitted surface 9 %): the second half."""
    from reentry.mdo.surrogates import fit_surface
    from reentry.mdo.xv_aero import XV_ENGINE_DEPTH, XV_INPUTS, xv_engine_depth, xv_screen

    forces, _ = xv_screen(dict(samples.forces))
    s = np.column_stack([samples.shapes, xv_engine_depth(samples.shapes[:, 1], samples.shapes[:, 2])])
    smoothed = 0
    for i, key in enumerate(("L/q", "D/q", "M/q")):
        for k, mach in enumerate(samples.mach):
            for j in range(4):
                ok = np.isfinite(forces[key][:, k, j])
                surface = models.aero.surfaces[i][k][j]
                if surface.smoothing == 0.0:
                    assert surface(s[ok]) == pytest.approx(
                        forces[key][ok, k, j], rel=1e-6, abs=1e-6 * np.ptp(forces[key])
                    )
                    continue
                assert mach <= xv.SMOOTHED_UP_TO_MACH
                smoothed += 1
                interpolating = fit_surface(
                    s[ok], forces[key][ok, k, j], surface.lower, surface.upper, (*XV_INPUTS, XV_ENGINE_DEPTH),
                    anisotropic=False,
                )  # fmt: skip
                assert surface.loo_error < interpolating.loo_error
    assert 0 < smoothed < 48  # of the 48 surfaces up to Mach 1.1
    d = forces["D/q"][:, 0]  # Mach 0.3
    extended = d[:, 0] + 4.0 * (d[:, 1] - d[:, 0])
    ok = np.isfinite(d[:, 2])
    fitted = models.aero.surfaces[1][0][2](s[ok])
    miss = np.max(np.abs(extended[ok] / d[ok, 2] - 1.0))
    assert miss > 0.1
    assert np.max(np.abs(fitted / d[ok, 2] - 1.0)) < miss


def test_the_phase_dynamics_are_the_simulators_equations(models):
    """The XV phase's derivatives are the 3DoF equations the simulator integrates (Dynamics with
    xp=casadi), fed the surfaces' forces and the propulsion table's thrust and fuel flow."""
    from reentry.planet import EARTH
    from reentry.trajectory.dynamics import SphericalRotating
    from reentry.trajectory.eom import STATE_NAMES, Forces

    study = xv.XVStudy()
    dyn = SphericalRotating.of(EARTH, "point_mass", rotation=True)
    ode = xv.xv_ode(study, models, dyn)
    p = _table3()
    y = np.array([EARTH.radius + 12e3, 0.01, 0.02, 600.0, 0.05, 1.7, 3500.0])
    u = {"alpha": np.radians(4.0), "bank": 0.3, "throttle": 0.8, "elevon": np.radians(-3.0)}
    deriv, out = _numeric(ode, dict(zip(STATE_NAMES, y, strict=True)), u, p)
    rho = float(models.atmosphere.density(12e3))
    mach = 600.0 / float(models.atmosphere.speed_of_sound(12e3))
    lq, dq, _ = models.aero.forces(xv.geometry_of(p), mach, u["alpha"], u["elevon"], np)
    q = 0.5 * rho * 600.0**2
    f_a, isp = models.propulsion.numpy(mach, 12e3)
    thrust = 0.8 * float(f_a) * p["intake_area"]
    forces = Forces(
        q * float(lq) / y[6], q * float(dq) / y[6], 0.0, thrust / y[6], thrust / (9.80665 * float(isp))
    )
    ref = dyn.derivatives(y, forces, u["alpha"], u["bank"], np)
    assert np.array([float(d) for d in deriv]) == pytest.approx(np.array(ref, float), rel=1e-9, abs=1e-12)
    assert float(out["dynamic_pressure"]) == pytest.approx(q, rel=1e-12)
    assert float(out["thrust"]) == pytest.approx(thrust, rel=1e-9)


def test_pitching_moment_about_the_cg_and_its_slope(models):
    """C_m about the c.g. moves by N Δx from the surfaces' moment point (0.6 l_f), and the stability
    output is its α derivative (checked by central differences) at every Mach number by default."""
    from reentry.planet import EARTH
    from reentry.trajectory.dynamics import SphericalRotating
    from reentry.trajectory.eom import STATE_NAMES

    study = xv.XVStudy()
    ode = xv.xv_ode(study, models, SphericalRotating.of(EARTH, "point_mass", rotation=True))
    p = _table3()
    y = dict(zip(STATE_NAMES, [EARTH.radius + 24e3, 0.0, 0.0, 1480.0, 0.0, 1.6, 3400.0], strict=True))

    def moment(alpha):
        u = {"alpha": alpha, "bank": 0.0, "throttle": 1.0, "elevon": 0.02}
        return _numeric(ode, y, u, p)[1]

    a, h = np.radians(5.0), 1e-5
    out = moment(a)
    slope = (float(moment(a + h)["pitching_moment"]) - float(moment(a - h)["pitching_moment"])) / (2 * h)
    assert float(out["mach"]) > 4.5
    assert float(out["stability"]) == pytest.approx(slope, rel=1e-5)
    masses, xs = xv.masses(study, models, p, np)
    dry = sum(masses[n] * xs[n] for n in masses if n != "propellant")
    x_cg = (dry + (3400.0 - (p["gross_mass"] - p["propellant_mass"])) * xs["propellant"]) / 3400.0
    lq, dq, mq = models.aero.forces(xv.geometry_of(p), float(out["mach"]), a, 0.02, np)
    normal = float(lq) * np.cos(a) + float(dq) * np.sin(a)
    expected = (float(mq) + (x_cg - 0.6 * p["length"]) * normal) / p["length"] ** 3
    assert float(out["pitching_moment"]) == pytest.approx(expected, rel=1e-9)
    # at 250 m/s (Mach 0.8) as well: checked at every Mach number, as 001 does, unless a gate is asked for
    y["speed"] = 250.0
    sub = moment(a)
    slope = (float(moment(a + h)["pitching_moment"]) - float(moment(a - h)["pitching_moment"])) / (2 * h)
    assert float(sub["mach"]) < 0.9 and float(sub["stability"]) == pytest.approx(slope, rel=1e-5)
    gated = xv.xv_ode(
        replace(study, stability_mach=1.2), models, SphericalRotating.of(EARTH, "point_mass", rotation=True)
    )
    u = {"alpha": a, "bank": 0.0, "throttle": 1.0, "elevon": 0.02}
    assert abs(float(_numeric(gated, y, u, p)[1]["stability"])) < 1e-6 * abs(slope)


def test_the_problem_transcribes_with_its_constraints_finite_at_the_guess(models):
    """001's two-phase problem: both phases, the design parameters and the tied surfaces in the NLP, every
    constraint finite at the initial guess; the mass closure holds at Table 3's figures to the rows'
    accuracy (the guess is not closed: 001's rows with this project's relations)."""
    import casadi as ca

    from reentry.mdo.collocation.solve import transcribe
    from reentry.planet import EARTH

    study = xv.XVStudy(intervals=(6, 6))
    problem = xv.xv_problem(study, models, EARTH)
    assert [ph.name for ph in problem.phases] == ["acceleration", "return"]
    names = {c.name for c in problem.constraints}
    assert {"mass_closure", "takeoff_run", "tank_volume", "propellant_margin", "final_mach"} <= names
    tr = transcribe(problem)
    w, g, w0, *_ = tr.nlp.arrays()
    g0 = np.asarray(ca.Function("g", [w], [g])(w0)).ravel()
    assert np.all(np.isfinite(g0)) and g0.size == len(tr.nlp.names)
    surf = [i for i, n in enumerate(tr.nlp.names) if n.startswith("constraint.surfaces")]
    assert len(surf) == 12 * len(models.aero.mach) + len(xv.GEOMETRY_OUTPUTS)
    assert np.max(np.abs(g0[surf])) < 1e-7  # the auxiliary parameters start tied to the surfaces
    held = xv.xv_problem(study, models, EARTH, fixed_vehicle=True)
    fixed = {q.name for q in held.parameters if q.bounds[0] == q.bounds[1]}
    assert fixed == {"length", *xv.SHAPE_PARAMETERS}
    assert "tank_volume" not in {c.name for c in held.constraints}


def test_the_approach_floor_bounds_the_return_and_its_gate(models):
    """``approach_floor``: the return phase flies no lower than the floor and ends in the gate between it
    and the approach's top; the acceleration still starts on the ground; a floor at or above the top is
    refused."""
    from reentry.planet import EARTH

    study = xv.XVStudy(intervals=(6, 6), approach_floor=300.0)
    acc, ret = xv.xv_problem(study, models, EARTH).phases
    r0 = EARTH.radius
    assert ret.state_bounds["radius"][0] == pytest.approx(r0 + 300.0)
    assert ret.final["radius"] == pytest.approx((r0 + 300.0, r0 + study.approach[0]))
    assert acc.state_bounds["radius"][0] == pytest.approx(r0) and acc.initial["radius"] == pytest.approx(r0)
    with pytest.raises(InputError, match="approach_floor"):
        xv.XVStudy(approach_floor=study.approach[0])


def test_solve_steps_cap_the_acceleration_on_the_coarse_mesh_only():
    """The coarse steps hold the acceleration below ``coarse_duration_max`` (a coarse mesh steps over the
    transonic thrust deficit in a long phase); the last step is the study itself, its duration free;
    trim and stability come after the free design; the held airframe only when asked."""
    study = xv.XVStudy(intervals=(80, 80))
    steps = xv_solve.solve_steps(study)
    names = [n for n, _, _ in steps]
    assert names == ["design", "design, tank", "design, trimmed", "design, full mesh"]
    for _, st, held in steps[:-1]:
        assert st.intervals == (40, 40) and not held
        assert st.acceleration_duration == (60.0, study.coarse_duration_max)
    assert not steps[0][1].trim and not steps[0][1].tank and steps[1][1].tank
    assert steps[2][1].trim and steps[2][1].stability
    assert steps[-1][1] is study and steps[-1][1].acceleration_duration == (60.0, 3000.0)
    held = xv_solve.solve_steps(replace(study, trim=False, stability=False, tank=False), hold_first=True)
    expected = [("held airframe", True), ("design", False), ("design, full mesh", False)]
    assert [(n, h) for n, _, h in held] == expected
    # a study on the coarse mesh with its duration already within the cap has nothing left to refine
    small = replace(study, intervals=(40, 40), trim=False, stability=False, tank=False,
                    acceleration_duration=(60.0, 1000.0))  # fmt: skip
    assert [n for n, _, _ in xv_solve.solve_steps(small)] == ["design"]


def test_trimmed_and_fine_steps_are_not_expanded():
    """The expanded SX Hessian of 001's NLP outgrew the machine's memory with trim at 40 intervals and
    without at 120 (measured: 10.8 GB, > 15 GB): those steps keep the mapped form."""
    study = xv.XVStudy(intervals=(40, 40), trim=False, stability=False)
    assert xv_solve.expanded(study)
    assert not xv_solve.expanded(replace(study, trim=True))
    assert not xv_solve.expanded(replace(study, stability=True))
    assert not xv_solve.expanded(replace(study, intervals=(xv_solve.EXPANDED_INTERVALS + 1,) * 2))


def test_the_case_files_engine_station_puts_table_3s_cg_at_57_percent(models):
    """001 §III: the pitching moment is taken "about the c.g. of the vehicle (57% of the fuselage
    length)" of Table 3's two-engine optimum. The [codesign] default engine station (0.42 l_f) puts the
    study's mass model's c.g. there for Table 3's geometry and masses (the propellant aboard); the
    family's default 0.3 puts it near 50 %, where no elevon within 001's ±10° trims the supersonic
    flight (measured on the study's surfaces)."""
    from reentry.config.trajopt_spec import CodesignSpec

    station = CodesignSpec().engine_station
    p = {**xv.TABLE3_TWO_ENGINE, "max_load_factor": 3.0, "max_thrust": 45e3}

    def cg(s):
        m, x = xv.masses(xv.XVStudy(fixed={"engine_station": s}), models, p, np)
        return sum(float(m[k]) * float(x[k]) for k in m) / sum(float(v) for v in m.values()) / p["length"]

    assert cg(station) == pytest.approx(0.57, abs=0.005)
    assert cg(0.3) < 0.52
    m, _ = xv.masses(xv.XVStudy(fixed={"engine_station": station}), models, p, np)
    assert sum(float(v) for v in m.values()) == pytest.approx(3744.0, rel=0.01)  # Table 3's gross mass


def test_the_fuselage_depth_ratio_reaches_the_mass_model_and_the_sampled_hulls(models):
    """``[codesign] fuselage_depth_ratio`` (2.9: the depth 001's tank rule implies) is the family's
    parameter in the sampled vehicles and HASA's equivalent diameter D_be = √(4 w_f depth / π) in the
    mass model (at the same wetted area the body mass changes only through D_be, by the ratio that
    hasa.body_mass itself gives), and the sampled hulls are deeper: they hold 2.5-2.9 times the volume."""
    from reentry.config.trajopt_spec import CodesignSpec
    from reentry.mass import hasa

    p = {**xv.TABLE3_TWO_ENGINE, "max_load_factor": 3.0, "max_thrust": 45e3}
    flat, _ = xv.masses(xv.XVStudy(fixed={"fuselage_depth_ratio": 1.0}), models, p, np)
    deep, _ = xv.masses(xv.XVStudy(fixed={"fuselage_depth_ratio": 2.9}), models, p, np)
    lf, k = p["length"], p["length"] / 10.0
    d_be = math.sqrt(4.0 * p["width"] * p["height"] * k * k / math.pi)
    area = 30.0
    expected = hasa.body_mass(lf, d_be * math.sqrt(2.9), area, 4.5, 5e4) / hasa.body_mass(
        lf, d_be, area, 4.5, 5e4
    )
    assert float(deep["fuselage"]) / float(flat["fuselage"]) == pytest.approx(expected, rel=1e-9)
    assert expected < 0.99  # a deeper D_be at the same wetted area is lighter: the check can fail
    others = [k for k in flat if k != "fuselage"]
    assert [float(flat[k]) for k in others] == [float(deep[k]) for k in others]

    shapes = latin_hypercube(2, xv.SAMPLE_LOWER, xv.SAMPLE_UPPER, seed=2)
    fixed = {"engine_intake_area_m2": 0.393 * (10 / 11.97) ** 2 / 2}
    vol = xv.GEOMETRY_OUTPUTS.index("fuselage_volume")
    v1 = xv.geometry_samples(shapes, 2, fixed)[:, vol]
    v29 = xv.geometry_samples(shapes, 2, {**fixed, "fuselage_depth_ratio": 2.9})[:, vol]
    assert np.all((v29 / v1 > 2.5) & (v29 / v1 < 2.9))  # 2.62-2.68 measured: the ramp and nose take a share
    with pytest.raises(ValueError, match="fuselage_depth_ratio"):
        CodesignSpec(fuselage_depth_ratio=0.5)


def test_the_wing_station_and_taper_reach_the_sampled_vehicles_and_the_mass_model(models):
    """``[codesign] wing_station`` and ``wing_taper`` (the family's, not given by 001) reach the sampled
    vehicles (x_wing moves by the root's shift) and the mass model (HASA's wing relation takes the taper;
    the area grows as b (c_r + c_t)); every fixed family parameter is in the surfaces file's key."""
    from reentry.cases.codesign import FAMILY_FIXED, _surfaces_key, study_of
    from reentry.config import load_case
    from reentry.config.trajopt_spec import CodesignSpec

    p = {**xv.TABLE3_TWO_ENGINE, "max_load_factor": 3.0, "max_thrust": 45e3}
    slim, _ = xv.masses(xv.XVStudy(fixed={"wing_taper": 0.25}), models, p, np)
    full, _ = xv.masses(xv.XVStudy(fixed={"wing_taper": 0.6}), models, p, np)
    assert float(full["wing"]) > 1.1 * float(slim["wing"])  # 1.6 / 1.25 of the area
    assert float(full["fuselage"]) == float(slim["fuselage"])

    shapes = latin_hypercube(2, xv.SAMPLE_LOWER, xv.SAMPLE_UPPER, seed=2)
    fixed = {"engine_intake_area_m2": 0.393 * (10 / 11.97) ** 2 / 2}
    x_wing = xv.GEOMETRY_OUTPUTS.index("x_wing")
    aft = xv.geometry_samples(shapes, 2, {**fixed, "wing_station": 0.6})[:, x_wing]
    ahead = xv.geometry_samples(shapes, 2, {**fixed, "wing_station": 0.56})[:, x_wing]
    assert np.all(np.abs(aft - ahead - 0.4) < 0.01)  # the root's 0.04 l_f at 10 m (measured 0.401)
    other = {"engine_station": 0.5, "fuselage_depth_ratio": 2.0, "wing_station": 0.5, "wing_taper": 0.5}
    assert set(other) == set(FAMILY_FIXED)  # each of the fixed family parameters changes the key
    base = _surfaces_key(CodesignSpec())
    assert all(_surfaces_key(CodesignSpec(**{k: v})) != base for k, v in other.items())
    case = load_case(STUDY_FILE)
    assert study_of(case).fixed["wing_taper"] == case.codesign.wing_taper
    for name, bad in (("wing_station", 0.3), ("wing_taper", 0.9)):
        with pytest.raises(ValueError, match=name):
            CodesignSpec(**{name: bad})


class _Solver:
    """Stands in for IPOPT in the tests of :func:`xv_solve.solve_xv`'s steps (their NLPs take minutes):
    each call returns a converged result whose gross mass numbers the call and whose propellant fills
    ``fill`` of the fuselage, or fails / is killed at the call named. ``calls``: the studies solved,
    ``starts``: the gross mass each started from."""

    def __init__(self, fail_at=None, kill_at=None, fill=0.5):
        self.calls, self.starts, self.fail_at, self.kill_at, self.fill = [], [], fail_at, kill_at, fill

    def __call__(self, problem, options):
        from reentry.mass.hypersonic import LH2_DENSITY
        from reentry.mdo.collocation.result import CollocationResult, NLPSize, PhaseSolution

        study, start = problem
        self.calls.append(study)
        self.starts.append(start.get("gross_mass"))
        n = len(self.calls)
        if n == self.kill_at:
            raise KeyboardInterrupt
        t = np.linspace(0.0, 100.0, 3)
        states = {k: np.full(3, float(n)) for k in ("radius", "speed", "mass")}
        phase = PhaseSolution("acceleration", t, states, {"alpha": np.zeros(3)}, {})
        p = {
            "gross_mass": float(n),
            "propellant_mass": 2.0 * self.fill * LH2_DENSITY,
            "geo_fuselage_volume": 2.0,
        }
        ok = n != self.fail_at
        return CollocationResult(ok, "s", "m", 10 * n, float(n), (phase, phase), p, (), NLPSize(1, 1, 1, 1),
                                 0.0, options.method)  # fmt: skip


def _record_run(monkeypatch, tmp_path, solver, study, options=None, key="k", guess=None):
    monkeypatch.setattr(xv_solve, "solve", solver)
    monkeypatch.setattr(xv_solve, "xv_problem", lambda st, models, planet, start, *a, **k: (st, start))
    record = xv_solve.StepRecord(tmp_path / "steps", key)
    opts = options or xv_solve.SolverOptions()
    return xv_solve.solve_xv(study, None, None, opts, guess=guess, record=record, initial="analytic")


def test_a_killed_codesign_resumes_after_its_last_finished_step(monkeypatch, tmp_path):
    """Each converged step is kept as it finishes; a run killed in its second step solves only the
    steps after the first when run again, from the first's recorded optimum; a step that failed is not
    kept."""
    study = xv.XVStudy(intervals=(80, 80), trim=False, stability=False)  # design, tank, full mesh
    killed = _Solver(kill_at=2)
    with pytest.raises(KeyboardInterrupt):
        _record_run(monkeypatch, tmp_path, killed, study)
    assert sorted(p.name for p in (tmp_path / "steps").iterdir()) == ["step_0.pkl"]
    again = _Solver(fail_at=1)
    result, log, converged = _record_run(monkeypatch, tmp_path, again, study)
    assert [st.tank for st in again.calls] == [True]  # the design step was read back, not solved
    assert log == [("design", True, 10), ("design, tank", False, 10)]
    assert converged.parameters["gross_mass"] == 1.0 and not result.success
    third = _Solver()
    result, log, _ = _record_run(monkeypatch, tmp_path, third, study)
    assert [st.intervals for st in third.calls] == [(40, 40), (80, 80)]  # the failed step is solved again
    assert [ok for _, ok, _ in log] == [True, True, True] and result.parameters["gross_mass"] == 2.0
    fourth = _Solver()
    _record_run(monkeypatch, tmp_path, fourth, study)
    assert fourth.calls == []


@pytest.mark.parametrize(
    "change",
    ["options", "key", "start", "first step's study", "corrupt file"],
)
def test_a_recorded_step_is_solved_again_when_what_it_came_from_changed(monkeypatch, tmp_path, change):
    """A step is read back only if it, everything before it, the solver options, the record's key (the
    surfaces' samples) and the start are those of the run; a change to the first step's study solves the
    later steps again too (their start changed); a file that cannot be read is solved again."""
    study = xv.XVStudy(intervals=(80, 80), trim=False, stability=False)
    _record_run(monkeypatch, tmp_path, _Solver(), study)
    kw = {}
    if change == "options":
        kw["options"] = xv_solve.SolverOptions(tolerance=1e-6)
    elif change == "key":
        kw["key"] = "other samples"
    elif change == "start":
        kw["guess"] = {**xv.TABLE3_TWO_ENGINE, "gross_mass": 4000.0}
    elif change == "first step's study":
        study = replace(study, coarse_duration_max=1100.0)
    else:
        (tmp_path / "steps" / "step_0.pkl").write_bytes(b"not a pickle")
    again = _Solver()
    _record_run(monkeypatch, tmp_path, again, study, **kw)
    assert len(again.calls) == (1 if change == "corrupt file" else 3)
    unchanged = _Solver()
    _record_run(monkeypatch, tmp_path, unchanged, study, **kw)
    assert unchanged.calls == []


def test_the_tank_step_is_reached_by_continuation_on_the_share(monkeypatch, tmp_path):
    """A design whose propellant fills 3.0 of its fuselage (001's flat hull, measured) reaches the 50 %
    tank by shares at most 1.6 apart, each step from the last one's optimum; one within 1.6 of the
    target goes straight to it."""
    from reentry.mass.hypersonic import LH2_DENSITY

    assert xv_solve.tank_shares(0.8, 0.5) == []
    assert xv_solve.tank_shares(0.81, 0.5) == [pytest.approx(0.5 * 1.62**0.5)]
    filled = {"propellant_mass": 6.0 * LH2_DENSITY, "geo_fuselage_volume": 2.0}
    assert xv_solve.filled_share(None, filled) == pytest.approx(3.0)
    study = xv.XVStudy(intervals=(80, 80), trim=False, stability=False)
    solver = _Solver(fill=3.0)
    _, log, _ = _record_run(monkeypatch, tmp_path, solver, study)
    shares = [st.tank_share for st in solver.calls if st.tank]
    assert shares[-2:] == [0.5, 0.5] and len(shares) == 5  # 3 → 0.5 in four ratios of 1.57, then the mesh
    full = np.array([3.0, *shares[:4]])
    ratios = full[:-1] / full[1:]
    assert np.all(ratios <= 1.6) and ratios == pytest.approx(np.full(4, 6.0**0.25))
    assert [n for n, _, _ in log][1:4] == [f"design, tank share {v:.3g}" for v in shares[:3]]
    assert solver.starts[1:] == [1.0, 2.0, 3.0, 4.0, 5.0]  # each from the step before


class _Refiner:
    """Stands in for :func:`refine.refine` with the stand-in solver: records the problem and first
    solution it was given and returns a 'refined' result (gross mass + 0.5), its passes, or a failed one."""

    def __init__(self, fail=False):
        self.calls, self.fail = [], fail

    def __call__(self, problem, options, tolerance, passes, max_intervals, first):
        from dataclasses import replace as _replace

        from reentry.mdo.collocation.refine import Refinement

        self.calls.append((problem[0], options, tolerance, passes, max_intervals, first))
        p = {**first.parameters, "gross_mass": first.parameters["gross_mass"] + 0.5}
        result = _replace(first, success=not self.fail, parameters=p)
        steps = (((80, 80), 3e-4), ((120, 97), 2e-5))
        return Refinement(result, {}, steps, tolerance)


def test_the_last_step_is_refined_from_its_solution_and_recorded_with_its_passes(monkeypatch, tmp_path):
    """``refinement``: only the last step (the study's mesh) is refined, from its own solution, with the
    dynamics mapped (the refined mesh may pass 48 intervals); the refined result is the run's, the log
    names each refinement solve, and a resumed run reads the refined step back without solving."""
    study = xv.XVStudy(intervals=(80, 80), trim=False, stability=False)
    refiner = _Refiner()
    monkeypatch.setattr(xv_solve, "refine", refiner)
    refining = xv_solve.Refining(1e-5, 3, 120)
    monkeypatch.setattr(xv_solve, "solve", solver := _Solver())
    monkeypatch.setattr(xv_solve, "xv_problem", lambda st, models, planet, start, *a, **k: (st, start))
    record = xv_solve.StepRecord(tmp_path / "steps", "k")
    result, log, _ = xv_solve.solve_xv(
        study, None, None, None, record=record, refinement=refining, initial="analytic"
    )
    assert len(refiner.calls) == 1
    st, opts, tol, passes, cap, first = refiner.calls[0]
    assert st.intervals == (80, 80) and (tol, passes, cap) == (1e-5, 3, 120) and not opts.expand
    assert first.parameters["gross_mass"] == len(solver.calls)  # the last step's own solution
    assert result.parameters["gross_mass"] == len(solver.calls) + 0.5
    assert log[-1][0] == (
        "design, full mesh, refined: (80, 80) intervals, largest error 3.0e-04; "
        "(120, 97) intervals, largest error 2.0e-05"
    )
    again, refiner2 = _Solver(), _Refiner()
    monkeypatch.setattr(xv_solve, "solve", again)
    monkeypatch.setattr(xv_solve, "refine", refiner2)
    result2, log2, _ = xv_solve.solve_xv(
        study, None, None, None, record=record, refinement=refining, initial="analytic"
    )
    assert again.calls == [] and refiner2.calls == []
    assert result2.parameters == result.parameters and log2[-1][0] == log[-1][0]
    # another tolerance is another step: solved and refined again, the steps before it read back
    xv_solve.solve_xv(
        study, None, None, None, record=record, refinement=xv_solve.Refining(1e-6), initial="analytic"
    )
    assert len(again.calls) == 1 and len(refiner2.calls) == 1


def test_a_failed_refinement_keeps_the_unrefined_step_as_the_last_converged(monkeypatch, tmp_path):
    study = xv.XVStudy(intervals=(80, 80), trim=False, stability=False)
    monkeypatch.setattr(xv_solve, "refine", _Refiner(fail=True))
    monkeypatch.setattr(xv_solve, "solve", solver := _Solver())
    monkeypatch.setattr(xv_solve, "xv_problem", lambda st, models, planet, start, *a, **k: (st, start))
    result, log, converged = xv_solve.solve_xv(
        study, None, None, None, refinement=xv_solve.Refining(1e-5), initial="analytic"
    )
    assert not result.success and not log[-1][1]
    assert converged.success and converged.parameters["gross_mass"] == len(solver.calls)


def test_the_reintegrated_engines_are_the_nlps_to_1e_4():
    """The re-integration flies the NLP's propulsion B-splines as a bilinear table (the simulator's
    Propulsion): at the default 0.01 Mach x 50 m grid within 1e-4 of the NLP's thrust and 1e-5 of its
    I_sp over the flight envelope. The former 0.05 x 250 m grid was 8.8e-4 off in thrust, and the powered
    acceleration of 001's refined design step re-integrated 0.75 % of its path off with it (0.068 % with
    this grid; cases/codesign.reintegration_engines)."""
    from types import SimpleNamespace

    from reentry.cases.codesign import reintegration_engines
    from reentry.mdo.collocation.propulsion import SmoothPropulsion
    from reentry.trajectory.propulsion import precooled_turbojet

    models = SimpleNamespace(propulsion=SmoothPropulsion.of(precooled_turbojet()))
    rng = np.random.default_rng(0)
    mach, alt = rng.uniform(0.3, 5.0, 2000), rng.uniform(0.0, 30e3, 2000)
    fa, isp = models.propulsion.numpy(mach, alt)
    thrust, isp_table = reintegration_engines(models, 0.4)(mach, alt)
    assert np.max(np.abs(thrust / (0.4 * fa) - 1.0)) < 1e-4
    assert np.max(np.abs(isp_table / isp - 1.0)) < 1e-5
    coarse, _ = reintegration_engines(models, 0.4, grid=(121, 161))(mach, alt)
    assert np.max(np.abs(coarse / (0.4 * fa) - 1.0)) > 5e-4


def _tail_lead_gap(chord: float) -> float:
    """The tails' leading edge less the wing root's trailing edge [m] of the family's vehicle at l_f 10 m
    (the family's other parameters: its defaults; the tails' root chord grows with the wing area)."""
    from reentry.geometry.families import vehicle_geometry
    from reentry.geometry.families.hypersonic_xv import HypersonicXVParameters

    mesh, _ = vehicle_geometry("hypersonic_xv", {"fuselage_length_m": 10.0, "wing_root_chord_m": chord})
    tail = mesh.corners[mesh.tag_mask("tail_right", "tail_left")]
    return float(tail[..., 0].min()) - (HypersonicXVParameters().wing_station * 10.0 + chord)


def test_no_sampled_wing_reaches_the_tails():
    """Both surface boxes end their c_w before the wing root's trailing edge reaches the tails' leading
    edge: from there the two cut the same hull stations and the panel method's subsonic forces scatter
    (xv_surfaces.SHAPE_UPPER). The check can fail: at c_w 3.05 m the edges overlap."""
    from reentry.mdo.xv_aero import XV_INPUTS, XV_MODEL_FILE, XVAeroModel

    chord = XV_INPUTS.index("wing_root_chord_m")
    shipped = XVAeroModel.load(XV_MODEL_FILE).bounds()["wing_root_chord_m"][1]
    for upper in (xv.SAMPLE_UPPER[chord], shipped):
        assert _tail_lead_gap(upper) > 0.05
    assert _tail_lead_gap(3.05) < 0.0
