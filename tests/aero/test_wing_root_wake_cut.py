"""The panel method on the hypersonic_xv union meshes of seed 001's response surfaces (the study's subsonic
layout: 16 panels around the fuselage, 6 along a wing chord, no engine boxes, seam slivers flipped).

Measured before these checks (α = 8°, incompressible, 12 vehicles of the study's sampling box): the
fuselage fragments that the union cuts out behind the wing-root trailing edge, on either side of the
line where the root's wake meets the fuselage, shared a vertex millimetres apart, and the least-squares
surface gradient differenced μ across the wake's strength there: C_p of −38 to −1938 on the fuselage,
L/q from −0.81 to 4.72 m² (α = 4°: 1.09 to 2.64), L(8°) − 2 L(4°) + L(0) up to −2.5 m². With the jump
cut (:func:`reentry.aero.panel_kernels._cut_pairs`) the worst fuselage C_p is −5.3 and the second
difference at most 0.14 m² (the cos α terms). Folded seam triangles no longer shed a wake, and a
gradient stencil whose neighbours lie in a line gives none (C_p of −2e7 on a seam's end face before).
"""

from __future__ import annotations

import numpy as np
import pytest

from reentry.aero.options import PotentialOptions
from reentry.aero.potential import PotentialSolver
from reentry.aero.wake import folded_panels, trailing_edges
from reentry.geometry import vehicle_mesh
from reentry.geometry.components import flip_slivers, symmetrized

#: (w_f, h_f [m], θ_f [deg], c_w [m], Λ [deg]) at l_f = 10 m, inside the study's sampling box
SHAPES = {
    "narrow_ramp": (2.128, 0.274, 4.894, 2.294, 56.978),  # C_p −1938 behind the wing root before
    "wide_swept": (2.206, 0.326, 3.980, 2.359, 58.987),  # C_p −650
}
FOLDED = (1.942, 0.336, 1.710, 2.271, 58.609)  # a 0.67° "trailing edge" between a folded seam triangle
ALPHA = np.radians([0.0, 4.0, 8.0])


def _mesh(shape):
    w, h, ramp, chord, sweep = shape
    params = {
        "fuselage_length_m": 10.0,
        "fuselage_width_m": w,
        "fuselage_height_m": h,
        "ramp_angle_deg": ramp,
        "wing_root_chord_m": chord,
        "wing_sweep_deg": sweep,
        "engine_count": 0,
        "wing_resolution": 6,
    }
    # the study's layout: 16 panels around the fuselage (reentry.mdo.xv_aero.XVMesh)
    from reentry.mdo.xv_aero import XV_SLIVER_AREA, XV_SUBSONIC_MESH

    params.update(XV_SUBSONIC_MESH.parameters(params))
    mesh = vehicle_mesh("hypersonic_xv", params)
    cleaned = flip_slivers(mesh, XV_SLIVER_AREA)
    return (symmetrized(cleaned) or cleaned).with_reference(mesh.reference)


def _lift_and_fuselage_cp(mesh, jump_cut):
    solver = PotentialSolver(mesh, PotentialOptions(base_tags=("base",)), jump_cut=jump_cut)
    d = np.stack([np.cos(ALPHA), 0.0 * ALPHA, np.sin(ALPHA)], axis=1)
    cp = solver.solve(d).cp
    cp_forces = np.where(mesh.tag_mask("base")[None, :], 0.0, cp)  # the base's own pressure aside
    force = -(cp_forces @ mesh.area_vectors)
    lift = force[:, 2] * np.cos(ALPHA) - force[:, 0] * np.sin(ALPHA)
    fuselage = np.isin(mesh.tags, ["fuselage_upper", "fuselage_lower"])
    return lift, cp[:, fuselage].min(axis=1)


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_no_suction_spike_on_the_fuselage_behind_the_wing_root(name):
    mesh = _mesh(SHAPES[name])
    lift, cp_min = _lift_and_fuselage_cp(mesh, jump_cut=True)
    print(f"\n{name}: L/q {np.round(lift, 3)} m², fuselage C_p min {np.round(cp_min, 2)}")
    assert cp_min.min() > -10.0  # the fuselage's own suction peaks are about -2
    assert lift[0] < lift[1] < lift[2]
    # lift linear in α but for the cos α terms (before: -2.5 m² on the narrow-ramp vehicle)
    assert abs(lift[2] - 2.0 * lift[1] + lift[0]) < 0.05 * lift[2]
    # the cause, seen without the cut: μ differenced across the root wake's strength
    _, cp_without = _lift_and_fuselage_cp(mesh, jump_cut=False)
    assert cp_without[2] < -100.0


def test_a_folded_seam_triangle_sheds_no_wake():
    mesh = _mesh(FOLDED)
    folded = folded_panels(mesh)
    assert 0 < folded.sum() < 10
    te = trailing_edges(mesh)  # no base wake: the fold edges of wings, elevons and tails only
    n = mesh.normals
    included = np.degrees(np.arccos(np.clip(-np.einsum("ij,ij->i", n[te.upper], n[te.lower]), -1, 1)))
    assert not folded[te.upper].any() and not folded[te.lower].any()
    assert included.min() > 1.0  # the NACA 0005 trailing edges: 6.6-7.1°; the fold's was 0.67°
