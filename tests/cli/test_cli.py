from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from reentry import __version__
from reentry.cli.main import main

ROOT = Path(__file__).resolve().parents[2]


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert __version__ in capsys.readouterr().out


def test_atmosphere_json_matches_us76_table(capsys):
    """The issue's check: values at the layer boundaries and above, in JSON (US76 Table I)."""
    alts = ["0", "11", "20", "32", "47", "51", "71", "86", "100", "120", "200", "500", "1000"]
    assert main(["atmosphere", *alts, "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == len(alts)
    keys = {
        "altitude_m",
        "temperature_K",
        "pressure_Pa",
        "density_kg_m3",
        "speed_of_sound_m_s",
        "viscosity_Pa_s",
        "molar_mass_kg_mol",
    }
    assert keys <= set(rows[0])
    table_i = {
        0: (288.150, 1.01325e5, 1.2250),
        20: (216.650, 5.5293e3, 8.8910e-2),
        86: (186.87, 3.7338e-1, 6.958e-6),
        200: (854.56, 8.4736e-5, 2.541e-10),
        1000: (1000.0, 7.5138e-9, 3.561e-15),
    }
    for r in rows:
        z = round(r["altitude_m"] / 1000)
        if z in table_i:
            t, p, rho = table_i[z]
            tol = 1e-3 if z < 86 else 1e-2
            assert r["temperature_K"] == pytest.approx(t, rel=tol)
            assert r["pressure_Pa"] == pytest.approx(p, rel=tol)
            assert r["density_kg_m3"] == pytest.approx(rho, rel=tol)


def test_atmosphere_table_output(capsys):
    assert main(["atmosphere", "0", "10", "--model", "exponential"]) == 0
    out = capsys.readouterr().out
    assert "temperature_K" in out and "exponential" in out


def test_out_of_range_altitude_is_one_line_exit_2(capsys):
    assert main(["atmosphere", "1200"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "1200 km" in err and err.startswith("reentry: error: ")


def test_negative_altitude_beyond_minus_5_km(capsys):
    assert main(["atmosphere", "-6"]) == 2
    assert "-6 km" in capsys.readouterr().err


def test_malformed_toml_is_one_line_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[mission]\nname = \n")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(bad) in err and "invalid TOML" in err


def test_check_good_case(capsys):
    assert main(["check", str(ROOT / "examples/cases/demo.toml")]) == 0
    assert "valid case file" in capsys.readouterr().out


def test_atmosphere_from_case(tmp_path, capsys):
    case = tmp_path / "c.toml"
    case.write_text('[atmosphere]\nmodel = "us76"\ndensity_multiplier = 1.5\n')
    assert main(["atmosphere", "0", "--case", str(case), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)[0]["density_kg_m3"] == pytest.approx(1.5 * 1.225)


def test_profile_job_writes_outputs(tmp_path, capsys):
    """The demo's profile job (``make demo``) on the demo case with 0.3 m panels instead of the glider's
    default 0.12 m (1,116 panels, not 7,176: the subsonic Göthert solves were four fifths of the
    test's time); every output and its contents are checked, the full-size run is ``make demo``."""
    text = (ROOT / "examples/cases/demo.toml").read_text()
    assert "[vehicle.aero]" in text and "[vehicle.parameters]" not in text
    case = tmp_path / "demo.toml"
    case.write_text(
        text.replace("[vehicle.aero]", "[vehicle.parameters]\npanel_size_m = 0.3\n\n[vehicle.aero]")
    )
    assert main(["profile", str(case), "--out", str(tmp_path), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    e = summary["entry_conditions"]
    # q = rho V^2 / 2 at 120 km (US76 Table I density 2.222e-8) and 7835 m/s
    assert e["dynamic_pressure_Pa"] == pytest.approx(0.5 * 2.222e-8 * 7835.0**2, rel=1e-2)
    assert e["continuum_below_altitude_m"] < e["altitude_m"] < e["free_molecular_above_altitude_m"]
    assert summary["vehicle_mesh"]["closed"] and summary["vehicle_mesh"]["panels"] > 1000
    for name in (
        "atmosphere_profile.csv",
        "atmosphere_profile.png",
        "summary.json",
        "vehicle.vtu",
        "vehicle.png",
    ):
        assert (tmp_path / name).stat().st_size > 0
    _check_profile_csvs(tmp_path)


def _check_profile_csvs(out: Path) -> None:
    """The contents of the profile job's tables, not only their presence: the atmosphere profile at
    US76 Table I points (0, 20, 86, 1000 km), species densities only above 86 km (the model's
    diffusive range), density falling with altitude; the aerodynamic tables of the demo's symmetric
    vehicle with no side force or rolling/yawing moment at zero sideslip and L/D = C_L / C_D."""
    import numpy as np

    atm = np.genfromtxt(out / "atmosphere_profile.csv", delimiter=",", names=True)
    assert "n_O_m3" in atm.dtype.names and atm.size > 1000
    h = atm["altitude_m"]
    assert np.all(np.diff(h) > 0) and np.all(np.diff(atm["density_kg_m3"]) < 0)
    table_i = {0.0: (288.150, 1.2250), 20e3: (216.650, 8.8910e-2), 86e3: (186.87, 6.958e-6)}
    table_i[1000e3] = (1000.0, 3.561e-15)
    for z, (t, rho) in table_i.items():
        i = int(np.argmin(np.abs(h - z)))
        assert h[i] == pytest.approx(z, abs=1.0)
        assert atm["temperature_K"][i] == pytest.approx(t, rel=1e-2)
        assert atm["density_kg_m3"][i] == pytest.approx(rho, rel=1e-2)
    assert np.all(np.isnan(atm["n_O_m3"][h < 85e3])) and np.all(atm["n_O_m3"][h > 87e3] > 0)
    for name in ("aero_all_mach.csv", "aero_entry.csv"):
        aero = np.genfromtxt(out / name, delimiter=",", names=True)
        assert aero.size > 5 and np.all(np.isfinite(aero["CL"])) and np.all(aero["CD"] > 0)
        for side in ("CS", "CY", "Cl", "Cn"):
            assert np.abs(aero[side]).max() < 1e-6
        assert np.allclose(aero["L_over_D"], aero["CL"] / aero["CD"], rtol=1e-4)


def test_console_script_exit_status(tmp_path):
    """The installed entry point: a user error is one stderr line and exit status 2, no traceback."""
    bad = tmp_path / "bad.toml"
    bad.write_text('[atmosphere]\nmodel = "mars"\n')
    r = subprocess.run(
        [sys.executable, "-m", "reentry.cli.main", "check", str(bad)], capture_output=True, text=True
    )
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and r.stderr.count("\n") == 1
    assert "atmosphere.model" in r.stderr


def test_version_loads_no_numerical_library():
    """``reentry --version`` builds the whole parser but imports neither scipy nor numpy (the commands
    import them when they run): the installed entry point answers in a few hundredths of a second."""
    code = (
        "import sys\n"
        "from reentry.cli.main import main\n"
        "try:\n    main(['--version'])\nexcept SystemExit:\n    pass\n"
        "print(','.join(m for m in ('scipy', 'numpy', 'pydantic', 'numba') if m in sys.modules))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.startswith("reentry ")
    assert r.stdout.splitlines()[-1] == ""


def test_only_project_errors_are_user_errors(monkeypatch, capsys):
    """main turns a ReentryError into one line and exit status 2; any other exception is a bug: one line
    naming its type and the file holding its traceback, exit status 1 (no blanket ValueError as a user
    error, no traceback on the terminal); Ctrl-C exits 130; warnings come after the error line."""
    import re
    import warnings

    from reentry.cli import geometry
    from reentry.errors import ParameterError

    def bad(_args):
        warnings.warn("dropped 3 degenerate panels", stacklevel=1)
        raise ParameterError("span_m", "30 is outside [5, 11]")

    def bug(_args):
        raise ValueError("a bug")

    def interrupted(_args):
        raise KeyboardInterrupt

    monkeypatch.setattr(geometry, "_cmd_check", bad)
    assert main(["check", "x.toml"]) == 2
    assert capsys.readouterr().err.splitlines() == [
        "reentry: error: span_m: 30 is outside [5, 11]",
        "reentry: warning: dropped 3 degenerate panels",
    ]
    monkeypatch.setattr(geometry, "_cmd_check", bug)
    assert main(["check", "x.toml"]) == 1
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "internal error: ValueError: a bug" in err
    log = re.search(r"traceback in (\S+)\)", err).group(1)
    assert "raise ValueError" in Path(log).read_text()
    monkeypatch.setattr(geometry, "_cmd_check", interrupted)
    assert main(["check", "x.toml"]) == 130
