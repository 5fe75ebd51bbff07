"""The definition of an optimal-control problem for direct collocation: phases, their dynamics, bounds,
boundary conditions, path constraints and control-rate limits; static parameters shared by the phases;
linkage between phases; an objective of end points, parameters and integrals.

A phase's dynamics is a function ``ode(x, u, p) -> (derivatives, outputs)``: ``x``, ``u``, ``p`` map the
state, control and parameter names to CasADi symbols, ``derivatives`` is the tuple of dx/dt in the order
of ``states``, ``outputs`` a mapping of named path quantities (dynamic pressure, heat flux…) that path
constraints and integral objectives refer to. The functions of :mod:`reentry.trajectory.eom` fit this
form with ``xp=casadi`` (:func:`.models.entry_ode`), so the NLP integrates the simulator's equations.
Units are the caller's (SI and radians in this project); scaling is done by the transcription.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from reentry.errors import InputError

FloatArray = NDArray[np.float64]
Bounds = tuple[float, float]
Ode = Callable[[Mapping, Mapping, Mapping], tuple[tuple, Mapping]]
FREE: Bounds = (-np.inf, np.inf)


@dataclass(frozen=True)
class Guess:
    """An initial guess: ``time`` [s], shape (n,) increasing, and histories of (some) states and
    controls over it (missing ones are interpolated linearly between their boundary values or bounds)."""

    time: FloatArray
    states: Mapping[str, FloatArray] = field(default_factory=dict)
    controls: Mapping[str, FloatArray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        t = np.asarray(self.time, float)
        if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0.0):
            raise InputError("guess.time", "needs at least two strictly increasing times")


@dataclass(frozen=True)
class Phase:
    """One phase of the trajectory.

    ``initial`` / ``final``: boundary conditions by state name, a value (fixed) or (lower, upper);
    ``state_bounds`` / ``control_bounds``: (lower, upper) along the phase; ``rate_limits``: |du/dt| ≤
    limit [unit/s] by control name; ``path``: (lower, upper) on named outputs at every collocation point;
    ``initial_time``: a value (fixed) or (lower, upper); ``duration``: (lower, upper) [s], free final
    time when they differ; ``scales``: characteristic magnitudes by state, control or output name
    (default: from the bounds and the guess); ``intervals``: number of mesh intervals, uniform in normalized
    time unless ``mesh`` gives the interval end points in τ ∈ [0, 1] (0 first, 1 last, increasing; mesh
    refinement's).
    """

    name: str
    states: tuple[str, ...]
    controls: tuple[str, ...]
    ode: Ode
    duration: Bounds
    guess: Guess
    initial: Mapping[str, float | Bounds] = field(default_factory=dict)
    final: Mapping[str, float | Bounds] = field(default_factory=dict)
    state_bounds: Mapping[str, Bounds] = field(default_factory=dict)
    control_bounds: Mapping[str, Bounds] = field(default_factory=dict)
    rate_limits: Mapping[str, float] = field(default_factory=dict)
    path: Mapping[str, Bounds] = field(default_factory=dict)
    initial_time: float | Bounds = 0.0
    scales: Mapping[str, float] = field(default_factory=dict)
    intervals: int = 50
    mesh: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        names = set(self.states) | set(self.controls)
        for key, table in (
            ("initial", self.initial),
            ("final", self.final),
            ("state_bounds", self.state_bounds),
        ):
            unknown = set(table) - set(self.states)
            if unknown:
                raise InputError(f"phase {self.name}.{key}", f"unknown states {sorted(unknown)}")
        for key, table in (("control_bounds", self.control_bounds), ("rate_limits", self.rate_limits)):
            unknown = set(table) - set(self.controls)
            if unknown:
                raise InputError(f"phase {self.name}.{key}", f"unknown controls {sorted(unknown)}")
        if len(names) != len(self.states) + len(self.controls):
            raise InputError(f"phase {self.name}", "state and control names must be distinct")
        lo, hi = self.duration
        if not (0.0 < lo <= hi):
            raise InputError(f"phase {self.name}.duration", f"needs 0 < lower <= upper, got {self.duration}")
        if self.intervals < 2:
            raise InputError(f"phase {self.name}.intervals", f"needs at least 2, got {self.intervals}")
        if self.mesh is not None:
            m = np.asarray(self.mesh, float)
            if m.ndim != 1 or m.size < 3 or m[0] != 0.0 or m[-1] != 1.0 or np.any(np.diff(m) <= 0.0):
                raise InputError(f"phase {self.name}.mesh", "needs >= 3 increasing points from 0 to 1")
        if any(not (r > 0.0) for r in self.rate_limits.values()):
            raise InputError(f"phase {self.name}.rate_limits", "limits must be positive")

    def mesh_points(self) -> np.ndarray:
        """The mesh's interval end points in normalized time τ ∈ [0, 1]."""
        if self.mesh is not None:
            return np.asarray(self.mesh, float)
        return np.linspace(0.0, 1.0, self.intervals + 1)


@dataclass(frozen=True)
class Parameter:
    """A static parameter shared by every phase (a design variable: mass, size, n_max…)."""

    name: str
    bounds: Bounds
    guess: float
    scale: float | None = None


@dataclass(frozen=True)
class Linkage:
    """Continuity from the end of phase ``before`` to the start of phase ``after``: time, and the
    named states (default all states the two phases share)."""

    before: str
    after: str
    states: tuple[str, ...] | None = None


class Ends:
    """What an objective sees: symbols of the phases' end points, durations, parameters and integrals."""

    def __init__(self, initial, final, t0, duration, parameters, integrals) -> None:
        self._initial, self._final = initial, final
        self._t0, self._duration = t0, duration
        self._parameters, self._integrals = parameters, integrals

    def initial(self, phase: str, state: str):
        return self._initial[phase][state]

    def final(self, phase: str, state: str):
        return self._final[phase][state]

    def duration(self, phase: str):
        return self._duration[phase]

    def final_time(self, phase: str):
        return self._t0[phase] + self._duration[phase]

    def parameter(self, name: str):
        return self._parameters[name]

    def integral(self, phase: str, output: str):
        """∫ output dt over the phase, by the transcription's own quadrature."""
        return self._integrals[(phase, output)]


@dataclass(frozen=True)
class Objective:
    """``function(ends)`` → scalar to minimize (``maximize``: to maximize); ``integrals``: the
    (phase, output) pairs it integrates through :meth:`Ends.integral`."""

    function: Callable[[Ends], object]
    maximize: bool = False
    integrals: tuple[tuple[str, str], ...] = ()


def maximize_final(phase: str, state: str) -> Objective:
    """Maximum of a final state (crossrange as final latitude, final speed…)."""
    return Objective(lambda e: e.final(phase, state), maximize=True)


def minimize_time(phase: str) -> Objective:
    """Minimum final time of ``phase``."""
    return Objective(lambda e: e.final_time(phase))


def minimize_integral(phase: str, output: str) -> Objective:
    """Minimum ∫ output dt over ``phase`` (heat load from the heat flux)."""
    return Objective(lambda e: e.integral(phase, output), integrals=((phase, output),))


@dataclass(frozen=True)
class Constraint:
    """A constraint on end points and parameters (``function(ends)`` within [lower, upper], divided by
    ``scale`` in the NLP): a mass closure, a boundary condition linking phases, a take-off run."""

    name: str
    function: Callable[[Ends], object]
    lower: float = 0.0
    upper: float = 0.0
    scale: float = 1.0

    def __post_init__(self) -> None:
        if not (self.lower <= self.upper) or not (self.scale > 0.0):
            raise InputError(f"constraint {self.name}", "needs lower <= upper and a positive scale")


@dataclass(frozen=True)
class Problem:
    """Phases in flight order, the objective, shared static parameters, phase linkages and constraints
    on end points and parameters."""

    phases: tuple[Phase, ...]
    objective: Objective
    parameters: tuple[Parameter, ...] = ()
    linkages: tuple[Linkage, ...] = ()
    constraints: tuple[Constraint, ...] = ()

    def __post_init__(self) -> None:
        names = [p.name for p in self.phases]
        if not names or len(set(names)) != len(names):
            raise InputError("problem.phases", "needs at least one phase, with distinct names")
        for link in self.linkages:
            if link.before not in names or link.after not in names:
                raise InputError("problem.linkages", f"unknown phase in {link}")

    def phase(self, name: str) -> Phase:
        return next(p for p in self.phases if p.name == name)


@dataclass(frozen=True)
class SolverOptions:
    """Transcription ``method`` ("hermite-simpson", "trapezoid" or "radau", with ``radau_degree``
    points per interval), ``eliminate_decoupled`` (take the states that feed back into nothing out of
    the NLP and rebuild them after the solve by the same quadrature: see :mod:`.transcription`) and
    IPOPT settings (``ipopt``: further IPOPT options by name, e.g. ``{"mu_strategy": "adaptive"}``).
    ``expand``: build the NLP as one SX graph (fastest evaluations; the default) or keep the per-node
    dynamics as one mapped function (memory grows linearly with the mesh: for large dynamics, such as
    001's with its mass model and 103 surface coefficients in every node, the expanded Hessian of a
    fine mesh does not fit in memory)."""

    method: str = "hermite-simpson"
    radau_degree: int = 3
    eliminate_decoupled: bool = True
    tolerance: float = 1e-8
    max_iterations: int = 3000
    print_level: int = 0
    linear_solver: str = "mumps"
    ipopt: Mapping[str, object] = field(default_factory=dict)
    expand: bool = True

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise InputError("method", f"must be one of {METHODS}, got {self.method!r}")


METHODS = ("hermite-simpson", "trapezoid", "radau")
