from __future__ import annotations

import json
from typing import ClassVar

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.database import (
    AeroDatabase,
    FamilyBuilder,
    Grid,
    build_database,
    coefficients_from_database,
)
from reentry.aero.trim import cm_about, database_equilibria, equilibria, iso_trim_family, trim_control
from reentry.errors import InputError
from reentry.geometry import Reference

MN = PressureModel(SurfaceMethods("modified_newtonian", "zero"), base_tags=())
REF = Reference(64.0, 9.0, (25.0, 0.0, 0.0), 9.0)
COARSE = {"n_theta": 32, "fin_resolution": 6}


class CountingBuilder(FamilyBuilder):
    calls: ClassVar[list] = []

    def __call__(self, controls):
        CountingBuilder.calls.append(dict(controls))
        return super().__call__(controls)


@pytest.fixture(scope="module")
def starship_db():
    grid = Grid(
        (5.0, 10.0, 20.0),
        tuple(np.radians(np.arange(0.0, 181.0, 5.0))),
        controls={"front_fin_deg": (-90.0, -45.0, 0.0), "rear_fin_deg": (-60.0, -30.0, 0.0)},
    )
    return build_database(FamilyBuilder("starship", COARSE, REF), grid, MN, progress=False)


def test_separable_fast_path_equals_direct_evaluation(starship_db):
    mesh = FamilyBuilder("starship", COARSE, REF)({"front_fin_deg": -45.0, "rear_fin_deg": -30.0})
    cond = FlightConditions.grid(10.0, np.radians([15.0, 60.0, 120.0]))
    direct = inclination_coefficients(mesh, cond, MN)
    db = coefficients_from_database(starship_db, cond, {"front_fin_deg": -45.0, "rear_fin_deg": -30.0})
    for k in ("CA", "CN", "Cm", "CL", "CD"):
        np.testing.assert_allclose(getattr(db, k), getattr(direct, k), rtol=1e-10, atol=1e-12)


def test_generic_path_with_prandtl_meyer_matches_direct():
    model = PressureModel(SurfaceMethods("tangent_cone", "prandtl_meyer"))
    grid = Grid((3.0, 6.0), tuple(np.radians([0.0, 10.0, 20.0])), controls={"elevon_deg": (-10.0, 10.0)})
    b = FamilyBuilder("hypersonic_xv", {"panel_size_m": 0.4, "wing_resolution": 6})
    db = build_database(b, grid, model, progress=False)
    mesh = b({"elevon_deg": 10.0})
    d = inclination_coefficients(mesh, FlightConditions.grid(6.0, np.radians(10.0)), model)
    r = db.interpolate(6.0, np.radians(10.0), 0.0, {"elevon_deg": 10.0})
    assert r["CN"] == pytest.approx(d.CN[0], rel=1e-10) and r["Cm"] == pytest.approx(d.Cm[0], rel=1e-9)
    # positive elevon (trailing edge down) gives a nose-down increment
    up = db.interpolate(6.0, np.radians(10.0), 0.0, {"elevon_deg": -10.0})
    assert r["Cm"] < up["Cm"]


def test_netcdf_round_trip_and_metadata(starship_db, tmp_path):
    path = starship_db.save(tmp_path / "db.nc")
    back = AeroDatabase.load(path)
    assert back.control_names == ["front_fin_deg", "rear_fin_deg"]
    assert back.reference == REF
    assert json.loads(back.attrs["methods"])["default"] == ["modified_newtonian", "zero"]
    np.testing.assert_allclose(back.dataset["CL"].values, starship_db.dataset["CL"].values)
    csv = starship_db.to_csv(tmp_path / "db.csv")
    lines = csv.read_text().splitlines()
    assert (
        lines[0].startswith("front_fin_deg,rear_fin_deg,mach,alpha_deg") and len(lines) == 1 + 3 * 3 * 3 * 37
    )


def test_interpolation_is_exact_at_nodes_and_smooth_option(starship_db):
    ds = starship_db.dataset
    ctl = {"front_fin_deg": -45.0, "rear_fin_deg": -30.0}

    def node(a):
        return float(
            ds["CN"].sel(front_fin_deg=-45.0, rear_fin_deg=-30.0, mach=10.0, alpha=np.radians(a)).squeeze()
        )

    assert starship_db.interpolate(10.0, np.radians(40.0), 0.0, ctl)["CN"] == pytest.approx(
        node(40.0), rel=1e-12
    )
    mid = starship_db.interpolate(10.0, np.radians(42.5), 0.0, ctl)["CN"]
    assert mid == pytest.approx(0.5 * (node(40.0) + node(45.0)))
    with pytest.raises(ValueError, match="at least 4 grid values"):
        starship_db.interpolate(10.0, 0.5, 0.0, ctl, method="pchip")
    grid = Grid(
        (4.0, 8.0, 16.0, 30.0),
        tuple(np.radians(np.arange(0.0, 91.0, 10.0))),
        controls={"rear_fin_deg": (-60.0, -20.0, 20.0, 60.0)},
    )
    db4 = build_database(FamilyBuilder("starship", COARSE, REF), grid, MN, progress=False)

    def cl(a):
        return float(db4.dataset["CL"].sel(rear_fin_deg=20.0, mach=8.0, alpha=np.radians(a)).squeeze())

    smooth = db4.interpolate(8.0, np.radians(30.0), 0.0, {"rear_fin_deg": 20.0}, method="pchip")["CL"]
    assert smooth == pytest.approx(cl(30.0), rel=1e-10)
    between = db4.interpolate(8.0, np.radians(35.0), 0.0, {"rear_fin_deg": 20.0}, method="pchip")["CL"]
    assert min(cl(30.0), cl(40.0)) <= between <= max(cl(30.0), cl(40.0))  # shape-preserving


def test_outside_the_grid(starship_db):
    ctl = {"front_fin_deg": 0.0, "rear_fin_deg": 0.0}
    with pytest.raises(ValueError, match="mach = 25 is outside the database range 5 to 20"):
        starship_db.interpolate(25.0, 0.3, 0.0, ctl)
    clamped = starship_db.interpolate(25.0, 0.3, 0.0, ctl, extrapolation="clamp")
    edge = starship_db.interpolate(20.0, 0.3, 0.0, ctl)
    assert clamped["CN"] == pytest.approx(edge["CN"])
    with pytest.raises(ValueError, match="control 'rear_fin_deg' is a database axis"):
        starship_db.interpolate(10.0, 0.3, 0.0, {"front_fin_deg": 0.0})
    with pytest.raises(ValueError, match="unknown control 'elevon'"):
        starship_db.interpolate(10.0, 0.3, 0.0, {**ctl, "elevon": 1.0})


def test_checkpoint_resume_skips_finished_combinations(tmp_path):
    grid = Grid((5.0,), tuple(np.radians([0.0, 30.0, 60.0])), controls={"rear_fin_deg": (-30.0, 0.0, 30.0)})
    b = CountingBuilder("starship", COARSE, REF)
    CountingBuilder.calls = []
    first = build_database(b, grid, MN, checkpoint=tmp_path / "parts", progress=False)
    assert len(CountingBuilder.calls) == 3 + 1  # one extra build for the reference
    (tmp_path / "parts" / "combo_000001.npz").unlink()  # as if killed before the second finished
    CountingBuilder.calls = []
    second = build_database(b, grid, MN, reference=REF, checkpoint=tmp_path / "parts", progress=False)
    assert CountingBuilder.calls == [{"rear_fin_deg": 0.0}]
    np.testing.assert_allclose(second.dataset["Cm"].values, first.dataset["Cm"].values)


def test_parallel_build_equals_serial():
    grid = Grid((5.0, 10.0), tuple(np.radians([0.0, 40.0, 80.0])), controls={"front_fin_deg": (-90.0, 0.0)})
    b = FamilyBuilder("starship", COARSE, REF)
    serial = build_database(b, grid, MN, progress=False)
    parallel = build_database(b, grid, MN, workers=2, progress=False)
    np.testing.assert_allclose(parallel.dataset["CD"].values, serial.dataset["CD"].values)


def test_equilibria_on_a_known_curve():
    a = np.radians(np.linspace(0.0, 180.0, 181))
    cm = np.sin(2 * (a - np.radians(40.0)))  # zeros at 40 (unstable: rising), 130 (stable)
    eq = equilibria(a, -cm)
    assert [round(float(np.degrees(e.alpha)), 6) for e in eq] == [40.0, 130.0]
    assert [e.stable for e in eq] == [True, False]


def test_cm_about_centre_of_mass():
    assert cm_about(0.1, 0.5, 0.2, x_ref=25.0, x_cg=27.5, length=9.0) == pytest.approx(0.1 + 2.5 / 9 * 0.5)


def test_trim_families_and_modulation(starship_db):
    eq = database_equilibria(starship_db, 10.0, 27.5, {"front_fin_deg": 0.0, "rear_fin_deg": 0.0})
    stable = [e for e in eq if e.stable]
    assert stable and 20.0 < np.degrees(stable[0].alpha) < 40.0
    alpha = stable[0].alpha
    rear = trim_control(starship_db, 10.0, alpha, 27.5, "rear_fin_deg", {"front_fin_deg": 0.0})
    assert rear == pytest.approx(0.0, abs=1.0)
    fam = iso_trim_family(starship_db, 10.0, np.radians(60.0), 27.5, "front_fin_deg", "rear_fin_deg", n=7)
    ok = np.isfinite(fam.second_values)
    assert ok.sum() >= 2
    cl_min, cl_max, cd_min, cd_max = fam.modulation()
    assert cl_max > cl_min and cd_max > cd_min
    assert (
        trim_control(starship_db, 10.0, np.radians(5.0), 27.5, "rear_fin_deg", {"front_fin_deg": 0.0}) is None
    )


def test_database_with_friction_over_altitude():
    from reentry.aero import FrictionModel

    grid = Grid((6.0,), tuple(np.radians([0.0, 10.0])), altitude=(20e3, 60e3))
    b = FamilyBuilder("capsule", {"n_theta": 16})
    model = PressureModel(SurfaceMethods("modified_newtonian", "prandtl_meyer"))
    db = build_database(b, grid, model, FrictionModel(), progress=False)
    cd = db.dataset["CD"].squeeze().values  # (alpha, altitude)
    assert cd.shape == (2, 2)
    # friction grows relative to pressure drag as density falls (lower Reynolds number)
    bare = build_database(b, Grid((6.0,), tuple(np.radians([0.0, 10.0]))), model, progress=False)
    extra = cd - bare.dataset["CD"].squeeze().values[:, None]
    assert np.all(extra > 0) and extra[0, 1] > extra[0, 0]
    r = db.interpolate(6.0, 0.0, 0.0, {}, altitude=40e3)
    assert min(cd[0]) < r["CD"] < max(cd[0])


def test_axes_are_radians_in_memory_and_in_the_file_degrees_in_the_csv(starship_db, tmp_path):
    want = np.radians(np.arange(0.0, 181.0, 5.0))
    np.testing.assert_array_equal(starship_db.alpha, want)
    np.testing.assert_array_equal(starship_db.beta, [0.0])
    assert list(starship_db.dataset["CN"].dims) == [
        "front_fin_deg",
        "rear_fin_deg",
        "mach",
        "alpha",
        "beta",
        "altitude_m",
    ]
    back = AeroDatabase.load(starship_db.save(tmp_path / "db.nc"))
    np.testing.assert_array_equal(back.alpha, want)
    assert back.dataset["alpha"].attrs["units"] == "rad" and back.dataset["beta"].attrs["units"] == "rad"
    assert json.loads(back.attrs["units"])["alpha"] == "rad"
    rows = starship_db.to_csv(tmp_path / "db.csv").read_text().splitlines()
    header = rows[0].split(",")
    assert header[3:5] == ["alpha_deg", "beta_deg"]
    assert sorted({float(r.split(",")[3]) for r in rows[1:]}) == list(np.arange(0.0, 181.0, 5.0))
    ctl = {"front_fin_deg": 0.0, "rear_fin_deg": 0.0}
    with pytest.raises(InputError, match=r"alpha = 3.4\d+ rad \(200°\) is outside the database range 0 rad"):
        starship_db.interpolate(10.0, np.radians(200.0), 0.0, ctl)


def test_a_file_with_degree_axes_is_read_in_radians(starship_db, tmp_path):
    ds = starship_db.dataset
    old = ds.assign_coords(alpha=np.degrees(ds["alpha"].values), beta=np.degrees(ds["beta"].values))
    old = old.rename({"alpha": "alpha_deg", "beta": "beta_deg"})
    back = AeroDatabase.load(AeroDatabase(old).save(tmp_path / "old.nc"))
    np.testing.assert_allclose(back.alpha, starship_db.alpha, rtol=1e-15, atol=0.0)
    ctl = {"front_fin_deg": -45.0, "rear_fin_deg": -30.0}
    a = np.radians([12.5, 47.0, 133.0])
    np.testing.assert_allclose(
        back.interpolate(10.0, a, 0.0, ctl)["CN"],
        starship_db.interpolate(10.0, a, 0.0, ctl)["CN"],
        rtol=1e-12,
    )


def test_checkpoint_of_other_inputs_is_discarded_and_corrupt_parts_recomputed(tmp_path):
    """A checkpoint is fingerprinted by everything the build depends on: reusing it after a change of the
    vehicle's parameters would mix stale coefficients into a file labelled with the new inputs (the
    reliability issue measured |ΔC_m| up to 3.73), so its parts are discarded, with a warning; an empty or
    truncated part is recomputed, not a traceback."""
    grid = Grid((5.0,), tuple(np.radians([0.0, 30.0])), controls={"rear_fin_deg": (-30.0, 0.0)})
    ckpt = tmp_path / "parts"
    build_database(CountingBuilder("starship", COARSE, REF), grid, MN, checkpoint=ckpt, progress=False)
    longer = CountingBuilder("starship", {**COARSE, "body_length_m": 55.0}, REF)
    CountingBuilder.calls = []
    with pytest.warns(UserWarning, match="written for other inputs"):
        changed = build_database(longer, grid, MN, checkpoint=ckpt, progress=False)
    assert {"rear_fin_deg": 0.0} in CountingBuilder.calls and {"rear_fin_deg": -30.0} in CountingBuilder.calls
    fresh = build_database(longer, grid, MN, progress=False)
    np.testing.assert_array_equal(changed.dataset["Cm"].values, fresh.dataset["Cm"].values)
    (ckpt / "combo_000000.npz").write_bytes(b"")  # killed while writing
    (ckpt / "combo_000001.npz").write_bytes(b"PK\x03\x04 truncated")
    CountingBuilder.calls = []
    again = build_database(longer, grid, MN, reference=REF, checkpoint=ckpt, progress=False)
    assert len(CountingBuilder.calls) == 2  # both parts, nothing else
    np.testing.assert_array_equal(again.dataset["Cm"].values, fresh.dataset["Cm"].values)


def test_pool_workers_end_with_their_parent(tmp_path):
    """kill -9 of a parallel build leaves no pool worker behind (the reliability issue saw both workers of
    ``aerodb --workers 2`` live on for over 10 minutes)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "parent.py"
    script.write_text(
        "import os, sys, time\n"
        "from concurrent.futures import ProcessPoolExecutor\n"
        "from reentry.aero.database_build import die_with_parent\n"
        "def child(_):\n"
        "    return os.getpid()\n"
        "with ProcessPoolExecutor(2, initializer=die_with_parent) as pool:\n"
        "    print(*pool.map(child, range(8)), flush=True)\n"
        "    time.sleep(600)\n"
    )
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    pids = {int(p) for p in proc.stdout.readline().split()}
    assert pids and os.getpid() not in pids
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    deadline = time.time() + 10.0
    alive = set(pids)
    while alive and time.time() < deadline:
        for pid in list(alive):
            try:
                os.kill(pid, 0)
                # a zombie still answers kill(0): count it as gone once it is no longer running
                with open(f"/proc/{pid}/stat") as fh:
                    if fh.read().split()[2] == "Z":
                        alive.discard(pid)
            except (ProcessLookupError, FileNotFoundError):
                alive.discard(pid)
        time.sleep(0.1)
    assert not alive


def test_file_follows_cf_conventions_without_a_nan_axis(starship_db, tmp_path):
    import xarray as xr

    path = starship_db.save(tmp_path / "cf.nc", provenance={"history": "reentry aerodb v.toml g.toml"})
    with xr.open_dataset(path, engine="scipy") as ds:
        assert "altitude_m" not in ds.dims and "altitude_m" not in ds.coords
        assert ds.attrs["Conventions"] == "CF-1.8" and ds.attrs["history"] == "reentry aerodb v.toml g.toml"
        assert ds.attrs["reentry_version"] and ds.attrs["source"].startswith("reentry ")
        for name in [*ds.coords, *ds.data_vars]:
            assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
            assert not np.any(np.isnan(ds[name].values)), name
        assert ds["alpha"].attrs["units"] == "rad" and ds["front_fin_deg"].attrs["units"] == "degree"
        cl = ds["CL"].sel(front_fin_deg=0.0, rear_fin_deg=0.0, mach=10.0, beta=0.0)
        cl = cl.sel(alpha=np.radians(40.0), method="nearest")
    ctl = {"front_fin_deg": 0.0, "rear_fin_deg": 0.0}
    assert float(cl) == pytest.approx(starship_db.interpolate(10.0, np.radians(40.0), 0.0, ctl)["CL"])
    assert "Conventions" not in starship_db.attrs  # the file's form, not the database's
    back = AeroDatabase.load(path)
    assert list(back.dataset["CN"].dims) == list(starship_db.dataset["CN"].dims)
    np.testing.assert_array_equal(back.dataset["CN"].values, starship_db.dataset["CN"].values)
    assert back.interpolate(10.0, np.radians(40.0), 0.0, ctl)["CL"] == pytest.approx(float(cl))


def test_file_with_an_altitude_axis_keeps_it(tmp_path):
    import xarray as xr

    grid = Grid((6.0,), tuple(np.radians([0.0, 10.0])), altitude=(20e3, 60e3))
    db = build_database(FamilyBuilder("capsule", {"n_theta": 16}), grid, MN, progress=False)
    path = db.save(tmp_path / "alt.nc")
    with xr.open_dataset(path, engine="scipy") as ds:
        assert ds["CD"].sel(altitude_m=60e3).shape == ds["CD"].sel(altitude_m=20e3).shape
        assert ds["altitude_m"].attrs["units"] == "m"
    back = AeroDatabase.load(path)
    assert back.interpolate(6.0, 0.0, 0.0, {}, altitude=40e3)["CD"] == pytest.approx(
        db.interpolate(6.0, 0.0, 0.0, {}, altitude=40e3)["CD"]
    )
