from __future__ import annotations

import functools
import json
from pathlib import Path

import pytest

from reentry.cli.main import main
from reentry.config import FAMILIES, load_case
from reentry.geometry import read_mesh, vehicle_mesh

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "examples" / "vehicles"
KEYS = {
    "panels",
    "wetted_area_m2",
    "volume_m3",
    "planform_area_m2",
    "bbox_m",
    "reference_area_m2",
    "reference_length_m",
    "moment_reference_m",
    "tags",
}


def test_every_example_vehicle_file_builds(capsys):
    files = sorted(VEHICLES.glob("*.toml"))
    names = {f.stem for f in files}
    assert set(FAMILIES) <= names  # one example file per family
    for f in files:
        assert main(["geometry", str(f), "--json"]) == 0, f
        out = json.loads(capsys.readouterr().out)
        assert KEYS <= set(out) and out["closed"] and out["volume_m3"] > 0


def test_starship_example_uses_the_paper_reference(capsys):
    assert main(["geometry", str(VEHICLES / "starship.toml"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["reference_area_m2"] == 64.0 and out["moment_reference_m"] == [25.0, 0.0, 0.0]


@functools.cache
def _family_mesh(name):
    """The example file's mesh built by the library (once per family for the four formats below)."""
    vehicle = load_case(VEHICLES / f"{name}.toml").vehicle
    return vehicle_mesh(vehicle.family, vehicle.parameters)


@pytest.mark.parametrize("name", ["glider", "hypersonic_xv", "starship", "space_rescue", "launcher"])
@pytest.mark.parametrize("suffix", [".stl", ".obj", ".tri", ".vtu"])
def test_families_export_plot_and_reimport(tmp_path, capsys, name, suffix):
    """Done-when of the geometry issue: build, plot, export and re-import with the same panel count and
    area (1e-9 relative; STL and Cart3D hold triangles, so quads count twice there)."""
    out_file = tmp_path / f"{name}{suffix}"
    png = tmp_path / f"{name}.png"
    args = ["geometry", str(VEHICLES / f"{name}.toml"), "--json", "--export", str(out_file)]
    if suffix == ".stl":
        args += ["--ascii", "--plot", str(png)]
    assert main(args) == 0
    summary = json.loads(capsys.readouterr().out)
    back = read_mesh(out_file)
    mesh = _family_mesh(name)
    assert mesh.n_panels == summary["panels"]
    # STL and Cart3D hold triangles: compare with the triangulated mesh (a warped quad's two triangles
    # differ slightly in area from its mean-plane area)
    ref = mesh.triangulated() if suffix in (".stl", ".tri") else mesh
    assert back.n_panels == ref.n_panels
    assert back.wetted_area == pytest.approx(ref.wetted_area, rel=1e-9)
    if suffix == ".stl":
        assert png.stat().st_size > 10_000


def test_set_overrides_a_parameter(capsys):
    assert main(["geometry", str(VEHICLES / "glider.toml"), "--json", "--set", "length_m=10.0"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["bbox_m"][1][0] == pytest.approx(10.0)


@pytest.mark.parametrize(
    ("extra", "fragment"),
    [
        (
            ["--set", "rear_fin_deg=200"],
            "vehicle.parameters.rear_fin_deg: 200 is outside [-60, 120]",
        ),
        (["--set", "rear_fin_deg"], "expected NAME=VALUE"),
        (["--set", "rear_fin_deg=abc"], "not a number"),
        (["--set", "fin_count=3"], "vehicle.parameters.fin_count: unknown parameter"),
        (["--export", "x.ply"], "unknown mesh format"),
    ],
)
def test_bad_geometry_requests_are_one_line_exit_2(capsys, tmp_path, extra, fragment):
    extra = [str(tmp_path / e) if e.endswith(".ply") else e for e in extra]
    assert main(["geometry", str(VEHICLES / "starship.toml"), *extra]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and fragment in err


def test_bad_vehicle_file(tmp_path, capsys):
    f = tmp_path / "v.toml"
    f.write_text('[vehicle]\nname = "x"\nfamily = "glider"\n[vehicle.parameters]\nspan_m = 30.0\n')
    assert main(["geometry", str(f)]) == 2
    assert f"{f}: vehicle.parameters.span_m" in capsys.readouterr().err
    f.write_text('title = "no vehicle"\n')
    assert main(["geometry", str(f)]) == 2
    assert "no [vehicle] table" in capsys.readouterr().err


def test_geometry_params_lists_bounds_and_units(capsys):
    """``geometry FILE --params``: every family parameter with its value, bounds and unit, no mesh."""
    import json as _json

    from reentry.cli.main import main as _main

    path = Path(__file__).resolve().parents[2] / "examples/vehicles/capsule.toml"
    assert _main(["geometry", str(path), "--params", "--json"]) == 0
    out = _json.loads(capsys.readouterr().out)
    rows = {r["name"]: r for r in out["parameters"]}
    assert out["family"] == "capsule" and "nose_radius_m" in rows
    r = rows["rear_angle_deg"]
    assert (r["lower"], r["upper"], r["lower_inclusive"], r["upper_inclusive"]) == (0, 90, False, False)
    assert "[deg]" in r["doc"]
    assert _main(["geometry", str(path), "--params"]) == 0
    assert "(0, 90)" in capsys.readouterr().out
