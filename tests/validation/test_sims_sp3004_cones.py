"""Sharp cones by the tangent-cone method: the Taylor–Maccoll solution against Sims (1964), NASA
SP-3004 tables (data/sims_sp3004/cones.csv, where each row comes from), and a cone mesh at zero incidence
carrying the cone pressure."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.aero.taylor_maccoll import cone_table, solve_cone
from reentry.geometry.primitives import cone


def _sims():
    with (Path(__file__).parent / "data" / "sims_sp3004" / "cones.csv").open() as fh:
        return list(csv.DictReader(row for row in fh if not row.startswith("#")))


@pytest.mark.parametrize("row", _sims(), ids=lambda r: f"M{r['mach']}-{r['cone_angle_deg']}deg")
def test_taylor_maccoll_against_sims_sp3004(row):
    m, c = float(row["mach"]), math.radians(float(row["cone_angle_deg"]))
    sol = solve_cone(m, c)
    # Sims's Mach numbers are nominal (set through the shock angle), hence 1e-4 rather than round-off
    assert sol.shock_angle == pytest.approx(float(row["shock_angle_rad"]), rel=1e-4)
    if row["pressure_ratio"]:
        assert sol.pressure_ratio == pytest.approx(float(row["pressure_ratio"]), rel=2e-4)
    cp_ref = float(row["cp"]) if row["cp"] else (float(row["pressure_ratio"]) - 1) / (0.7 * m**2)
    assert sol.cp == pytest.approx(cp_ref, rel=5e-3)
    # the shipped table used by the tangent-cone method, within 1 %
    assert float(cone_table()(m, c)) == pytest.approx(cp_ref, rel=1e-2)


def test_cone_mesh_at_zero_incidence_carries_the_cone_pressure():
    """A sharp cone at α = 0 with the tangent-cone method: C_A (on base area) equals the cone C_p."""
    body = cone(1.0, math.tan(math.radians(15.0)), 96)
    model = PressureModel(SurfaceMethods("tangent_cone", "zero"), base_tags=("base",))
    c = inclination_coefficients(body, FlightConditions.grid(2.0, 0.0), model)
    from reentry.aero.pressure import base_cp

    assert c.CA[0] - (-base_cp(2.0)) == pytest.approx(0.2022339, rel=0.01)  # Sims Table 9
