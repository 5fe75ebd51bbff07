"""The compiled kernels of the panel method, the panel heating and the conduction march are compiled for
one signature each whatever their callers pass (read-only mesh arrays, np.broadcast_to views, scalar or
per-panel wall and initial temperatures, a full or one-column hot-wall slope): each further signature is
a compilation of seconds on a fresh clone (no numba cache)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

import reentry.aero.panel_kernels as kernels
from reentry.atmosphere import US76_ATMOSPHERE
from reentry.geometry.primitives import sphere
from reentry.thermal import conduction, heating
from reentry.thermal.conduction import Layer, Stack, solve_conduction
from reentry.thermal.materials import material


def _read_only(a):
    a = np.array(a)
    a.setflags(write=False)
    return a


def _at_most_one_writable(*kernels_):
    """Each kernel compiled for one signature at most, with no read-only array in it. A kernel called only
    from another compiled one has none when its caller was loaded from the numba cache (a second run of
    the suite): its caller's machine code holds it."""
    for kernel in kernels_:
        assert len(kernel.signatures) <= 1, (kernel, kernel.signatures)
        for sig in kernel.signatures:
            assert not any(arg.readonly for arg in sig if hasattr(arg, "readonly")), (kernel, sig)


def test_panel_kernels_compile_one_signature_for_read_only_mesh_arrays():
    mesh = sphere(1.0, 8)
    assert not mesh.normals.flags.writeable  # the mesh's arrays are read-only: the case guarded here
    corners, nverts, diam, cen = kernels._flat_panels(mesh)
    own = np.arange(mesh.n_panels, dtype=np.int64)
    d_ro, s_ro = kernels._influence(cen, corners, nverts, mesh.normals, cen, mesh.areas, diam, 6.0, own)
    d_rw, s_rw = kernels._influence(
        cen, corners, nverts, mesh.normals.copy(), cen, mesh.areas.copy(), diam, 6.0, own
    )
    a, _ = kernels._reduced_influence(
        cen, corners, nverts, mesh.normals, cen, mesh.areas, diam, 6.0, own, own, np.ones((1, mesh.n_panels))
    )
    assert np.array_equal(d_ro, d_rw) and np.array_equal(s_ro, s_rw)
    assert np.abs(a[0] - d_ro).max() < 1e-14 * np.abs(d_ro).max()
    for kernel in (kernels._influence_kernel, kernels._reduced_influence_kernel):
        assert len(kernel.signatures) == 1, (kernel, kernel.signatures)
    _at_most_one_writable(
        kernels._influence_kernel, kernels._panel_integrals, kernels._reduced_influence_kernel
    )


def _trajectory(n=4):
    air = US76_ATMOSPHERE(np.full(n, 65e3))
    return SimpleNamespace(
        time=np.linspace(0.0, 50.0, n),
        density=np.full(n, 1e-4),
        speed=np.full(n, 6000.0),
        altitude=np.full(n, 65e3),
        mach=np.full(n, 20.0),
        alpha=np.full(n, 0.3),
        temperature=air.temperature,
        pressure=air.pressure,
        speed_of_sound=air.speed_of_sound,
    )


def test_panel_heating_compiles_one_signature_for_scalar_and_per_panel_walls():
    mesh = sphere(1.0, 8)
    tr = _trajectory()
    scalar = heating.panel_heating(mesh, tr, 0.3, 300.0)
    per_panel = heating.panel_heating(mesh, tr, 0.3, _read_only(np.full(mesh.n_panels, 300.0)))
    assert np.array_equal(scalar.heat_flux, per_panel.heat_flux)
    assert len(heating._panel_flux.signatures) == 1, heating._panel_flux.signatures


def test_conduction_march_compiles_one_signature_for_broadcast_and_read_only_inputs():
    stack = Stack([Layer(material("HRSI"), 0.02, 4)])
    t = np.linspace(0.0, 20.0, 6)
    q = np.full((t.size, 3), 2e4)
    runs = [
        solve_conduction(stack, t, q, initial_temperature=300.0),
        solve_conduction(stack, _read_only(t), _read_only(q), initial_temperature=np.full(3, 300.0)),
        solve_conduction(stack, t, q, hot_wall_slope=np.full(t.size, 2.0)),
        solve_conduction(stack, t, q, hot_wall_slope=_read_only(np.full(q.shape, 2.0))),
    ]
    assert np.array_equal(runs[0].surface_temperature, runs[1].surface_temperature)
    assert np.array_equal(runs[2].surface_temperature, runs[3].surface_temperature)
    assert not np.array_equal(runs[0].surface_temperature, runs[2].surface_temperature)
    assert len(conduction._march.signatures) == 1, conduction._march.signatures
    _at_most_one_writable(conduction._march, conduction._march_block)
