"""The arrangement of response-surface samples and the weights (001 §II.D: "the arrangement of the sample
inputs s_i and the values of β_j and w_i are optimized"): the power function of a Gaussian surface, the
infill that adds samples where it is largest (reentry.mdo.surrogates.power_function, infill), and the
ridge smoothing chosen by leave-one-out (fit_surface(smoothing=...))."""

import numpy as np
import pytest

from reentry.errors import InputError
from reentry.mdo.surrogates import (
    SMOOTHING,
    ResponseSurface,
    fit_surface,
    infill,
    latin_hypercube,
    leave_one_out_error,
    nmse,
    power_function,
)


def _fit(s, lo, hi, epsilons=None):
    y = np.sin(3.0 * s[:, 0]) + s[:, -1] ** 2
    return fit_surface(s, y, lo, hi, **({} if epsilons is None else {"epsilons": epsilons}))


def test_one_centre_power_function_in_closed_form():
    """One Gaussian centre: K = 1, k(x) = exp(−ε² |x − c|²) in the unit box, so P² = 1 − exp(−2 ε² r²)."""
    lo, hi = np.zeros(2), np.array([2.0, 4.0])
    rs = _fit(np.array([[0.5, 1.0], [1.5, 3.0], [1.0, 0.5]]), lo, hi, epsilons=(1.3,))
    one = type(rs)(rs.names, lo, hi, rs.epsilon, rs.centres[:1], rs.weights[:1], 0.0, 0.0)
    x = np.array([[0.5, 1.0], [1.0, 2.0], [2.0, 4.0], [0.0, 3.0]])
    r2 = np.sum(((x - [0.5, 1.0]) / (hi - lo)) ** 2, axis=1)
    np.testing.assert_allclose(power_function(one, x), 1.0 - np.exp(-2.0 * 1.3**2 * r2), rtol=0, atol=1e-12)


def test_power_function_vanishes_at_the_samples_and_nears_one_far_from_them():
    lo, hi = np.zeros(5), np.ones(5)
    s = latin_hypercube(20, lo, hi, seed=1)
    rs = _fit(s, lo, hi, epsilons=(2.0,))  # narrow enough that 20 samples leave the box undetermined
    assert np.all(power_function(rs, s) < 1e-6)
    away = np.random.default_rng(3).uniform(lo, hi, (200, 5))
    p = power_function(rs, away)
    assert np.all((p >= 0.0) & (p <= 1.0)) and p.max() > 0.05
    assert power_function(rs, np.full((1, 5), 20.0))[0] > 1.0 - 1e-9
    # a point taken as an extra centre is determined there
    assert power_function(rs, away[:1], extra=away[:1])[0] < 1e-6 < p[0]


def test_infill_fills_the_largest_gap_first_and_spreads_a_batch():
    """Samples on [0, 0.3] of [0, 1]: the first pick is the far end; the second, with the first taken as
    a centre, falls in the gap between (not next to either)."""
    lo, hi = np.zeros(1), np.ones(1)
    rs = _fit(np.array([[0.0], [0.1], [0.2], [0.3]]), lo, hi, epsilons=(2.0,))
    cand = np.linspace(0.0, 1.0, 101)[:, None]
    first, second = cand[infill([rs], cand, 2), 0]
    assert first == 1.0
    assert 0.4 < second < 0.9


def test_infill_lowers_the_largest_power_function_below_random_points():
    """Ten points added to six by infill leave a smaller worst power function over the box than ten
    random ones (the factor that bounds the interpolation error)."""
    lo, hi = np.zeros(2), np.ones(2)
    s = latin_hypercube(6, lo, hi, seed=2)
    rs = _fit(s, lo, hi, epsilons=(3.0,))
    rng = np.random.default_rng(5)
    cand = rng.uniform(lo, hi, (2000, 2))
    grid = np.stack(np.meshgrid(np.linspace(0, 1, 41), np.linspace(0, 1, 41)), axis=-1).reshape(-1, 2)
    chosen = cand[infill([rs, rs], cand, 10)]
    random = rng.uniform(lo, hi, (10, 2))
    worst_infill = power_function(rs, grid, extra=chosen).max()
    worst_random = power_function(rs, grid, extra=random).max()
    assert worst_infill < 0.5 * worst_random


@pytest.mark.parametrize("n, bad", [(0, False), (11, False), (2, True)])
def test_infill_refuses_bad_requests(n, bad):
    lo, hi = np.zeros(2), np.ones(2)
    rs = _fit(latin_hypercube(6, lo, hi, seed=2), lo, hi)
    cand = np.random.default_rng(0).uniform(lo, hi, (10, 2))
    if bad:
        cand[3, 1] = np.nan
    with pytest.raises(InputError, match="infill"):
        infill([rs], cand, n)


def test_ridge_leave_one_out_in_closed_form_is_the_refit_without_each_sample():
    """Rippa's formula with the ridge, c_i / ((K + λ I)⁻¹)_ii, against refitting on the other samples."""
    lo, hi = np.zeros(3), np.ones(3)
    x = latin_hypercube(12, lo, hi, seed=4)
    y = np.sin(3.0 * x[:, 0]) + x[:, 1] * x[:, 2] - 0.4
    eps, lam = np.array([1.5, 2.0, 1.0]), 1e-3
    z = x * eps
    k = np.exp(-np.sum((z[:, None] - z[None]) ** 2, axis=-1))
    errors = []
    for i in range(12):
        keep = np.arange(12) != i
        w = np.linalg.solve(k[np.ix_(keep, keep)] + lam * np.eye(11), y[keep])
        errors.append(y[i] - k[i, keep] @ w)
    expected = float(np.mean(np.square(errors)))
    assert leave_one_out_error(x, y, eps, lam) == pytest.approx(expected, rel=1e-9)
    assert leave_one_out_error(x, y, eps, 0.0) != pytest.approx(expected, rel=1e-3)


def test_smoothing_passes_beside_scattered_samples():
    """Samples of a smooth function with a scatter of 2 % of its spread (as the subsonic panel method's
    forces scatter): the ridge chosen by leave-one-out is > 0 and the surface is nearer the smooth
    function on held-out points than the interpolating one."""
    lo, hi = np.zeros(3), np.ones(3)
    s = latin_hypercube(40, lo, hi, seed=6)

    def f(p):
        return np.sin(2.0 * p[:, 0]) + p[:, 1] ** 2 + 0.5 * p[:, 2]

    y = f(s) + 0.02 * np.std(f(s)) * np.random.default_rng(8).standard_normal(40)
    test = np.random.default_rng(9).uniform(lo, hi, (300, 3))
    exact = fit_surface(s, y, lo, hi, anisotropic=False)
    smooth = fit_surface(s, y, lo, hi, anisotropic=False, smoothing=SMOOTHING)
    assert exact.smoothing == 0.0 and smooth.smoothing > 0.0
    assert nmse(smooth(test), f(test)) < 0.8 * nmse(exact(test), f(test))
    back = ResponseSurface.from_dict(smooth.to_dict())
    assert back.smoothing == smooth.smoothing
    np.testing.assert_array_equal(back(test), smooth(test))
    with pytest.raises(InputError, match="smoothing"):
        fit_surface(s, y, lo, hi, smoothing=(0.0, -1e-6))
    with pytest.raises(InputError, match="smoothing"):
        ResponseSurface.from_dict(smooth.to_dict() | {"smoothing": -1.0})


def test_xv_model_smooths_the_panel_methods_mach_numbers_only():
    """fit_xv_model(smoothed_up_to_mach=1.1): the surfaces at 001 Table 2's Mach 0.3–1.1 take their ridge
    from SMOOTHING (> 0 on forces with a 2 % scatter), those at Mach 3–6 interpolate."""
    from reentry.mdo.xv_aero import XV_MACH, XV_OUTPUTS, fit_xv_model

    lo, hi = np.array([1.35, 0.26, 2.5, 2.1, 45.0]), np.array([2.10, 0.46, 5.0, 2.9, 62.0])
    s = latin_hypercube(20, lo, hi, seed=3)
    u = (s - lo) / (hi - lo)
    base = np.sin(2.0 * u[:, 0]) + u[:, 1] * u[:, 3] + 0.5 * u[:, 4]
    scatter = 0.02 * np.std(base) * np.random.default_rng(1).standard_normal(20)
    forces = {
        key: np.repeat((base + scatter)[:, None, None], len(XV_MACH), 1).repeat(4, 2) for key in XV_OUTPUTS
    }
    model = fit_xv_model(s, forces, lo, hi, XV_MACH, anisotropic=False, smoothed_up_to_mach=1.1)
    for per_mach in model.surfaces:
        for m, row in zip(XV_MACH, per_mach, strict=True):
            for rs in row:
                if m <= 1.1:
                    assert rs.smoothing in SMOOTHING and rs.smoothing > 0.0
                else:
                    assert rs.smoothing == 0.0
