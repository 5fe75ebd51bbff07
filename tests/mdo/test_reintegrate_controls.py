"""The re-integration flies an optimum's controls as its transcription represents them
(reentry.mdo.collocation.reintegrate.InterpolatedControls)."""

import numpy as np
import pytest

from reentry.mdo.collocation.reintegrate import InterpolatedControls
from reentry.mdo.collocation.result import PhaseSolution


def _phase(t, alpha):
    return PhaseSolution("p", t, {}, {"alpha": alpha, "bank": np.zeros_like(t)}, {})


def test_hermite_simpson_controls_are_each_intervals_quadratic():
    """Nodes at 0, 1, 3 s with midpoints: a control quadratic in each interval (a different quadratic in
    each) is reproduced exactly between the points; the linear form misses it between them."""
    t = np.array([0.0, 0.5, 1.0, 2.0, 3.0])
    first, second = (lambda x: 1.0 + 2.0 * x - 3.0 * x * x), (lambda x: -1.5 + 0.5 * x + x * x)
    alpha = np.array([first(0.0), first(0.5), first(1.0), second(2.0), second(3.0)])
    alpha[2] = second(1.0)  # the node between them: both quadratics must agree there
    assert first(1.0) == pytest.approx(second(1.0))
    hs = InterpolatedControls(_phase(t, alpha), method="hermite-simpson")
    lin = InterpolatedControls(_phase(t, alpha))
    tt = np.linspace(0.0, 3.0, 31)
    exact = np.where(tt <= 1.0, first(tt), second(tt))
    np.testing.assert_allclose(hs.at(tt, alpha), exact, rtol=0, atol=1e-12)
    np.testing.assert_allclose(hs.at(t, alpha), alpha, rtol=0, atol=1e-12)
    assert np.max(np.abs(lin.at(tt, alpha) - exact)) > 0.05


def test_hermite_simpson_controls_need_an_odd_count_of_points():
    t = np.array([0.0, 0.5, 1.0, 2.0])
    with pytest.raises(ValueError, match="2N \\+ 1"):
        InterpolatedControls(_phase(t, np.zeros(4)), method="hermite-simpson")
