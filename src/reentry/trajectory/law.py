"""What the integrators require of a guidance law: a pure function of the flight state and an explicit
law state that the integrator carries.

A law has ``initial_law_state(n)`` (its state for a batch of n trajectories: latched modes, bank side,
reversal counts…) and ``command(state, law_state) -> (Controls, new_law_state)``, which must not mutate
anything. The integrators call ``command`` once per accepted step at the step's start and carry the new
law state to the next step; inside a step the law state is frozen. A plain callable
``guidance(state) -> Controls`` is a law without state (:class:`StatelessLaw`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from reentry.trajectory.state import Controls, FlightState


@runtime_checkable
class GuidanceLaw(Protocol):
    def initial_law_state(self, n: int) -> Any: ...

    def command(self, state: FlightState, law_state: Any) -> tuple[Controls, Any]: ...


@dataclass(frozen=True)
class StatelessLaw:
    """A function of the flight state alone, as a :class:`GuidanceLaw` (its law state is ``()``)."""

    function: Callable[[FlightState], Controls]

    def initial_law_state(self, n: int) -> tuple:
        return ()

    def command(self, state: FlightState, law_state: Any) -> tuple[Controls, Any]:
        return self.function(state), law_state


def as_law(guidance) -> GuidanceLaw:
    """``guidance`` itself when it is a :class:`GuidanceLaw`, else the stateless law of a callable."""
    if isinstance(guidance, GuidanceLaw):
        return guidance
    if not callable(guidance):
        raise TypeError(f"guidance must be a GuidanceLaw or a callable state -> Controls, got {guidance!r}")
    return StatelessLaw(guidance)
