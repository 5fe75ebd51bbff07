"""The design-optimization engine: study definition from a case file, isolated evaluations, the SQLite
record with kill and resume, determinism across Dask worker counts, the GA and the SLSQP refinement."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from function_studies import sphere_study

from reentry.cases import build
from reentry.config import CaseFileError, load_case
from reentry.mdo.optimize import OptimizerSettings, optimize, refine
from reentry.mdo.recorder import Recorder

PROBE = Path(__file__).parent / "data" / "probe_study.toml"


@pytest.fixture(scope="module")
def probe():
    case = load_case(PROBE)
    return case, build.study(case, PROBE.parent, str(PROBE))


def test_study_from_the_case_file(probe):
    _, study = probe
    rn, gamma = study.variables
    assert (rn.target, rn.scale) == ("vehicle.nose_radius_m", 1.0)
    assert gamma.target == "entry.flight_path_angle" and gamma.scale == pytest.approx(np.pi / 180.0)
    design, mission, _ = study.point((0.45, -7.0))
    assert design.parameters["nose_radius_m"] == 0.45
    assert mission.entry.flight_path_angle == pytest.approx(np.radians(-7.0))
    # the base design is untouched (frozen inputs)
    assert study.design.parameters["nose_radius_m"] == 0.3


@pytest.mark.parametrize(
    ("variable", "match"),
    [
        ({"name": "vehicle.wingspan_m", "lower": 1.0, "upper": 2.0}, "has no parameter"),
        ({"name": "vehicle.nose_radius_m", "lower": 0.1, "upper": 2e4}, "leave the family's"),
        ({"name": "mission.colour", "lower": 0.0, "upper": 1.0}, "not a design variable"),
    ],
)
def test_bad_study_variables_are_one_line_errors(probe, variable, match):
    case, _ = probe
    bad = case.model_copy(
        update={
            "study": case.study.model_copy(update={"variables": [type(case.study.variables[0])(**variable)]})
        }
    )
    with pytest.raises(CaseFileError, match=match) as exc:
        build.study(bad, PROBE.parent, str(PROBE))
    assert "study.variables.0.name" in str(exc.value) and "\n" not in str(exc.value)


def test_unknown_objective_is_refused(probe):
    case, _ = probe
    spec = case.study.objectives[0].model_copy(update={"name": "happiness"})
    bad = case.model_copy(update={"study": case.study.model_copy(update={"objectives": [spec]})})
    with pytest.raises(CaseFileError, match="unknown study quantity"):
        build.study(bad, PROBE.parent, str(PROBE))


def test_failures_are_infeasible_records_with_their_reason(probe):
    _, study = probe
    climbing = study.evaluate((0.3, 0.5))  # a climbing entry leaves the atmosphere: skip-out
    assert not climbing.feasible and "skip-out" in climbing.reason
    outside = study.evaluate((0.3, 50.0))  # an exception inside the chain never escapes the study
    assert (
        not outside.feasible
        and outside.reason.startswith("ParameterError")
        and "flight_path_angle" in outside.reason
    )
    good = study.evaluate((0.3, -12.0))
    assert good.feasible and good.reason is None and np.all(np.isfinite(good.objectives))
    assert good.objectives[0] > study.evaluate((0.6, -12.0)).objectives[0]  # blunter nose, less heating


def _run(args, out, **kw):
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "reentry.cli.main",
            "optimize",
            str(PROBE),
            "-o",
            str(out),
            "--quiet",
            "--json",
            *args,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


def _records(path: Path) -> int:
    try:
        with sqlite3.connect(path) as db:
            return db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_kill_and_resume_gives_the_uninterrupted_front(tmp_path, capsys):
    # the uninterrupted reference run in-process, the killed and resumed ones as processes; all without
    # the HTML report (3.5 CPU-s a run; test_results_command_summarizes_a_run checks it)
    from reentry.cli.main import main

    whole = ["optimize", str(PROBE), "-o", str(tmp_path / "whole"), "--quiet", "--json", "--no-report"]
    assert main(whole) == 0
    ref = json.loads(capsys.readouterr().out)
    # on a loaded machine this test process may be descheduled long enough for the run to finish before
    # the kill arrives: such a try says nothing about resuming, so the kill is tried again (three times)
    for attempt in range(3):
        folder = tmp_path / f"killed{attempt}"
        killed = _run(["--no-report"], folder)
        deadline = time.time() + 240
        record = folder / "run.sqlite"
        while _records(record) < 10 and time.time() < deadline and killed.poll() is None:
            time.sleep(0.05)
        killed.send_signal(signal.SIGKILL)
        killed.wait()
        done = _records(record)
        if done < ref["evaluations"]:
            break
    assert 0 < done < ref["evaluations"], "the kill must land mid-run"
    resumed = _run(["--resume", "--no-report"], folder)
    out, err = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, err
    again = json.loads(out)
    assert again["computed"] == ref["evaluations"] - done  # nothing recorded is evaluated twice
    assert again["evaluations"] == ref["evaluations"] and again["front"] == ref["front"]
    # a resumed run of another study is refused, not mixed with stale records (in-process: the refusal
    # needs no kill, and a process costs ~2.5 CPU-s of imports before it is refused)
    other = ["optimize", str(PROBE), "-o", str(folder), "--quiet", "--json", "--resume", "--seed", "99"]
    assert main([*other, "--no-report"]) == 2
    err = capsys.readouterr().err
    assert "records another run" in err and len(err.strip().splitlines()) == 1


def test_existing_run_is_not_overwritten_without_resume(tmp_path):
    Recorder(tmp_path / "run.sqlite", {"study": "a"}).close()
    from reentry.errors import InputError

    with pytest.raises(InputError, match="--resume"):
        Recorder(tmp_path / "run.sqlite", {"study": "a"})


def test_dask_workers_give_the_same_records_as_serial(probe, tmp_path):
    import distributed  # a declared dependency: its absence fails the test, it does not skip it

    _, study = probe
    settings = OptimizerSettings("nsga2", 6, 2, 5)
    serial = optimize(study, settings, tmp_path / "serial.sqlite")
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        parallel = optimize(study, settings, tmp_path / "dask.sqlite", client=client)
    key = lambda rs: sorted((r.x, r.objectives, r.constraints, r.feasible, r.reason) for r in rs)  # noqa: E731
    assert key(parallel.records) == key(serial.records) and key(parallel.front) == key(serial.front)


def test_the_single_objective_ga_is_reproducible_per_seed(tmp_path):
    """Two runs of the GA with one seed give the same records. pymoo 0.6.2's Gaussian mutation repaired
    out-of-bounds values with an unseeded generator: the sphere study's runs differed from the second
    generation on (measured), and the refinement test below failed one clean run in four (0.0433 against
    0.04 ± 0.002) from a different GA optimum."""
    study = sphere_study()
    settings = OptimizerSettings("ga", 40, 6, 2)
    a = optimize(study, settings, tmp_path / "a.sqlite").records
    b = optimize(study, settings, tmp_path / "b.sqlite").records
    assert len(a) == len(b) > 40
    assert [(r.x, r.objectives) for r in a] == [(r.x, r.objectives) for r in b]


def test_single_objective_ga_with_004_settings_and_slsqp_refinement(tmp_path):
    study = sphere_study()
    res = optimize(study, OptimizerSettings("ga", 40, 40, 2), tmp_path / "ga.sqlite")
    best = res.front[0]
    assert best.feasible and best.objectives[0] < 0.02 + 0.04  # optimum 0.04 at x0 = 0.5 (the bound)
    refined, _ = refine(study, best.x)
    assert refined.feasible and refined.objectives[0] == pytest.approx(0.04, abs=2e-3)
    assert refined.x[0] == pytest.approx(0.5, abs=2e-2)


def test_refinement_returns_a_feasible_design_when_slsqp_ends_outside():
    """Stopped after 2 iterations from this start, SLSQP's end point violates x₀ ≥ 0.5 by ~0.06 (x₀ 0.44,
    measured; far outside, so that no machine's rounding puts it back inside); the refinement returns the
    best feasible design it evaluated instead, near the optimum 0.04 at x₀ = 0.5."""
    study = sphere_study()
    start = (0.6, 0.0, 0.0, 0.0)
    refined, res = refine(study, start, max_iterations=2)
    end = study.evaluate(tuple(study.lower + np.clip(res.x, 0.0, 1.0) * (study.upper - study.lower)))
    assert not end.feasible and end.x[0] < 0.5 - 1e-2  # the case this test is about: SLSQP ended outside
    assert refined.feasible and refined.x[0] >= 0.5
    assert refined.objectives[0] < study.evaluate(start).objectives[0]
    assert refined.objectives[0] == pytest.approx(0.04, abs=2e-3)


def test_results_command_summarizes_a_run(tmp_path, capsys):
    """In-process (the commands' outputs are tested here; the kill test above runs them as processes)."""
    from reentry.cli.main import main

    args = ["optimize", str(PROBE), "-o", str(tmp_path), "--quiet", "--json", "--budget-evals", "8"]
    assert main(args) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["evaluations"] == 8 and os.path.isfile(summary["files"]["front_csv"])
    page = Path(summary["files"]["report_html"]).read_text()
    # one self-contained page: the front and, per pick, its three-view and mass table, images inline
    assert page.count("data:image/png;base64,") >= 3 and "mass [kg]" in page
    assert "A: minimum peak_heat_flux_W_m2" in page
    assert main(["results", str(tmp_path / "run.sqlite"), "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["evaluations"] == 8 and again["front"] == summary["front"]


def test_progress_reports_every_evaluation_and_the_front(tmp_path):
    seen = []
    res = optimize(
        sphere_study(), OptimizerSettings("ga", 10, 3, 4), tmp_path / "p.sqlite", progress=seen.append
    )
    evals = [p.evaluations for p in seen]
    assert evals == sorted(evals) and evals[-1] == len(res.records)
    assert seen[-1].feasible == sum(r.feasible for r in res.records) and seen[-1].front == len(res.front)
