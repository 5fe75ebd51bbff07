"""Issue 15 items 3-5 at the command line: plausible ranges, work and memory estimates refused before
the work starts (and run with ``--force``), results checked before they are printed, outputs checked
writable before computing. Each refusal is one line naming its cause, exit 2."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

from reentry.cli import budget
from reentry.cli.common import UserError
from reentry.cli.main import main
from reentry.cli.results import check_result

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "examples" / "vehicles"
CASES = ROOT / "examples" / "cases"

TABLE_VEHICLE = (
    '[vehicle]\nname = "v"\nfamily = "sphere"\nmass_kg = 2000.0\nreference_area_m2 = 4.0\n'
    'nose_radius_m = 0.5\naero_table_file = "aero.csv"\n'
)
AERO_TABLE = "mach,alpha_deg,CL,CD\n2,0,0,0.1\n2,60,0.8,0.9\n30,0,0,0.1\n30,60,0.7,0.8\n"


def _flight(tmp_path, entry="altitude_m = 100000.0\nspeed_m_s = 7000.0", extra="", table=AERO_TABLE):
    (tmp_path / "aero.csv").write_text(table)
    case = tmp_path / "c.toml"
    case.write_text(
        f'{TABLE_VEHICLE}[mission]\nname = "m"\n[mission.entry]\n{entry}\nflight_path_angle_deg = -3.0\n'
        f"[mission.guidance]\nalpha_deg = 30.0\n[mission.stop]\nmach_min = 3.0\n{extra}"
    )
    return case


def _one_error(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    errors = [line for line in err if line.startswith("reentry: error:")]
    assert len(errors) == 1 and all(e.startswith("reentry: ") for e in err), err
    return errors[0]


# item 3: ranges in the schema
@pytest.mark.parametrize(
    ("edit", "key"),
    [
        ("mass_kg = 1e300", "vehicle.mass_kg"),
        ("mass_kg = 5e-324", "vehicle.mass_kg"),  # the fuzz campaign's hang: a stiff flight
        ('[thermal]\nnose_material = "' + "x" * 5000 + '"', "thermal.nose_material"),
        ("reference_area_m2 = 5e-324", "vehicle.reference_area_m2"),
        ("nose_radius_m = 9.2e18", "vehicle.nose_radius_m"),
    ],
)
def test_implausible_vehicle_values_are_refused_by_check(tmp_path, capsys, edit, key):
    path = tmp_path / "v.toml"
    path.write_text(f'[vehicle]\nname = "v"\nfamily = "sphere"\n{edit}\n')
    assert main(["check", str(path)]) == 2
    assert f"{key}:" in _one_error(capsys)


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ("[thermal]\ntime_step_s = 5e-324", "thermal.time_step_s"),
        ("[mission]\nname='m'\n[mission.entry]\naltitude_m=1e5\nspeed_m_s=5e-324", "mission.entry.speed_m_s"),
        ("[mission]\nname='m'\n[mission.entry]\naltitude_m=1e5\nspeed_m_s=7e3\n"
         "[mission.integration]\nstep_s = 5e-324", "mission.integration.step_s"),
        ("[grid]\nmach = [5.0]\nalpha_deg = {start = 0, stop = 1e300, step = 1}", "grid"),
        ("[grid]\nmach = [5.0]\nalpha_deg = {start = 0, stop = 10, step = 5e-324}", "grid"),
        ("[grid]\nmach = [1e300]\nalpha_deg = [0.0]", "grid"),
    ],
)  # fmt: skip
def test_implausible_steps_and_grid_ranges_are_refused_at_once(tmp_path, capsys, table, key):
    path = tmp_path / "c.toml"
    path.write_text(table + "\n")
    assert main(["check", str(path)]) == 2
    line = _one_error(capsys)
    assert f"{key}" in line and len(line) < 400
    # "at once", checked by what refused it, not by a wall time: a declared bound of the schema, or the
    # axis's size estimate (RangeSpec.values refuses before it builds a value), so no axis was built
    assert "Input should be" in line or "values, more than the 1,000,000 an axis may hold" in line


# item 3: work and memory estimates, --force
def test_a_huge_wedge_mesh_is_refused_with_its_estimate_and_limit(capsys):
    args = ["geometry", str(VEHICLES / "wedge.toml"), "--set", "length_m=1000", "--set", "span_m=1000"]
    assert main([*args, "--json"]) == 2
    line = _one_error(capsys)
    assert "panels" in line and f"{budget.MAX_PANELS:.3g}" in line and "--force" in line


def test_force_runs_a_mesh_over_the_limit(monkeypatch, capsys):
    monkeypatch.setattr(budget, "MAX_PANELS", 10)
    assert main(["geometry", str(VEHICLES / "wedge.toml"), "--json"]) == 2
    assert "limit of 10 panels" in _one_error(capsys)
    assert main(["geometry", str(VEHICLES / "wedge.toml"), "--json", "--force"]) == 0
    assert json.loads(capsys.readouterr().out)["panels"] > 10


def test_an_rk4_flight_of_1e9_steps_is_refused(tmp_path, capsys):
    extra = 'time_max_s = 1e6\n[mission.integration]\nmethod = "RK4"\nstep_s = 1e-3\n'
    case = _flight(tmp_path, extra=extra)
    assert main(["simulate", str(case), "--json"]) == 2
    line = _one_error(capsys)
    assert "1e+09 steps" in line and "limit" in line


def test_force_runs_a_flight_over_the_step_limit(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(budget, "MAX_FLIGHT_STEPS", 10)
    case = _flight(tmp_path)
    assert main(["simulate", str(case), "--json"]) == 2
    assert "steps" in _one_error(capsys)
    assert main(["simulate", str(case), "--json", "--force"]) == 0
    assert json.loads(capsys.readouterr().out)["stop_reason"] == "Mach threshold"


def test_montecarlo_of_1e8_runs_is_refused_at_once(capsys, monkeypatch):
    _no_vehicle_built(monkeypatch)
    assert main(["montecarlo", str(CASES / "entry_000_glider.toml"), "-n", "100000000"]) == 2
    assert "1e+08 runs" in _one_error(capsys)


def test_heating_with_a_fine_conduction_step_is_refused(tmp_path, capsys):
    text = (CASES / "heating_000_glider.toml").read_text().replace("time_step_s = 4.0", "time_step_s = 1e-3")
    case = tmp_path / "h.toml"
    case.write_text(text)
    assert main(["heating", str(case), "--json"]) == 2
    line = _one_error(capsys)
    assert "conduction grid" in line and "limit" in line


def test_force_runs_heating_over_the_limit(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(budget, "MAX_CELL_UPDATES", 1.0)
    text = (
        (CASES / "heating_000_glider.toml")
        .read_text()
        .replace("[mission.stop]", "[mission.stop]\ntime_max_s = 60.0")
    )
    case = tmp_path / "h.toml"
    case.write_text(text)
    assert main(["heating", str(case), "--json"]) == 2
    assert "cell updates" in _one_error(capsys)
    assert main(["heating", str(case), "--json", "--force"]) == 0
    assert math.isfinite(json.loads(capsys.readouterr().out)["peak_stagnation_heat_flux_W_m2"])


def test_an_alpha_range_of_1e9_values_is_refused_before_it_is_made(capsys):
    args = ["aero", str(VEHICLES / "sphere.toml"), "--mach", "5", "--alpha", "0:1e7:1e-2"]
    assert main(args) == 2
    assert "1e+09 values" in _one_error(capsys)


def test_aero_sweep_estimate_and_force(monkeypatch, capsys):
    args = ["aero", str(VEHICLES / "sphere.toml"), "--mach", "5", "--alpha", "0:10:5", "--json"]
    monkeypatch.setattr(budget, "MAX_PANEL_EVALUATIONS", 100.0)
    assert main(args) == 2
    assert "panel evaluations" in _one_error(capsys)
    assert main([*args, "--force"]) == 0
    assert len(json.loads(capsys.readouterr().out)) == 3


# item 4: results checked before they are printed
def test_an_atmosphere_table_below_the_entry_is_refused_naming_both_altitudes(tmp_path, capsys):
    (tmp_path / "atm.csv").write_text("altitude_m,temperature_K,density_kg_m3\n0,288,1.225\n50000,270,1e-3\n")
    case = _flight(tmp_path, extra='[atmosphere]\nmodel = "table"\ntable_file = "atm.csv"\n')
    assert main(["simulate", str(case), "--json"]) == 2
    line = _one_error(capsys)
    assert "atmosphere.table_file" in line and "50000 m" in line and "100000 m" in line


@pytest.mark.parametrize(
    ("table", "fragment"),
    [
        ("mach,alpha_deg,CL,CD\n2,0,0,-0.1\n2,60,0.8,0.9\n30,0,0,0.1\n30,60,0.7,0.8\n", "CD = -0.1 < 0"),
        ("mach,alpha_deg,CL,CD\n", "no data rows"),
    ],
)
def test_bad_aero_tables_are_refused(tmp_path, capsys, table, fragment):
    case = _flight(tmp_path, table=table)
    assert main(["simulate", str(case), "--json"]) == 2
    line = _one_error(capsys)
    assert "vehicle.aero_table_file" in line and fragment in line


def test_an_entry_at_sea_level_at_orbital_speed_is_an_error_not_a_result(tmp_path, capsys):
    case = _flight(tmp_path, entry="altitude_m = 0.0\nspeed_m_s = 7800.0")
    assert main(["simulate", str(case), "--json"]) == 2
    assert "peak load factor" in _one_error(capsys)


def test_check_result_names_a_nan_and_keeps_unavailable_quantities_as_null():
    with pytest.raises(UserError, match=r"the result tags\.nose\.area is not a finite number"):
        check_result({"tags": {"nose": {"area": math.nan}}}, "x")
    with pytest.raises(UserError, match=r"\[1\]\.CD"):
        check_result([{"CD": 1.0}, {"CD": math.inf}], "x")
    assert check_result({"q": math.nan}, "x", unavailable=("q",)) == {"q": None}


def _no_vehicle_built(monkeypatch):
    """Any vehicle mesh built from here on fails the test: a refusal "at once" comes before the work,
    and every command's work starts with its vehicle (checked by the work done, not by a wall time)."""
    from reentry.geometry.families.base import Family

    def refuse(self, *a, **k):
        raise AssertionError(f"the {self.name} vehicle was built before the refusal")

    monkeypatch.setattr(Family, "build", refuse)


# item 5: outputs checked writable before computing
@pytest.mark.parametrize(
    "args",
    [
        ["aerodb", str(VEHICLES / "sphere.toml"), str(ROOT / "examples/grids/starship_small.toml"),
         "-o", "/nonexistent/db.nc"],
        ["simulate", str(CASES / "entry_000_glider.toml"), "-o", "/nonexistent/t.nc"],
        ["heating", str(CASES / "heating_000_glider.toml"), "--vtu", "/nonexistent/h.vtu"],
        ["heating", str(CASES / "heating_000_glider.toml"), "--plot", "/nonexistent/h.png"],
        ["geometry", str(VEHICLES / "sphere.toml"), "--export", "/nonexistent/m.stl"],
        ["geometry", str(VEHICLES / "sphere.toml"), "--plot", "/nonexistent/m.png"],
        ["aero", str(VEHICLES / "sphere.toml"), "--mach", "5", "--plot", "/nonexistent/a.png"],
        ["montecarlo", str(CASES / "entry_000_glider.toml"), "-n", "2", "--plot", "/nonexistent/f.png"],
    ],
)  # fmt: skip
def test_an_unwritable_output_exits_2_at_once(capsys, args, tmp_path, monkeypatch):
    # the missing folder is made sure of under tmp_path: a process elsewhere on the machine had created
    # /nonexistent itself (a cache directory), and every case then wrote its output there
    missing = str(tmp_path / "nonexistent")
    args = [a.replace("/nonexistent", missing) for a in args]
    _no_vehicle_built(monkeypatch)
    assert main(args) == 2
    assert missing in _one_error(capsys)


# item 3: the memory estimates bound what the commands really take
def _peak_rss_bytes(args, cwd) -> float:
    """Peak resident memory of ``reentry ARGS`` run as a real subprocess (its own rusage from wait4: the
    RUSAGE_CHILDREN figure of this one child); the command must succeed."""
    import os
    import subprocess
    import sys

    proc = subprocess.Popen(
        [sys.executable, "-m", "reentry.cli.main", *args],
        cwd=cwd,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    _, status, usage = os.wait4(proc.pid, 0)
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert os.waitstatus_to_exitcode(status) == 0, err[-500:]
    return usage.ru_maxrss * 1024.0  # KiB on Linux


def _assert_within_estimate(small, big, est_small, est_big, cwd, least_growth):
    """The growth of the peak memory from the small to the big input (the small run is the baseline:
    interpreter, libraries, compiled kernels) is within the estimate's growth, the estimate grows with
    the input, and the memory really grew (so the bound was tested against something)."""
    base, peak = _peak_rss_bytes(small, cwd), _peak_rss_bytes(big, cwd)
    mib = 2.0**20
    print(f"{big[0]}: measured growth {(peak - base) / mib:.0f} MiB (baseline {base / mib:.0f} MiB), "
          f"estimated {(est_big - est_small) / mib:.0f} MiB")  # fmt: skip
    assert est_big > est_small > 0
    assert peak - base <= est_big - est_small, (peak - base, est_big - est_small)
    assert peak - base >= least_growth, peak - base


needs_linux_rusage = pytest.mark.skipif(
    not sys.platform.startswith("linux"), reason="ru_maxrss in KiB from wait4 is Linux's"
)


@pytest.mark.slow
@needs_linux_rusage
def test_aerodb_memory_is_within_its_estimate(tmp_path):
    from reentry.cli.common import case_mesh, load_vehicle

    vehicle = tmp_path / "starship.toml"
    head = "[vehicle.parameters]"
    text = (VEHICLES / "starship.toml").read_text()
    vehicle.write_text(text.replace(head, f"{head}\nn_theta = 32\nfin_resolution = 6"))
    grids = {}
    for step in (10.0, 1.0):
        grids[step] = tmp_path / f"grid_{step:g}.toml"
        grids[step].write_text(
            f"[grid]\nmach = [5.0, 10.0, 15.0, 20.0, 25.0]\nalpha_deg = {{ start = 0.0, stop = 180.0, "
            f"step = {step} }}\n[grid.controls]\nrear_fin_deg = [-60.0, 0.0]\n"
        )
    case = load_vehicle(vehicle)

    def estimate(n_theta, step):
        panels = case_mesh(case, str(vehicle), {"n_theta": n_theta}).n_panels  # as the command counts
        return budget.aero_memory_bytes(panels, 5 * (180 / step + 1), 2)

    small = ["aerodb", str(vehicle), str(grids[10.0]), "-o", "small.nc", "--set", "n_theta=32"]
    big = ["aerodb", str(vehicle), str(grids[1.0]), "-o", "big.nc", "--set", "n_theta=96"]
    _assert_within_estimate(small, big, estimate(32, 10.0), estimate(96, 1.0), tmp_path, 20 * 2**20)


@pytest.mark.slow
@needs_linux_rusage
def test_heating_memory_is_within_its_estimate(tmp_path):
    from reentry.cli.common import load

    text = (CASES / "heating_000_glider.toml").read_text()
    text = text.replace("[mission.stop]", "[mission.stop]\ntime_max_s = 600.0")
    est = {}
    for step in ("4.0", "2.0"):
        case = tmp_path / f"h_{step}.toml"
        case.write_text(text.replace("time_step_s = 4.0", f"time_step_s = {step}"))
        c = load(case)
        est[step] = budget.heating_memory_bytes(budget.estimate_panels(c), budget.conduction_grid(c)[0])
    small, big = (["heating", str(tmp_path / f"h_{s}.toml"), "--json"] for s in ("4.0", "2.0"))
    _assert_within_estimate(small, big, est["4.0"], est["2.0"], tmp_path, 30 * 2**20)


@pytest.mark.slow
@needs_linux_rusage
def test_montecarlo_memory_is_within_its_estimate(tmp_path):
    from reentry.cli.common import load

    case = _flight(tmp_path, extra="[mission.dispersions]\nspeed_m_s = 5.0\nmass_frac = 0.02\n")
    c = load(case)
    est = {n: budget.flight_memory_bytes(c, n) for n in (2, 2000)}
    small, big = (["montecarlo", str(case), "-n", str(n), "--json"] for n in (2, 2000))
    _assert_within_estimate(small, big, est[2], est[2000], tmp_path, 0.0)


def test_a_monte_carlo_of_1e5_runs_is_not_refused_for_memory():
    """The runs keep their peaks and end states, not their trajectories: 10⁵ runs of a 10⁴-point flight
    were estimated at 119 GiB (runs × points × 16 values) and refused; measured, a run takes 80 B on the
    compiled path and 2.7 kB in lockstep."""
    from reentry.config import load_case

    case = load_case(CASES / "entry_000_glider.toml")
    assert budget.flight_memory_bytes(case, 100_000) < 2**30
    budget.check_flight(case, "entry_000_glider.toml", force=False, runs=100_000)  # no refusal


def test_the_separable_database_path_in_chunks_equals_one_pass(monkeypatch):
    """The (α, β) pairs of the separable database path go in chunks of CHUNK_ELEMENTS pairs × panels, so
    its memory is bounded whatever the grid; the chunks give the one-pass coefficients."""
    import numpy as np

    from reentry.aero import database_build
    from reentry.aero.database import FamilyBuilder, Grid, build_database
    from reentry.aero.model import PressureModel, SurfaceMethods

    model = PressureModel(SurfaceMethods("modified_newtonian", "vacuum"), base_tags=())
    grid = Grid((5.0, 20.0), tuple(np.radians(np.arange(0.0, 181.0, 15.0))), tuple(np.radians([0.0, 5.0])))
    b = FamilyBuilder("starship", {"n_theta": 24, "fin_resolution": 4})
    one = build_database(b, grid, model, progress=False)
    monkeypatch.setattr(database_build, "CHUNK_ELEMENTS", 1)  # one (α, β) pair a chunk
    chunked = build_database(b, grid, model, progress=False)
    for k in ("CA", "CN", "Cm", "CY"):
        np.testing.assert_allclose(chunked.dataset[k].values, one.dataset[k].values, rtol=1e-13, atol=1e-13)
