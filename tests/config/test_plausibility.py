"""Plausibility warnings: a value inside the schema's bounds that looks like a unit mistake is named,
one line each, on the command line's stderr; the shipped cases raise none."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry.cli.main import main
from reentry.config import load_case, parse_case, plausibility_warnings

ROOT = Path(__file__).resolve().parents[2]


def _case(entry: str = "", guidance: str = "") -> dict:
    import tomllib

    text = (
        '[mission]\nname = "m"\n[mission.entry]\naltitude_m = 120000.0\n'
        + (entry or "speed_m_s = 7835.0\nflight_path_angle_deg = -1.0\n")
        + "[mission.guidance]\n"
        + (guidance or "alpha_deg = 40.0\n")
    )
    return parse_case(tomllib.loads(text))


@pytest.mark.parametrize(
    ("entry", "guidance", "key"),
    [
        ("speed_m_s = 7835.0\nflight_path_angle_deg = -0.01745\n", "", "flight_path_angle_deg"),
        ("speed_m_s = 7.835\nflight_path_angle_deg = -1.0\n", "", "speed_m_s"),
        (
            "",
            'type = "schedule"\nschedule_points = [1000.0, 5000.0]\nschedule_alpha_deg = [0.698, 0.698]\n',
            "schedule_alpha_deg",
        ),
        ("", "alpha_deg = 0.698\n", "alpha_deg"),
    ],
)
def test_unit_mistakes_are_warned(entry, guidance, key):
    (w,) = plausibility_warnings(_case(entry, guidance))
    assert key in w and ("radians" in w or "km/s" in w)


def test_plausible_case_has_no_warning():
    assert plausibility_warnings(_case()) == []
    for path in sorted((ROOT / "examples/cases").glob("*.toml")):
        assert plausibility_warnings(load_case(path)) == [], path


def test_cli_prints_each_warning_on_one_stderr_line(tmp_path, capsys):
    text = (ROOT / "examples/cases/demo.toml").read_text()
    bad = text.replace("speed_m_s = 7835.0", "speed_m_s = 7.835").replace(
        "flight_path_angle_deg = -1.0", "flight_path_angle_deg = -0.01745"
    )
    case = tmp_path / "bad.toml"
    case.write_text(bad)
    assert main(["check", str(case)]) == 0
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 2 and all(line.startswith("reentry: warning: ") for line in lines)
    assert "valid case file" in captured.out


def test_warnings_come_after_the_error_line(tmp_path, capsys):
    """A case that warns (radians in a _deg key) and then fails (a flight without [mission.dispersions]
    asked for a Monte Carlo): the error line is the first line on stderr, the warning after it."""
    text = (ROOT / "examples/cases/entry_003_guided.toml").read_text()
    case = tmp_path / "bad.toml"
    case.write_text(text.replace("flight_path_angle_deg = -1.5", "flight_path_angle_deg = -0.0262", 1))
    assert main(["montecarlo", str(case), "-n", "2"]) == 2
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith("reentry: error:") and any(
        line.startswith("reentry: warning:") for line in lines[1:]
    )
