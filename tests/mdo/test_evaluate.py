"""One vehicle, one analysis chain: the nose radius has one source (the geometry), and the whole chain —
mesh, flight table, trajectory heating, panel heating, TPS — sees a change of it."""

from __future__ import annotations

import json
import pickle

import numpy as np
import pytest

from reentry.cases import build
from reentry.config import CaseFileError, parse_case
from reentry.errors import ParameterError
from reentry.geometry import GeometryQuantities
from reentry.geometry.vehicle import vehicle_from_mesh
from reentry.mdo import Evaluation, build_vehicle, evaluate

CASE = {
    "vehicle": {
        "name": "probe",
        "family": "sphere_cone",
        "mass_kg": 400.0,
        "parameters": {"nose_radius_m": 0.3, "half_angle_deg": 45.0, "base_radius_m": 0.9, "n_theta": 24},
    },
    "mission": {
        "name": "ballistic entry",
        "entry": {"altitude_m": 100e3, "speed_m_s": 6500.0, "flight_path_angle_deg": -12.0},
        "guidance": {"type": "constant", "alpha_deg": 0.0},
        "stop": {"mach_min": 3.0},
        "integration": {"method": "RK4", "step_s": 0.5, "output_step_s": 1.0},
    },
    "thermal": {"nose_tags": ["nose"], "time_step_s": 1.0, "cells_per_layer": 6},
}


def _chain(case_dict: dict, **parameters: float):
    case = parse_case(case_dict)
    design = build.vehicle_design(case, ".", "<test>", parameters)
    mission = build.mission(case, ".", "<test>")
    return evaluate(design, mission, build.evaluation_options(case, "<test>", tps=True))


def _coefficient(ev: Evaluation, q: np.ndarray) -> np.ndarray:
    """q / (√ρ V³): what Sutton–Graves multiplies, k R_n^-1/2."""
    tr = ev.trajectory
    return q / (np.sqrt(tr.density) * tr.speed**3)


@pytest.fixture(scope="module")
def two_noses():
    return _chain(CASE), _chain(CASE, nose_radius_m=0.6)


def test_nose_radius_from_geometry_reaches_every_heating_consumer(two_noses):
    small, large = two_noses
    assert small.vehicle.nose_radius == 0.3 and large.vehicle.nose_radius == 0.6
    assert small.vehicle.mesh.n_panels > 0 and large.vehicle.wetted_area != small.vehicle.wetted_area
    # the trajectory's Sutton–Graves stagnation flux: the coefficient scales exactly as R_n^-1/2
    k_small = _coefficient(small, small.trajectory.heat_flux)
    k_large = _coefficient(large, large.trajectory.heat_flux)
    np.testing.assert_allclose(k_large / k_small, np.sqrt(0.3 / 0.6), rtol=1e-12)
    # the panel heating's stagnation flux (Tauber, 1 − h_w/h_0 at 300 K): the same scaling
    h_s, h_l = small.heating, large.heating
    ratio_s = h_s.stagnation / (np.sqrt(small.trajectory.density) * small.trajectory.speed**3)
    ratio_l = h_l.stagnation / (np.sqrt(large.trajectory.density) * large.trajectory.speed**3)
    hw_s = 1.0 - 1004.5 * 300.0 / (1004.5 * small.trajectory.temperature + 0.5 * small.trajectory.speed**2)
    hw_l = 1.0 - 1004.5 * 300.0 / (1004.5 * large.trajectory.temperature + 0.5 * large.trajectory.speed**2)
    np.testing.assert_allclose((ratio_l / hw_l).mean() / (ratio_s / hw_s).mean(), np.sqrt(0.5), rtol=1e-9)
    # and the peak falls by about √2 (the trajectory itself changes a little with the blunter nose)
    assert large.tps.peak_stagnation_cold_wall_heat_flux / small.tps.peak_stagnation_cold_wall_heat_flux == (
        pytest.approx(np.sqrt(0.5), rel=0.05)
    )
    # the TPS is laid on the new mesh: its mass changes with it
    assert large.tps.mass != pytest.approx(small.tps.mass, rel=1e-3)
    assert large.mass.by_group()["tps"] == pytest.approx(large.tps.mass)
    # the breakdown closes on the given entry mass: TPS plus what is not yet allocated to components
    assert large.mass.total == pytest.approx(400.0, rel=1e-12)
    assert large.mass.by_group()["unallocated"] == pytest.approx(400.0 - large.tps.mass)


def test_a_tps_heavier_than_the_vehicle_is_reported_as_the_failure():
    light = {**CASE, "vehicle": {**CASE["vehicle"], "mass_kg": 5.0}}
    ev = _chain(light)
    assert not ev.feasible and "heavier than the entry mass" in ev.failure
    assert ev.mass.total == pytest.approx(ev.tps.mass)


def test_evaluation_is_picklable_and_deterministic(two_noses):
    small, _ = two_noses
    again = pickle.loads(pickle.dumps(small))
    np.testing.assert_array_equal(again.trajectory.time, small.trajectory.time)
    assert again.tps.mass == small.tps.mass
    assert _chain(CASE).tps.mass == small.tps.mass


def test_mission_nose_radius_is_refused_with_where_it_went():
    bad = {**CASE, "mission": {**CASE["mission"], "nose_radius_m": 0.3}}
    with pytest.raises(CaseFileError, match=r"mission.*vehicle") as exc:
        parse_case(bad)
    assert "\n" not in str(exc.value)


def test_explicit_nose_radius_conflicting_with_the_geometry_is_refused():
    case = parse_case(CASE)
    design = build.vehicle_design(case, ".", "<test>")
    v = build_vehicle(design)
    q = GeometryQuantities(0.3, None, 0.0, v.planform_area, v.wetted_area, v.length)
    sharp = GeometryQuantities(None, None, 0.0, v.planform_area, v.wetted_area, v.length)
    with pytest.raises(ParameterError, match="nose_radius_m"):
        vehicle_from_mesh("probe", "sphere_cone", v.parameters, v.mesh, q, 400.0, nose_radius=0.5)
    # a family without a nose radius takes the explicit one, and heating without any is a named error
    assert vehicle_from_mesh("c", "cone", {}, v.mesh, sharp, 400.0, nose_radius=0.5).nose_radius == 0.5
    with pytest.raises(ParameterError, match="nose_radius_m"):
        vehicle_from_mesh("c", "cone", {}, v.mesh, sharp, 400.0).require_nose_radius()


def test_set_nose_radius_on_the_command_line(tmp_path, capsys):
    path = tmp_path / "probe.toml"
    path.write_text(
        """
[vehicle]
name = "probe"
family = "sphere_cone"
mass_kg = 400.0
[vehicle.parameters]
nose_radius_m = 0.3
half_angle_deg = 45.0
base_radius_m = 0.9
n_theta = 24
[mission]
name = "ballistic entry"
[mission.entry]
altitude_m = 100000.0
speed_m_s = 6500.0
flight_path_angle_deg = -12.0
[mission.guidance]
type = "constant"
alpha_deg = 0.0
[mission.stop]
mach_min = 3.0
[mission.integration]
method = "RK4"
step_s = 0.5
[thermal]
time_step_s = 1.0
cells_per_layer = 6
"""
    )

    from reentry.cli.main import main

    def run(*extra):  # in-process: the command's options and output, not the process, are tested here
        assert main(["heating", str(path), "--json", *extra]) == 0
        return json.loads(capsys.readouterr().out)

    base, big = run(), run("--set", "nose_radius_m=0.6")
    q0, q1 = (s["peak_stagnation_cold_wall_heat_flux_W_m2"] for s in (base, big))
    assert q1 / q0 == pytest.approx(np.sqrt(0.5), rel=0.05)
    assert big["tps_mass_kg"] != pytest.approx(base["tps_mass_kg"], rel=1e-3)
    assert main(["heating", str(path), "--set", "nose_radius_m=-1"]) == 2
    err = capsys.readouterr().err
    assert "nose_radius_m" in err and len(err.strip().splitlines()) == 1
