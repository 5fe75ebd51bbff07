"""Progress reports of the case jobs: ``progress(done, total)`` callbacks, called as countable work
completes (``done`` never decreases, never exceeds ``total`` and reaches it when the job ends), so that a
display can draw a bar with the time remaining (see :func:`reentry.cli.progress.working`).

The units are what the job can count from here: stages of a flight job (mesh, flight table, flight with
its heating and TPS), panel-method factorizations and condition batches of the aerodynamics, steps of the
profile job. A flight's own integration has no progress hook, so a flight is one unit."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from reentry.aero import FlightConditions
from reentry.aero.coefficients import AeroCoefficients
from reentry.aero.gothert import GothertModel
from reentry.aero.options import GOTHERT_BETA_NODES
from reentry.aero.regimes import MultiRegimeModel

#: ``progress(done, total)``: ``done`` of ``total`` units of work finished
Progress = Callable[[float, float], None]


class Counter:
    """Units of work done out of a total known up front; each :meth:`advance` reports to ``progress``
    (``None``: nothing is reported). The total may grow (:meth:`expect`) but ``done`` never passes it."""

    def __init__(self, progress: Progress | None, total: float) -> None:
        self.progress = progress
        self.total = float(total)
        self.done = 0.0
        self._report()

    def _report(self) -> None:
        if self.progress is not None:
            self.progress(self.done, self.total)

    def expect(self, more: float) -> None:
        """``more`` units added to the total (work found on the way)."""
        self.total += float(more)
        self._report()

    def advance(self, units: float = 1.0) -> None:
        self.done = min(self.done + float(units), self.total)
        self._report()

    def finish(self) -> None:
        """Everything done (the last report is ``(total, total)``)."""
        self.done = self.total
        self._report()


def factorizations(model: MultiRegimeModel, mach) -> int:
    """How many panel-method matrices ``model`` factorizes for the Mach numbers ``mach`` (0 when every
    one is in the inclination regime; Göthert's rule: one per β node). Nothing is computed."""
    which = model.regimes(np.asarray(mach, dtype=float))
    if not np.isin(which, ("potential", "blend")).any():
        return 0
    if model.options.potential.compressibility != "gothert":
        return 1
    return len(model.options.gothert_nodes or GOTHERT_BETA_NODES)


def panel_coefficients(
    model: MultiRegimeModel, conditions: FlightConditions, counter: Counter | None = None
) -> AeroCoefficients:
    """``model.coefficients(conditions)`` with the panel method's factorizations done first, one at a
    time, each a unit of ``counter`` (see :func:`factorizations`; the coefficients are then one more
    unit). The result is the same as without a counter: the factorized solvers are the model's own."""
    n = factorizations(model, conditions.mach)
    if counter is not None:
        counter.expect(n + 1)
    if n:
        solver = model.solver  # one solver: its matrix is factorized as it is built
        if isinstance(solver, GothertModel):
            # with sideslip asked for, both mirror parts at once (built later, the odd part would be
            # rebuilt from its influence rows: about a third more time on the Starship)
            sideslip = bool(np.any(np.asarray(conditions.beta, float) != 0.0))
            for beta in solver.nodes:
                solver.solver(beta, sideslip)
                if counter is not None:
                    counter.advance()
        elif counter is not None:
            counter.advance()
    c = model.coefficients(conditions)
    if counter is not None:
        counter.advance()
    return c
