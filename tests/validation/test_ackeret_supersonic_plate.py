"""Low supersonic Mach numbers (1.2–2) with the inclination methods the seeds use there (tangent wedge
and Prandtl–Meyer; 000 shows they hold at M = 2): a thin flat plate's lift against Ackeret's linear
theory C_L = 4α / √(M² − 1) (Ackeret 1925; e.g. Anderson, *Modern Compressible Flow*, §9.3)."""

import math

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel, SurfaceMethods, inclination_coefficients
from reentry.geometry.primitives import flat_plate


@pytest.mark.parametrize(
    ("mach", "alpha_deg", "tolerance"),
    [
        (1.5, 2.0, 0.03),
        (1.5, 5.0, 0.03),
        (2.0, 2.0, 0.03),
        (2.0, 5.0, 0.03),
        (1.2, 2.0, 0.03),
        (1.2, 5.0, 0.10),
    ],
)
def test_flat_plate_lift_ackeret(mach, alpha_deg, tolerance):
    """Within 3 % of linear theory while the windward shock is attached; at Mach 1.2 and 5°, past the
    wedge's detachment (about 3.9°), the continued branch stays within 10 % (measured +7.6 %; the former
    switch to modified Newtonian gave −57 %)."""
    model = PressureModel(SurfaceMethods("tangent_wedge", "prandtl_meyer"), base_tags=())
    c = inclination_coefficients(flat_plate(), FlightConditions.grid(mach, math.radians(alpha_deg)), model)
    ackeret = 4.0 * math.radians(alpha_deg) / math.sqrt(mach**2 - 1.0)
    assert float(c.CL[0]) == pytest.approx(ackeret, rel=tolerance)
    assert np.isfinite(c.CD).all()
