"""Plausibility checks of a validated case file: values that pass the schema's bounds but look like a
unit mistake (radians in a ``_deg`` key, km/s in ``speed_m_s``). They are warnings, not errors — the
value may be meant — and the command line prints each one as a line on stderr, so none flies silently.
"""

from __future__ import annotations

import math

from reentry.config.schema import CaseFile

#: an entry interface slower than this [m/s] is most likely a speed given in km/s
MIN_ENTRY_SPEED_M_S = 1000.0
#: a non-zero flight-path angle smaller than this [deg] is most likely one given in radians
MIN_FLIGHT_PATH_ANGLE_DEG = 0.1
#: non-zero angles of attack or bank all below this [deg] (≈ π/2, ≈ 92°) look like radians
RADIAN_LIKE_DEG = 1.6


def plausibility_warnings(case: CaseFile) -> list[str]:
    """One sentence per suspicious value, naming its key, the value and the likely mistake."""
    out: list[str] = []
    if case.mission is None:
        return out
    e = case.mission.entry
    if e.speed_m_s < MIN_ENTRY_SPEED_M_S:
        out.append(
            f"mission.entry.speed_m_s = {e.speed_m_s:g}: an entry speed below "
            f"{MIN_ENTRY_SPEED_M_S:g} m/s — was it given in km/s?"
        )
    gamma = e.flight_path_angle_deg
    if 0.0 < abs(gamma) < MIN_FLIGHT_PATH_ANGLE_DEG:
        out.append(
            f"mission.entry.flight_path_angle_deg = {gamma:g}: below {MIN_FLIGHT_PATH_ANGLE_DEG:g}° — "
            f"was it given in radians ({math.degrees(gamma):.3g}°)?"
        )
    g = case.mission.guidance
    if g.type == "constant":
        out += _radian_like("mission.guidance.alpha_deg", [g.alpha_deg])
    elif g.type == "schedule":
        out += _radian_like("mission.guidance.schedule_alpha_deg", g.schedule_alpha_deg)
        out += _radian_like("mission.guidance.schedule_bank_deg", g.schedule_bank_deg or [])
    return out


def _radian_like(key: str, values: list[float]) -> list[str]:
    """A warning when the key's non-zero angles are all smaller than :data:`RADIAN_LIKE_DEG`."""
    nonzero = [v for v in values if v != 0.0]
    if not nonzero or max(abs(v) for v in nonzero) >= RADIAN_LIKE_DEG:
        return []
    shown = ", ".join(f"{v:g}" for v in values)
    as_deg = ", ".join(f"{math.degrees(v):.3g}" for v in values)
    return [
        f"{key} = {shown}: every angle below {RADIAN_LIKE_DEG:g}° — were they given in radians ({as_deg}°)?"
    ]
