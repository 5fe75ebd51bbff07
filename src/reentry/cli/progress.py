"""Progress displays (rich) for long commands."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator


@contextlib.contextmanager
def study_progress(show: bool) -> Iterator:
    """A callback for :func:`reentry.mdo.optimize.optimize` drawing generation, evaluations done and per
    second, feasible fraction, front size and an ETA on stderr; ``None`` when not shown."""
    if not show:
        yield None
        return
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    bar = Progress(
        TextColumn("generation {task.fields[gen]}/{task.total}"),
        BarColumn(),
        TextColumn("{task.fields[evals]} evaluations ({task.fields[rate]:.2f}/s)"),
        TextColumn("feasible {task.fields[feasible]:.0%}, front {task.fields[front]}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=Console(stderr=True),
    )
    task = bar.add_task("study", total=None, gen=0, evals=0, rate=0.0, feasible=0.0, front=0)

    def show_progress(p) -> None:
        bar.update(
            task,
            total=p.generations,
            completed=max(p.generation - 1, 0),
            gen=p.generation,
            evals=p.evaluations,
            rate=p.computed / max(p.elapsed, 1e-9),
            feasible=p.feasible / max(p.evaluations, 1),
            front=p.front,
        )

    with bar:
        yield show_progress
