"""One definition of when a flight stops, shared by :func:`.simulate`, Monte Carlo and the compiled path.

Each standard condition is a function g decreasing through zero at the stop: altitude floor
(h − h_min), skip-out (h_skip − h), speed threshold (V − V_min), Mach threshold (M − M_min); a disabled
threshold is −inf, so its g stays +inf. A step from g_old > 0 to g_new ≤ 0 crosses it, at the fraction
w = g_old / (g_old − g_new) of the step (linear in the state). The functions use arithmetic only, so
numba compiles the same source for the compiled path.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: stop reasons by code: 0 for the time limit, then the conditions in the order of :func:`stop_values`
STOP_REASONS = ("time limit", "altitude floor", "skip-out", "speed threshold", "Mach threshold")


@dataclass(frozen=True)
class StopConditions:
    """When to stop: altitude floor [m], Mach and speed [m/s] thresholds (falling through), skip-out
    (climbing back above ``skip_out_altitude``, default the initial altitude + 1 m), time limit [s], and
    user events ``(name, g(t, y) -> float)`` stopping where g changes sign (y the state vector of one
    trajectory)."""

    altitude_min: float = 0.0
    mach_min: float | None = None
    speed_min: float | None = None
    skip_out_altitude: float | None = None
    time_max: float = 10_000.0
    user: Sequence[tuple[str, Callable[[float, FloatArray], float]]] = ()

    def limits(self, initial_altitude: float) -> tuple[float, float, float, float]:
        """(altitude floor, skip-out altitude, speed floor, Mach floor), −inf where disabled."""
        skip = self.skip_out_altitude if self.skip_out_altitude is not None else initial_altitude + 1.0
        off = -np.inf
        return (
            float(self.altitude_min),
            float(skip),
            off if self.speed_min is None else float(self.speed_min),
            off if self.mach_min is None else float(self.mach_min),
        )


def stop_values(altitude, speed, mach, alt_min, skip_alt, speed_min, mach_min):
    """The four stop functions (tuple), each decreasing through zero at its stop."""
    return altitude - alt_min, skip_alt - altitude, speed - speed_min, mach - mach_min


def crossed(g_old, g_new):
    """True where a stop function went from positive to zero or below over the step."""
    return (g_old > 0.0) & (g_new <= 0.0)


def crossing_weight(g_old, g_new):
    """Fraction of the step at which g reaches zero, linear between the ends (g_old − g_new ≠ 0)."""
    return g_old / (g_old - g_new)
