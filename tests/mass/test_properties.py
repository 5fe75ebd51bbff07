"""Centre of gravity and inertia from component placement against closed forms."""

import numpy as np
import pytest

from reentry.errors import InputError
from reentry.mass import mass_properties, point_mass, solid_box, solid_cylinder, thin_plate


def test_two_point_masses_cg_and_inertia():
    p = mass_properties([point_mass("a", 2.0, [0, 0, 0]), point_mass("b", 1.0, [3, 0, 0])])
    assert p.mass == 3.0
    np.testing.assert_allclose(p.cg, [1.0, 0, 0])
    # I_yy = I_zz = Σ m d² = 2·1² + 1·2² = 6; I_xx = 0
    np.testing.assert_allclose(p.inertia, np.diag([0.0, 6.0, 6.0]), atol=1e-12)


def test_box_split_in_halves_equals_the_box():
    whole = mass_properties([solid_box("w", 6.0, [1, 2, 3], [2.0, 1.0, 0.5])])
    halves = mass_properties(
        [solid_box("l", 3.0, [0.5, 2, 3], [1.0, 1.0, 0.5]), solid_box("r", 3.0, [1.5, 2, 3], [1.0, 1.0, 0.5])]
    )
    np.testing.assert_allclose(halves.cg, whole.cg)
    np.testing.assert_allclose(halves.inertia, whole.inertia, atol=1e-12)
    np.testing.assert_allclose(whole.inertia, 6.0 / 12.0 * np.diag([1.25, 4.25, 5.0]))


def test_cylinder_closed_form_and_parallel_axis():
    m, r, h = 10.0, 0.5, 4.0
    c = solid_cylinder("c", m, [0, 0, 0], r, h, "x")
    transverse = m * (3 * r * r + h * h) / 12
    np.testing.assert_allclose(np.diag(c.inertia), [m * r * r / 2, transverse, transverse])
    p = mass_properties([c, point_mass("tip", 0.0, [2, 0, 0])])
    np.testing.assert_allclose(p.inertia, c.inertia)
    shifted = mass_properties(
        [solid_cylinder("c", m, [0, 1.0, 0], r, h, "z"), point_mass("o", m, [0, -1.0, 0])]
    )
    np.testing.assert_allclose(shifted.cg, 0.0, atol=1e-15)
    # z-axis cylinder: I_zz = m r²/2 + m·1² (own + shift), the point mass adds m·1²
    assert shifted.inertia[2, 2] == pytest.approx(m * r * r / 2 + 2 * m)


def test_thin_plate_perpendicular_axis_theorem():
    p = thin_plate("p", 3.0, [0, 0, 0], [2.0, 1.0], "z")
    assert p.inertia[2, 2] == pytest.approx(p.inertia[0, 0] + p.inertia[1, 1])


def test_inertia_is_symmetric_and_positive_for_random_placements():
    rng = np.random.default_rng(1)
    parts = [
        solid_box(f"b{i}", m, c, s)
        for i, (m, c, s) in enumerate(
            zip(rng.uniform(1, 5, 8), rng.normal(size=(8, 3)), rng.uniform(0.1, 1, (8, 3)), strict=True)
        )
    ]
    p = mass_properties(parts)
    np.testing.assert_allclose(p.inertia, p.inertia.T, atol=1e-12)
    assert np.all(p.principal_moments > 0.0)


@pytest.mark.parametrize(
    "bad",
    [
        lambda: point_mass("a", -1.0, [0, 0, 0]),
        lambda: point_mass("a", 1.0, [0, 0]),
        lambda: solid_box("a", 1.0, [0, 0, 0], [1.0, -1.0, 1.0]),
        lambda: solid_cylinder("a", 1.0, [0, 0, 0], 1.0, 1.0, "w"),
        lambda: mass_properties([]),
    ],
)
def test_bad_input_is_one_line_input_error(bad):
    with pytest.raises(InputError) as err:
        bad()
    assert "\n" not in str(err.value)
