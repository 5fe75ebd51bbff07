"""Forces and moments of a panel mesh by local surface inclination (plus optional skin friction),
vectorized over panels and flight conditions.

Pressure: C_F = −Σ C_p n A / S_ref, C_M = −Σ C_p (r − r_ref) × n A / (S_ref l) (a closed mesh needs no
freestream-pressure term). Friction: τ_w A along the flow's projection on each panel. All sums are
matrix products over panels; conditions are processed in chunks to bound memory.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from reentry.aero.coefficients import AeroCoefficients, FlightConditions, body_axes
from reentry.aero.friction import wall_shear
from reentry.aero.model import FrictionModel, PressureModel
from reentry.aero.pressure import base_cp, panel_cp
from reentry.atmosphere.us76 import US76_ATMOSPHERE
from reentry.errors import InputError
from reentry.geometry.mesh import Mesh, MeshError, Reference

FloatArray = NDArray[np.float64]
CHUNK_ELEMENTS = 4_000_000  # conditions x panels per chunk


def _method_groups(
    mesh: Mesh, model: PressureModel
) -> tuple[list[tuple[str, str, NDArray[np.intp]]], NDArray[np.intp]]:
    """Panel index groups sharing (compression, expansion), and the base panels."""
    base = (
        np.nonzero(np.isin(mesh.tags, list(model.base_tags)))[0] if model.base_tags else np.array([], np.intp)
    )
    groups: dict[tuple[str, str], list[int]] = {}
    is_base = np.zeros(mesh.n_panels, bool)
    is_base[base] = True
    for tid, tag in enumerate(mesh.tag_names):
        m = model.methods_for(tag)
        idx = np.nonzero((mesh.tag_ids == tid) & ~is_base)[0]
        if idx.size:
            groups.setdefault((m.compression, m.expansion), []).extend(idx.tolist())
    return [(c, e, np.asarray(sorted(i), dtype=np.intp)) for (c, e), i in groups.items()], base


def pressure_coefficients(
    mesh: Mesh, conditions: FlightConditions, model: PressureModel | None = None
) -> FloatArray:
    """C_p of every panel for every condition, shape (n_cond, n_panels)."""
    model = model or PressureModel()
    d = conditions.flow_directions()
    delta = np.arcsin(np.clip(-(d @ mesh.normals.T), -1.0, 1.0))  # impact angle, + windward
    cp = np.empty_like(delta)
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
    pressure and temperature come from ``atmosphere`` (default US76).
    """
    ref = reference or mesh.reference
    if ref is None:
        raise MeshError("the mesh has no reference quantities; pass reference=Reference(...)")
    model = model or PressureModel()
    if friction is not None:
        if np.any(~np.isfinite(conditions.altitude)):
            raise InputError("", "skin friction needs an altitude for every flight condition")
        air = (atmosphere or US76_ATMOSPHERE)(conditions.altitude)
    na = mesh.area_vectors
    r = mesh.centroids - np.asarray(ref.moment_point)
    rxna = np.cross(r, na)
    basis = np.concatenate([na, rxna], axis=1)  # (M, 6)
    n = conditions.size
    out = np.empty((n, 6))
    chunk = max(1, CHUNK_ELEMENTS // max(mesh.n_panels, 1))
    for s in range(0, n, chunk):
        sl = slice(s, min(n, s + chunk))
        cond = FlightConditions(
            conditions.mach[sl], conditions.alpha[sl], conditions.beta[sl], conditions.altitude[sl]
        )
        cp = pressure_coefficients(mesh, cond, model)
        out[sl] = -(cp @ basis)
        if friction is not None:
            out[sl] += _friction_part(
                mesh, cond, cp, r, friction, air.pressure[sl], air.temperature[sl], model.gamma, ref
            )
    return AeroCoefficients.from_body(conditions, body_axes(out, ref), ref)


def _friction_part(mesh, cond, cp, r, friction, pressure, temperature, gamma, ref) -> FloatArray:
    """Σ τ_w/q A t and Σ r × (τ_w/q A t), shape (n, 6); t = unit projection of the flow on the panel."""
    d = cond.flow_directions()  # (n, 3)
    nrm = mesh.normals
    dn = d @ nrm.T  # (n, M)
    windward = dn < 0.0
    stag = np.argmin(dn, axis=1)  # most windward panel per condition
    c = mesh.centroids
    x = np.linalg.norm(c[None, :, :] - c[stag][:, None, :], axis=2)
    x = np.maximum(x, 0.01 * ref.length)
    tau = wall_shear(cp, windward, x, cond.mach, pressure, temperature, friction, gamma)
    tlen = np.sqrt(np.maximum(1.0 - dn**2, 0.0))
    f = np.where(tlen > 1e-9, tau * mesh.areas[None, :] / np.where(tlen > 1e-9, tlen, 1.0), 0.0)
    # t = (d − (d·n) n)/|...|: Σ f t = d Σ f − Σ (f dn) n ; Σ r × f t = (Σ f r) × d − Σ (f dn) (r × n)
    fd = f * dn
    force = d * f.sum(axis=1, keepdims=True) - fd @ nrm
    moment = np.cross(f @ r, d) - fd @ np.cross(r, nrm)
    return np.concatenate([force, moment], axis=1)
