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


@pytest.mark.parametrize("method", ["linear", "hermite-simpson"])
def test_a_later_phases_controls_are_flown_from_its_start(method):
    """The simulator flies every phase from t = 0; a phase whose collocation times start at 980 s (the
    001 return after its acceleration) must be flown with its own controls from its start, not held at
    its first value until 980 s (the bug that made the 001 return's re-integration miss by 67 %)."""
    t = 980.0 + np.array([0.0, 5.0, 10.0, 15.0, 20.0])
    alpha = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    c = InterpolatedControls(_phase(t, alpha), method=method)

    class State:
        radius = np.zeros(1)

        def __init__(self, time):
            self.time = np.array([time])

    np.testing.assert_allclose(c(State(10.0)).alpha, [2.0], atol=1e-12)
    np.testing.assert_allclose(c(State(17.5)).alpha, [3.5], atol=1e-12)
