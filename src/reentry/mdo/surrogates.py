"""Gaussian radial-basis-function response surfaces (001 §II.D, eq. 2):

    f(p) = f₀ + Σ_i w_i Π_j exp(−(p_j − s_ij)² / β_j²),

a linear combination of Gaussians centred on the samples s_i, with one width β_j per input. The inputs
are first mapped to the unit box of the design space, x_j = (p_j − lo_j) / (hi_j − lo_j), and scaled by
a shape parameter ε_j per input, so β_j = (hi_j − lo_j) / ε_j. The weights solve the Gaussian system
K w = y − f₀ (K_ik = Π_j exp(−ε_j² (x_ij − x_kj)²), symmetric positive definite), here by its
eigendecomposition; f₀ is the mean of the sampled values (``offset``: 001 prints eq. 2 without it; a
Gaussian sum decays to 0 away from its centres, so an output whose spread is small beside its mean, as
D/q is, would spend its widest Gaussians carrying the mean; with f₀ = 0 the form is exactly eq. 2).

The ε_j are chosen by leave-one-out cross-validation, the mean square of the errors at each sample
predicted by the surface fitted to the others, in closed form (Rippa 1999, Adv. Comput. Math. 11: the
error at sample i is c_i / (K⁻¹)_ii with c = K⁻¹ (y − f₀)): first one ε for all inputs (the best of a
log-spaced list), then the five ε_j from there by Nelder–Mead on log ε_j within the list's range
(``anisotropic``). Shape parameters whose system is worse conditioned than 1/``RCOND`` are refused (their
weights would be large and cancelling, so the surface would depend on rounding).

001 optimizes β_j and the arrangement of the samples by its ref. [13], which it does not print. Here the
samples start from a Latin hypercube (:func:`latin_hypercube`) and are added in batches where the fitted
surfaces are least determined by the samples they have (:func:`infill`): the candidate of the largest
power function P(x)² = 1 − k(x)ᵀ K⁻¹ k(x) (k_i(x) the Gaussian of centre i at x, K the system above), the
factor by which the interpolation error at x is bounded (Schaback 1995, Adv. Comput. Math. 3; Wendland
2005, *Scattered Data Approximation*, §11.1), averaged over the surfaces and their own shape parameters.
It is 0 at a sample and 1 far from all; it depends on where the samples are, not on their values, so a
batch is chosen point by point, each chosen point taken as a centre before the next.

A surface evaluates on numbers, numpy arrays (broadcast) or CasADi symbols (:meth:`ResponseSurface.
evaluate` with ``xp=casadi``), so an optimizer can carry the geometry as NLP parameters.

Accuracy is reported as 001 does: the normalized mean-square error, the mean-square error on held-out
samples over the variance of the analysis there (001: < 1e-2 with 15–30 samples).

For 001's hypersonic experimental vehicle the analysis, the 96 surfaces and their model are in
:mod:`reentry.mdo.xv_aero`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize
from scipy.stats import qmc

from reentry.errors import InputError

FloatArray = NDArray[np.float64]

#: shape parameters ε (in the unit box) tried by leave-one-out
EPSILONS = tuple(np.geomspace(0.03, 20.0, 40))
#: smallest eigenvalue ratio λ_min / λ_max of the Gaussian system accepted by the fit
RCOND = 1e-8
#: ridge values λ tried by leave-one-out where the analysis scatters (the subsonic panel method's, whose
#: forces move by a few thousandths of their spread between nearby vehicles; K has a unit diagonal)
SMOOTHING = (0.0, *np.geomspace(1e-8, 1e-2, 13))


def is_casadi(xp: Any) -> bool:
    return getattr(xp, "__name__", "") == "casadi"


@dataclass(frozen=True, eq=False)
class ResponseSurface:
    """A fitted Gaussian RBF surface (eq. 2). Call it with inputs (n, d) or (d,) in the inputs' own units,
    or :meth:`evaluate` it on d separate inputs (numbers, arrays, CasADi symbols).

    ``lower``/``upper``: the box the inputs are normalized by, (d,); ``epsilon``: the shape parameters
    ε_j in the unit box, (d,); ``centres``: the samples in the unit box, (n, d); ``weights``: w_i, (n,);
    ``offset``: f₀; ``loo_error``: the leave-one-out mean-square error at these ε_j; ``smoothing``: the
    ridge λ the weights were solved with, (K + λ I) w = y − f₀ (0: the surface interpolates)."""

    names: tuple[str, ...]
    lower: FloatArray
    upper: FloatArray
    epsilon: FloatArray
    centres: FloatArray
    weights: FloatArray
    offset: float
    loo_error: float
    smoothing: float = 0.0

    @property
    def widths(self) -> FloatArray:
        """β_j of eq. 2 in the inputs' units."""
        return (self.upper - self.lower) / self.epsilon

    @property
    def samples(self) -> FloatArray:
        """The centres s_i in the inputs' units, (n, d)."""
        return self.lower + self.centres * (self.upper - self.lower)

    def evaluate(self, p, xp: Any = np):
        """f(p) of eq. 2 for ``p``, a sequence of d inputs in :attr:`names` order and the inputs' units:
        floats or numpy arrays (broadcast together; the result has their shape) with ``xp=numpy``, or
        CasADi SX/MX scalars (or numbers) with ``xp=casadi`` (a 1×1 expression, casadi.exp and a sum
        over the centres)."""
        d = self.lower.size
        if len(p) != d:
            raise InputError("inputs", f"need {d} inputs {list(self.names)}, got {len(p)}")
        scale = self.epsilon / (self.upper - self.lower)
        z = self.centres * self.epsilon  # centres, normalized and scaled, (n, d)
        if is_casadi(xp):
            x = xp.vertcat(*[(p[j] - float(self.lower[j])) * float(scale[j]) for j in range(d)])
            diff = xp.repmat(x.T, z.shape[0], 1) - xp.DM(z)
            return self.offset + xp.dot(xp.DM(self.weights), xp.exp(-xp.sum2(diff * diff)))
        x = np.broadcast_arrays(*[(np.asarray(p[j], float) - self.lower[j]) * scale[j] for j in range(d)])
        r2 = sum((x[j][..., None] - z[:, j]) ** 2 for j in range(d))
        return self.offset + np.exp(-r2) @ self.weights

    def __call__(self, p: ArrayLike) -> FloatArray:
        p = np.asarray(p, float)
        one = p.ndim == 1
        p = np.atleast_2d(p)
        if p.ndim != 2 or p.shape[1] != self.lower.size:
            raise InputError(
                "inputs", f"need shape (n, {self.lower.size}) for {list(self.names)}, got {p.shape}"
            )
        out = self.evaluate(tuple(p.T))
        return out[0] if one else out

    def to_dict(self) -> dict[str, Any]:
        """Plain lists and floats (JSON): the inverse of :meth:`from_dict`."""
        return {
            "names": list(self.names),
            "lower": self.lower.tolist(),
            "upper": self.upper.tolist(),
            "epsilon": self.epsilon.tolist(),
            "centres": self.centres.tolist(),
            "weights": self.weights.tolist(),
            "offset": float(self.offset),
            "loo_error": float(self.loo_error),
            "smoothing": float(self.smoothing),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ResponseSurface:
        try:
            names = tuple(str(n) for n in data["names"])
            lo, hi, eps, w = (
                np.asarray(data[k], float).ravel() for k in ("lower", "upper", "epsilon", "weights")
            )
            c = np.asarray(data["centres"], float).reshape(w.size, lo.size)
            offset, loo = float(data["offset"]), float(data["loo_error"])
            smoothing = float(data.get("smoothing", 0.0))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError("surface", f"not a response surface record: {exc}") from None
        if not (len(names) == lo.size == hi.size == eps.size) or np.any(hi <= lo):
            raise InputError(
                "surface", "a response surface record needs lower < upper, one name and epsilon per input"
            )
        if not (np.isfinite(smoothing) and smoothing >= 0.0):
            raise InputError("surface", f"a response surface's smoothing must be >= 0, got {smoothing}")
        return cls(names, lo, hi, eps, c, w, offset, loo, smoothing)


def _unit(p: FloatArray, lower: FloatArray, upper: FloatArray, names) -> FloatArray:
    if p.ndim != 2 or p.shape[1] != lower.size:
        raise InputError("inputs", f"need shape (n, {lower.size}) for {list(names)}, got {p.shape}")
    return (p - lower) / (upper - lower)


def _gaussians(x: FloatArray, centres: FloatArray, epsilon) -> FloatArray:
    """exp(−Σ_j ε_j² (x_ij − c_kj)²) of unit-box points ``x`` (m, d) and ``centres`` (n, d): (m, n)."""
    z, zc = x * epsilon, centres * epsilon
    return np.exp(-np.sum((z[:, None, :] - zc[None, :, :]) ** 2, axis=-1))


def _system(x: FloatArray, epsilon) -> tuple[FloatArray, FloatArray]:
    """Eigenvalues and eigenvectors of the Gaussian matrix K of the unit-box samples ``x`` at shape
    parameters ``epsilon``."""
    return np.linalg.eigh(_gaussians(x, x, epsilon))


def _weights(system, y: FloatArray, smoothing: float = 0.0) -> tuple[FloatArray, FloatArray] | None:
    """(weights, leave-one-out errors) of the surface through y (with ridge λ = ``smoothing``) on the
    eigen-``system`` of K, or ``None`` where K + λ I is worse conditioned than 1/RCOND."""
    lam, v = system
    lam = lam + smoothing
    if not lam[0] > RCOND * lam[-1]:
        return None
    w = v @ ((v.T @ y) / lam)
    inv_diag = (v * v) @ (1.0 / lam)  # diag((K + λ I)⁻¹)
    return w, w / inv_diag  # Rippa: y_i − f̂_(−i)(x_i) = c_i / ((K + λ I)⁻¹)_ii


def leave_one_out_error(x: FloatArray, y: FloatArray, epsilon, smoothing: float = 0.0) -> float:
    """Mean square of f_i − f̂_(−i)(x_i): each sample predicted by the surface fitted without it
    (``epsilon``: one shape parameter, or one per input; ``x`` in the unit box; ``y`` with the offset
    already taken off; ``smoothing``: the ridge λ); ``inf`` where the system is too ill-conditioned."""
    eps = np.broadcast_to(np.asarray(epsilon, float), (x.shape[1],))
    return _loo(_system(x, eps), y, smoothing)


def _loo(system, y: FloatArray, smoothing: float) -> float:
    """:func:`leave_one_out_error` on an eigen-``system`` already formed (one per ε, every λ)."""
    out = _weights(system, y, smoothing)
    return np.inf if out is None else float(np.mean(out[1] ** 2))


def fit_surface(
    samples: ArrayLike,
    values: ArrayLike,
    lower: ArrayLike,
    upper: ArrayLike,
    names: tuple[str, ...] = (),
    epsilons: tuple[float, ...] = EPSILONS,
    anisotropic: bool = True,
    offset: bool = True,
    smoothing: tuple[float, ...] = (0.0,),
) -> ResponseSurface:
    """The Gaussian RBF surface through ``values`` (n,) at ``samples`` (n, d), inputs normalized by the
    box [``lower``, ``upper``], the shape parameter chosen by leave-one-out among ``epsilons``, then
    (``anisotropic``) one per input by Nelder–Mead on the leave-one-out error; ``offset``: fit y − ȳ
    and add ȳ back (else exactly eq. 2, f₀ = 0); ``smoothing``: ridge values λ ≥ 0 tried by leave-one-out
    with each shape parameter (the default, 0 alone, interpolates; a λ > 0 lets the surface pass beside
    samples whose analysis scatters, see :data:`SMOOTHING`)."""
    s = np.asarray(samples, float)
    y = np.asarray(values, float)
    lo, hi = np.asarray(lower, float).ravel(), np.asarray(upper, float).ravel()
    names = tuple(names) or tuple(f"p{j}" for j in range(lo.size))
    ridge = np.asarray(smoothing, float).ravel()
    if lo.shape != hi.shape or np.any(hi <= lo) or len(names) != lo.size:
        raise InputError("bounds", "need lower < upper for every input, one name per input")
    if y.ndim != 1 or s.ndim != 2 or s.shape[0] != y.size or s.shape[0] < 3:
        raise InputError("samples", f"need (n, d) samples with n >= 3 and n values, got {s.shape}, {y.shape}")
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(y))):
        raise InputError("samples", "samples and values must be finite")
    if ridge.size == 0 or not np.all(np.isfinite(ridge) & (ridge >= 0.0)):
        raise InputError("smoothing", f"need one or more ridge values >= 0, got {list(ridge)}")
    x = _unit(s, lo, hi, names)
    f0 = float(np.mean(y)) if offset else 0.0
    r = y - f0

    grid = []
    for e in epsilons:
        system = _system(x, np.full(lo.size, e))
        grid += [(_loo(system, r, lam), float(e), float(lam)) for lam in ridge]
    err, e, lam = min(grid)
    if not np.isfinite(err):
        raise InputError("samples", "no shape parameter gives a solvable RBF system (repeated samples?)")
    eps = np.full(lo.size, e)
    if anisotropic and lo.size > 1 and max(epsilons) > min(epsilons):
        res = minimize(
            lambda z: _loo(_system(x, np.exp(z)), r, lam), np.log(eps), method="Nelder-Mead",
            bounds=[(np.log(min(epsilons)), np.log(max(epsilons)))] * lo.size,
            options={"maxiter": 100 * lo.size, "xatol": 1e-3, "fatol": 1e-4 * err},
        )  # fmt: skip
        if np.isfinite(res.fun) and res.fun < err:
            eps, err = np.exp(res.x), float(res.fun)
    w, _ = _weights(_system(x, eps), r, lam)
    return ResponseSurface(names, lo, hi, eps, x, w, f0, err, lam)


def nmse(predicted: ArrayLike, actual: ArrayLike) -> float:
    """Normalized mean-square error: mean((f̂ − f)²) / var(f) (001 §II.D)."""
    f, y = np.asarray(predicted, float).ravel(), np.asarray(actual, float).ravel()
    var = float(np.var(y))
    if f.shape != y.shape or y.size < 2 or var <= 0.0:
        raise InputError("actual", "needs >= 2 values of non-zero variance, as many as predicted")
    return float(np.mean((f - y) ** 2) / var)


def latin_hypercube(n: int, lower: ArrayLike, upper: ArrayLike, seed: int = 0) -> FloatArray:
    """``n`` points of an optimized (centred-discrepancy) Latin hypercube in the box, (n, d)."""
    lo, hi = np.asarray(lower, float).ravel(), np.asarray(upper, float).ravel()
    sampler = qmc.LatinHypercube(d=lo.size, seed=seed, optimization="random-cd")
    return qmc.scale(sampler.random(n), lo, hi)


def power_function(surface: ResponseSurface, points: ArrayLike, extra: ArrayLike | None = None) -> FloatArray:
    """P(x)² = 1 − k(x)ᵀ K⁻¹ k(x) of ``surface``'s centres and shape parameters at ``points`` (m, d) in
    the inputs' units (the centres with ``extra`` (k, d) points added, if given): 0 at a centre, up to 1
    away from them."""
    x = _unit(np.atleast_2d(np.asarray(points, float)), surface.lower, surface.upper, surface.names)
    c = surface.centres
    if extra is not None and len(extra):
        e = np.atleast_2d(np.asarray(extra, float))
        c = np.vstack([c, _unit(e, surface.lower, surface.upper, surface.names)])
    lam, v = _system(c, surface.epsilon)
    proj = _gaussians(x, c, surface.epsilon) @ v
    return np.clip(1.0 - np.sum(proj * proj / np.maximum(lam, RCOND * lam[-1]), axis=1), 0.0, 1.0)


def infill(surfaces, candidates: ArrayLike, n: int) -> NDArray[np.intp]:
    """Indices of ``n`` of the ``candidates`` (m, d), in the surfaces' inputs and units, chosen one by
    one: each the candidate of the largest power function averaged over ``surfaces`` (all of one input
    space), with the ones chosen before it added to every surface's centres."""
    cand = np.atleast_2d(np.asarray(candidates, float))
    surfaces = list(surfaces)
    if not surfaces or n < 1 or n > cand.shape[0] or not np.all(np.isfinite(cand)):
        raise InputError(
            "infill", f"need surfaces, finite candidates and 1 <= n <= {cand.shape[0]}, got n={n}"
        )
    chosen: list[int] = []
    for _ in range(n):
        extra = cand[chosen]
        score = np.mean([power_function(rs, cand, extra) for rs in surfaces], axis=0)
        score[chosen] = -1.0
        chosen.append(int(np.argmax(score)))
    return np.array(chosen, dtype=np.intp)


@functools.lru_cache(maxsize=16)
def _mach_basis(grid: tuple[float, ...]) -> tuple[FloatArray, FloatArray]:
    """Cardinal functions of the cubic spline (not-a-knot) through ``grid``: breakpoints (m + 1,) and
    polynomial coefficients (4, m, K) of B_k on each interval, highest power first (B_k(M_j) = δ_kj)."""
    from scipy.interpolate import PPoly, make_interp_spline

    x = np.asarray(grid, float)
    spline = make_interp_spline(x, np.eye(x.size), k=3)
    pieces = [PPoly.from_spline((spline.t, spline.c[:, k], 3)) for k in range(x.size)]
    keep = np.diff(pieces[0].x) > 0.0  # drop the zero-length intervals of repeated end knots
    brk = np.concatenate([pieces[0].x[:-1][keep], pieces[0].x[-1:]])
    return brk, np.stack([pp.c[:, keep] for pp in pieces], axis=2)


def mach_basis(mach, grid: tuple[float, ...], xp: Any = np) -> list:
    """B_k(M), k over ``grid``: the cubic spline's cardinal functions (C², fixed once for the grid, so
    C(M) = Σ_k B_k(M) c_k interpolates values c_k given at the grid's Mach numbers), Mach held at the
    grid's ends outside it. ``mach``: a number or array (``xp=numpy``) or a CasADi scalar
    (``xp=casadi``)."""
    brk, coef = _mach_basis(tuple(float(g) for g in grid))
    lo, hi = float(brk[0]), float(brk[-1])
    if is_casadi(xp):
        m = xp.fmin(xp.fmax(mach, lo), hi)
        ind = [
            (1 if i == 0 else m >= float(brk[i])) * (1 if i == brk.size - 2 else m < float(brk[i + 1]))
            for i in range(brk.size - 1)
        ]
    else:
        m = np.clip(np.asarray(mach, float), lo, hi)
        idx = np.clip(np.searchsorted(brk, m, side="right") - 1, 0, brk.size - 2)
        ind = [(idx == i).astype(float) for i in range(brk.size - 1)]
    out = []
    for k in range(coef.shape[2]):
        total = 0.0
        for i in range(brk.size - 1):
            t = m - float(brk[i])
            c = coef[:, i, k]
            total = total + ind[i] * (((float(c[0]) * t + float(c[1])) * t + float(c[2])) * t + float(c[3]))
        out.append(total)
    return out
