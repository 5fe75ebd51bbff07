"""Results checked before they are printed: a NaN or inf anywhere in a summary, or a physically
impossible value (a load factor above :data:`MAX_LOAD_FACTOR_G`), is an error naming the quantity
instead of a number a user might take at face value."""

from __future__ import annotations

import math

from reentry.cli.common import UserError

#: no vehicle, crew or structure survives this [g]; a flight reporting more left its models' range
#: (an entry at 0 m at orbital speed gives 11,161 g)
MAX_LOAD_FACTOR_G = 1000.0


def _non_finite(value, key: str) -> str | None:
    """The key path of the first NaN or inf in ``value`` (dicts and lists walked), else ``None``."""
    if isinstance(value, float) and not math.isfinite(value):
        return key
    if isinstance(value, dict):
        return next(
            (k for k2, v in value.items() if (k := _non_finite(v, f"{key}.{k2}" if key else k2))), None
        )
    if isinstance(value, list | tuple):
        return next((k for i, v in enumerate(value) if (k := _non_finite(v, f"{key}[{i}]"))), None)
    return None


def check_result(result, what: str, unavailable: tuple[str, ...] = ()):
    """``result`` (a summary dict or a list of rows) if every number in it is finite and plausible,
    else a one-line :class:`UserError` naming the quantity and the likely cause. The top-level keys in
    ``unavailable`` are quantities the inputs may not give at all (a heat flux without a nose radius):
    NaN there becomes ``None`` (JSON null, "–" in a table), not an error."""
    if isinstance(result, dict):
        for k in unavailable:
            v = result.get(k)
            if isinstance(v, float) and math.isnan(v):
                result[k] = None
    bad = _non_finite(result, "")
    if bad is not None:
        raise UserError(
            f"{what}: the result {bad} is not a finite number — the inputs lie outside the models' range"
        )
    g = result.get("peak_load_factor_g") if isinstance(result, dict) else None
    if isinstance(g, float) and g > MAX_LOAD_FACTOR_G:
        raise UserError(
            f"{what}: peak load factor {g:.4g} g exceeds {MAX_LOAD_FACTOR_G:g} g, beyond any vehicle — "
            "check the entry state (altitude, speed, flight-path angle), the mass and the atmosphere"
        )
    return result
