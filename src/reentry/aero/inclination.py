"""Forces and moments of a panel mesh by local surface inclination (plus optional skin friction),
vectorized over panels and flight conditions.

Pressure: C_F = −Σ C_p n A / S_ref, C_M = −Σ C_p (r − r_ref) × n A / (S_ref l) (a closed mesh needs no
freestream-pressure term). Friction: τ_w A along the flow's projection on each panel. All sums are
matrix products over panels; conditions are processed in chunks to bound memory.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reentry.aero import gas
from reentry.aero.coefficients import AeroCoefficients, FlightConditions, body_axes
from reentry.aero.friction import wall_shear
from reentry.aero.inclination_kernel import CLOSED_FORM, TABULATED, fused_sums
from reentry.aero.model import FrictionModel, PressureModel
from reentry.aero.pressure import GRID_STEP, base_cp, cp_table, panel_cp
from reentry.atmosphere.us76 import US76_ATMOSPHERE
from reentry.errors import InputError
from reentry.geometry.mesh import Mesh, MeshError, Reference

FloatArray = NDArray[np.float64]
CHUNK_ELEMENTS = 4_000_000  # conditions x panels per chunk


def flow_through_mask(mesh: Mesh, model: PressureModel) -> NDArray[np.bool_]:
    """Panels of the model's flow-through faces (intake and nozzle-exit planes), shape (n_panels,)."""
    if not model.flow_through_tags:
        return np.zeros(mesh.n_panels, bool)
    return np.isin(mesh.tags, list(model.flow_through_tags))


def _method_groups(
    mesh: Mesh, model: PressureModel
) -> tuple[list[tuple[str, str, NDArray[np.intp]]], NDArray[np.intp]]:
    """Panel index groups sharing (compression, expansion), and the base panels; flow-through panels
    are in neither (no pressure: they drop out of every method pair's sums)."""
    base = (
        np.nonzero(np.isin(mesh.tags, list(model.base_tags)))[0] if model.base_tags else np.array([], np.intp)
    )
    groups: dict[tuple[str, str], list[int]] = {}
    skip = flow_through_mask(mesh, model)
    skip[base] = True
    for tid, tag in enumerate(mesh.tag_names):
        m = model.methods_for(tag)
        idx = np.nonzero((mesh.tag_ids == tid) & ~skip)[0]
        if idx.size:
            groups.setdefault((m.compression, m.expansion), []).extend(idx.tolist())
    return [(c, e, np.asarray(sorted(i), dtype=np.intp)) for (c, e), i in groups.items()], base


_MACH_CHUNK = 32  # distinct Mach numbers per kernel call (bounds the stacked C_p tables' memory)
_CONTROLLER: list = []


@contextmanager
def single_blas_thread():
    """BLAS limited to one thread inside the kernels: the panel sums are small matrix products, for
    which a second BLAS thread costs more CPU than it saves (measured 1.7x CPU at 2 threads, issue 14);
    parallelism comes from processes over meshes or conditions instead."""
    from threadpoolctl import ThreadpoolController

    if not _CONTROLLER:
        _CONTROLLER.append(ThreadpoolController())
    with _CONTROLLER[0].limit(limits=1, user_api="blas"):
        yield


@dataclass(frozen=True)
class PanelSums:
    """A mesh's panels ordered by method group, as the fused kernel reads them.

    normals (3, M), basis (6, M): unit normals and (n A, r × n A) about the moment point [m², m³];
    groups: (compression, expansion, start, end) with panels start:end in this order; base_basis (6,):
    Σ (n A, r × n A) of the base panels.
    """

    normals: FloatArray
    basis: FloatArray
    groups: tuple[tuple[str, str, int, int], ...]
    base_basis: FloatArray
    has_base: bool

    @classmethod
    def of(cls, mesh: Mesh, model: PressureModel, moment_point) -> PanelSums:
        groups, base = _method_groups(mesh, model)
        order = np.concatenate([idx for _, _, idx in groups]) if groups else np.array([], np.intp)
        na = mesh.area_vectors
        rxna = np.cross(mesh.centroids - np.asarray(moment_point, dtype=float), na)
        basis = np.concatenate([na, rxna], axis=1)
        bounds = np.cumsum([0] + [idx.size for _, _, idx in groups])
        return cls(
            np.ascontiguousarray(mesh.normals[order].T),
            np.ascontiguousarray(basis[order].T),
            tuple((c, e, int(bounds[k]), int(bounds[k + 1])) for k, (c, e, _) in enumerate(groups)),
            basis[base].sum(axis=0),
            bool(base.size),
        )


def _closed_form(compression: str, expansion: str) -> bool:
    return compression in ("newtonian", "modified_newtonian") and expansion in ("zero", "vacuum")


def _kernel_inputs(sums: PanelSums, machs: FloatArray, model: PressureModel):
    """Group table (start, end, kind, slot), closed-form scales a(M), b(M) and stacked C_p tables."""
    groups = np.zeros((len(sums.groups), 4), dtype=np.intp)
    scales = np.zeros((len(sums.groups), 2, machs.size))
    tables = []
    gamma = model.gamma
    for g, (comp, expn, start, end) in enumerate(sums.groups):
        if _closed_form(comp, expn):
            groups[g] = (start, end, CLOSED_FORM, 0)
            scales[g, 0] = 2.0 if comp == "newtonian" else gas.cp_max(machs, model.cp_max_gamma or gamma)
            scales[g, 1] = 0.0 if expn == "zero" else -2.0 / (gamma * machs**2)
        else:
            groups[g] = (start, end, TABULATED, len(tables))
            tables.append(
                np.stack([cp_table(comp, expn, float(m), float(gamma), model.cp_max_gamma) for m in machs])
            )
    # (n_tables, n_grid, n_mach): the kernel's inner loop runs over Mach numbers
    stacked = (
        np.ascontiguousarray(np.stack(tables).transpose(0, 2, 1)) if tables else np.zeros((1, 2, machs.size))
    )
    return groups, scales, stacked


def pressure_sums(
    mesh: Mesh, conditions: FlightConditions, model: PressureModel, reference: Reference
) -> FloatArray:
    """Σ −C_p (n A, r × n A) over the panels for every condition, shape (n_cond, 6) [m², m³] (moments
    about ``reference.moment_point``): the fused kernel over blocks of conditions with one flow
    direction (see :mod:`reentry.aero.inclination_kernel`)."""
    sums = PanelSums.of(mesh, model, reference.moment_point)
    out = np.zeros((conditions.size, 6))
    if conditions.size == 0:
        return out
    machs, mach_of = np.unique(conditions.mach, return_inverse=True)
    angles = np.stack([conditions.alpha, conditions.beta], axis=1)
    _, block_of = np.unique(angles, axis=0, return_inverse=True)
    block_of = block_of.reshape(-1)
    if sums.has_base:
        out -= base_cp(conditions.mach)[:, None] * sums.base_basis[None, :]
    for lo in range(0, machs.size, _MACH_CHUNK):
        sel = np.nonzero((mach_of >= lo) & (mach_of < lo + _MACH_CHUNK))[0]
        sel = sel[np.argsort(block_of[sel], kind="stable")]
        _, first = np.unique(block_of[sel], return_index=True)
        starts = np.append(first, sel.size).astype(np.intp)
        a, b = conditions.alpha[sel[first]], conditions.beta[sel[first]]
        directions = np.stack([np.cos(a) * np.cos(b), -np.sin(b), np.sin(a) * np.cos(b)], axis=1)
        groups, scales, tables = _kernel_inputs(sums, machs[lo : lo + _MACH_CHUNK], model)
        fused_sums(
            directions, starts, sel.astype(np.intp), (mach_of[sel] - lo).astype(np.intp), sums.normals,
            sums.basis, groups, scales, tables, GRID_STEP, out,
        )  # fmt: skip
    return out


def pressure_coefficients(
    mesh: Mesh, conditions: FlightConditions, model: PressureModel | None = None
) -> FloatArray:
    """C_p of every panel for every condition, shape (n_cond, n_panels); 0 on flow-through faces."""
    model = model or PressureModel()
    d = conditions.flow_directions()
    delta = np.arcsin(np.clip(-(d @ mesh.normals.T), -1.0, 1.0))  # impact angle, + windward
    cp = np.zeros_like(delta)  # flow-through panels stay at freestream pressure
    groups, base = _method_groups(mesh, model)
    for comp, expn, idx in groups:
        cp[:, idx] = panel_cp(comp, expn, conditions.mach, delta[:, idx], model.gamma, model.cp_max_gamma)
    if base.size:
        cp[:, base] = base_cp(conditions.mach)[:, None]
    return cp


def inclination_coefficients(
    mesh: Mesh,
    conditions: FlightConditions,
    model: PressureModel | None = None,
    friction: FrictionModel | None = None,
    reference: Reference | None = None,
    atmosphere=None,
) -> AeroCoefficients:
    """Body-axis force and moment coefficients of ``mesh`` for every condition.

    ``reference`` defaults to the mesh's. With ``friction``, conditions need altitudes; freestream
    pressure and temperature come from ``atmosphere`` (default US76). Without friction the pressure
    sums come from the fused compiled kernel (:func:`pressure_sums`).
    """
    ref = reference or mesh.reference
    if ref is None:
        raise MeshError("the mesh has no reference quantities; pass reference=Reference(...)")
    model = model or PressureModel()
    if friction is None:
        return AeroCoefficients.from_body(
            conditions, body_axes(pressure_sums(mesh, conditions, model, ref), ref), ref
        )
    if np.any(~np.isfinite(conditions.altitude)):
        raise InputError("", "skin friction needs an altitude for every flight condition")
    air = (atmosphere or US76_ATMOSPHERE)(conditions.altitude)
    r = mesh.centroids - np.asarray(ref.moment_point)
    basis = np.concatenate([mesh.area_vectors, np.cross(r, mesh.area_vectors)], axis=1)  # (M, 6)
    n = conditions.size
    out = np.empty((n, 6))
    chunk = max(1, CHUNK_ELEMENTS // max(mesh.n_panels, 1))
    with single_blas_thread():
        for s in range(0, n, chunk):
            sl = slice(s, min(n, s + chunk))
            cond = FlightConditions(
                conditions.mach[sl], conditions.alpha[sl], conditions.beta[sl], conditions.altitude[sl]
            )
            cp = pressure_coefficients(mesh, cond, model)
            out[sl] = -(cp @ basis)
            out[sl] += _friction_part(
                mesh, cond, cp, r, friction, air.pressure[sl], air.temperature[sl], model, ref
            )
    return AeroCoefficients.from_body(conditions, body_axes(out, ref), ref)


def _friction_part(mesh, cond, cp, r, friction, pressure, temperature, model, ref) -> FloatArray:
    """Σ τ_w/q A t and Σ r × (τ_w/q A t), shape (n, 6); t = unit projection of the flow on the panel.
    Flow-through faces are no wall: no shear, and no stagnation point."""
    d = cond.flow_directions()  # (n, 3)
    nrm = mesh.normals
    dn = d @ nrm.T  # (n, M)
    windward = dn < 0.0
    opening = flow_through_mask(mesh, model)
    stag = np.argmin(np.where(opening[None, :], np.inf, dn), axis=1)  # most windward wall panel
    c = mesh.centroids
    x = np.linalg.norm(c[None, :, :] - c[stag][:, None, :], axis=2)
    x = np.maximum(x, 0.01 * ref.length)
    tau = wall_shear(cp, windward, x, cond.mach, pressure, temperature, friction, model.gamma)
    tau[:, opening] = 0.0
    tlen = np.sqrt(np.maximum(1.0 - dn**2, 0.0))
    f = np.where(tlen > 1e-9, tau * mesh.areas[None, :] / np.where(tlen > 1e-9, tlen, 1.0), 0.0)
    # t = (d − (d·n) n)/|...|: Σ f t = d Σ f − Σ (f dn) n ; Σ r × f t = (Σ f r) × d − Σ (f dn) (r × n)
    fd = f * dn
    force = d * f.sum(axis=1, keepdims=True) - fd @ nrm
    moment = np.cross(f @ r, d) - fd @ np.cross(r, nrm)
    return np.concatenate([force, moment], axis=1)
