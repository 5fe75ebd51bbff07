"""Build the NLP of a :class:`.problem.Problem` (:mod:`.transcription`) and solve it with IPOPT:
``solve(problem, options) -> CollocationResult``. A failed solve (infeasible, iteration limit,
restoration failure) comes back with ``success = False``, IPOPT's status and the worst constraint
violations, never as a silent solution."""

from __future__ import annotations

import time as _time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from reentry.mdo.collocation.problem import Ends, Problem, SolverOptions
from reentry.mdo.collocation.result import CollocationResult, NLPSize, PhaseSolution, worst_violations
from reentry.mdo.collocation.transcription import _NLP, FEASIBILITY_TOLERANCE, _PhaseBlock, referenced_states

_SUCCESS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


@dataclass
class Transcribed:
    """The NLP of a problem: CasADi expressions, bounds, guess and the phase blocks."""

    nlp: _NLP
    blocks: list
    params: object
    parameter_scales: np.ndarray
    objective: object
    objective_scale: float
    sign: float


def transcribe(problem: Problem, options: SolverOptions | None = None) -> Transcribed:
    """The scaled NLP: variables, collocation defects, boundary and path constraints, rate limits,
    linkages and the objective."""
    opt = options or SolverOptions()
    nlp = _NLP()
    pars = problem.parameters
    names = tuple(p.name for p in pars)
    p_scale = np.array([p.scale or max(abs(p.guess), 1e-8) or 1.0 for p in pars])
    if pars:
        P = nlp.variable(
            "parameters", np.array([[p.guess] for p in pars]), np.array([p.bounds[0] for p in pars]),
            np.array([p.bounds[1] for p in pars]), p_scale,
        )  # fmt: skip
    else:
        P = ca.MX(0, 1)
    keep = referenced_states(problem) if opt.eliminate_decoupled else None
    blocks = [_PhaseBlock(nlp, ph, opt.method, P, names, opt.radau_degree,
                          None if keep is None else keep[ph.name]) for ph in problem.phases]  # fmt: skip
    for b in blocks:
        b.defects(nlp)
        b.boundary(nlp)
        b.path_constraints(nlp)
        b.rate_limits(nlp)
    _link(nlp, problem, blocks)
    by_name = {b.phase.name: b for b in blocks}
    ends = Ends(
        {k: b.ends()[0] for k, b in by_name.items()},
        {k: b.ends()[1] for k, b in by_name.items()},
        {k: b.t0 for k, b in by_name.items()},
        {k: b.duration for k, b in by_name.items()},
        {n: P[i] for i, n in enumerate(names)},
        {(ph, o): by_name[ph].integral(o) for ph, o in problem.objective.integrals},
    )
    for c in problem.constraints:
        nlp.constraint(
            f"constraint.{c.name}", c.function(ends) / c.scale, c.lower / c.scale, c.upper / c.scale
        )
    J = problem.objective.function(ends)
    w, _, w0, *_ = nlp.arrays()
    j0 = float(ca.Function("j0", [w], [J])(w0))
    scale = abs(j0) if np.isfinite(j0) and abs(j0) > 1e-8 else 1.0
    sign = -1.0 if problem.objective.maximize else 1.0
    return Transcribed(nlp, blocks, P, p_scale, J, scale, sign)


def _link(nlp: _NLP, problem: Problem, blocks) -> None:
    """Time and state continuity from one phase's end to the next one's start."""
    by_name = {b.phase.name: b for b in blocks}
    for link in problem.linkages:
        a, b = by_name[link.before], by_name[link.after]
        tag = f"link.{link.before}.{link.after}"
        nlp.constraint(f"{tag}.time", (a.t0 + a.duration - b.t0) / max(float(a.phase.duration[1]), 1.0), 0, 0)
        shared = link.states or tuple(s for s in a.phase.states if s in b.phase.states)
        for s in shared:
            i, j = a.phase.states.index(s), b.phase.states.index(s)
            nlp.constraint(f"{tag}.{s}", (a.X[i, -1] - b.X[j, 0]) / a.x_scale[i], 0.0, 0.0)


def solve(problem: Problem, options: SolverOptions | None = None) -> CollocationResult:
    """Transcribe and solve ``problem``; see :class:`.result.CollocationResult`."""
    opt = options or SolverOptions()
    tr = transcribe(problem, opt)
    w, g, w0, lbw, ubw, lbg, ubg = tr.nlp.arrays()
    ipopt = {
        "expand": opt.expand,
        "print_time": False,
        "ipopt.print_level": opt.print_level,
        "ipopt.sb": "yes",
        "ipopt.tol": opt.tolerance,
        "ipopt.max_iter": opt.max_iterations,
        "ipopt.linear_solver": opt.linear_solver,
        "ipopt.hessian_approximation": "exact",
        **{f"ipopt.{k}": v for k, v in opt.ipopt.items()},
    }
    solver = ca.nlpsol("collocation", "ipopt", {"x": w, "f": tr.sign * tr.objective / tr.objective_scale,
                                                "g": g}, ipopt)  # fmt: skip
    start = _time.perf_counter()
    sol = solver(x0=w0, lbx=lbw, ubx=ubw, lbg=lbg, ubg=ubg)
    elapsed = _time.perf_counter() - start
    stats = solver.stats()
    status = str(stats.get("return_status", "unknown"))
    x = np.asarray(sol["x"]).ravel()
    worst, violations = worst_violations(np.asarray(sol["g"]).ravel(), lbg, ubg, tr.nlp.names)
    ok = status in _SUCCESS and worst <= FEASIBILITY_TOLERANCE
    if ok:
        violations = tuple(v for v in violations if v.amount > FEASIBILITY_TOLERANCE)
    message = (
        f"optimal ({status}) after {stats.get('iter_count', 0)} iterations"
        if ok
        else f"no solution: IPOPT {status}, worst violation {worst:.3g}"
        + (f" at {violations[0].name}" if violations else "")
    )
    return CollocationResult(
        success=ok,
        status=status,
        message=message,
        iterations=int(stats.get("iter_count", 0)),
        objective=float(ca.Function("J", [w], [tr.objective])(x)),
        phases=tuple(_phase_solution(b, w, x) for b in tr.blocks),
        parameters=_parameters(problem, tr, w, x),
        violations=violations,
        size=_size(solver, w, g),
        solve_time=elapsed,
        method=opt.method,
        max_violation=worst,
    )


def _phase_solution(block, w, x) -> PhaseSolution:
    """The phase's histories at the solution ``x``, with the states taken out of the NLP rebuilt by
    the transcription's quadrature (:meth:`.transcription._PhaseBlock.rebuild`)."""
    t0, dur, X, U, outs, p = (np.asarray(v) for v in ca.Function("h", [w], [*block.history(), block.P])(x))
    t0, dur = float(t0.ravel()[0]), float(dur.ravel()[0])
    if block.eliminated:
        X, outs = block.rebuild(dur, X, U, p)
    ph = block.phase
    return PhaseSolution(
        ph.name,
        t0 + block.taus() * dur,
        {n: X[i].copy() for i, n in enumerate(ph.states)},
        {n: U[i].copy() for i, n in enumerate(ph.controls)},
        {n: outs[i].copy() for i, n in enumerate(block.output_names)},
    )


def _parameters(problem: Problem, tr: Transcribed, w, x) -> dict[str, float]:
    if not problem.parameters:
        return {}
    vals = np.asarray(ca.Function("p", [w], [tr.params])(x)).ravel()
    return {p.name: float(v) for p, v in zip(problem.parameters, vals, strict=True)}


def _size(solver, w, g) -> NLPSize:
    jac = solver.get_function("nlp_jac_g").sparsity_out(1).nnz()
    hess = solver.get_function("nlp_hess_l").sparsity_out(0).nnz()
    return NLPSize(int(w.shape[0]), int(g.shape[0]), int(jac), int(hess))
