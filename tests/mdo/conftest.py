"""Fixtures shared by the co-design tests (seed 001)."""

from pathlib import Path

import pytest

from reentry.mdo.collocation import xv

XV_SAMPLES = Path(__file__).parent / "data" / "xv_surface_samples.json"


@pytest.fixture(scope="session")
def samples():
    """The 10 sampled vehicles of tests/mdo/data/xv_surface_samples.json."""
    out = xv.load_samples(XV_SAMPLES, {"test": "10 samples, seed 5, two engines"})
    assert out is not None
    return out


@pytest.fixture(scope="session")
def models(samples):
    """The study's models on 10 sampled vehicles (tests/mdo/data/xv_surface_samples.json, written by
    xv.sample_surfaces on the family's default mesh: Latin hypercube seed 5 in the sampling box of
    SURFACES_VERSION 6, c_w 2.25-3.55 m: four of them lie beyond today's 2.92 m, outside the unit box the
    fit normalizes by. The tests' figures were measured on these vehicles)."""
    from reentry.atmosphere import US76_ATMOSPHERE
    from reentry.mdo.collocation.models import SmoothAtmosphere
    from reentry.mdo.collocation.propulsion import SmoothPropulsion
    from reentry.trajectory.propulsion import precooled_turbojet

    aero, geometry = xv.fit_surfaces(samples)
    air = SmoothAtmosphere.of(US76_ATMOSPHERE, (-2000.0, 60_000.0))
    return xv.XVModels(aero, geometry, SmoothPropulsion.of(precooled_turbojet()), air)
