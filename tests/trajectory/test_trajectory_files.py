"""Trajectory files other tools read: CF attributes in netCDF, units in the CSV header, atomic writes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reentry.guidance import ConstantAttitude
from reentry.trajectory import ConstantAero, EntryState, StopConditions, VehicleModel, simulate
from reentry.trajectory.result import SERIES_UNITS, Trajectory

VEH = VehicleModel(7000.0, 20.0, ConstantAero(0.5, 0.6))
INIT = EntryState(120e3, 7500.0, math.radians(-1.5), math.radians(45.0), math.radians(30.0), 0.0)


@pytest.fixture(scope="module")
def flight():
    return simulate(VEH, INIT, ConstantAttitude(math.radians(40.0), 0.5), stop=StopConditions(mach_min=5.0))


def test_every_series_has_a_unit():
    assert set(SERIES_UNITS) == {"time", *Trajectory.SERIES}


def test_netcdf_follows_cf_and_round_trips(flight, tmp_path):
    import xarray as xr

    prov = {"history": "reentry simulate case.toml -o t.nc", "case_hash_sha256": "ab" * 32}
    path = flight.to_netcdf(tmp_path / "t.nc", provenance=prov)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.nc"]  # no temporary file left
    with xr.open_dataset(path, engine="scipy") as ds:
        assert ds.attrs["Conventions"] == "CF-1.8" and ds.attrs["reentry_version"]
        assert ds.attrs["history"] == prov["history"] and ds.attrs["case_hash_sha256"] == "ab" * 32
        for name in [*ds.coords, *ds.data_vars]:
            assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
        assert ds["time"].attrs["units"] == "s" and ds["latitude"].attrs["units"] == "rad"
        assert ds["latitude_deg"].attrs["units"] == "degrees_north"
        assert ds["longitude_deg"].attrs["standard_name"] == "longitude"
        assert np.all(np.abs(ds["latitude_deg"].values) <= 90.0)
        np.testing.assert_allclose(ds["latitude_deg"].values, np.degrees(flight.latitude))
        for k in Trajectory.SERIES:
            np.testing.assert_array_equal(ds[k].values, getattr(flight, k))
        t = float(flight.time[flight.time.size // 2])
        assert float(ds["altitude"].sel(time=t)) == flight.altitude[flight.time.size // 2]


def test_csv_header_carries_units(flight, tmp_path):
    path = flight.to_csv(tmp_path / "t.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert header[:6] == [
        "time_s",
        "radius_m",
        "longitude_rad",
        "latitude_rad",
        "speed_m_s",
        "flight_path_angle_rad",
    ]
    for col in ("mass_kg", "mach", "density_kg_m3", "dynamic_pressure_Pa", "load_factor_g", "heat_flux_W_m2"):
        assert col in header
    table = np.genfromtxt(path, delimiter=",", names=True)
    np.testing.assert_allclose(table["altitude_m"], flight.altitude, rtol=1e-9)
