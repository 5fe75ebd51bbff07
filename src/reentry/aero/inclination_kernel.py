"""Compiled fused kernel of the local-inclination methods: force and moment sums of a panel mesh for
blocks of flight conditions that share one flow direction (one (α, β), any number of Mach numbers).

For each block the kernel passes once over the panels of each method group. sin δ is the dot product of
the flow direction with the inward normal, −d·n, so no arcsin is taken where a method needs only sin²δ:

- closed-form groups (Newtonian or modified Newtonian windward; zero or vacuum leeward), C_p = a(M) sin²δ
  for δ > 0 and b(M) for δ < 0: the sums Σ sin²δ (n A, r × n A) over windward panels and Σ (n A, r × n A)
  over leeward ones are formed once per block and scaled by a(M), b(M) for every Mach number of it;
- tabulated groups (tangent wedge or cone, van Dyke, Prandtl–Meyer): the index and weight of δ on the
  uniform δ grid of :mod:`reentry.aero.pressure` are computed once per block (one arcsin per panel and
  direction), then every Mach number reads its own table row (linear interpolation, as
  :func:`reentry.aero.pressure.panel_cp`).

Arrays are plain float64/intp; the caller (:mod:`reentry.aero.inclination`) orders the panels by group so
that every group is a contiguous range and no per-condition gather of panel data is needed.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

CLOSED_FORM = 0
TABULATED = 1


@njit(cache=True)
def _closed_form_sums(d0, d1, d2, normals, basis, start, end):
    """Σ sin²δ · basis over windward panels (12 sums: the first 6) and Σ basis over leeward ones."""
    w0 = w1 = w2 = w3 = w4 = w5 = 0.0
    l0 = l1 = l2 = l3 = l4 = l5 = 0.0
    for p in range(start, end):
        x = d0 * normals[0, p] + d1 * normals[1, p] + d2 * normals[2, p]  # −sin δ
        if x < 0.0:
            q = x * x
            w0 += q * basis[0, p]
            w1 += q * basis[1, p]
            w2 += q * basis[2, p]
            w3 += q * basis[3, p]
            w4 += q * basis[4, p]
            w5 += q * basis[5, p]
        elif x > 0.0:
            l0 += basis[0, p]
            l1 += basis[1, p]
            l2 += basis[2, p]
            l3 += basis[3, p]
            l4 += basis[4, p]
            l5 += basis[5, p]
    return np.array([w0, w1, w2, w3, w4, w5]), np.array([l0, l1, l2, l3, l4, l5])


@njit(cache=True)
def _grid_positions(d0, d1, d2, normals, start, end, step, last, index, weight):
    """Index and weight of each panel's impact angle on the δ grid (as ``panel_cp``), into scratch
    (a loop of its own: the arcsin call would keep the accumulation loop from staying in registers)."""
    half_pi = 0.5 * math.pi
    for p in range(start, end):
        x = -(d0 * normals[0, p] + d1 * normals[1, p] + d2 * normals[2, p])  # sin δ
        x = min(max(x, -1.0), 1.0)
        s = (math.asin(x) + half_pi) / step
        i = min(int(s), last)
        index[p - start] = i
        weight[p - start] = s - i


@njit(cache=True)
def _tabulated_sums(basis, start, end, table, m0, m1, index, weight, acc):
    """acc[:, m] = Σ C_p,m · basis over panels ``start:end`` for the Mach columns m0:m1 of ``table``
    (n_grid, n_mach), C_p read off the δ grid at the scratch positions. One arcsin per panel serves every
    Mach number; the inner loop over Mach numbers reads contiguous table columns and adds into an array of
    the kernel's own (it aliases no argument, so LLVM vectorizes the loop: 3.7e8 → 7.1e8 panel-conditions
    per second on a synthetic block of the Starship's size; the same sums in the same order)."""
    n = m1 - m0
    sums = np.zeros((6, n))
    for p in range(start, end):
        i = index[p - start]
        f = weight[p - start]
        g = 1.0 - f
        b0, b1, b2, b3, b4, b5 = basis[0, p], basis[1, p], basis[2, p], basis[3, p], basis[4, p], basis[5, p]
        lo = table[i, m0:m1]
        hi = table[i + 1, m0:m1]
        for m in range(n):
            cp = lo[m] * g + hi[m] * f
            sums[0, m] += cp * b0
            sums[1, m] += cp * b1
            sums[2, m] += cp * b2
            sums[3, m] += cp * b3
            sums[4, m] += cp * b4
            sums[5, m] += cp * b5
    for r in range(6):  # a loop, not acc[:, m0:m1] = sums: numba compiles a slice assignment's shape
        for m in range(n):  # check with the text of its error message (~2 CPU-s per kernel, cold)
            acc[r, m0 + m] = sums[r, m]


@njit(cache=True)
def fused_sums(
    directions, block_start, cond_index, cond_mach, normals, basis, groups, scales, tables, step, out
):
    """Subtract Σ C_p (n A, r × n A) of every condition from ``out`` (n_cond, 6).

    directions (n_blocks, 3): flow direction of each block; block_start (n_blocks + 1,): the block's
    range in ``cond_index`` (condition numbers) and ``cond_mach`` (their Mach number's index into
    ``scales``/``tables``); normals (3, M), basis (6, M): unit normals and (n A, r × n A) of panels ordered
    by group; groups (n_groups, 4): start, end, kind, table slot; scales (n_groups, 2, n_mach): a(M), b(M)
    of closed-form groups; tables (n_tables, n_grid, n_mach): C_p on the δ grid, Mach along the rows.
    """
    acc = np.zeros((6, tables.shape[2]))
    last = tables.shape[1] - 2
    n_scratch = 1
    for g in range(groups.shape[0]):
        n_scratch = max(n_scratch, groups[g, 1] - groups[g, 0])
    index = np.empty(n_scratch, np.intp)
    weight = np.empty(n_scratch)
    for b in range(directions.shape[0]):
        d0, d1, d2 = directions[b, 0], directions[b, 1], directions[b, 2]
        k0, k1 = block_start[b], block_start[b + 1]
        m0, m1 = cond_mach[k0], cond_mach[k0] + 1
        for k in range(k0, k1):
            m0 = min(m0, cond_mach[k])
            m1 = max(m1, cond_mach[k] + 1)
        for g in range(groups.shape[0]):
            start, end, kind, slot = groups[g, 0], groups[g, 1], groups[g, 2], groups[g, 3]
            if kind == CLOSED_FORM:
                w, lee = _closed_form_sums(d0, d1, d2, normals, basis, start, end)
                for k in range(k0, k1):
                    c, m = cond_index[k], cond_mach[k]
                    for j in range(6):
                        out[c, j] -= scales[g, 0, m] * w[j] + scales[g, 1, m] * lee[j]
                continue
            _grid_positions(d0, d1, d2, normals, start, end, step, last, index, weight)
            _tabulated_sums(basis, start, end, tables[slot], m0, m1, index, weight, acc)
            for k in range(k0, k1):
                c, m = cond_index[k], cond_mach[k]
                for j in range(6):
                    out[c, j] -= acc[j, m]
