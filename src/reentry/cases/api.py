"""The small Python API that ``import reentry`` exposes (``reentry.load_case``, ``reentry.fly``,
``reentry.evaluate``, ``reentry.heat``): a case file, or its path, to typed results — the same jobs as
the ``simulate`` and ``heating`` commands, without the command line."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from reentry.cases.flight import case_evaluation, run_simulation
from reentry.cases.heating import HeatingRun, run_heating
from reentry.config import CaseFile, load_case
from reentry.mdo import Evaluation
from reentry.trajectory.result import Trajectory

__all__ = ["evaluate", "fly", "heat", "load_case"]


def _case(case: CaseFile | str | Path, base_dir: str | Path | None) -> tuple[CaseFile, Path, str]:
    """The validated case, the folder its relative paths start from, and its name for error messages."""
    if isinstance(case, CaseFile):
        return case, Path(base_dir or "."), "<case>"
    path = Path(case)
    return load_case(path), Path(base_dir) if base_dir is not None else path.parent, str(path)


def fly(
    case: CaseFile | str | Path,
    overrides: Mapping[str, float] | None = None,
    base_dir: str | Path | None = None,
) -> Trajectory:
    """The case's mission flown with its guidance law (``overrides``: family parameters by name)."""
    c, base, source = _case(case, base_dir)
    return run_simulation(c, base, source, overrides)


def evaluate(
    case: CaseFile | str | Path,
    overrides: Mapping[str, float] | None = None,
    base_dir: str | Path | None = None,
    tps: bool = False,
) -> Evaluation:
    """The case's design through the analysis chain (``tps``: with panel heating and TPS design)."""
    c, base, source = _case(case, base_dir)
    return case_evaluation(c, base, source, overrides, tps=tps)


def heat(
    case: CaseFile | str | Path,
    overrides: Mapping[str, float] | None = None,
    base_dir: str | Path | None = None,
) -> HeatingRun:
    """The case's entry with panel heating, in-depth conduction and TPS design (``reentry heating``)."""
    c, base, source = _case(case, base_dir)
    return run_heating(c, base, source, overrides)
