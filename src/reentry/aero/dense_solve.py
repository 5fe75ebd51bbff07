"""Dense linear algebra of the panel method's systems (:mod:`.potential`, :mod:`.mirror`): a
single-precision LU with iterative refinement in double precision (:func:`lu_single`, :func:`solve_dense`)
and a block GMRES for several right-hand sides preconditioned by another body's LU, corrected where rows
differ (:func:`solve_preconditioned`, the Göthert bodies), its products and triangular solves compiled
with numba so that each step reads the matrix once."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numba import njit, prange
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
_FAST = {"reassoc", "contract", "nsz"}


@njit(cache=True, parallel=True, fastmath=_FAST)
def _products(a, v):
    """``v @ a.T`` for k vectors ``v`` (k, m) and a dense (n, m) matrix of float32 or float64 entries,
    summed in float64: (k, n). The matrix is read once for all k vectors (memory-bound like one product,
    where BLAS's GEMM of two or three columns costs two to four times its GEMV)."""
    n = a.shape[0]
    m = a.shape[1]
    k = v.shape[0]
    out = np.empty((k, n))
    for i in prange(n):
        row = a[i]
        for c in range(k):
            vc = v[c]
            s = 0.0
            for j in range(m):
                s += row[j] * vc[j]
            out[c, i] = s
    return out


@njit(cache=True, fastmath=_FAST)
def _transposed_lu_solve(t, piv, b):
    """x with A x = b for k right-hand sides ``b`` (k, n), from LAPACK's LU of Aᵀ = P L U stored
    transposed, ``t = lu.T`` (C order, so that both sweeps read rows): A = Uᵀ Lᵀ Pᵀ, so Uᵀ y = b
    (forward, the lower triangle of ``t`` with its diagonal), Lᵀ z = y (backward, unit diagonal, the
    strict upper triangle), x = P z (the interchanges ``piv`` undone in reverse order). The (float32)
    factors are read once for all k, the sums in float64: memory-bound, about one product's time,
    where LAPACK's getrs of a few columns costs four times its one-column solve."""
    k, n = b.shape
    y = b.copy()
    for i in range(n):
        row = t[i, :i]
        for c in range(k):
            yc = y[c, :i]
            acc = 0.0
            for j in range(i):
                acc += row[j] * yc[j]
            y[c, i] = (y[c, i] - acc) / t[i, i]
    for i in range(n - 1, -1, -1):
        row = t[i, i + 1 :]
        for c in range(k):
            yc = y[c, i + 1 :]
            acc = 0.0
            for j in range(n - i - 1):
                acc += row[j] * yc[j]
            y[c, i] -= acc
    for i in range(n - 1, -1, -1):
        p = piv[i]
        if p != i:
            for c in range(k):
                tmp = y[c, i]
                y[c, i] = y[c, p]
                y[c, p] = tmp
    return y


@dataclass(frozen=True)
class SingleLU:
    """The single-precision LU factors of a dense matrix A (n, n): LAPACK's of Aᵀ, ``lu`` (Fortran
    order) and ``piv``, for :func:`_transposed_lu_solve` on ``lu.T``; ``slivers``: the rows of A that
    are sliver equations (see :func:`_sliver_rows`; None: not known), for the low-rank correction of
    :func:`solve_preconditioned` on a matrix whose sliver rows differ."""

    lu: NDArray[np.float32]
    piv: NDArray[np.int32]
    slivers: NDArray[np.bool_] | None = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.lu.shape

    def solve(self, b: FloatArray) -> FloatArray:
        """A⁻¹ b for k vectors b (k, n) (rows), float64."""
        return _transposed_lu_solve(self.lu.T, self.piv.astype(np.int64), np.ascontiguousarray(b, np.float64))


def lu_single(d: FloatArray, slivers: NDArray[np.bool_] | None = None) -> SingleLU:
    """The single-precision LU factorization of a dense matrix (for :func:`solve_dense` and
    :func:`solve_preconditioned`): of its float32 copy's transpose, in place (no further copy)."""
    single = np.array(d, dtype=np.float32, order="C")
    lu, piv = scipy.linalg.lu_factor(single.T, overwrite_a=True, check_finite=False)
    return SingleLU(lu, piv, None if slivers is None else np.asarray(slivers, bool))


def _rows(a: FloatArray) -> FloatArray:
    """Columns (n, k) as C-ordered rows (k, n) for the kernels."""
    return np.ascontiguousarray(a.T, dtype=np.float64)


def solve_dense(
    d: FloatArray, rhs: FloatArray, rtol: float = 1e-13, max_refinements: int = 8, lu=None
) -> FloatArray:
    """D⁻¹ rhs for the dense collocation matrix: LU in single precision (half the memory traffic and
    about three times faster than double) and iterative refinement of the residual in double precision
    until ‖rhs − D x‖ ≤ ``rtol`` ‖rhs‖ per column — the double-precision solution, the refinement
    converging by a factor ~ cond(D) × 6e-8 per pass (a few passes for the well-conditioned
    second-kind panel equations). Where it does not converge, GMRES preconditioned with the same
    factors (:func:`solve_preconditioned`, residual ≤ 1e-10), and failing that a double-precision LU.
    ``lu``: the :func:`lu_single` factors of ``d`` where the caller has them."""
    lu = lu_single(d) if lu is None else lu
    b = _rows(rhs)
    x = lu.solve(b)
    scale = np.maximum(np.abs(b).max(axis=1), 1e-300)
    for _ in range(max_refinements):
        r = b - _products(d, x)
        if np.all(np.abs(r).max(axis=1) <= rtol * scale):
            return x.T.copy()
        x += lu.solve(r)
    # refinement diverges where cond(D) × 6e-8 ≳ 1 (e.g. many sliver rows): GMRES preconditioned with the
    # same factors still converges, else the double-precision LU
    y = solve_preconditioned(d, rhs, lu, rtol=rtol * 100.0, guess=x.T, fallback=False)
    if y is not None:
        return y
    return scipy.linalg.lu_solve(scipy.linalg.lu_factor(d, check_finite=False), rhs, check_finite=False)


class _Preconditioner:
    """M⁻¹ for k vectors (rows): the LU of a nearby matrix, corrected where the sliver rows differ.

    Where the matrix A solved has other sliver rows S than the factorized F (a Göthert body compressed
    to another β turns some panels into slivers or back), M is F with the rows S replaced by A's: a
    rank-|S| change, applied by the Sherman–Morrison–Woodbury formula (e.g. Golub & Van Loan, *Matrix
    Computations*, 4th ed., §2.1.4) without F's rows: with W = F⁻¹ E_S and u = F⁻¹ v,
    M⁻¹ v = u − W (A_S W)⁻¹ (A_S u − v_S), since F_S F⁻¹ = E_Sᵀ. Those few rows are most of the
    difference between the two matrices (on the XV at β = 0.4, GMRES needs 110 iterations without the
    correction, 31 with it)."""

    def __init__(self, a: FloatArray, lu: SingleLU, slivers: NDArray[np.bool_] | None) -> None:
        self.lu = lu
        self.rows = np.zeros(0, np.intp)
        if slivers is not None and lu.slivers is not None and lu.slivers.shape == slivers.shape:
            self.rows = np.nonzero(np.asarray(slivers, bool) != lu.slivers)[0]
        if self.rows.size:
            n = a.shape[0]
            unit = np.zeros((n, self.rows.size), np.float32)
            unit[self.rows, np.arange(self.rows.size)] = 1.0
            # F⁻¹ E_S by LAPACK's triangular solves of many columns (BLAS 3), trans=1: the factors are Fᵀ's
            w = scipy.linalg.lu_solve((lu.lu, lu.piv), unit, trans=1, check_finite=False)
            self.w = np.ascontiguousarray(w, dtype=np.float64)  # (n, |S|)
            self.a_rows = np.ascontiguousarray(a[self.rows])  # (|S|, n)
            # the small dense products of each application by the numba kernel, not BLAS (whose threads
            # cost more than the work at these sizes on a loaded machine)
            self.capacitance_inverse = np.ascontiguousarray(np.linalg.inv(self.a_rows @ self.w))

    def __call__(self, v: FloatArray) -> FloatArray:
        u = self.lu.solve(v)
        if self.rows.size:
            y = _products(self.capacitance_inverse, _products(self.a_rows, u) - v[:, self.rows])
            u -= _products(self.w, y)
        return u


def _gmres_rows(matvec, precond, r: FloatArray, tol: FloatArray, max_iterations: int):
    """Right-preconditioned GMRES (Saad & Schultz 1986) for k systems A δ = r (rows of ``r``, (k, n))
    in lockstep, so that each step applies ``precond`` and ``matvec`` to all unconverged vectors at once
    (one pass over each matrix); column q stops when its residual estimate is below ``tol[q]`` ‖r_q‖.
    Arnoldi by classical Gram–Schmidt with one re-orthogonalization, Givens rotations for the residual.
    Returns δ (k, n) and the steps taken."""
    k, n = r.shape
    m = max_iterations
    norm = np.linalg.norm(r, axis=1)
    v = np.zeros((k, m + 1, n))
    z = np.zeros((k, m, n))
    h = np.zeros((k, m + 1, m))
    cs = np.zeros((k, m))
    sn = np.zeros((k, m))
    g = np.zeros((k, m + 1))
    g[:, 0] = norm
    steps = np.zeros(k, np.intp)
    active = np.nonzero(norm > 0.0)[0]
    v[active, 0] = r[active] / norm[active, None]
    j = 0
    while active.size and j < m:
        zj = precond(v[active, j])
        w = matvec(zj)
        still = []
        for a, q in enumerate(active):
            z[q, j] = zj[a]
            basis = v[q, : j + 1]
            col = basis @ w[a]
            wq = w[a] - col @ basis
            again = basis @ wq
            wq -= again @ basis
            col = np.r_[col + again, np.linalg.norm(wq)]
            for i in range(j):
                c0 = cs[q, i] * col[i] + sn[q, i] * col[i + 1]
                col[i + 1] = -sn[q, i] * col[i] + cs[q, i] * col[i + 1]
                col[i] = c0
            rr = math.hypot(col[j], col[j + 1])
            cs[q, j], sn[q, j] = col[j] / rr, col[j + 1] / rr
            g[q, j + 1] = -sn[q, j] * g[q, j]
            g[q, j] *= cs[q, j]
            lucky = col[j + 1] <= 1e-14 * norm[q]  # an invariant subspace: exact
            col[j], col[j + 1] = rr, 0.0
            h[q, : j + 2, j] = col
            steps[q] = j + 1
            if abs(g[q, j + 1]) > tol[q] * norm[q] and not lucky:
                v[q, j + 1] = wq / np.linalg.norm(wq)
                still.append(q)
        active = np.array(still, np.intp)
        j += 1
    out = np.zeros((k, n))
    for q in range(k):
        s = steps[q]
        if s:
            y = scipy.linalg.solve_triangular(h[q, :s, :s], g[q, :s], check_finite=False)
            out[q] = y @ z[q, :s]
    return out, j


def _minimal_residual_start(d: FloatArray, b: FloatArray, guesses: FloatArray):
    """The combination of the candidate solutions ``guesses`` (g, k, n) (rows) that minimizes each
    column's residual ‖b − D x‖₂ (zero included): the solutions of nearby β scaled and mixed (the
    nearest alone can be a worse start than zero). Returns x (k, n) and its residual b − D x (from the
    guesses' images: no further product)."""
    n_guess, k, n = guesses.shape
    images = _products(d, guesses.reshape(n_guess * k, n)).reshape(n_guess, k, n)
    x = np.zeros((k, n))
    r = b.copy()
    for q in range(k):
        coef = np.linalg.lstsq(images[:, q].T, b[q], rcond=None)[0]
        x[q] = coef @ guesses[:, q]
        r[q] -= coef @ images[:, q]
    return x, r


def solve_preconditioned(
    d: FloatArray,
    rhs: FloatArray,
    lu: SingleLU,
    rtol: float = 1e-10,
    max_iterations: int = 150,
    guess: FloatArray | None = None,
    fallback: bool = True,
    slivers: NDArray[np.bool_] | None = None,
) -> FloatArray | None:
    """D⁻¹ rhs by GMRES preconditioned with the single-precision LU ``lu`` of a nearby matrix (the same
    panels on a body compressed by Göthert's rule to another β): 10–30 iterations of two O(P²) passes
    instead of an O(P³) factorization. Mixed precision: the preconditioner in single precision, the
    Krylov products with D in double, one pass to the tolerance (Krylov passes on a float32 copy of D,
    refined in double, halve a product's traffic but restart the Krylov space: measured no faster on the
    Starship and the XV, and a copy more in memory), all
    columns in lockstep (:func:`_gmres_rows`); ``slivers``: D's sliver rows, where they differ from
    ``lu``'s the preconditioner is corrected (:class:`_Preconditioner`). Each column stops where
    ‖rhs − D x‖₂ ≤ ``rtol`` ‖rhs‖∞ (so ‖·‖∞ too) and is accepted where the recomputed residual has
    ‖rhs − D x‖∞ ≤ 10 ``rtol`` ‖rhs‖∞; otherwise it falls back to :func:`solve_dense` (with ``fallback``
    off: returns None). ``guess``: a starting solution (rhs's shape) or several (g, *rhs.shape), e.g.
    those of the nearby βs: the start is their combination of least residual
    (:func:`_minimal_residual_start`)."""
    b = _rows(rhs)
    scale = np.maximum(np.abs(b).max(axis=1), 1e-300)
    x, r = np.zeros_like(b), b.copy()
    if guess is not None:
        g = np.asarray(guess, dtype=np.float64)
        g = g[None] if g.ndim == 2 else g
        x, r = _minimal_residual_start(d, b, np.ascontiguousarray(g.transpose(0, 2, 1)))
    precond = _Preconditioner(d, lu, slivers)
    used = 0
    while True:
        err = np.abs(r).max(axis=1)
        open_ = np.nonzero(err > rtol * scale)[0]
        if not open_.size or used >= max_iterations:
            break
        tol = rtol * scale[open_] / np.linalg.norm(r[open_], axis=1)
        step, taken = _gmres_rows(
            lambda v: _products(d, v), precond, r[open_], tol, min(100, max_iterations - used)
        )
        x[open_] += step
        used += taken
        r = b - _products(d, x)  # the true residual (GMRES's estimate is of the rotated system)
    if np.any(err > 10.0 * rtol * scale):
        return solve_dense(d, rhs) if fallback else None
    return x.T.copy()
