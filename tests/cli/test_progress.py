"""Progress on long commands: drawn on stderr only when it is a terminal and the output is not JSON, so
``--json`` output stays pure JSON and pipes stay clean; output files record their provenance."""

from __future__ import annotations

import io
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
