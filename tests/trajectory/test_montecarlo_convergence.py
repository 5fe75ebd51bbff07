"""Step convergence of the Monte Carlo of the 003 guided entry (issue 14): the compiled RK4 campaign at
:data:`~reentry.trajectory.montecarlo.CONVERGED_STEP` (2 s) gives the same statistics as a 0.25 s step
to :data:`TOLERANCE` (0.5 %), the same stop reasons run by run, and converges (the 2 s error is larger
than the 1 s error: the law is commanded once per step and held, a first-order hold).

Measured on the 300 runs here (seed 1, the benchmark's dispersions, benchmarks/bench_trajectory.py),
largest relative change of a statistic from the 0.25 s step's (of max(|mean|, std)): 1 s step: peak g
3.8e-4, peak q 7.7e-4, peak heat flux 1.3e-3 (peaks are sampled at the steps' starts), flight time 3.4e-4,
downrange 8.4e-4, crossrange 3.9e-4; 2 s step: 6.1e-4, 1.6e-3, 3.3e-3, 5.0e-4, 1.5e-3, 8.9e-4. On 2,000
runs the stop reasons stay identical (1994 altitude floor, 6 skip-out) at 0.25, 0.5, 1 and 2 s."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from reentry.trajectory.montecarlo import CONVERGED_STEP, Dispersions, monte_carlo

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"
#: largest relative change of a statistic (mean, p01, p50, p99) from the 0.25 s step's
TOLERANCE = 5e-3
KEYS = (
    "peak_load_factor_g",
    "peak_dynamic_pressure_Pa",
    "peak_heat_flux_W_m2",
    "flight_time_s",
    "downrange_m",
    "crossrange_m",
    "final_speed_m_s",
)


@pytest.fixture(scope="module")
def campaigns():
    from reentry.cases.flight import flight_setup
    from reentry.config import load_case

    name = "entry_003_guided.toml"
    _, _, fi = flight_setup(load_case(CASES / name), CASES, name)
    disp = Dispersions(
        speed=5.0, flight_path_angle=math.radians(0.05), heading=math.radians(0.1), mass=0.03,
        drag=0.05, density=0.15,
    )  # fmt: skip
    kw = {
        "planet": fi.planet, "atmosphere": fi.atmosphere, "stop": fi.stop, "gravity": fi.options.gravity,
        "rotation": fi.options.rotation, "heating": fi.heating,
    }  # fmt: skip
    args = (fi.model, fi.initial, fi.guidance, 300, disp, 1)
    return {s: monte_carlo(*args, step=s, **kw) for s in (0.25, 1.0, CONVERGED_STEP)}


def _errors(a, b) -> dict[str, float]:
    """largest relative difference of each output's statistics (mean, p01, p50, p99)"""
    sa, sb = a.statistics(), b.statistics()
    out = {}
    for k in KEYS:
        ref = sb[k]
        scale = max(abs(ref["mean"]), ref["std"])
        out[k] = max(abs(sa[k][q] - ref[q]) / scale for q in ("mean", "p01", "p50", "p99"))
    return out


def test_the_converged_step_keeps_the_statistics_of_a_fine_step(campaigns):
    fine, coarse = campaigns[0.25], campaigns[CONVERGED_STEP]
    assert coarse.stop_reason == fine.stop_reason
    err = _errors(coarse, fine)
    assert max(err.values()) < TOLERANCE, err
    # per run too (measured: peak g 1.6e-3, flight time 5.8 s, peak heat flux 3.9e-3)
    np.testing.assert_allclose(coarse.peak_load_factor, fine.peak_load_factor, rtol=5e-3)
    np.testing.assert_allclose(coarse.peak_heat_flux, fine.peak_heat_flux, rtol=1e-2)
    np.testing.assert_allclose(coarse.final_time, fine.final_time, atol=10.0)


def test_the_monte_carlo_converges_with_the_step(campaigns):
    """first order: halving the step from 2 s to 1 s shrinks the peak-g and range errors"""
    fine = campaigns[0.25]
    e1, e2 = _errors(campaigns[1.0], fine), _errors(campaigns[CONVERGED_STEP], fine)
    for k in ("peak_load_factor_g", "downrange_m"):
        assert 0.0 < e1[k] < e2[k], (k, e1[k], e2[k])
