"""The flagship study (examples/studies/glider_pareto.toml, seed 000 §3) at 000 Table 3's configurations:
every one builds and flies the chain; the mass model closes on the flight mass; B, C and D meet 000's
§3.6 constraints at a 30° bank (A, the shortest and sharpest-nosed, exceeds the RCC limit and the
dynamic pressure there — 000 does not give the bank of its designs)."""

from __future__ import annotations

from pathlib import Path

import pytest

from reentry.cases import build
from reentry.config import load_case
from reentry.mdo import evaluate

STUDY = Path(__file__).resolve().parents[2] / "examples" / "studies" / "glider_pareto.toml"
# 000 Table 3: total length [m], nose radius [m], winglet bent angle [deg], span [m]
TABLE_3 = {"A": (8.15, 0.379, 0.9, 8.2), "B": (9.252, 0.469, 40.0, 8.6), "C": (9.212, 0.446, 13.0, 8.5),
           "D": (10.122, 0.598, 37.0, 9.0)}  # fmt: skip


@pytest.fixture(scope="module")
def study():
    case = load_case(STUDY)
    return build.study(case, STUDY.parent, str(STUDY))


@pytest.fixture(scope="module")
def table_3(study):
    return {k: study.evaluate((ln, w, rn, th, 0.38, 30.0, 0.05)) for k, (ln, rn, th, w) in TABLE_3.items()}


def test_configuration_b_closes_at_000_mass(study, table_3):
    b = table_3["B"]
    assert b.feasible, b.reason
    # the study's fixed mass is set so that B closes at 000's 12,105 kg: the closure must reproduce it
    assert b.objectives[0] == pytest.approx(12105.0, rel=0.01)
    ev = evaluate(*study.point((9.252, 8.6, 0.469, 40.0, 0.38, 30.0, 0.05)))
    # the flight is flown at the gross mass the model estimates (closed within the study's tolerance)
    assert ev.vehicle.mass == pytest.approx(ev.mass.total, rel=0.01)
    groups = ev.mass.by_group()
    assert groups["tps"] == pytest.approx(ev.tps.mass) and ev.mass.properties is not None


def test_table_3_designs_against_000_constraints(table_3):
    for k in ("B", "C", "D"):
        assert table_3[k].feasible, (k, table_3[k].reason)
    a = table_3["A"]
    assert not a.feasible and "max_temperature_RCC_K" in a.reason
    # the largest design is the heaviest and glides farthest (000 Fig. 6: mass grows with crossrange)
    mass = {k: r.objectives[0] for k, r in table_3.items()}
    cross = {k: r.objectives[1] for k, r in table_3.items()}
    assert mass["D"] > mass["B"] > mass["A"] and cross["D"] > cross["B"]


def test_governing_panels_against_every_panel(study, table_3):
    """The study marches each zone's governing panels only (examples/studies/glider_pareto.toml:
    ``governing_panels``); against marching every panel, its constraint values agree within 2 % (the
    performance issue's check) at Table 3's configuration D."""
    import dataclasses

    tps = dataclasses.replace(study.options.tps, governing_panels=None)
    full = dataclasses.replace(study, options=dataclasses.replace(study.options, tps=tps))
    x = (10.122, 9.0, 0.598, 37.0, 0.38, 30.0, 0.05)
    every = full.evaluate(x)
    assert every.constraints == pytest.approx(table_3["D"].constraints, rel=0.02)
    assert every.objectives == pytest.approx(table_3["D"].objectives, rel=0.02)
