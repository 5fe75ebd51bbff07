"""000 §3.4–3.6 thermal model on the glider entry (examples/cases/heating_000_glider.toml): RCC on nose,
leading edges and belly, LI-900 elsewhere, bi-linear thickness law with the nose thickness as the design
variable, radiative-equilibrium outer wall T_w2 imposed on 1D conduction with an adiabatic inner wall
T_w1, leeward panels at a fixed wall temperature, limits 1920 K (RCC) and 1644 K (T_w1)."""

from pathlib import Path

import numpy as np
import pytest

from reentry.cases.build import tps_options
from reentry.cases.heating import run_heating
from reentry.config import load_case
from reentry.constants import STEFAN_BOLTZMANN
from reentry.thermal.design import tps_thickness
from reentry.thermal.materials import material

CASE = Path(__file__).resolve().parents[2] / "examples" / "cases" / "heating_000_glider.toml"


@pytest.fixture(scope="module")
def result():
    case = load_case(CASE)
    return case, run_heating(case, CASE.parent, str(CASE))


def test_radiative_equilibrium_wall_and_limits_000(result):
    _, h = result
    v = h.summary()
    rcc = material("RCC")
    # T_w2 at the stagnation point is the radiative-equilibrium temperature of its peak flux (closed form)
    t_eq = (v["peak_stagnation_heat_flux_W_m2"] / (STEFAN_BOLTZMANN * rcc.emissivity)) ** 0.25
    assert v["peak_stagnation_temperature_K"] == pytest.approx(t_eq, rel=2e-3)
    assert v["material_limits"]["RCC"]["limit_K"] == 1920.0
    assert v["material_limits"]["LI900"]["limit_K"] == 1644.0
    assert v["inner_wall_limit_K"] == 1644.0
    # the adiabatic inner wall lags the outer wall but stays below it
    assert 300.0 < v["inner_wall_max_temperature_K"] < v["max_surface_temperature_K"]
    assert v["fixed_temperature_leeward_panels"] > 0
    assert v["tps_mass_kg"] == pytest.approx(sum(v["tps_mass_by_material_kg"].values()))


def test_bilinear_law_field_and_nose_thickness_design_variable_000(result):
    case, h = result
    spec = case.thermal
    th = h.fields["tps_thickness_m"]
    mesh = h.mesh
    x = mesh.centroids[:, 0] - mesh.bounding_box[0, 0]
    windward = h.fields["peak_heat_flux_W_m2"] > 0.0
    aft = x > spec.bilinear_break_station * mesh.length
    assert th.max() <= spec.nose_thickness_m + 1e-12
    assert np.allclose(
        th[aft & (th > spec.bilinear_body_ratio * spec.nose_thickness_m * 0.75)],
        spec.bilinear_body_ratio * spec.nose_thickness_m,
    )
    assert np.all(th[aft & ~windward] <= spec.bilinear_body_ratio * spec.nose_thickness_m)
    # the thickness field, hence the TPS mass, is linear in the design variable
    nose = np.isin(mesh.tags, spec.nose_tags)
    wind = np.ones(mesh.n_panels, bool)
    double = spec.model_copy(update={"nose_thickness_m": 2.0 * spec.nose_thickness_m})
    one, two = tps_options(spec, str(CASE)), tps_options(double, str(CASE))
    assert np.allclose(tps_thickness(mesh, two, wind, nose), 2.0 * tps_thickness(mesh, one, wind, nose))
