"""``reentry trajopt``: the 003 maximum-crossrange case on a coarse mesh (one relaxed solve) writes the
simulate-style outputs, the collocation points, the summary with the parameters found and an HTML
report; an infeasible problem exits 1 with its worst constraint violations named; bad input exits 2."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from reentry.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "examples" / "trajopt" / "entry_003_max_crossrange.toml"


def case_with(tmp_path: Path, trajopt: str) -> Path:
    """The 003 example with its [trajopt] table replaced."""
    text = CASE.read_text()
    path = tmp_path / "case.toml"
    path.write_text(text[: text.index("[trajopt]")] + "[trajopt]\n" + trajopt)
    return path


@pytest.mark.slow
@pytest.mark.parametrize("transcription", ["hs", "radau"])
def test_trajopt_outputs(tmp_path, capsys, transcription):
    case = case_with(tmp_path, "continuation = [1.3]\nmax_iterations = 300\n")
    out = tmp_path / "out"
    args = ["trajopt", str(case), "--nodes", "30", "--transcription", transcription, "--json", "-o", str(out)]
    assert main(args) == 0
    captured = capsys.readouterr()
    s = json.loads(captured.out)
    assert s["success"] and s["violations"] == [] and s["max_violation"] < 1e-6
    # 30 intervals over ~3000 s: the re-integration check is reported, and flagged when it misses 0.1 %
    r = s["reintegration"]
    assert r["within_tolerance"] == (r["relative_defect"] <= 1e-3)
    assert ("raise --nodes" in captured.err) == (not r["within_tolerance"])
    assert s["method"] == {"hs": "hermite-simpson", "radau": "radau"}[transcription]
    assert s["parameters"] == {}  # this problem has no static parameters; the key is always there
    assert s["nlp"]["variables"] > 30 * 6 and s["stagnation_limit"] == "corridor boundary"
    assert abs(s["crossrange_m"]) > 1e5 and abs(s["guided_crossrange_m"]) > 1e5
    assert s["reintegration"]["range_m"] > 1e6
    for key in ("trajectory", "guided_trajectory", "collocation", "report", "summary"):
        assert Path(s[key]).stat().st_size > 0, key
    html = (out / "report.html").read_text()
    assert "<img" in html and "Re-integration" in html
    head = (out / "collocation.csv").read_text().splitlines()
    assert head[0].startswith("phase,time_s,radius") and len(head) - 1 == s["phases"]["entry"]["points"]
    assert json.loads((out / "solution.json").read_text())["objective"] == pytest.approx(s["objective"])


@pytest.mark.slow
def test_trajopt_infeasible_reports_violations(tmp_path, capsys):
    # 7.59 km/s at 45 km or below: the nose would take several times the corridor's flux
    case = case_with(
        tmp_path, "intervals = 20\nfinal_speed_m_s = 7590.0\ncontinuation = [1.0]\nmax_iterations = 30\n"
    )
    assert main(["trajopt", str(case), "--json"]) == 1
    s = json.loads(capsys.readouterr().out)
    assert not s["success"] and s["message"].startswith("no solution")
    assert s["violations"] and s["violations"][0]["amount"] == pytest.approx(s["max_violation"])
    assert s["max_violation"] > 1e-3
    assert s["violations"][0]["name"] in s["message"]
    assert "reintegration" not in s


def test_mesh_refinement_of_the_last_solve_is_run_and_reported(tmp_path, capsys):
    """``refine_tolerance``: the last solve's intervals re-integrated one by one and the ones that miss
    split, the problem solved again on the finer mesh; the passes (intervals, largest error) in the
    summary, the solution on the refined mesh (20 intervals over ~3000 s: errors of ~6e-2, split)."""
    case = case_with(
        tmp_path,
        "intervals = 20\ncontinuation = [1.3]\nmax_iterations = 1000\nrefine_tolerance = 1e-3\n"
        "refine_passes = 2\n",
    )
    assert main(["trajopt", str(case), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    (first, second) = s["refinement"]
    assert first["intervals"] == 20 and first["largest_error"] > 1e-3
    assert second["intervals"] > 20 and second["largest_error"] < first["largest_error"]
    assert s["phases"]["entry"]["points"] == 2 * second["intervals"] + 1  # HS: nodes and midpoints
    assert s["success"] and "reintegration" in s


def test_trajopt_refuses_bad_nodes(tmp_path, capsys):
    case = case_with(tmp_path, "intervals = 20\n")
    assert main(["trajopt", str(case), "--nodes", "1"]) == 2
    assert "--nodes" in capsys.readouterr().err


def test_resume_needs_an_output_folder_and_a_codesign_case(tmp_path, capsys):
    """``--resume`` reads back the co-design's finished steps under ``-o DIR/steps``: without a folder,
    or on a one-solve [trajopt] case, it is one line naming ``--resume``, exit 2."""
    for args in (["trajopt", str(XV), "--resume"], ["trajopt", str(case_with(tmp_path, "intervals = 20\n")),
                                                    "--resume", "-o", str(tmp_path / "o")]):  # fmt: skip
        assert main(args) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--resume" in err[0]


@pytest.mark.slow
def test_003_max_crossrange_example_converges_and_reintegrates():
    """The example as it is (150 intervals, continuation 1.3 / 1.1 / 1.0, the last solve's mesh
    refined): every solve converges, the optimum beats the drag-tracking crossrange it started from
    (3417.4 km against 2272.3 km when written), and the simulator flying its controls ends within
    0.1 % of the range of its end point (0.054 %; 19 % on the unrefined 150-interval mesh)."""
    from reentry.cases.trajopt import run_trajopt
    from reentry.cli.common import load

    run = run_trajopt(load(CASE), CASE.parent, str(CASE))
    assert [ok for _, ok, _ in run.continuation] == [True, True, True]
    assert run.result.success, run.result.message
    assert abs(run.optimal_crossrange) > 1.3 * abs(run.guided_crossrange)
    assert run.reintegration.relative_defect < 1e-3
    assert run.refinement and run.refinement[0][0] == 150 and run.refinement[-1][0] > 150
    ph = run.result.phase("entry")
    assert ph.outputs["heat_flux_ratio"].max() <= 1.0 + 1e-6
    assert ph.outputs["load_factor"].max() <= 1.1 + 1e-6


XV = ROOT / "examples" / "studies" / "hypersonic_xv.toml"


@pytest.mark.parametrize(
    ("key", "bad"),
    [
        ("case", "3"),
        ("engine_count", "0"),
        ("final_mach", "9.0"),
        ("intervals", "2"),
        ("surface_samples", "3"),
        ("approach_altitude_min_m", "-5.0"),
        ("approach_altitude_min_m", "1500.0"),  # above the gate's top (approach_altitude_max_m 1000)
        ("acceptable_tolerance", "0.0"),
        ("fuselage_depth_ratio", "0.9"),
        ("initial_guess", '"flown"'),
    ],
)
def test_codesign_table_refuses_bad_values_naming_the_key(tmp_path, capsys, key, bad):
    """001's study file: a value out of range is one line naming the key, exit 2, before any sampling."""
    text = XV.read_text()
    lines = [ln for ln in text.splitlines() if not ln.startswith(f"{key} ")]
    path = tmp_path / "xv.toml"
    path.write_text("\n".join(lines).replace("[codesign]", f"[codesign]\n{key} = {bad}") + "\n")
    assert main(["trajopt", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0]


def test_codesign_example_parses_into_001s_study():
    from reentry.cases.codesign import study_of
    from reentry.cli.common import load

    st = study_of(load(XV))
    assert (st.engine_count, st.case, st.final_mach) == (2, 1, 5.0)
    assert st.dynamic_pressure_max == 50e3 and st.takeoff_run_max == 2000.0
    assert st.alpha[1] == pytest.approx(np.radians(10.0)) and st.elevon == pytest.approx(
        np.radians([-10, 10])
    )


def test_codesign_models_load_the_surfaces_file_and_need_no_entry_state(tmp_path):
    """The study's models from its surfaces file (10 sampled vehicles, test data), with the case's
    atmosphere up to the flight's ceiling: a [codesign] file has no [mission] (the first version asked
    the mission's entry altitude and failed)."""
    from reentry.cases.codesign import models_of
    from reentry.cli.common import load
    from reentry.mdo.collocation import xv

    data = json.loads((ROOT / "tests" / "mdo" / "data" / "xv_surface_samples.json").read_text())
    # the test data's vehicles have the family's engine station, 0.3, and wing, 0.6 l_f with taper 0.25
    # (the key names them, as the case does)
    data["key"] = {"samples": 10, "seed": 5, "engines": 2, "mesh": {}, "version": xv.SURFACES_VERSION,
                   "engine_station": 0.3, "depth_ratio": 1.0,
                   "wing_station": 0.6, "wing_taper": 0.25}  # fmt: skip
    (tmp_path / "s.json").write_text(json.dumps(data))
    text = XV.read_text()
    drop = ("surface_samples", "surfaces_file", "engine_station", "wing_station", "wing_taper")
    keep = [ln for ln in text.splitlines() if not ln.startswith(drop)]
    extra = '[codesign]\nsurface_samples = 10\nsurface_seed = 5\nsurfaces_file = "s.json"'
    extra += "\nengine_station = 0.3\nwing_station = 0.6\nwing_taper = 0.25"
    (tmp_path / "xv.toml").write_text("\n".join(keep).replace("[codesign]", extra) + "\n")
    case = load(tmp_path / "xv.toml")
    models = models_of(case, tmp_path, "xv.toml")
    assert json.loads((tmp_path / "s.json").read_text()) == data  # loaded, not sampled anew
    assert float(models.atmosphere.density(0.0)) == pytest.approx(1.225, rel=1e-3)
    assert float(models.atmosphere.density(40e3)) == pytest.approx(3.996e-3, rel=2e-2)  # US76
    assert len(models.aero.mach) == len(xv.STUDY_MACH)
    geo = xv.geometry_of(xv.TABLE3_TWO_ENGINE)
    lq, dq, _ = models.aero.forces(geo, 5.0, np.radians(4.0), 0.0)
    assert 2.0 < float(lq) / float(dq) < 8.0  # 001: L/D "about 4" in supersonic cruise


@pytest.mark.parametrize("phases", [0, 2])
def test_codesign_report_page_with_and_without_reintegration(tmp_path, phases):
    """The study's HTML page from its summary, when the NLP failed (no re-integration) or converged (a row
    per phase); the first version failed on the list of phases."""
    from reentry.cli.codesign import _flat
    from reentry.cli.trajopt import _html

    rei = [
        {
            "phase": f"p{i}",
            "position_defect_m": 10.0 * i,
            "relative_defect": 1e-4 * i,
            "within_tolerance": True,
        }
        for i in range(phases)
    ]
    s = {"message": "no solution", "parameters": {"gross_mass": 3000.0}, "masses_kg": {"wing": 90.0},
         "reintegration": rei, "phases": {}}  # fmt: skip
    page = _html(tmp_path / "r.html", "xv", _flat(s), []).read_text()
    assert "mass wing [kg]" in page and "gross_mass" in page
    assert ("Re-integration" in page) == bool(phases)
    assert ("p1 relative_defect" in page) == bool(phases)


def test_codesign_report_page_shows_the_last_converged_step(tmp_path):
    """When a later step of the sequence fails, the page gives the design and re-integration of the last
    step that converged beside the failed step's message."""
    from reentry.cli.codesign import _flat
    from reentry.cli.trajopt import _html

    c = {
        "step": "design",
        "gross_mass_kg": 2977.0,
        "parameters": {"gross_mass": 2977.0, "length": 9.0},
        "reintegration": [{"phase": "acceleration", "position_defect_m": 16.4e3, "relative_defect": 0.041}],
    }
    s = {"message": "no solution", "parameters": {"gross_mass": 3000.0}, "masses_kg": {"wing": 90.0},
         "reintegration": [], "phases": {}, "converged_step": c}  # fmt: skip
    page = _html(tmp_path / "r.html", "xv", _flat(s), []).read_text()
    assert "last converged step (design) gross_mass" in page and "2977.0" in page
    assert "last converged step (design) acceleration relative_defect" in page
    assert "<td>0.041</td>" in page
