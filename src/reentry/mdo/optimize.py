"""Run a study with pymoo's genetic algorithms (NSGA-II for fronts; a single-objective GA with 004 Table 3's
settings), every evaluation recorded as it completes, resumable, serial or on a Dask cluster, with a
gradient-based refinement of a chosen design (SciPy SLSQP).

The algorithm runs ask–tell: each generation's designs are asked for, evaluated (recorded ones are read
back, not recomputed), told. For a given seed the algorithm's own random draws do not depend on who
evaluated the designs, so a resumed run — or one on any number of workers — gives the same front.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.algorithms.soo.nonconvex.ga import GA, comp_by_cv_and_fitness
from pymoo.core.evaluator import Evaluator
from pymoo.core.problem import Problem
from pymoo.core.variable import get as pymoo_get
from pymoo.operators.crossover.sbx import SBX
from pymoo.operators.mutation.gauss import GaussianMutation
from pymoo.operators.repair.bounds_repair import repair_random_init
from pymoo.operators.selection.tournament import TournamentSelection
from pymoo.problems.static import StaticProblem
from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting
from scipy.optimize import minimize as scipy_minimize

from reentry.errors import ParameterError
from reentry.mdo.recorder import Recorder
from reentry.mdo.study import Study, StudyRecord

ALGORITHMS = ("nsga2", "ga")


@dataclass(frozen=True)
class OptimizerSettings:
    """Algorithm (``nsga2`` or ``ga``), population, generations, seed and an optional evaluation budget
    (the run stops after the generation that reaches it)."""

    algorithm: str = "nsga2"
    population: int = 40
    generations: int = 50
    seed: int = 0
    budget: int | None = None

    def __post_init__(self) -> None:
        if self.algorithm not in ALGORITHMS:
            raise ParameterError(
                "algorithm", f"must be one of {', '.join(ALGORITHMS)}, got {self.algorithm!r}"
            )
        if self.population < 2 or self.generations < 1:
            raise ParameterError("population", "needs a population of at least 2 and one generation")


@dataclass(frozen=True)
class Progress:
    """What a progress display shows after each evaluation."""

    generation: int
    generations: int
    evaluations: int
    computed: int
    feasible: int
    front: int
    elapsed: float


@dataclass(frozen=True)
class RunResult:
    """All records of the run (in evaluation order) and the non-dominated feasible ones (the front, or
    the best design for one objective)."""

    records: tuple[StudyRecord, ...]
    front: tuple[StudyRecord, ...]
    generations: int
    computed: int


def _problem(study: Study) -> Problem:
    return Problem(
        n_var=len(study.variables),
        n_obj=len(study.objectives),
        n_ieq_constr=max(len(study.constraints), 1),
        xl=study.lower,
        xu=study.upper,
    )


class _SeededGaussianMutation(GaussianMutation):
    """pymoo's Gaussian mutation (the same draws in the same order) with its bound repair drawn from the
    algorithm's seeded random state. pymoo 0.6.2's ``mut_gauss`` repairs the values a mutation put out of
    bounds with an unseeded ``default_rng``, so a GA run with a seed differed from one run to the next (the
    sphere study's second generation already did, measured)."""

    def _do(self, problem, X, random_state=None, **kwargs):
        X = X.astype(float)
        sigma = pymoo_get(self.sigma, size=len(X))
        mutate = random_state.random(X.shape) < self.get_prob_var(problem, size=len(X))[:, None]
        scale = sigma[:, None] * (problem.xu - problem.xl)[None, :]
        Xp = X.copy()
        Xp[mutate] = random_state.normal(X[mutate], scale[mutate])
        return repair_random_init(Xp, X, problem.xl, problem.xu, random_state=random_state)


def _algorithm(s: OptimizerSettings, n_obj: int):
    if s.algorithm == "nsga2":
        return NSGA2(pop_size=s.population)
    if n_obj != 1:
        raise ParameterError("algorithm", "the single-objective GA needs exactly one objective (use nsga2)")
    # 004 Table 3: population 100, 50 generations, tournament selection, Gaussian mutation, crossover 0.8
    return GA(
        pop_size=s.population,
        selection=TournamentSelection(func_comp=comp_by_cv_and_fitness),
        crossover=SBX(prob=0.8),
        mutation=_SeededGaussianMutation(sigma=0.1),
    )


#: environment of a local cluster's worker processes: one thread each for BLAS and numba's parallel loops
#: (two workers on two cores otherwise run four or more threads and contend for the cores)
WORKER_ENV = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "NUMBA_NUM_THREADS": "1"}  # fmt: skip

#: Dask settings of a local cluster (issue 18). Dask's nanny starts its workers with
#: ``MALLOC_TRIM_THRESHOLD_=65536`` (its ``distributed.nanny.pre-spawn-environ`` default, meant to hand
#: freed memory back to the OS). Setting it turns off glibc's dynamic mmap threshold (mallopt(3)), which
#: stays at 128 KiB: every temporary array above it (the per-panel heating and TPS arrays) is mapped and
#: unmapped anew, its pages faulted in and zeroed again. Measured on the flagship study: 49,000 minor page
#: faults per evaluation against 3,800, 0.26 CPU-s against 0.16, the same in a plain process given the
#: variable (or ``MALLOC_MMAP_THRESHOLD_=131072``). It is left unset (a value in this process's own
#: environment still reaches the workers). The statistical profiler (the task's stack sampled every
#: 10 ms, shown only on the dashboard, which a local cluster does not serve) took a further ~0.005 CPU-s
#: per evaluation (3 %): off.
WORKER_DASK_CONFIG = {
    "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
    "distributed.worker.profile.enabled": False,
}


def local_cluster(workers: int, **kwargs):
    """A Dask ``LocalCluster`` of ``workers`` single-threaded worker processes on loopback, BLAS and numba
    pinned to one thread each (:data:`WORKER_ENV`), glibc's allocator at its defaults and the worker
    profiler off (:data:`WORKER_DASK_CONFIG`)."""
    import dask
    from distributed import LocalCluster  # the cluster is optional: imported only when one is used

    opts = {"threads_per_worker": 1, "processes": True, "host": "127.0.0.1", "dashboard_address": None}
    # the nannies read their pre-spawn environment and hand their workers the configuration when they are
    # made: here, inside the setting
    with dask.config.set(WORKER_DASK_CONFIG):
        return LocalCluster(n_workers=workers, env=dict(WORKER_ENV), **{**opts, **kwargs})


def _evaluate_on(study: Study, x: tuple[float, ...]) -> StudyRecord:
    return study.evaluate(x)


def evaluate_batch(
    study: Study,
    xs: np.ndarray,
    client=None,
    on_done: Callable[[int, StudyRecord], None] | None = None,
    scattered=None,
):
    """Records of the designs ``xs`` (rows), on a Dask ``client`` when given; ``on_done(i, record)`` is called
    as each completes (in completion order), the returned list is in row order. ``scattered``: the study
    already on the cluster (``client.scatter(study, broadcast=True)``; scattered here otherwise), so that
    each task carries only its design point."""
    out: list[StudyRecord | None] = [None] * len(xs)
    if client is None:
        for i, x in enumerate(xs):
            out[i] = study.evaluate(x)
            if on_done:
                on_done(i, out[i])
        return out
    from distributed import as_completed

    if scattered is None:
        scattered = client.scatter(study, broadcast=True)
    futures = {
        client.submit(_evaluate_on, scattered, tuple(map(float, x)), pure=False): i for i, x in enumerate(xs)
    }
    for fut in as_completed(list(futures)):
        i = futures[fut]
        out[i] = fut.result()
        if on_done:
            on_done(i, out[i])
    return out


def non_dominated(records: Sequence[StudyRecord], senses: Sequence[str]) -> tuple[StudyRecord, ...]:
    """The feasible records no other feasible record dominates (all objectives minimized after signs)."""
    feas = [r for r in records if r.feasible]
    if not feas:
        return ()
    f = np.array([r.pymoo_f(senses) for r in feas])
    # pymoo's non-dominated sorting (equal points dominate neither); the pairwise test it replaces was
    # quadratic in the records and, run once a generation, dominated a 10,000-evaluation run
    keep = NonDominatedSorting().do(f, only_non_dominated_front=True)
    order = sorted(sorted(map(int, keep)), key=lambda i: tuple(f[i]))  # ties: in record order
    seen, front = set(), []
    for i in order:
        if feas[i].x not in seen:
            seen.add(feas[i].x)
            front.append(feas[i])
    return tuple(front)


def optimize(
    study: Study,
    settings: OptimizerSettings,
    record: str | Path,
    resume: bool = False,
    client=None,
    progress: Callable[[Progress], None] | None = None,
) -> RunResult:
    """Run the study; every evaluation goes to the SQLite file ``record`` as it completes."""
    senses = [o.sense for o in study.objectives]
    meta = {
        "study": study.name,
        "fingerprint": study.fingerprint(),
        "algorithm": settings.algorithm,
        "population": str(settings.population),
        "seed": str(settings.seed),
        "variables": json.dumps([v.name for v in study.variables]),
        "objectives": json.dumps([o.name for o in study.objectives]),
        "senses": json.dumps(senses),
    }
    rec = Recorder(record, meta, resume=resume)
    problem = _problem(study)
    alg = _algorithm(settings, len(study.objectives))
    alg.setup(problem, termination=("n_gen", settings.generations), seed=settings.seed, verbose=False)
    scattered = client.scatter(study, broadcast=True) if client is not None else None
    t0, computed, gen = time.perf_counter(), 0, 0
    # the display's counts: feasible records kept as they come, the front (quadratic in the records)
    # recomputed once a generation, not after every evaluation
    feasible = sum(r.feasible for r in rec.cached())
    front = len(non_dominated(list(rec.cached()), senses)) if progress else 0

    def show() -> None:
        if progress:
            elapsed = time.perf_counter() - t0
            progress(Progress(gen, settings.generations, len(rec), computed, feasible, front, elapsed))

    try:
        while alg.has_next():
            gen += 1
            pop = alg.ask()
            xs = pop.get("X")
            recs: list[StudyRecord | None] = [rec.get(x) for x in xs]
            todo = [i for i, r in enumerate(recs) if r is None]

            def finished(j, r, todo=todo, recs=recs, gen=gen):
                nonlocal computed, feasible
                rec.add(r, gen)
                recs[todo[j]] = r
                computed += 1
                feasible += r.feasible
                show()

            evaluate_batch(study, xs[todo], client, finished, scattered)
            f = np.array([r.pymoo_f(senses) for r in recs])
            g = np.array([r.pymoo_g() if study.constraints else [0.0 if r.feasible else 1e6] for r in recs])
            Evaluator().eval(StaticProblem(problem, F=f, G=g), pop)
            alg.tell(infills=pop)
            if progress:
                front = len(non_dominated(list(rec.cached()), senses))
            show()
            if settings.budget is not None and len(rec) >= settings.budget:
                break
        records = tuple(rec.records())
    finally:
        rec.close()
    return RunResult(records, non_dominated(records, senses), gen, computed)


def refine(
    study: Study, x0: Sequence[float], weights: Sequence[float] | None = None, max_iterations: int = 30
):
    """Gradient-based refinement (SLSQP with finite-difference gradients over the chain) of a design:
    minimizes the weighted sum of the objectives (signed by sense, scaled by their values at ``x0``)
    subject to the study's constraints. Returns (record at the optimum, scipy result). SLSQP holds the
    constraints only to its own tolerance, and within ``max_iterations`` its end point on an active
    constraint can be infeasible (measured: by 5e-4 from one start of the sphere study, by 1e-6 after a
    GA): the record returned is then the best feasible design among those it evaluated (x0 included, if
    feasible), never an infeasible one when a feasible one was seen."""
    base = study.evaluate(x0)
    if not all(math.isfinite(v) for v in base.objectives):
        raise ParameterError("x0", f"the starting design does not evaluate: {base.reason}")
    senses = [o.sense for o in study.objectives]
    w = np.ones(len(senses)) if weights is None else np.asarray(weights, float)
    scale = np.maximum(np.abs(base.objectives), 1e-12)
    span = study.upper - study.lower
    cache: dict[tuple, StudyRecord] = {}

    def at(u):
        x = tuple(study.lower + np.clip(u, 0.0, 1.0) * span)
        if x not in cache:
            cache[x] = study.evaluate(x)
        return cache[x]

    def fun(u):
        return float(np.dot(w, np.array(at(u).pymoo_f(senses)) / scale))

    cons = [
        {"type": "ineq", "fun": lambda u, k=k: -at(u).violations[k]} for k in range(len(study.constraints))
    ]
    u0 = (np.asarray(x0, float) - study.lower) / span
    res = scipy_minimize(
        fun, u0, method="SLSQP", bounds=[(0.0, 1.0)] * len(u0), constraints=cons,
        options={"maxiter": max_iterations, "eps": 1e-3},
    )  # fmt: skip
    end = at(res.x)
    if not end.feasible:
        seen = [
            r for r in (base, *cache.values()) if r.feasible and all(math.isfinite(v) for v in r.objectives)
        ]
        if seen:
            end = min(seen, key=lambda r: float(np.dot(w, np.array(r.pymoo_f(senses)) / scale)))
    return end, res
