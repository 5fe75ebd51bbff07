"""The base of every case-file table: frozen, unknown keys refused, NaN and inf refused."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, str_strip_whitespace=True)


Positive = Annotated[float, Field(gt=0.0)]
