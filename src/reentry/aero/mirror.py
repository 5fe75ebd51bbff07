"""Mirror symmetry of the panel method: the mirror images of a mesh's panels about y = 0 and z = 0, the
reduction of the dense system to one side's panels per even/odd part, its solution, and the symmetrized
surface-gradient operator (see :mod:`reentry.aero.potential`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from reentry.aero.dense_solve import lu_single, solve_dense, solve_preconditioned
from reentry.aero.options import PotentialOptions
from reentry.geometry.mesh import Mesh
from reentry.geometry.remesh import mirror_map

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class MirrorGroup:
    """The mirror symmetries of a mesh about y = 0 and z = 0: for each group element (the identity
    first) the image of every panel, ``images`` (g, P), and the diagonal of its reflection, ``flips``
    (g, 3)."""

    images: NDArray[np.intp]
    flips: FloatArray

    @property
    def order(self) -> int:
        return int(self.images.shape[0])

    @classmethod
    def identity(cls, n_panels: int) -> MirrorGroup:
        return cls(np.arange(n_panels)[None, :], np.ones((1, 3)))


def mirror_group(mesh: Mesh, options: PotentialOptions | None = None) -> MirrorGroup:
    """The mesh's exact mirror symmetries (:func:`reentry.geometry.remesh.mirror_map` about y = 0 and
    z = 0, and their product); tags may change under a mirror (upper and lower surfaces) but not the
    panels that ``options.wake_tags`` and ``base_tags`` select."""
    options = options or PotentialOptions()
    selected = [np.isin(mesh.tags, list(t)) for t in (options.wake_tags, options.base_tags) if t]

    def usable(image: NDArray[np.intp] | None) -> bool:
        return image is not None and all(np.array_equal(m[image], m) for m in selected)

    images = [np.arange(mesh.n_panels)]
    flips = [(1.0, 1.0, 1.0)]
    my = mirror_map(mesh, 1, same_tags=False)
    mz = mirror_map(mesh, 2, same_tags=False)
    my = my if usable(my) else None
    mz = mz if usable(mz) else None
    if my is not None:
        images.append(my)
        flips.append((1.0, -1.0, 1.0))
    if mz is not None:
        images.append(mz)
        flips.append((1.0, 1.0, -1.0))
    if my is not None and mz is not None:
        images.append(my[mz])
        flips.append((1.0, -1.0, -1.0))
    return MirrorGroup(np.stack(images), np.array(flips))


def _representatives(group: MirrorGroup) -> NDArray[np.intp]:
    """One panel of each mirror orbit (the lowest index), in increasing order."""
    return np.nonzero(group.images.min(axis=0) == np.arange(group.images.shape[1]))[0]


def _reduction(group: MirrorGroup, reps: NDArray[np.intp]):
    """The mirror-reduced unknowns: for each panel its orbit's position among ``reps`` (P,); for each
    character of the excited freestream axes (see :func:`_solve_symmetric`) the sign of each panel's
    doublet in its orbit's unknown (n_char, P), 0 where the orbit has no such mode; the characters as
    (χ, axes) and the orbits each keeps (n_char, R)."""
    images = group.images
    n_panels = images.shape[1]
    rep_of = images.min(axis=0)
    pos = np.full(n_panels, -1)
    pos[reps] = np.arange(reps.size)
    column = pos[rep_of]
    element = np.argmax(images[:, rep_of] == np.arange(n_panels)[None, :], axis=0)  # g with g(rep) = p
    fixed = images[:, reps] == reps[None, :]  # (g, R): g fixes representative j
    characters: dict[tuple[float, ...], list[int]] = {}
    for k in range(3):
        characters.setdefault(tuple(group.flips[:, k]), []).append(k)
    signs, keeps = [], []
    for chi_key in characters:
        chi = np.asarray(chi_key)
        keep = ~np.any(fixed & (chi[:, None] < 0.0), axis=0)
        signs.append(chi[element] * keep[column])
        keeps.append(keep)
    return column, np.array(signs), list(characters.items()), np.array(keeps)


def _solve_symmetric(
    d: FloatArray,
    rhs: FloatArray,
    reps: NDArray[np.intp],
    group: MirrorGroup,
    preconditioners: dict | None = None,
    guess: FloatArray | None = None,
    slivers: NDArray[np.bool_] | None = None,
    which: list[int] | None = None,
    out: FloatArray | None = None,
) -> tuple[FloatArray, dict]:
    """Doublets (P, 3) of the three unit freestream directions from the mirror-reduced collocation
    equations of one panel per mirror orbit, ``d`` (n_char, R, R) and ``rhs`` (R, 3), and the
    single-precision LU factors of the reduced systems it factorized, by character (none where
    ``preconditioners`` served).

    The right-hand side of freestream axis k is even or odd under each mirror g (its sign ``flips[g, k]``,
    a character χ of the group), and so is its solution: μ at panel g(j) is χ(g) μ_j. Substituted, the
    equations at the orbit representatives i read Σ_j A_ij μ_j = r_i with A_ij = Σ_p χ(g_p) D_ip over
    the distinct panels p = g_p(j) of j's orbit (a panel on a plane of odd symmetry has μ = 0 and drops
    out). One system of R unknowns per character (two for one plane, three for two: the fourth is never
    excited) instead of one of P: the LU costs 1/4 (two planes: 3/64) and the influence rows 1/2 (1/4);
    the solution is exactly symmetric. ``preconditioners``: LU factors by character of the same panels'
    systems on another body (another Göthert β), used to precondition GMRES instead of factorizing, from
    the doublets ``guess`` (P, 3), or the best combination of several (g, P, 3), where given;
    ``slivers``: which of the representatives' equations are sliver rows (R,), kept with the factors so
    that a body whose slivers differ corrects its preconditioner (:func:`solve_preconditioned`).
    ``which``: the characters to solve, by index (default: all), ``d`` then holding their matrices in
    that order; ``out``: the doublets (P, 3) to fill in (default: zeros), the other axes' columns left
    as they are (each character's solution depends on its own matrix, factors and guess columns only)."""
    preconditioners = preconditioners or {}
    column, signs, characters, keeps = _reduction(group, reps)
    out = np.zeros((group.images.shape[1], 3)) if out is None else out
    factors = {}
    which = list(range(len(characters))) if which is None else list(which)
    for at, c in enumerate(which):
        chi_key, ks = characters[c]
        keep = keeps[c]
        a, rows = _character_matrix(d[at], keep, slivers)
        b = np.ascontiguousarray(rhs[np.ix_(keep, ks)])
        pre = preconditioners.get(chi_key)
        x = None
        if pre is not None and pre.shape == a.shape:
            start = None
            if guess is not None:
                g = np.asarray(guess)
                start = g[..., reps[keep], :][..., ks]
            x = solve_preconditioned(a, b, pre, guess=start, fallback=False, slivers=rows)
        if x is None:  # no preconditioner, or GMRES did not converge with it: factorize this one
            factors[chi_key] = lu_single(a, rows)
            x = solve_dense(a, b, lu=factors[chi_key])
        kept = np.cumsum(keep) - 1
        panels = np.nonzero(keep[column])[0]
        out[np.ix_(panels, ks)] = signs[c, panels, None] * x[kept[column[panels]]]
    return out, factors


def _character_matrix(
    d: FloatArray, keep: NDArray[np.bool_], slivers: NDArray[np.bool_] | None
) -> tuple[FloatArray, NDArray[np.bool_] | None]:
    """One character's reduced matrix (the orbits it keeps) and its sliver rows, from its matrix over
    every orbit (R, R) and the representatives' sliver flags (R,)."""
    a = d if keep.all() else d[np.ix_(keep, keep)]
    return a, None if slivers is None else np.asarray(slivers, bool)[keep]


def _sideslip_characters(group: MirrorGroup) -> list[int]:
    """The characters (indices, as :func:`_reduction` orders them) that only the freestream's y axis
    excites: the odd part about y = 0, which a flow without sideslip (V∞ in the x-z plane) leaves
    unexcited; none where y shares its character with x or z (no mirror about y = 0)."""
    _, _, characters, _ = _reduction(group, _representatives(group))
    return [c for c, (_, ks) in enumerate(characters) if ks == [1]]


def _symmetrized_gradient(gradient: sp.csr_matrix, group: MirrorGroup) -> sp.csr_matrix:
    """The mean over the mirror group of the conjugated gradient operators, (1/|G|) Σ_g T_g G Π_g with
    (Π_g f)_i = f_g(i) and (T_g v)_i = M_g v_g(i): exactly equivariant, so that the surface velocity of
    a symmetric flow is symmetric (the least-squares stencils differ across the plane by round-off,
    e.g. where neighbours meet at right angles)."""
    if group.order == 1:
        return gradient
    n = group.images.shape[1]
    total = None
    for image, flip in zip(group.images, group.flips, strict=True):
        perm = sp.csr_matrix((np.ones(n), (np.arange(n), image)), shape=(n, n))
        rows = (3 * np.arange(n)[:, None] + np.arange(3)).reshape(-1)
        cols = (3 * image[:, None] + np.arange(3)).reshape(-1)
        turn = sp.csr_matrix((np.tile(flip, n), (rows, cols)), shape=(3 * n, 3 * n))
        term = turn @ gradient @ perm
        total = term if total is None else total + term
    return (total / group.order).tocsr()


# ---------------------------------------------------------------------------------------------- solver
