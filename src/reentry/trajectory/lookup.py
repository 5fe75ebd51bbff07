"""Scalar lookups (numba) in the tables of the compiled flight's flat pack (:mod:`.kernels`, offsets given):
an interval by bisection or walked from a hint kept in the flight's work array, piecewise-linear
interpolation held beyond the ends (``np.interp``), bilinear interpolation of the C_L, C_D tables clamped
at the edges. Split from :mod:`.kernels`, which re-exports them."""

from __future__ import annotations

from numba import njit

from reentry.trajectory.jit import INLINE


@njit(cache=True, inline=INLINE, error_model="numpy")
def _find(x, d, o, n):
    """i with d[o+i] <= x < d[o+i+1] (0 <= i <= n-2), x within the axis"""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) >> 1
        if d[o + mid] <= x:
            lo = mid + 1
        else:
            hi = mid
    return min(max(lo - 1, 0), n - 2)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _find_near(x, d, o, n, w, k):
    """:func:`_find`'s interval, walked from the one stored in w[k] (updated): the same i for any x
    within the axis"""
    i = min(max(int(w[k]), 0), n - 2)
    while i < n - 2 and d[o + i + 1] <= x:
        i += 1
    while i > 0 and d[o + i] > x:
        i -= 1
    w[k] = i
    return i


@njit(cache=True, inline=INLINE, error_model="numpy")
def interp_near(x, d, ox, oy, n, w, k, oz):
    """:func:`interp1` of the values at d[oy:oy+n] and at d[oz:oz+n] on one axis, one hinted search
    (:func:`_find_near`)"""
    if x <= d[ox]:
        return d[oy], d[oz]
    if x >= d[ox + n - 1]:
        return d[oy + n - 1], d[oz + n - 1]
    i = _find_near(x, d, ox, n, w, k)
    f = x - d[ox + i]
    dx = d[ox + i + 1] - d[ox + i]
    return d[oy + i] + f * ((d[oy + i + 1] - d[oy + i]) / dx), d[oz + i] + f * (
        (d[oz + i + 1] - d[oz + i]) / dx
    )


@njit(cache=True, inline=INLINE, error_model="numpy")
def bilinear_near(x, y, d, o, nx, ny, w, kx, ky):
    """:func:`bilinear2` with the hinted searches of :func:`_find_near`"""
    oy = o + nx
    x = min(max(x, d[o]), d[o + nx - 1])
    y = min(max(y, d[oy]), d[oy + ny - 1])
    i, j = _find_near(x, d, o, nx, w, kx), _find_near(y, d, oy, ny, w, ky)
    return _bilinear_cell(x, y, d, o, nx, ny, i, j)


@njit(cache=True, inline=INLINE, error_model="numpy")
def interp1(x, d, ox, oy, n):
    """np.interp of the axis d[ox:ox+n] and values d[oy:oy+n]: piecewise linear, held beyond the ends"""
    if x <= d[ox]:
        return d[oy]
    if x >= d[ox + n - 1]:
        return d[oy + n - 1]
    i = _find(x, d, ox, n)
    return d[oy + i] + (x - d[ox + i]) * ((d[oy + i + 1] - d[oy + i]) / (d[ox + i + 1] - d[ox + i]))


@njit(cache=True, inline=INLINE, error_model="numpy")
def bilinear2(x, y, d, o, nx, ny):
    """C_L, C_D tables (nx, ny) at d[o + 2nx... ] on the axes d[o:o+nx], d[o+nx:o+nx+ny], bilinear,
    clamped at the edges"""
    oy = o + nx
    x = min(max(x, d[o]), d[o + nx - 1])
    y = min(max(y, d[oy]), d[oy + ny - 1])
    i, j = _find(x, d, o, nx), _find(y, d, oy, ny)
    return _bilinear_cell(x, y, d, o, nx, ny, i, j)


@njit(cache=True, inline=INLINE, error_model="numpy")
def _bilinear_cell(x, y, d, o, nx, ny, i, j):
    """the two tables of :func:`bilinear2` interpolated in cell (i, j), (x, y) already clamped"""
    oy = o + nx
    u = (x - d[o + i]) / (d[o + i + 1] - d[o + i])
    v = (y - d[oy + j]) / (d[oy + j + 1] - d[oy + j])
    w00, w10, w01, w11 = (1 - u) * (1 - v), u * (1 - v), (1 - u) * v, u * v
    ta = oy + ny + i * ny + j
    tb = ta + nx * ny
    a = d[ta] * w00 + d[ta + ny] * w10 + d[ta + 1] * w01 + d[ta + ny + 1] * w11
    b = d[tb] * w00 + d[tb + ny] * w10 + d[tb + 1] * w01 + d[tb + ny + 1] * w11
    return a, b
