"""How seed 001's problem (:mod:`.xv`) is solved: a sequence of NLPs, each started from the last one's
optimum, from a free design on a coarse mesh to the whole problem on the study's mesh
(:func:`solve_xv`, :func:`solve_steps`)."""

from __future__ import annotations

import hashlib
import math
import pickle
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from reentry.errors import InputError
from reentry.files import atomic_path
from reentry.mass.hypersonic import LH2_DENSITY
from reentry.mdo.collocation.models import guess_from_solution
from reentry.mdo.collocation.problem import SolverOptions
from reentry.mdo.collocation.refine import refine
from reentry.mdo.collocation.solve import solve
from reentry.mdo.collocation.xv import XVModels, XVStudy, geometry_values, parameters, xv_problem
from reentry.mdo.collocation.xv_guess import START
from reentry.mdo.collocation.xv_simulated import simulated_guess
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
    refinement: Refining | None = None,
    initial: str = "simulated",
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
       local infeasibility), reached by a continuation on the tank share when the design's propellant
       fills more than 1.6 times the study's share (:func:`tank_shares`);
    4. with trim and stability as the study asks;
    5. the whole problem on the study's mesh (the acceleration's duration free again).

    Steps with trim or stability, or over :data:`EXPANDED_INTERVALS` intervals, keep the per-node
    dynamics as one mapped function (``SolverOptions.expand`` False): with the mass model, the trim
    derivative and 103 surface coefficients in every node, the expanded SX Hessian took 10.8 GB at 40
    intervals with trim and over 15 GB at 120 without (measured). The mapped form needs ~1.5 GB at 120
    intervals but each iteration costs several times more.

    ``refinement``: the last step's mesh refined from its solution (:func:`.refine.refine`; its NLPs
    mapped when they may pass :data:`EXPANDED_INTERVALS`), the log's name of the step then giving the
    intervals and largest interval error of every solve.

    ``guess``: the parameters to start from (default :data:`.xv_guess.START`); ``initial``: the first
    step's states and controls, ``"simulated"`` (the start's vehicle flown by the NLP's dynamics,
    :func:`.xv_simulated.simulated_guess`, which also sets its intake, propellant, T_max and n_max) or
    ``"analytic"`` (:func:`.xv_guess.initial_guess`). ``record``: where each
    converged step's result is kept as it finishes, and read back instead of solved again when the same
    step of the same problem is asked for (a killed run resumes after its last finished step). Returns
    (the last result, [(step, success, iterations)], the last converged step's result or None); a step
    that fails ends the sequence with its result (``success`` False, its worst violations)."""
    if initial not in ("simulated", "analytic"):
        raise InputError("initial", f"must be 'simulated' or 'analytic', got {initial!r}")
    opts = options or SolverOptions()
    params, phases, log, result = dict(START if guess is None else guess), None, [], None
    converged, key, index = None, repr((sorted(params.items()), initial)), -1
    steps = solve_steps(study, coarse, hold_first)
    if initial == "simulated":
        first = simulated_guess(steps[0][1], models, planet, params)
        params, phases = dict(first.parameters), first.phases
        if not first.reached:
            warnings.warn(
                f"the simulated initial guess does not reach Mach {steps[0][1].final_mach:g} within "
                f"{steps[0][1].acceleration_duration[1]:.0f} s, even with a "
                f"{params['intake_area']:.3g} m2 intake; the first step starts from that flight",
                stacklevel=2,
            )
    reached = [params]
    for name, st, held in _continued(steps, models, reached):
        index += 1
        step_opts = replace(opts, expand=opts.expand and expanded(st))
        refining = refinement if name == steps[-1][0] else None
        key = _step_key(key, st, held, step_opts) + (repr(refining) if refining else "")
        loaded = record.load(index, key) if record is not None else None
        if loaded is None:
            design_names = {q.name for q in parameters(st)}
            problem = xv_problem(st, models, planet, {k: v for k, v in params.items() if k in design_names},
                                 phases, fixed_vehicle=held)  # fmt: skip
            result, passes = solve(problem, step_opts), ()
            if refining is not None and result.success:
                converged = result  # kept if a refined solve fails
                big = refining.max_intervals > EXPANDED_INTERVALS
                ref = refine(problem, replace(step_opts, expand=step_opts.expand and not big),
                             refining.tolerance, refining.passes, refining.max_intervals, result)  # fmt: skip
                result, passes = ref.result, ref.passes
            if record is not None and result.success:
                record.save(index, key, name, result, passes)
        else:
            result, passes = loaded
        if passes:
            name += ", refined: " + "; ".join(f"{n} intervals, largest error {e:.1e}" for n, e in passes)
        if index == 0 and initial == "simulated":
            name += " (from the simulated flight)"
        log.append((name, result.success, result.iterations))
        if not result.success:
            break
        converged = result
        params = reached[0] = dict(result.parameters)
        phases = tuple(guess_from_solution(ph) for ph in result.phases)
    return result, log, converged


@dataclass(frozen=True)
class Refining:
    """The mesh refinement of :func:`solve_xv`'s last step (arguments of :func:`.refine.refine`)."""

    tolerance: float
    passes: int = 4
    max_intervals: int = 120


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
        """(the converged result, its refinement passes) of step ``index`` if it was recorded under
        ``key``, else None."""
        path = self._path(index)
        if not path.is_file():
            return None
        try:
            with path.open("rb") as f:
                held = pickle.load(f)
        except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError):
            return None
        if held.get("key") != self._full(key):
            return None
        return held["result"], tuple(held.get("passes", ()))

    def save(self, index: int, key: str, name: str, result, passes: tuple = ()) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        held = {"key": self._full(key), "step": name, "result": result, "passes": tuple(passes)}
        with atomic_path(self._path(index)) as tmp, tmp.open("wb") as f:
            pickle.dump(held, f)

    def clear(self) -> None:
        """Forget every recorded step (a run that does not resume)."""
        for path in Path(self.folder).glob("step_*.pkl"):
            path.unlink()

    def _full(self, key: str) -> str:
        return hashlib.sha256(f"{self.key}|{key}".encode()).hexdigest()


def _continued(steps, models: XVModels, reached: list):
    """The steps, with the tank step preceded by a continuation on the tank share when the design before
    it is far from holding its propellant: shares in geometric steps (:func:`tank_shares`) from the share
    its propellant fills now (``reached[0]``: the parameters of the last step solved) down to the
    study's. Decided when the tank step comes, from the design step's optimum. (On 001's study, flat
    hull: the design optimum's LH2 fills 3.0 of its fuselage; started at the study's 0.5 the tank step
    stopped at the 1,000-iteration cap, worst violation 0.41 at return.defect[179].)"""
    for name, st, held in steps:
        if st.tank and name == "design, tank":
            for share in tank_shares(filled_share(models, reached[0]), st.tank_share):
                yield f"design, tank share {share:.3g}", replace(st, tank_share=share), held
        yield name, st, held


def filled_share(models: XVModels, p: Mapping) -> float:
    """The share of the fuselage volume that the propellant of the parameters ``p`` fills."""
    volume = p.get("geo_fuselage_volume")  # an optimum's auxiliary parameter, else from the surfaces
    if volume is None:
        volume = geometry_values(models, p, np)["fuselage_volume"]
    return float(p["propellant_mass"] / LH2_DENSITY / volume)


def tank_shares(filled: float, target: float, ratio: float = 1.6) -> list[float]:
    """The tank shares solved before the ``target`` one, from a design whose propellant fills the share
    ``filled`` of its fuselage: none if ``filled`` is within ``ratio`` of the target, else a geometric
    sequence from ``filled`` down, each at most ``ratio`` above the next (the target excluded)."""
    if not filled > ratio * target:
        return []
    n = math.ceil(math.log(filled / target) / math.log(ratio))
    return [target * (filled / target) ** (k / n) for k in range(n - 1, 0, -1)]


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
