"""Every value inside a family's bounds builds: a closed, outward-oriented mesh, or a
:class:`ParameterError` from the family's own cross-parameter rules (never a failed union or another
mesh error). Property test over all families, a few examples each (the mesh resolution is kept at or
below the family default, panel sizes at or above it, so that each example takes about a second)."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from reentry.errors import ParameterError
from reentry.geometry.families import FAMILIES


def _bounds(field: dataclasses.Field) -> tuple[float, float]:
    m = field.metadata
    lo = m["ge"] if m.get("ge") is not None else m["gt"]
    hi = m["le"] if m.get("le") is not None else m["lt"]
    return lo, hi


def _strategy(field: dataclasses.Field) -> st.SearchStrategy:
    if isinstance(field.default, bool):
        return st.booleans()
    lo, hi = _bounds(field)
    m = field.metadata
    if isinstance(field.default, int):
        if field.name == "n_theta":
            hi = field.default  # around the body: finer only costs time
        return st.integers(int(lo), int(hi))
    if field.name.startswith("panel_size"):
        lo = field.default  # coarser panels only, for the same reason
    # a fraction of the range, not raw floats: an open bound (> 0) is approached to 1e-3 of the range,
    # not to a denormal
    u_min = 1e-3 if m.get("gt") is not None else 0.0
    u_max = 1.0 - 1e-3 if m.get("lt") is not None else 1.0
    return st.floats(u_min, u_max).map(lambda u: lo + u * (hi - lo))


def _values(family: str) -> st.SearchStrategy:
    fields = dataclasses.fields(FAMILIES[family].parameters)
    return st.fixed_dictionaries({f.name: _strategy(f) for f in fields})


def _builds(family: str, values: dict) -> None:
    fam = FAMILIES[family]
    try:
        params = fam.parse(values)
    except ParameterError:
        assume(False)  # a cross-parameter rule refused it, with the parameter's name: allowed
    mesh = fam.build(params)
    assert mesh.is_closed and mesh.is_consistently_oriented and mesh.volume > 0.0


FAMILY_CASES = list(FAMILIES)


@pytest.mark.parametrize("family", FAMILY_CASES)
def test_every_value_inside_the_bounds_builds(family):
    @settings(
        max_examples=4, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.filter_too_much]
    )
    @given(_values(family))
    def check(values):
        _builds(family, values)

    check()


@pytest.mark.parametrize(
    "values",
    [
        {"fin_thickness_ratio": 0.04},
        {"fin_thickness_ratio": 0.15},
        {"fin_resolution": 32},
        {"fin_thickness_ratio": 0.04, "fin_resolution": 32, "front_fin_deg": -90.0, "rear_fin_deg": -60.0},
        {"fin_thickness_ratio": 0.15, "fin_resolution": 32, "front_fin_deg": 90.0, "rear_fin_deg": 120.0},
    ],
)
def test_starship_union_at_thin_thick_and_fine_fins(values):
    _builds("starship", values)
