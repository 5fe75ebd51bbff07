"""The co-design's trim and stability check (mdo.collocation.xv_trim) against a brute-force search of the
same moment: the elevon on a fine grid between 001's limits, the α derivative by its own difference at
the setting nearest the root (the drag's δ_e² term makes the derivative vary with δ_e: interpolating it
between two settings called stable nodes of a stability-limited optimum unstable)."""

from __future__ import annotations

import numpy as np
import pytest

from reentry.mdo.collocation import xv
from reentry.mdo.collocation.result import CollocationResult, NLPSize, PhaseSolution
from reentry.mdo.collocation.xv_trim import STABILITY_TOLERANCE, trim_check, trim_summary

MACH = np.array([0.3, 0.6, 0.9, 1.5, 3.0, 5.0, 5.0, 0.4])
#: the stand-in flight's nodes; the last one's α was 10° until xv_surfaces.FIT_VERSION 3: on the ridge-fitted
#: test surfaces that node trims with ±57° of elevon only up to 0.55 l_f, short of the Mach 5 α 8° node's
#: 0.56, so that no c.g. trimmed all eight and the summary's window (last test but one) was not exercised
ALPHA = np.radians([2.0, 6.0, 9.0, 1.0, 4.0, 8.0, 0.5, 8.0])


def _flight(p, mass):
    n = MACH.size
    phase = PhaseSolution(
        "glide", np.arange(n, dtype=float), {"mass": np.full(n, mass)},
        {"alpha": ALPHA, "elevon": np.zeros(n)}, {"mach": MACH},
    )  # fmt: skip
    return CollocationResult(True, "Solve_Succeeded", "stand-in flight", 0, 0.0, (phase,), p, (),
                             NLPSize(0, 0, 0, 0), 0.0, "hermite-simpson")  # fmt: skip


def _brute(models, study, p, x_cg, mach, alpha):
    """(trims, stable) about ``x_cg`` at one node: 2,001 elevon settings, the sign change of the moment
    and the slope's central difference at the setting nearest the root."""
    e = np.linspace(*study.elevon, 2001)
    g = xv.geometry_of(p)

    def cm(a):
        lq, dq, mq = models.aero.forces(g, np.full(e.size, mach), np.full(e.size, a), e, np)
        return xv.pitching_moment(lq, dq, mq, a, x_cg, p["length"], np)

    c = cm(alpha)
    if not (c.min() <= 0.0 <= c.max()):
        return False, False
    k = int(np.argmin(np.abs(c)))
    slope = (cm(alpha + 1e-5)[k] - cm(alpha - 1e-5)[k]) / 2e-5
    return True, bool(mach <= study.stability_mach or slope <= STABILITY_TOLERANCE)


@pytest.fixture(scope="module")
def table3():
    return {**xv.TABLE3_TWO_ENGINE, "max_load_factor": 4.0}


def test_trim_and_stability_at_the_flights_cg_are_the_brute_force_search(models, table3):
    study = xv.XVStudy()
    (c,) = trim_check(_flight(table3, 3500.0), study, models)
    x_cg = xv.centre_of_gravity(study, models, table3, 3500.0, np)
    assert np.allclose(c.x_cg, x_cg, rtol=1e-12)
    expected = [_brute(models, study, table3, x_cg, m, a) for m, a in zip(MACH, ALPHA, strict=True)]
    assert c.trimmed.tolist() == [t for t, _ in expected]
    assert (c.trimmed & c.stable).tolist() == [t and s for t, s in expected]
    # the cases are mixed (a check that says the same at every node would pass a constant)
    assert 0 < c.trimmed.sum() < MACH.size


def test_the_cg_window_holds_node_by_node_and_its_edges_are_where_trim_is_lost(models, table3):
    study = xv.XVStudy()
    (c,) = trim_check(_flight(table3, 3500.0), study, models)
    rng = np.random.default_rng(3)
    for k in range(MACH.size):
        for j in rng.choice(c.grid.size, 12, replace=False):
            t, s = _brute(models, study, table3, c.grid[j], MACH[k], ALPHA[k])
            assert c.trims[k, j] == t
            assert c.stable_at[k, j] == (t and s)
    # where a node trims some c.g., the ends of its range are where a limit of the elevon just trims
    for k in np.nonzero(c.trims.any(axis=1))[0]:
        idx = np.nonzero(c.trims[k])[0]
        for j, step in ((idx[0], -1), (idx[-1], 1)):
            if 0 <= j + step < c.grid.size:
                assert not _brute(models, study, table3, c.grid[j + step], MACH[k], ALPHA[k])[0]


def test_the_alpha_window_is_where_the_flights_cg_trims_stably(models, table3):
    study = xv.XVStudy()
    (c,) = trim_check(_flight(table3, 3500.0), study, models)
    for k in range(MACH.size):
        lo, hi = c.alpha_window[k]
        if np.isnan(lo):
            continue
        for a in (lo, hi):
            assert all(_brute(models, study, table3, c.x_cg[k], MACH[k], a))
        beyond = hi + np.radians(0.5)
        if beyond <= study.alpha[1]:
            assert not all(_brute(models, study, table3, c.x_cg[k], MACH[k], beyond))


def test_the_summary_counts_the_nodes_and_says_where_the_cg_would_trim(models, table3):
    study = xv.XVStudy()
    checks = trim_check(_flight(table3, 3500.0), study, models)
    s = trim_summary(checks, study)
    (d,), (line,) = s["phases"], s["lines"]
    c = checks[0]
    assert d["nodes"] == MACH.size and d["trimmed"] == int(c.trimmed.sum())
    assert d["trimmed_and_stable"] == int((c.trimmed & c.stable).sum())
    assert d["stability_checked"] == int((MACH > study.stability_mach).sum())
    assert f"trims {d['trimmed']} of {MACH.size} nodes" in line
    every = d["cg_share_trimming_every_node"]
    assert (every is None) == (not c.trims.all(axis=0).any())
    # 001's +-10 deg cannot trim these eight nodes about any one c.g.; +-57 deg (the surfaces' linear
    # extension) can, and the window's c.g. trims each node by the brute-force search too
    assert every is None
    # (stability checked above Mach 1.2 here: on these 10-sample test surfaces a subsonic node of the
    # window is unstable, so with the study's default, every Mach number, no c.g. does it stably)
    wide = xv.XVStudy(elevon=(-1.0, 1.0), stability_mach=1.2)
    w = trim_summary(trim_check(_flight(table3, 3500.0), wide, models), wide)["phases"][0]
    lo, hi = w["cg_share_trimming_every_node_stably"]
    assert lo < hi
    everywhere = xv.XVStudy(elevon=(-1.0, 1.0))
    e = trim_summary(trim_check(_flight(table3, 3500.0), everywhere, models), everywhere)["phases"][0]
    assert e["cg_share_trimming_every_node"] == w["cg_share_trimming_every_node"]
    assert e["stability_checked"] == MACH.size and e["cg_share_trimming_every_node_stably"] is None
    x = 0.5 * (lo + hi) * table3["length"]
    assert all(all(_brute(models, wide, table3, x, m, a)) for m, a in zip(MACH, ALPHA, strict=True))


def test_the_codesign_reports_the_check_of_its_last_converged_flight_on_its_page(models, table3, tmp_path):
    """A failed trimmed step: the check of the step before it, named, in the summary (strict JSON) and on
    the HTML page; none when the study asks for neither trim nor stability."""
    import json

    from reentry.cases.codesign import _trim
    from reentry.cli.codesign import _flat
    from reentry.cli.trajopt import _html

    flight, steps = _flight(table3, 3500.0), [("design", True, 120), ("design, trimmed", False, 1000)]
    trim = _trim(xv.XVStudy(), models, flight, steps)
    assert trim["flight"] == "design" and len(trim["lines"]) == 1
    json.dumps(trim, allow_nan=False)
    s = {"message": "no solution", "parameters": {}, "masses_kg": {}, "reintegration": [], "phases": {},
         "trim": trim}  # fmt: skip
    page = _html(tmp_path / "r.html", "xv", _flat(s), []).read_text()
    (c,) = trim_check(flight, xv.XVStudy(), models)
    assert 0 < c.trimmed.sum() < MACH.size
    assert "Trim and stability along step design" in page and f"trims {c.trimmed.sum()} of 8 nodes" in page
    assert _trim(xv.XVStudy(trim=False, stability=False), models, flight, steps) is None
    assert _trim(xv.XVStudy(), models, None, steps) is None
