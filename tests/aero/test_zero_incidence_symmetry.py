"""At α = 0, β = 0 a vehicle symmetric about y = 0 has zero side force, rolling and yawing moment, and one
symmetric about z = 0 as well (a cruciform launcher, the bodies of revolution, the plate and the wedge)
zero normal force and pitching moment, in every regime (panel method, transonic blend, inclination
methods), to 1e-10 of C_A. 004's cruciform gave C_N = −0.136 at Mach 0.3 when the union's triangulation
was symmetric about y = 0 only (the thin fins' near-singular panels amplify it); it is now made
symmetric about z = 0 too. The subsonic lateral residues of the glider (C_n 4.6e-7), the flat plate
(C_Y -7e-5) and the wedge (C_Y -1.9e-4) came from three round-offs that broke the mirror image: the
surface-gradient stencils took or left a neighbour at right angles by the sign of a round-off, the
far-field switch of mirror-image influence terms fell on either side of its threshold, and the friction
force acted at the area centroids of non-planar quadrilaterals, which depend on the diagonal they are
split along (the mirror image's runs the other way). The panel method now solves a mirror-symmetric mesh
by its even and odd parts, symmetrizes the gradient and leaves out right-angle neighbours, and friction
uses order-independent centroids. Coarse meshes."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.aero import FlightConditions, PressureModel
from reentry.aero.regimes import MultiRegimeModel
from reentry.geometry import build_family

MACH = [0.3, 0.95, 3.0, 10.0]  # potential, blend, inclination (twice)
COARSE = {
    "glider": {"panel_size_m": 0.5},
    "hypersonic_xv": {"panel_size_m": 0.5, "wing_resolution": 6},
    "starship": {"n_theta": 24, "fin_resolution": 4},
    "space_rescue": {"panel_size_m": 0.4, "fin_resolution": 4},
    # 16 around (the family's least) rather than 32: the symmetry is the mesh's whatever the count, the
    # thin fins' near-singular panels that amplify a broken mirror keep their 6 per chord (worst residue
    # 1e-4 of the 1e-10 C_A bound either way; 1.5 against 2.6 CPU-s a roll angle)
    "launcher": {"n_theta": 16, "fin_resolution": 6},
}
Z_SYMMETRIC = {
    ("launcher", 0.0),
    ("launcher", 45.0),
    *((name, None) for name in ("sphere", "cone", "sphere_cone", "cylinder", "ogive", "ellipsoid")),
    *((name, None) for name in ("capsule", "flat_plate", "wedge")),
}
CASES = [(name, None) for name in COARSE if name != "launcher"] + [("launcher", 0.0), ("launcher", 45.0)]
CASES += sorted((n, r) for n, r in Z_SYMMETRIC if n != "launcher")


@pytest.mark.parametrize(("name", "roll"), CASES)
def test_no_lateral_or_normal_load_at_zero_incidence(name, roll):
    params = dict(COARSE.get(name, {}))
    if roll is not None:
        params["fin_roll_deg"] = roll
    mesh = build_family(name, params)
    c = MultiRegimeModel(mesh, PressureModel()).coefficients(FlightConditions.grid(MACH, [0.0]))
    scale = 1e-10 * np.abs(c.CA)
    for k in ("CY", "Cl", "Cn"):
        assert np.all(np.abs(getattr(c, k)) <= scale), (k, getattr(c, k))
    if (name, roll) in Z_SYMMETRIC:
        for k in ("CN", "Cm"):
            assert np.all(np.abs(getattr(c, k)) <= scale), (k, getattr(c, k))
