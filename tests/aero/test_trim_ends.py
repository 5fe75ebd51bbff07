"""Equilibria at the ends of a sweep: a C_m that is zero to round-off there, and the sweep computed one
step beyond the range asked for."""

import numpy as np

from reentry.aero.trim import equilibria, sweep_equilibria


def test_round_off_zero_at_the_start_is_an_equilibrium_only_with_ends():
    a = np.radians(np.arange(0.0, 91.0, 1.0))
    cm = -0.1 * np.sin(a)
    cm[0] = -1e-17
    assert equilibria(a, cm) == []
    (e,) = equilibria(a, cm, ends=True)
    assert e.alpha == 0.0 and e.stable
    cm[0] = -1e-6  # a real, not round-off, C_m: no equilibrium
    assert equilibria(a, cm, ends=True) == []


def test_sweep_one_step_beyond_each_end():
    a = np.radians(np.arange(-1.0, 182.0, 1.0))  # 0..180 asked for
    cm = -0.1 * np.sin(a)  # zeros at 0 (stable) and 180 (unstable)
    eq = sweep_equilibria(a, cm)
    assert [round(float(np.degrees(e.alpha)), 9) for e in eq] == [0.0, 180.0]
    assert [e.stable for e in eq] == [True, False]
    assert (
        sweep_equilibria(np.radians(np.arange(9.0, 22.0)), -0.1 * np.sin(np.radians(np.arange(9.0, 22.0))))
        == []
    )
