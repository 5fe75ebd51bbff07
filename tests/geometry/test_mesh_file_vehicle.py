"""A vehicle from the user's own mesh file (``family = "mesh"``): read, scaled, rotated and checked on
every load; flown through the chain like a family's; bad files refused in one line."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.cases.flight import run_simulation
from reentry.config import CaseFileError, parse_case
from reentry.geometry.io import read_mesh, write_mesh
from reentry.geometry.primitives import sphere_cone

CASE = {
    "vehicle": {
        "name": "imported probe",
        "family": "mesh",
        "mesh_file": "probe.stl",
        "mesh_units": "mm",
        "mass_kg": 400.0,
        "reference_area_m2": 2.5,
        "reference_length_m": 1.8,
        "nose_radius_m": 0.3,
    },
    "mission": {
        "name": "entry",
        "entry": {"altitude_m": 100e3, "speed_m_s": 6500.0, "flight_path_angle_deg": -12.0},
        "guidance": {"type": "constant", "alpha_deg": 0.0},
        "stop": {"mach_min": 3.0},
        "integration": {"method": "RK4", "step_s": 1.0},
    },
}


@pytest.fixture
def probe_stl(tmp_path):
    m = sphere_cone(0.3, np.radians(45.0), 0.9, 16)
    write_mesh(m.scaled(1000.0), tmp_path / "probe.stl")  # the file in millimetres
    return m, tmp_path


def test_mesh_file_vehicle_flies_like_the_family(probe_stl):
    m, folder = probe_stl
    tr = run_simulation(parse_case(CASE), folder)
    assert tr.stop_reason == "Mach threshold" and np.isfinite(tr.heat_flux).all()
    # read back in metres: the same surface as the primitive (binary STL stores float32: 1e-6)
    back = read_mesh(folder / "probe.stl").scaled(0.001)
    assert back.wetted_area == pytest.approx(m.wetted_area, rel=1e-6)


def test_bad_mesh_files_are_one_line_errors(probe_stl, tmp_path):
    m, folder = probe_stl
    inverted = folder / "inverted.stl"
    write_mesh(m.flipped(), inverted)
    (folder / "noise.stl").write_bytes(np.random.default_rng(1).bytes(3000))
    opened = folder / "open.stl"
    write_mesh(m.subset(np.arange(m.n_panels) > 5), opened)
    for name, what in (("inverted.stl", "inward"), ("noise.stl", "not an STL"), ("open.stl", "not closed")):
        bad = {**CASE, "vehicle": {**CASE["vehicle"], "mesh_file": name}}
        with pytest.raises(CaseFileError, match=what) as exc:
            run_simulation(parse_case(bad), folder)
        assert "vehicle.mesh_file" in str(exc.value) and "\n" not in str(exc.value)
    with pytest.raises(CaseFileError, match="mesh_file go together"):
        parse_case({**CASE, "vehicle": {**CASE["vehicle"], "family": "sphere"}})
