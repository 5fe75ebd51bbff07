"""The base of every case-file table: frozen, unknown keys refused, NaN and inf refused; and the
plausible ranges shared by several tables (each a physical bound with a wide margin, so that a value
outside is a mistake — 1e300, 5e-324 — not a design)."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, str_strip_whitespace=True)


Positive = Annotated[float, Field(gt=0.0)]
#: a number without a narrower physical range, still bounded: |x| <= 1e12
Bounded = Annotated[float, Field(ge=-1e12, le=1e12)]
#: an angle [deg], -360..360
Angle = Annotated[float, Field(ge=-360.0, le=360.0)]
#: a planet-relative speed [m/s], 0..20000
Speed = Annotated[float, Field(ge=0.0, le=2.0e4)]
#: a drag acceleration [m/s^2], 0..1e4 (about 1000 g)
Drag = Annotated[float, Field(gt=0.0, le=1.0e4)]
#: a geometric altitude [m], -1e4..1e7
Altitude = Annotated[float, Field(ge=-1.0e4, le=1.0e7)]
#: a positive multiplying factor, 0..1e3
Factor = Annotated[float, Field(gt=0.0, le=1.0e3)]
#: a body-axis coordinate [m], -1e4..1e4
Length = Annotated[float, Field(ge=-1.0e4, le=1.0e4)]
#: the most values one grid axis may hold (a range with stop = 1e300 is refused, not expanded)
MAX_AXIS_VALUES = 1_000_000
