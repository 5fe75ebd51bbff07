"""``reentry heating`` and ``reentry corridor`` on the 003 rescue case (shortened for speed)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from reentry.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
CASE = ROOT / "examples" / "cases" / "entry_003_rescue.toml"
KEYS = (
    "peak_stagnation_heat_flux_W_m2",
    "peak_stagnation_temperature_K",
    "heat_load_J_m2",
    "max_structure_temperature_K",
    "tps_mass_kg",
)


# the vehicle at 0.3 m panels (2,200 panels, against 9,380 at its default 0.12 m): these tests check the
# command (outputs, options, errors, limits), none a field's resolution; the per-panel march, the VTU and
# the two field figures cost in proportion to the panels, the peak stagnation values move by < 0.1 %
COARSE = "[vehicle.parameters]\npanel_size_m = 0.3\n\n[vehicle.aero]"


def _short_case(tmp_path, extra=""):
    text = CASE.read_text().replace("mach_min = 2.0", "mach_min = 15.0").replace("[vehicle.aero]", COARSE)
    text = text.replace("[thermal]\n", "[thermal]\ntime_step_s = 5.0\n" + extra)
    p = tmp_path / "case.toml"
    p.write_text(text)
    return p


def test_heating_json_vtu_and_plot(tmp_path, capsys):
    import meshio

    case = _short_case(tmp_path)
    vtu = tmp_path / "h.vtu"
    assert main(["heating", str(case), "--json", "--vtu", str(vtu), "--plot", str(tmp_path / "h.png")]) == 0
    s = json.loads(capsys.readouterr().out)
    assert all(k in s and s[k] > 0 for k in KEYS)
    # the radiative nose runs hotter than the structure, which stays near its initial temperature early on
    assert s["peak_stagnation_temperature_K"] > 1000.0 > s["max_structure_temperature_K"] >= 300.0
    m = meshio.read(vtu)
    q = m.cell_data["peak_heat_flux_W_m2"][0]
    assert q.max() <= s["peak_stagnation_heat_flux_W_m2"] * (1 + 1e-9) and q.min() >= 0
    assert (tmp_path / "h.png").stat().st_size > 0
    # the fields on the vehicle
    assert s["field_plots"] == [str(tmp_path / "h_heat_flux.png"), str(tmp_path / "h_temperature.png")]
    assert all((tmp_path / f).stat().st_size > 10_000 for f in ("h_heat_flux.png", "h_temperature.png"))
    assert s["cabin_temperature_rise_K"] >= 0


def test_heating_bad_material_is_a_one_line_error(tmp_path, capsys):
    case = _short_case(tmp_path, 'nose_material = "unobtainium"\n').read_text()
    case = case.replace('nose_material = "RCC"\n', "")
    p = tmp_path / "bad.toml"
    p.write_text(case)
    assert main(["heating", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert "thermal.nose_material" in err and "unobtainium" in err and "\n" not in err


def test_corridor_json_and_plot(tmp_path, capsys):
    png = tmp_path / "c.png"
    assert main(["corridor", str(CASE), "--json", "--plot", str(png)]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["boundaries"] == ["equilibrium glide", "1.1 g", "stagnation 1800 K", "lower surface 1200 K"]
    assert 0.0 < s["feasible_fraction"] <= 1.0 and png.stat().st_size > 0
    if s["infeasible_speed_range_m_s"] is not None:
        assert "reason" in s


def test_corridor_fraction_out_of_range(capsys):
    assert main(["corridor", str(CASE), "--fraction", "2"]) == 2
    assert "--fraction" in capsys.readouterr().err


def test_heating_nose_radius_is_the_vehicles(tmp_path, capsys):
    # the nose radius of a mission is refused, with where it belongs
    p = tmp_path / "mission_rn.toml"
    p.write_text(
        CASE.read_text().replace('name = "rescue entry"\n', 'name = "rescue entry"\nnose_radius_m = 0.35\n')
    )
    assert main(["heating", str(p)]) == 2
    err = capsys.readouterr().err
    assert "mission" in err and "vehicle" in err and len(err.strip().splitlines()) == 1
    # a geometry without a nose radius (a sharp cone) cannot be heated until one is given
    cone = tmp_path / "cone.toml"
    text = CASE.read_text().replace('family = "space_rescue"', 'family = "cone"')
    cone.write_text(text.replace("mach_min = 2.0", "mach_min = 15.0"))
    assert main(["heating", str(cone)]) == 2
    err = capsys.readouterr().err
    assert "vehicle.nose_radius_m" in err and len(err.strip().splitlines()) == 1


def test_heating_with_fixed_temperature_leeward(tmp_path, capsys):
    import numpy as np

    from reentry.cases.heating import run_heating
    from reentry.config import load_case

    path = _short_case(tmp_path, "leeward_temperature_K = 500.0\n")
    h = run_heating(load_case(path), path.parent)
    held = h.fields["max_surface_temperature_K"] == 500.0
    assert h.summary()["fixed_temperature_leeward_panels"] == held.sum() > 0
    # held panels conduct 500 K inwards, so their structure warms above the 300 K start
    assert np.all(h.fields["max_structure_temperature_K"][held] > 300.0)
    assert main(["heating", str(path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["fixed_temperature_leeward_panels"] == held.sum()


def test_heating_conflicting_thickness_rules_one_line_error(tmp_path, capsys):
    p = _short_case(tmp_path, 'size = true\nthickness_law = "bilinear"\n')
    assert main(["heating", str(p)]) == 2
    err = capsys.readouterr().err.strip()
    assert "bilinear" in err and "\n" not in err


def test_heating_crank_nicolson_agrees_with_backward_euler(tmp_path, capsys):
    """Both time schemes on the same short entry: the structure maximum agrees within 1 %."""
    out = {}
    for scheme in ("backward_euler", "crank_nicolson"):
        assert (
            main(["heating", str(_short_case(tmp_path, f'conduction_scheme = "{scheme}"\n')), "--json"]) == 0
        )
        out[scheme] = json.loads(capsys.readouterr().out)["max_structure_temperature_K"]
    assert out["crank_nicolson"] == pytest.approx(out["backward_euler"], rel=0.01)


def test_heating_with_fay_riddell_runs_above_003(tmp_path, capsys):
    base = _short_case(tmp_path)
    assert main(["heating", str(base), "--json"]) == 0
    ref = json.loads(capsys.readouterr().out)
    p = tmp_path / "fr.toml"
    p.write_text(
        base.read_text().replace("[thermal]\n", '[thermal]\nstagnation_correlation = "fay_riddell"\n')
    )
    assert main(["heating", str(p), "--json"]) == 0
    fr = json.loads(capsys.readouterr().out)
    # the equilibrium-air formula runs above 003 eq. (4.3) at orbital speeds (see the validation tests)
    assert fr["peak_stagnation_heat_flux_W_m2"] > ref["peak_stagnation_heat_flux_W_m2"]
    assert fr["peak_stagnation_temperature_K"] > ref["peak_stagnation_temperature_K"]
    bad = tmp_path / "bad.toml"
    bad.write_text(base.read_text().replace("[thermal]\n", '[thermal]\nstagnation_correlation = "guess"\n'))
    assert main(["heating", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "stagnation_correlation" in err and len(err.strip().splitlines()) == 1


def test_corridor_fraction_case_fraction_csv_and_closed_range(tmp_path, capsys):
    """--fraction moves the reference drag in the JSON (not only the picture), the case's
    reference_corridor_fraction is the default, --csv exports the reference drag, and the closed range
    printed is where the band is empty (003 rescue: about 5.7–6.6 km/s), not the whole speed grid."""
    out = {}
    for f in ("0.5", "0.9"):
        assert main(["corridor", str(CASE), "--json", "--fraction", f]) == 0
        out[f] = json.loads(capsys.readouterr().out)
    assert out["0.5"]["reference_fraction"] == 0.5 and out["0.5"]["reference_fraction_from"] == "--fraction"
    assert out["0.5"]["reference_drag_range_m_s2"] != out["0.9"]["reference_drag_range_m_s2"]
    (lo, hi), v = out["0.5"]["closed_speed_ranges_m_s"][0], out["0.5"]["speed_range_m_s"]
    assert v[0] < lo < hi < v[1] and 5000.0 < lo < hi < 7000.0
    guided = tmp_path / "guided.toml"
    guided.write_text((ROOT / "examples/cases/entry_003_guided.toml").read_text())
    csv_path = tmp_path / "ref.csv"
    assert main(["corridor", str(guided), "--csv", str(csv_path)]) == 0
    text = capsys.readouterr().out
    assert "reference_corridor_fraction" in text and "open" in text
    import numpy as np

    t = np.genfromtxt(csv_path, delimiter=",", names=True)
    ok = t["feasible"] == 1
    a, b, r = t["glide_drag_m_s2"][ok], t["limit_drag_m_s2"][ok], t["reference_drag_m_s2"][ok]
    np.testing.assert_allclose(r, a**0.1 * b**0.9, rtol=1e-5)  # the case's 0.9 of the band
    assert main(["corridor", str(CASE)]) == 0
    assert f"closed over {lo:.0f}–{hi:.0f} m/s" in capsys.readouterr().out


def test_heating_announces_defaults_and_prints_violated_limits(tmp_path, capsys):
    """A case without [thermal] is heated with the default stack, said on stderr; every limit has an ok
    flag, and one exceeded is printed as VIOLATED (the short 003 entry warms the structure above a
    301 K limit)."""
    text = CASE.read_text().replace("mach_min = 2.0", "mach_min = 15.0").replace("[vehicle.aero]", COARSE)
    bare = tmp_path / "bare.toml"
    bare.write_text(text[: text.index("[thermal]")])
    assert main(["heating", str(bare), "--json"]) == 0
    captured = capsys.readouterr()
    s = json.loads(captured.out)
    assert s["thermal_defaults"] is True
    assert "no [thermal] table: default TPS" in captured.err and captured.err.count("\n") == 1
    assert isinstance(s["structure_limit_ok"], bool)
    assert all(isinstance(m["ok"], bool) for m in s["material_limits"].values())
    hot = (
        _short_case(tmp_path, "")
        .read_text()
        .replace("structure_limit_K = 470.0", "structure_limit_K = 301.0")
    )
    assert "structure_limit_K = 301.0" in hot
    p = tmp_path / "hot.toml"
    p.write_text(hot)
    assert main(["heating", str(p)]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    assert "VIOLATED: structure reaches" in captured.out and "temperature limits" in captured.out
    assert "{" not in captured.out


def test_corridor_plot_overlays_the_cases_flown_entry(tmp_path, capsys, monkeypatch):
    """--plot flies the case and hands its trajectory to the figure (drawn as 'flown')."""
    from reentry.report import corridor_plot

    seen = {}
    real = corridor_plot.plot_corridor

    def spy(c, path, title="", fraction=0.8, trajectory=None):
        seen["trajectory"] = trajectory
        return real(c, path, title, fraction, trajectory)

    monkeypatch.setattr(corridor_plot, "plot_corridor", spy)
    png = tmp_path / "c.png"
    assert main(["corridor", str(CASE), "--json", "--plot", str(png)]) == 0
    s = json.loads(capsys.readouterr().out)
    tr = seen["trajectory"]
    assert tr is not None and tr.stop_reason == s["plot_trajectory_stop_reason"] == "Mach threshold"
    assert tr.speed[0] == pytest.approx(7600.0) and png.stat().st_size > 0


def test_heating_records_provenance_and_overlays_003_on_its_guided_case(tmp_path, capsys, monkeypatch):
    """The JSON summary records version, case hash and command; the 003 guided case's figure gets the
    paper's Fig. 9 values, the rescue case (another guidance) none."""
    import hashlib

    from reentry import __version__
    from reentry.config import load_case
    from reentry.report import heating_plot
    from reentry.report.seeds import SPACE_RESCUE_GUIDED, heating_references

    assert heating_references(load_case(ROOT / "examples/cases/entry_003_guided.toml")) == SPACE_RESCUE_GUIDED
    assert heating_references(load_case(CASE)) == ()
    assert heating_references(load_case(ROOT / "examples/cases/heating_000_glider.toml")) == ()
    seen = {}
    monkeypatch.setattr(
        heating_plot, "plot_heating", lambda tps, path, title="", refs=(): seen.update(r=refs) or path
    )
    case = _short_case(tmp_path)
    assert main(["heating", str(case), "--json", "--plot", str(tmp_path / "h.png")]) == 0
    s = json.loads(capsys.readouterr().out)
    assert seen["r"] == ()
    p = s["provenance"]
    assert p["reentry_version"] == __version__ and p["case_file"] == str(case)
    assert p["case_hash_sha256"] == hashlib.sha256(case.read_bytes()).hexdigest()
    assert p["history"].startswith("reentry ")
