"""How seed 001's problem (:mod:`.xv`) is solved: a sequence of NLPs, each started from the last one's
optimum, from a free design on a coarse mesh to the whole problem on the study's mesh
(:func:`solve_xv`, :func:`solve_steps`)."""

from __future__ import annotations

import hashlib
import pickle
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path

from reentry.files import atomic_path
from reentry.mdo.collocation.models import guess_from_solution
from reentry.mdo.collocation.problem import SolverOptions
from reentry.mdo.collocation.solve import solve
from reentry.mdo.collocation.xv import XVModels, XVStudy, parameters, xv_problem
from reentry.mdo.collocation.xv_guess import START
from reentry.planet import Planet

#: the largest mesh (intervals per phase) whose NLP :func:`solve_xv` builds as one expanded SX graph
EXPANDED_INTERVALS = 48


def solve_xv(
    study: XVStudy,
    models: XVModels,
    planet: Planet,
    options=None,
    guess: Mapping | None = None,
    coarse: int | None = None,
    hold_first: bool = False,
    record: StepRecord | None = None,
):
    """001's problem solved in steps, each from the last one's optimum (states, controls, parameters):

    1. (``hold_first`` only) the guessed airframe (001 Table 3's by default) held, without the tank,
       trim and stability constraints, on the coarse mesh. With this project's models Table 3's
       airframe cannot take off within 2,000 m at the mass its mission needs (lift-off at α 10° needs
       ~167 m/s against 001's 125 m/s: its subsonic L/q is 0.6 of 001's), so the step is off by default;
    2. the whole design on the coarse mesh (``coarse`` intervals, default min(40, the study's)), the
       acceleration no longer than ``coarse_duration_max``;
    3. with the tank constraint, if the study asks for it (from a design that minimum mass made small,
       the hull grows to hold the propellant: started with the tank, IPOPT shrank the vehicle into a
       local infeasibility);
    4. with trim and stability as the study asks;
    5. the whole problem on the study's mesh (the acceleration's duration free again).

    Steps with trim or stability, or over :data:`EXPANDED_INTERVALS` intervals, keep the per-node
    dynamics as one mapped function (``SolverOptions.expand`` False): with the mass model, the trim
    derivative and 103 surface coefficients in every node, the expanded SX Hessian took 10.8 GB at 40
    intervals with trim and over 15 GB at 120 without (measured). The mapped form needs ~1.5 GB at 120
    intervals but each iteration costs several times more.

    ``guess``: the parameters to start from (default :data:`.xv_guess.START`). ``record``: where each
    converged step's result is kept as it finishes, and read back instead of solved again when the same
    step of the same problem is asked for (a killed run resumes after its last finished step). Returns
    (the last result, [(step, success, iterations)], the last converged step's result or None); a step
    that fails ends the sequence with its result (``success`` False, its worst violations)."""
    opts = options or SolverOptions()
    params, phases, log, result = dict(START if guess is None else guess), None, [], None
    converged, key = None, repr(sorted(params.items()))
    for index, (name, st, held) in enumerate(solve_steps(study, coarse, hold_first)):
        step_opts = replace(opts, expand=opts.expand and expanded(st))
        key = _step_key(key, st, held, step_opts)
        result = record.load(index, key) if record is not None else None
        if result is None:
            design_names = {q.name for q in parameters(st)}
            problem = xv_problem(st, models, planet, {k: v for k, v in params.items() if k in design_names},
                                 phases, fixed_vehicle=held)  # fmt: skip
            result = solve(problem, step_opts)
            if record is not None and result.success:
                record.save(index, key, name, result)
        log.append((name, result.success, result.iterations))
        if not result.success:
            break
        converged = result
        params = dict(result.parameters)
        phases = tuple(guess_from_solution(ph) for ph in result.phases)
    return result, log, converged


@dataclass(frozen=True)
class StepRecord:
    """The converged steps of :func:`solve_xv` kept in ``folder`` (one file per step, written whole or
    not at all), under a ``key`` naming what the steps were solved with beyond the study and the solver
    options (the response surfaces' samples): a step is read back only when its study, options, key and
    (for the first) start are those asked for; anything else is solved anew and overwrites it."""

    folder: Path
    key: str = ""

    def _path(self, index: int) -> Path:
        return Path(self.folder) / f"step_{index}.pkl"

    def load(self, index: int, key: str):
        """The converged result of step ``index`` if it was recorded under ``key``, else None."""
        path = self._path(index)
        if not path.is_file():
            return None
        try:
            with path.open("rb") as f:
                held = pickle.load(f)
        except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError):
            return None
        return held["result"] if held.get("key") == self._full(key) else None

    def save(self, index: int, key: str, name: str, result) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        with atomic_path(self._path(index)) as tmp, tmp.open("wb") as f:
            pickle.dump({"key": self._full(key), "step": name, "result": result}, f)

    def clear(self) -> None:
        """Forget every recorded step (a run that does not resume)."""
        for path in Path(self.folder).glob("step_*.pkl"):
            path.unlink()

    def _full(self, key: str) -> str:
        return hashlib.sha256(f"{self.key}|{key}".encode()).hexdigest()


def _step_key(before: str, study: XVStudy, held: bool, options: SolverOptions) -> str:
    """What a step was solved from: the key of the step before it (the first step's: its start), its
    study, whether the airframe is held, and the solver options (not the print level)."""
    text = f"{before}|{study!r}|{held}|{replace(options, print_level=0)!r}"
    return hashlib.sha256(text.encode()).hexdigest()


def expanded(study: XVStudy) -> bool:
    """Whether :func:`solve_xv` builds this step's NLP as one expanded SX graph (see there)."""
    return not (study.trim or study.stability) and max(study.intervals) <= EXPANDED_INTERVALS


def solve_steps(study: XVStudy, coarse: int | None = None, hold_first: bool = False) -> list:
    """:func:`solve_xv`'s steps: (name, the step's study, whether the airframe is held)."""
    n = coarse or min(40, study.intervals[0])
    short = (study.acceleration_duration[0], min(study.acceleration_duration[1], study.coarse_duration_max))
    loose = replace(
        study, intervals=(n, n), trim=False, stability=False, tank=False, acceleration_duration=short
    )
    tank = replace(loose, tank=study.tank)
    steps = [("held airframe", loose, True)] if hold_first else []
    steps.append(("design", loose, False))
    if study.tank:
        steps.append(("design, tank", tank, False))
    if study.trim or study.stability:
        steps.append(("design, trimmed", replace(tank, trim=study.trim, stability=study.stability), False))
    if study.intervals != (n, n) or short != study.acceleration_duration:
        steps.append(("design, full mesh", study, False))
    return steps
