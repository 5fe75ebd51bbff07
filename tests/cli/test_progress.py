"""Progress on long commands: drawn on stderr only when it is a terminal and the output is not JSON, so
``--json`` output stays pure JSON and pipes stay clean; output files record their provenance."""

from __future__ import annotations

import io
import itertools
import json
import sys
from pathlib import Path

from reentry.cli import progress
from reentry.cli.main import main

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_only_on_a_terminal_and_never_with_json(monkeypatch):
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    assert not progress.wanted(False)
    monkeypatch.setattr(sys, "stderr", _Terminal())
    assert progress.wanted(False) and not progress.wanted(True)


def test_working_draws_a_bar_with_eta_on_stderr(monkeypatch):
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    with progress.working(True, "counting") as step:
        step(3, 10)
    with progress.working(False, "hidden") as step:
        step(1, 2)  # a no-op, same calls either way
    assert "counting" in term.getvalue() and "hidden" not in term.getvalue()


def test_json_output_stays_pure_json_on_a_terminal(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)
    case = CASES / "entry_002_alpha90.toml"
    assert main(["simulate", str(case), "--json", "-o", str(tmp_path / "t.nc")]) == 0
    captured = capsys.readouterr()
    summary = json.loads(captured.out)
    assert summary["stop_reason"] and "simulating" not in captured.err
    assert main(["simulate", str(case)]) == 0  # a person at a terminal: progress on stderr only
    captured = capsys.readouterr()
    assert "simulating" in captured.err and "simulating" not in captured.out

    import xarray as xr

    with xr.open_dataset(tmp_path / "t.nc", engine="scipy") as ds:
        assert ds.attrs["case_file"] == str(case) and len(ds.attrs["case_hash_sha256"]) == 64
        assert ds.attrs["history"].startswith("reentry ") and ds.attrs["Conventions"] == "CF-1.8"


class _Reports:
    """A progress callback that keeps every ``(done, total)`` it is given."""

    def __init__(self) -> None:
        self.calls: list[tuple[float, float]] = []

    def __call__(self, done: float, total: float) -> None:
        self.calls.append((float(done), float(total)))

    def check(self) -> None:
        """done never decreases, never passes the total, and reaches it at the end."""
        assert self.calls, "no progress reported"
        done = [d for d, _ in self.calls]
        assert all(b >= a for a, b in itertools.pairwise(done)), self.calls
        assert all(d <= t for d, t in self.calls), self.calls
        assert self.calls[-1][0] == self.calls[-1][1] > 0, self.calls
        assert len({d for d in done}) >= 3, self.calls  # it moved on the way, not only at the end


def test_counter_reports_monotone_work_reaching_the_total():
    from reentry.cases.progress import Counter

    r = _Reports()
    c = Counter(r, 2)
    c.advance()
    c.expect(3)
    c.advance(10)  # never past the total
    c.finish()
    assert r.calls == [(0, 2), (1, 2), (1, 5), (5, 5), (5, 5)]
    r.check()


def test_panel_method_progress_counts_each_factorization():
    """Göthert's rule factorizes four bodies: four units, then the coefficients; the result is the
    one without a counter."""
    import numpy as np

    from reentry.aero import FlightConditions
    from reentry.aero.options import PotentialOptions
    from reentry.aero.regimes import MultiRegimeModel, RegimeOptions
    from reentry.cases.progress import Counter, factorizations, panel_coefficients
    from reentry.geometry.primitives import wing

    mesh = wing(4.0, 1.0, "rectangular", 0.08, 6, 6)
    cond = FlightConditions.grid((0.3, 0.7, 3.0), np.radians([0.0, 5.0]), 0.0, np.nan)
    gothert = RegimeOptions(potential=PotentialOptions(compressibility="gothert"))
    r = _Reports()
    c = panel_coefficients(MultiRegimeModel(mesh, options=gothert), cond, Counter(r, 0))
    assert factorizations(MultiRegimeModel(mesh, options=gothert), cond.mach) == 4
    assert r.calls[-1] == (5.0, 5.0) and [d for d, _ in r.calls] == [0, 0, 1, 2, 3, 4, 5]
    r.check()
    plain = MultiRegimeModel(mesh, options=gothert).coefficients(cond)
    np.testing.assert_array_equal(c.CL, plain.CL)
    assert factorizations(MultiRegimeModel(mesh), np.array([3.0, 6.0])) == 0  # inclination only


def test_flight_jobs_report_progress_to_the_end():
    from reentry.cases.flight import run_monte_carlo, run_simulation
    from reentry.config import load_case

    r = _Reports()
    case = CASES / "entry_002_alpha90.toml"
    tr = run_simulation(load_case(case), CASES, str(case), progress=r)
    assert tr.stop_reason and r.calls[-1] == (3.0, 3.0)
    r.check()
    r = _Reports()
    case = CASES / "entry_003_rescue.toml"
    run = run_monte_carlo(load_case(case), CASES, 20, 1, str(case), progress=r)
    assert r.calls[-1] == (22.0, 22.0) and len(run.result.stop_reason) == 20
    r.check()
    # the nominal flight is the undispersed one, on the same integrator
    assert run.nominal.downrange.shape == (1,) and run.dispersions["density_frac"] == 0.15
    assert abs(run.nominal_end[0] - float(run.result.downrange.mean())) < 3 * run.result.downrange.std()


def test_profile_reports_progress_and_records_provenance(tmp_path, capsys, monkeypatch):
    """``reentry profile``: progress in steps to the end; summary.json records version, case hash and
    command (the CSVs stay plain, with units in their column names). One run: the progress is what the
    command hands its bar (``run_profile``'s own callback, as the library call gets it)."""
    import contextlib
    import hashlib

    from reentry import __version__
    from reentry.aero import options, potential
    from reentry.cli import geometry

    monkeypatch.setattr(options, "MAX_DENSE_PANELS", 10)  # inclination Mach numbers only: fast
    monkeypatch.setattr(potential, "MAX_DENSE_PANELS", 10)
    # the demo case on 0.3 m panels (1,116, not 7,176: the progress and the provenance do not depend on
    # them; test_profile_job_writes_outputs does the same)
    text = (CASES / "demo.toml").read_text()
    case = tmp_path / "demo.toml"
    coarse = "[vehicle.parameters]\npanel_size_m = 0.3\n\n[vehicle.aero]"
    case.write_text(text.replace("[vehicle.aero]", coarse))
    assert case.read_text() != text
    r = _Reports()

    @contextlib.contextmanager
    def recording(show, description):
        yield r

    monkeypatch.setattr(geometry, "working", recording)
    argv = ["profile", str(case), "--out", str(tmp_path / "cli")]
    monkeypatch.setattr(sys, "argv", ["reentry", *argv])  # the command as typed
    assert main(argv) == 0
    capsys.readouterr()
    r.check()
    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    prov = summary["provenance"]
    assert prov["reentry_version"] == __version__ and prov["case_file"] == str(case)
    assert prov["case_hash_sha256"] == hashlib.sha256(case.read_bytes()).hexdigest()
    assert prov["history"] == "reentry " + " ".join(argv)
    header = (tmp_path / "cli" / "atmosphere_profile.csv").read_text().splitlines()[0].split(",")
    assert header[:4] == ["altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3"]


def test_commands_hand_their_progress_bar_the_work_done(monkeypatch, capsys):
    """montecarlo, simulate and subsonic aero report (done, total) to the bar they draw (the bar's
    ``step``), to the end."""
    import contextlib

    from reentry.cli import aero, flight

    bars: dict[str, _Reports] = {}

    @contextlib.contextmanager
    def recording(show, description):
        bars[description] = _Reports()
        yield bars[description]

    monkeypatch.setattr(flight, "working", recording)
    monkeypatch.setattr(aero, "working", recording)
    assert main(["montecarlo", str(CASES / "entry_003_rescue.toml"), "-n", "6", "--json"]) == 0
    assert main(["simulate", str(CASES / "entry_002_alpha90.toml"), "--json"]) == 0
    vehicle = Path(__file__).resolve().parents[2] / "examples" / "vehicles" / "sphere.toml"
    assert main(["aero", str(vehicle), "--mach", "0.3,0.5", "--alpha", "0", "--json"]) == 0
    capsys.readouterr()
    mc = bars["6 dispersed entries of entry_003_rescue.toml"]
    assert mc.calls[-1] == (8.0, 8.0)
    panel = next(r for d, r in bars.items() if "panel method" in d)
    assert panel.calls[-1] == (3.0, 3.0)  # a Göthert body per asked Mach number, then the coefficients
    for r in bars.values():
        r.check()


def test_monte_carlo_reports_its_runs_in_chunks_with_the_same_result(monkeypatch):
    """The dispersed runs report as chunks of them finish (the bar's ETA has something to go on), and the
    chunked batch is the one batch bit for bit: each run depends only on its own samples."""
    import numpy as np

    from reentry.cases.flight import run_monte_carlo
    from reentry.config import load_case
    from reentry.trajectory import montecarlo

    case = CASES / "entry_003_rescue.toml"
    one = run_monte_carlo(load_case(case), CASES, 200, 3, str(case))
    monkeypatch.setattr(montecarlo, "PROGRESS_CHUNKS", 3)
    r = _Reports()
    chunked = run_monte_carlo(load_case(case), CASES, 200, 3, str(case), progress=r)
    r.check()
    done = [d for d, _ in r.calls]
    # set-up, nominal, then 3 chunks of at least 64 runs: 67, 134, 200 runs (+2), then the finish
    assert [2.0 + k for k in (67, 134, 200)] == sorted(set(done) - {0.0, 1.0, 2.0})
    assert chunked.result.stop_reason == one.result.stop_reason
    for name in (
        "peak_load_factor",
        "peak_heat_flux",
        "downrange",
        "crossrange",
        "final_latitude",
        "final_time",
    ):
        np.testing.assert_array_equal(getattr(chunked.result, name), getattr(one.result, name))
