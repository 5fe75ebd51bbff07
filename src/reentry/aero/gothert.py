"""Göthert's rule for the subsonic panel method (:mod:`.potential`): the body's panels compressed by
β = √(1 − M²) along the freestream axis at a few β nodes (:data:`reentry.aero.options.GOTHERT_BETA_NODES`),
each solved by a :class:`~.potential.PotentialSolver` (the first factorized, the others by GMRES
preconditioned with it, see there), the surface sums Lagrange-interpolated in β between the nodes; and
the per-process cache of solved bodies by mesh digest, so that another model of the same mesh reuses
them."""

from __future__ import annotations

import hashlib
import math
from collections import OrderedDict

import numpy as np
from numpy.typing import NDArray

from reentry.aero.coefficients import FlightConditions
from reentry.aero.mirror import MirrorGroup, mirror_group
from reentry.aero.options import GOTHERT_BETA_NODES, PotentialOptions
from reentry.aero.panel_kernels import _flat_panels
from reentry.aero.potential import (
    PotentialSolution,
    PotentialSolver,
    Relatives,
    _set_drag,
    compressible_cp,
    dense_unknowns,
    potential_coefficients,
    solve_mesh,
)
from reentry.aero.wake import TrailingEdges, trailing_edges
from reentry.errors import InputError
from reentry.geometry.mesh import Mesh, Reference
from reentry.geometry.remesh import nearest_panels

FloatArray = NDArray[np.float64]


def _compressed_directions(directions: FloatArray, beta: float) -> FloatArray:
    """Göthert: the crossflow components of unit freestream directions (k, 3) scaled by β, renormalized."""
    d = directions * np.array([1.0, beta, beta])
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def _lagrange_weights(x: FloatArray, nodes: FloatArray) -> FloatArray:
    """Weights (n, n_nodes) of the polynomial through ``nodes`` evaluated at ``x`` (n,)."""
    w = np.ones((x.size, nodes.size))
    for i in range(nodes.size):
        for j in range(nodes.size):
            if i != j:
                w[:, i] *= (x - nodes[j]) / (nodes[i] - nodes[j])
    return w


#: solved bodies kept per process (each holds its doublets per unit freestream, (P, 3), and the sparse
#: gradient operator: a few MB; the dense matrices are freed after the solve, an odd part not yet solved
#: is built again when asked for)
SOLVER_CACHE_SIZE = 16
_SOLVERS: OrderedDict[tuple, PotentialSolver] = OrderedDict()


def mesh_digest(mesh: Mesh) -> str:
    """A digest of a mesh's vertices, panels, tags and reference quantities (the key of the solver
    cache: equal meshes, built again, share their solution)."""
    h = hashlib.blake2b(digest_size=16)
    for a in (mesh.vertices, mesh.panels, mesh.tag_ids):
        h.update(np.ascontiguousarray(a).tobytes())
    h.update(repr((mesh.tag_names, mesh.reference)).encode())
    return h.hexdigest()


def cached_solvers() -> int:
    """How many solved bodies the process keeps (at most :data:`SOLVER_CACHE_SIZE`)."""
    return len(_SOLVERS)


def clear_solver_cache() -> None:
    _SOLVERS.clear()


class GothertModel:
    """Göthert's rule: the linearized compressible flow about a body at Mach M is the incompressible flow
    about the body with its y and z shrunk by β = √(1 − M²) and its crossflow incidence scaled by β, with
    C_p = C'_p / β² (e.g. Katz & Plotkin §13.6; for a slender wing C_Lα stays πA/2 at every Mach, for a 2D
    airfoil it becomes Prandtl–Glauert). Unlike Prandtl–Glauert on C_p it gets the weak compressibility of
    low-aspect-ratio vehicles right.

    Solved once for each β of ``GOTHERT_BETA_NODES`` (one factorization: the other bodies, the same
    panels compressed, by GMRES preconditioned with it; each solved body kept per process for another
    model of the same mesh, see :func:`mesh_digest`), then for any Mach up to 0.917
    the coefficient sums times β are interpolated by the cubic through the nodes (smooth in Mach, with
    its Mach derivative). Induced drag (Trefftz) transforms as C_Di = C'_Di / β³ with C'_Di on the
    compressed reference area βS."""

    def __init__(
        self,
        mesh: Mesh,
        options: PotentialOptions | None = None,
        nodes: tuple[float, ...] = GOTHERT_BETA_NODES,
    ) -> None:
        if not nodes or any(not 0.0 < b <= 1.0 for b in nodes) or len(set(nodes)) != len(nodes):
            raise InputError("", f"Göthert nodes must be distinct values of β in (0, 1], got {nodes}")
        self.options = options or PotentialOptions(compressibility="gothert")
        # one coarsened copy for all the compressed bodies, so that every node solves the same panels
        self.source_mesh = mesh
        self.mesh = solve_mesh(mesh, self.options)
        self.nodes = tuple(float(b) for b in nodes)
        self._solvers: dict[float, PotentialSolver] = {}
        self._source_map: NDArray[np.intp] | None = None
        self.collocation = _flat_panels(self.mesh)[3]
        # scaling y and z keeps every mirror image: one group for all the compressed bodies
        self.mirrors = mirror_group(self.mesh, self.options) if self.options.symmetry else None

    @property
    def mach_limit(self) -> float:
        return min(self.options.mach_limit, math.sqrt(1.0 - min(self.nodes) ** 2))

    def solver(self, beta: float, sideslip: bool = False) -> PotentialSolver:
        """The solver of the body compressed to ``beta``: built once per mesh, options and β in this
        process (:func:`cached_solvers`), so that another model of the same mesh reuses it; ``sideslip``:
        with its odd part solved at construction (else on first use, see :class:`PotentialSolver`)."""
        if beta not in self._solvers:
            key = (mesh_digest(self.mesh), self.options, float(beta))
            if key in _SOLVERS:
                _SOLVERS.move_to_end(key)
                self._solvers[beta] = _SOLVERS[key]
                return self._solvers[beta]
            # the first body is factorized; the others, the same panels compressed to another β, are
            # solved by GMRES preconditioned with its factors
            first = self.nodes[0]
            relatives = None
            if beta != first:
                self.solver(first, sideslip)
                # by character, the factors of the nearest β that has them (the first body's, or one
                # whose GMRES did not converge and was factorized); GMRES starts from the least-residual
                # combination of every solved body's doublets (the nearest β's alone, unscaled, can be
                # a worse start than zero)
                nearest_last = sorted(self._solvers, key=lambda b: -abs(b - beta))
                relatives = Relatives(
                    tuple(self._solvers[b] for b in nearest_last if self._solvers[b]._keeps),
                    tuple(self._solvers.values()),
                )
            body = self.mesh if beta == 1.0 else self.mesh.scaled((1.0, beta, beta))
            self._solvers[beta] = PotentialSolver(
                body, self.options, self.mirrors, relatives, keep_factors=True, sideslip=sideslip
            )
            if all(b in self._solvers for b in self.nodes):
                for s in self._solvers.values():
                    s.free_factors()  # every node solved: free the factors
            _SOLVERS[key] = self._solvers[beta]
            while len(_SOLVERS) > SOLVER_CACHE_SIZE:
                _SOLVERS.popitem(last=False)
        return self._solvers[beta]

    def _prepared(self, directions: FloatArray) -> list[PotentialSolver]:
        """The nodes' solvers with the parts that unit directions (k, 3) excite solved, in one pass (the
        odd parts' first factors serve the other bodies' GMRES without being factorized again)."""
        sideslip = bool(np.any(directions[:, 1] != 0.0))
        memo: dict = {}
        solvers = []
        for beta in self.nodes:
            s = self.solver(beta, sideslip)
            s.prepare(_compressed_directions(directions, beta), memo)
            solvers.append(s)
        return solvers

    def sums(
        self,
        alpha: FloatArray,
        sideslip: FloatArray,
        reference: Reference,
        induced_drag: str,
        base_tags: tuple[str, ...] = (),
    ):
        """Geometry-frame force and moment sums over q∞ (k, 6) at each node β for the (α, β) pairs:
        shape (n_nodes, k, 6); panels tagged ``base_tags`` left out (the caller adds their empirical
        pressure)."""
        ab = FlightConditions(np.full(alpha.size, 0.5), alpha, sideslip, np.nan)
        d = ab.flow_directions()
        na = self.mesh.area_vectors
        r = self.collocation - np.asarray(reference.moment_point)
        basis = np.concatenate([na, np.cross(r, na)], axis=1)
        base = np.isin(self.mesh.tags, list(base_tags))
        out = np.empty((len(self.nodes), alpha.size, 6))
        for k, (beta, solver) in enumerate(zip(self.nodes, self._prepared(d), strict=True)):
            sol = solver.solve(_compressed_directions(d, beta))
            cp = sol.cp / beta**2
            cp[:, base] = 0.0
            s = -(cp @ basis)
            if induced_drag == "trefftz":
                _, cdi = solver.trefftz(sol, beta * reference.area)
                _set_drag(s, d, cdi / beta**3 * reference.area)
            out[k] = s
        return out

    def surface_cp(self, mach: float, alpha: float, sideslip: float) -> FloatArray:
        """Per-panel C_p (P,) at one condition: the nodes' C'_p/β² times β, cubic in β, divided by β."""
        if not 0.0 < mach <= self.mach_limit:
            raise InputError("", f"Göthert's rule is solved up to Mach {self.mach_limit:.3f}, got {mach}")
        d = FlightConditions(
            np.array([0.5]), np.array([alpha]), np.array([sideslip]), np.nan
        ).flow_directions()
        b = math.sqrt(1.0 - mach**2)
        weights = _lagrange_weights(np.array([b]), np.asarray(self.nodes))[0]
        total = np.zeros(self.mesh.n_panels)
        for w, beta, solver in zip(weights, self.nodes, self._prepared(d), strict=True):
            total += w * beta * solver.solve(_compressed_directions(d, beta)).cp[0] / beta**2
        return self._mapped(total / b)

    def _mapped(self, values: FloatArray) -> FloatArray:
        """Per-panel values of the solved (coarsened) mesh on the panels of ``source_mesh``."""
        if self.mesh is self.source_mesh:
            return values
        if self._source_map is None:
            self._source_map = nearest_panels(self.source_mesh, self.mesh)
        return values[..., self._source_map]

    def coefficients_sums(
        self,
        conditions: FlightConditions,
        reference: Reference,
        induced_drag: str = "trefftz",
        base_tags: tuple[str, ...] = (),
    ) -> FloatArray:
        """Sums (n, 6) for every condition: the cubic in β through the nodes' β·sums, divided by β
        (``base_tags`` panels left out)."""
        if np.any(conditions.mach > self.mach_limit):
            raise InputError(
                "",
                f"Göthert's rule is solved up to Mach {self.mach_limit:.3f}, "
                f"got {float(conditions.mach.max())}",
            )
        pairs = np.stack([conditions.alpha, conditions.beta], axis=1)
        uniq, inverse = np.unique(pairs, axis=0, return_inverse=True)
        nodes = self.sums(uniq[:, 0], uniq[:, 1], reference, induced_drag, base_tags)  # (n_nodes, k, 6)
        b = np.sqrt(1.0 - conditions.mach**2)
        xs = np.asarray(self.nodes)
        weights = _lagrange_weights(b, xs)
        scaled = nodes * xs[:, None, None]  # β · sums: nearly constant in β for thin lifting surfaces
        g = np.einsum("ni,inc->nc", weights, scaled[:, inverse.reshape(-1), :])
        return g / b[:, None]


__all__ = [
    "GOTHERT_BETA_NODES",
    "GothertModel",
    "MirrorGroup",
    "PotentialOptions",
    "PotentialSolution",
    "PotentialSolver",
    "TrailingEdges",
    "cached_solvers",
    "clear_solver_cache",
    "compressible_cp",
    "dense_unknowns",
    "mesh_digest",
    "mirror_group",
    "potential_coefficients",
    "trailing_edges",
]
