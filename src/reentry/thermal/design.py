"""TPS design along a flown trajectory: the zones, stacks and thicknesses of the thermal protection, the
in-depth conduction of every panel through the entry, optional per-zone sizing against the structure
limit, TPS mass, and the 003 cabin-contents temperature rise.

The nose material goes on the nose zone (the ``nose_tags``; with 000's rule also the wing leading edges
and the belly, 000 §3.4), the body material elsewhere, both over the structure skin (003 §4) unless the
TPS back is adiabatic (000). The outer wall is either the surface energy balance coupled to the
conduction (003 eq. 4.1) or the radiative-equilibrium temperature imposed on it (000 §3.5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from reentry.geometry.mesh import Mesh
from reentry.mass import MassItem, tps_mass
from reentry.thermal.conduction import (
    ConductionResult,
    Layer,
    Stack,
    radiative_equilibrium_temperature,
    solve_conduction,
)
from reentry.thermal.heating import PanelHeating
from reentry.thermal.materials import Material
from reentry.thermal.tps import CabinModel, bilinear_thickness, size_insulation

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: thickness [m] counted for a zone that no thickness up to the sizing's upper bound protects
UNSIZED_THICKNESS = 0.5


@dataclass(frozen=True)
class TPSOptions:
    """How the TPS is laid out, modelled and sized (SI; names carry their unit where not base SI).

    Materials are :class:`Material` objects; ``cabin`` the 003 §4(c) model or ``None``;
    ``governing_panels``: march only this many governing panels per zone and material (by peak heating and
    by heat load, :func:`governing`) instead of every panel — a design study's setting; ``None``: all."""

    nose_material: Material
    body_material: Material
    structure_material: Material
    nose_tags: tuple[str, ...] = ("nose",)
    nose_thickness_m: float = 0.2
    body_thickness_m: float = 0.045
    structure_thickness_m: float = 0.004
    structure_limit_K: float = 450.0
    initial_temperature_K: float = 300.0
    leeward_fraction: float = 0.02
    leeward_temperature_K: float | None = None
    transition_reynolds: float = 1.0e6
    cells_per_layer: int = 12
    size: bool = False
    zones: int = 8
    time_step_s: float = 2.0
    cabin: CabinModel | None = None
    lower_surface_x_m: float = 4.5
    wall_model: Literal["energy_balance", "radiative_equilibrium"] = "energy_balance"
    stagnation_correlation: str = "tauber"
    turbulent_origin: str = "transition"
    transition_edge: str = "oblique_shock"
    hot_wall: bool = True
    conduction_scheme: str = "backward_euler"
    structure: bool = True
    nose_zone: Literal["tags", "000"] = "tags"
    thickness_law: Literal["uniform", "bilinear"] = "uniform"
    bilinear_body_ratio: float = 0.4
    bilinear_break_station: float = 0.2
    bilinear_leeward_ratio: float = 0.5
    inner_wall_limit_K: float | None = None
    governing_panels: int | None = None


@dataclass(frozen=True)
class MaterialCheck:
    """A TPS material's hottest outer wall on its panels against its use limit [K]."""

    material: str
    max_surface_temperature: float
    limit: float
    area: float
    mass: float

    @property
    def ok(self) -> bool:
        return self.max_surface_temperature <= self.limit

    @property
    def margin(self) -> float:
        """Use limit less the hottest wall [K] (negative: over the limit)."""
        return self.limit - self.max_surface_temperature


@dataclass(frozen=True)
class TPSDesign:
    """The TPS of one design along one trajectory (frozen).

    Per panel (P,): ``thickness`` [m] (NaN where sizing found none), ``nose`` zone mask, ``peak_heat_flux``
    [W/m²] and ``heat_load`` [J/m²] received at the wall's own temperature, ``max_surface_temperature`` and
    ``max_structure_temperature`` [K]. Stagnation point: ``time`` (n_t,) [s], ``stagnation_temperature``
    (n_t,) [K], peak flux at its wall, cold-wall peak, heat load. ``sizing_feasible``: ``None`` when not
    sized; then ``zone_thickness`` [m] per heat-load zone, lightest-loaded first (NaN: no thickness up to
    the bound protects it). ``cabin_temperature`` and the lower-surface point's histories where a cabin is
    modelled."""

    time: FloatArray
    thickness: FloatArray
    nose: BoolArray
    fixed_temperature: BoolArray
    peak_heat_flux: FloatArray
    heat_load: FloatArray
    max_surface_temperature: FloatArray
    max_structure_temperature: FloatArray
    stagnation_temperature: FloatArray
    peak_stagnation_heat_flux: float
    peak_stagnation_cold_wall_heat_flux: float
    stagnation_heat_load: float
    materials: tuple[MaterialCheck, ...]
    options: TPSOptions
    sized_zones: int = 0
    sizing_feasible: bool | None = None
    zone_thickness: tuple[float, ...] = ()
    cabin_temperature: FloatArray | None = None
    lower_surface_temperature: FloatArray | None = None
    lower_structure_temperature: FloatArray | None = None

    @property
    def mass(self) -> float:
        """TPS mass [kg] (unsized zones counted at the sizing's upper bound)."""
        return float(sum(m.mass for m in self.materials))

    @property
    def structure_margin(self) -> float:
        """Structure (bondline) limit less the hottest structure [K] (negative: over the limit)."""
        return self.options.structure_limit_K - float(np.nanmax(self.max_structure_temperature))

    @property
    def peak_stagnation_temperature(self) -> float:
        return float(self.stagnation_temperature.max())

    @property
    def nose_material_ok(self) -> bool:
        return self.peak_stagnation_temperature <= self.options.nose_material.max_temperature

    @property
    def cabin_temperature_rise(self) -> float | None:
        c = self.cabin_temperature
        return None if c is None else float(c.max() - c[0])

    def mass_items(self) -> tuple[MassItem, ...]:
        """The TPS as mass-breakdown rows, one per material (source: this sizing)."""
        return tuple(
            MassItem(f"TPS {m.material}", m.mass, "tps", "thermal.design sizing") for m in self.materials
        )

    def fields(self) -> dict[str, FloatArray]:
        """Per-panel fields by name (units in the names), for VTU files and plots."""
        return {
            "peak_heat_flux_W_m2": self.peak_heat_flux,
            "heat_load_J_m2": self.heat_load,
            "max_surface_temperature_K": self.max_surface_temperature,
            "max_structure_temperature_K": self.max_structure_temperature,
            "tps_thickness_m": self.thickness,
        }

    def summary(self) -> dict:
        """Scalars for a report or JSON (units in the key names)."""
        o = self.options
        out: dict = {
            "peak_stagnation_heat_flux_W_m2": self.peak_stagnation_heat_flux,
            "peak_stagnation_cold_wall_heat_flux_W_m2": self.peak_stagnation_cold_wall_heat_flux,
            "peak_stagnation_temperature_K": self.peak_stagnation_temperature,
            "heat_load_J_m2": self.stagnation_heat_load,
            "hot_wall": o.hot_wall,
            "max_surface_temperature_K": float(np.nanmax(self.max_surface_temperature)),
            "max_structure_temperature_K": float(np.nanmax(self.max_structure_temperature)),
            "structure_limit_K": o.structure_limit_K if o.structure else None,
            "structure_margin_K": self.structure_margin if o.structure else None,
            "structure_limit_ok": self.structure_margin >= 0.0 if o.structure else None,
            "fixed_temperature_leeward_panels": int(self.fixed_temperature.sum()),
            "nose_material_limit_ok": self.nose_material_ok,
            "wall_model": o.wall_model,
            "thickness_law": o.thickness_law,
            "material_limits": {
                m.material: {
                    "max_surface_temperature_K": m.max_surface_temperature,
                    "limit_K": m.limit,
                    "ok": m.ok,
                }
                for m in self.materials
                if m.area > 0.0
            },
        }
        if o.inner_wall_limit_K is not None:
            back = float(np.nanmax(self.max_structure_temperature))
            out["inner_wall_max_temperature_K"] = back
            out["inner_wall_limit_K"] = o.inner_wall_limit_K
            out["inner_wall_limit_ok"] = back <= o.inner_wall_limit_K
        if self.sizing_feasible is not None:
            out["sized_zones"] = self.sized_zones
            out["sizing_feasible"] = self.sizing_feasible
            out["zone_thickness_m"] = list(self.zone_thickness)
            if not self.sizing_feasible:
                out["sizing_reason"] = (
                    f"no body thickness up to {UNSIZED_THICKNESS} m keeps the structure below its limit in "
                    "some zones"
                )
        out["tps_mass_kg"] = self.mass
        out["tps_mass_by_material_kg"] = {m.material: m.mass for m in self.materials}
        out["tps_area_m2"] = {m.material: m.area for m in self.materials}
        if self.cabin_temperature is not None:
            out["cabin_temperature_rise_K"] = self.cabin_temperature_rise
            out["lower_surface_structure_max_K"] = float(self.lower_structure_temperature.max())
        return out


def nose_zone(mesh: Mesh, options: TPSOptions, windward: BoolArray) -> BoolArray:
    """Panels that get the nose material: the ``nose_tags``; with ``nose_zone = "000"`` also 000 §3.4's
    other RCC regions as read here — wing leading edges (windward panels facing forward, n_x < −sin 15°)
    and the belly (panels facing down within 45°, n_z < −0.7)."""
    nose = np.isin(mesh.tags, options.nose_tags)
    if options.nose_zone == "000":
        n = mesh.normals
        nose = nose | (windward & (n[:, 0] < -math.sin(math.radians(15.0)))) | (n[:, 2] < -0.7)
    return nose


def tps_thickness(mesh: Mesh, options: TPSOptions, windward: BoolArray, nose: BoolArray) -> FloatArray:
    """Per-panel TPS thickness [m]: uniform (nose and body values) or 000's bi-linear law from the nose
    thickness along the body, reduced on the leeward side of each section (see ``bilinear_thickness``)."""
    o = options
    if o.thickness_law == "uniform":
        return np.where(nose, o.nose_thickness_m, o.body_thickness_m)
    x = mesh.centroids[:, 0] - mesh.bounding_box[0, 0]
    return bilinear_thickness(
        x, windward, mesh.length, o.nose_thickness_m, o.bilinear_body_ratio, o.bilinear_break_station,
        o.bilinear_leeward_ratio,
    )  # fmt: skip


def tps_stack(options: TPSOptions, mat: Material, thickness) -> Stack:
    """The TPS stack: ``mat`` of ``thickness`` [m] (scalar or per panel) in ``cells_per_layer`` cells,
    over the structure skin unless ``structure = False``."""
    layers = [Layer(mat, thickness, options.cells_per_layer)]
    if options.structure:
        layers.append(Layer(options.structure_material, options.structure_thickness_m, 3))
    return Stack(layers)


@dataclass(frozen=True)
class _Loads:
    """Panel heating on the conduction time grid, written q₀ − s T_w (s = 0 for a cold wall)."""

    time: FloatArray
    q: FloatArray
    s: FloatArray
    q_stag: FloatArray
    s_stag: FloatArray


def _on_conduction_grid(heat: PanelHeating, options: TPSOptions) -> _Loads:
    t = np.arange(0.0, heat.time[-1], options.time_step_s)
    t = np.append(t, heat.time[-1]) if t[-1] < heat.time[-1] else t
    # all panels onto the conduction time grid at once: one bracket and weight per conduction time
    k = np.clip(np.searchsorted(heat.time, t, side="right") - 1, 0, heat.time.size - 2)
    span = heat.time[k + 1] - heat.time[k]
    w = np.clip(np.divide(t - heat.time[k], span, out=np.zeros_like(t), where=span > 0), 0.0, 1.0)[:, None]

    def on_grid(panels, stagnation):
        return (1.0 - w) * panels[k] + w * panels[k + 1], np.interp(t, heat.time, stagnation)

    if options.hot_wall:
        # heating q₀ − s T_w with the wall temperature the conduction finds (003 eq. 4.3's 1 − h_w/h_0)
        q, q_stag = on_grid(*heat.hot_wall_intercept())
        s, s_stag = on_grid(heat.slope, heat.stagnation_slope)
    else:
        q, q_stag = on_grid(heat.heat_flux, heat.stagnation)
        s, s_stag = np.zeros_like(q), np.zeros_like(q_stag)
    return _Loads(t, q, s, q_stag, s_stag)


def march(options: TPSOptions, stack: Stack, time: FloatArray, flux, slope) -> ConductionResult:
    """Conduction through ``stack`` with the options' outer-wall model: the energy balance with the
    heating q₀ − s T_w (003 eq. 4.1), or 000 §3.5's radiative-equilibrium wall temperature (never below
    the initial temperature, where the flux is too small to hold a wall that warm) imposed on it."""
    kw = {"initial_temperature": options.initial_temperature_K, "scheme": options.conduction_scheme}
    if options.wall_model == "energy_balance":
        return solve_conduction(stack, time, surface_heat_flux=flux, hot_wall_slope=slope, **kw)
    wall = np.maximum(
        radiative_equilibrium_temperature(flux, stack.surface_emissivity, hot_wall_slope=slope),
        options.initial_temperature_K,
    )
    return solve_conduction(stack, time, surface_temperature=wall, **kw)


@dataclass(frozen=True)
class _PanelMarch:
    surface: FloatArray
    back: FloatArray
    peak: FloatArray
    load: FloatArray


def governing(q: FloatArray, t: FloatArray, thickness: FloatArray, count: int) -> NDArray[np.intp]:
    """Columns of ``q`` (n_t, P) that govern a zone's temperatures: the ``count`` with the highest peak
    heating (the outer wall), with the highest heat load and with the highest heat load per thickness
    (the back face of a thin part of a varying-thickness TPS)."""
    if q.shape[1] <= 3 * count:
        return np.arange(q.shape[1])
    heat = np.trapezoid(q, t, axis=0)
    ranks = (q.max(axis=0), heat, heat / np.maximum(thickness, 1e-6))
    return np.unique(np.concatenate([np.argsort(r)[-count:] for r in ranks]))


def _march_panels(mesh, options, loads: _Loads, nose, fixed, thick) -> _PanelMarch:
    """Every panel's stack through the entry, nose and body materials, free or held walls in groups; with
    ``governing_panels`` only each group's governing panels are marched (the others' temperatures NaN,
    their peak heating and heat load those of the heating at the initial wall temperature)."""
    o, t = options, loads.time
    surf, back = np.full(mesh.n_panels, np.nan), np.full(mesh.n_panels, np.nan)
    cold = loads.q - loads.s * o.initial_temperature_K
    peak, load = cold.max(axis=0), np.trapezoid(cold, t, axis=0)
    kw = {"initial_temperature": o.initial_temperature_K, "scheme": o.conduction_scheme}
    for sel, mat in ((nose, o.nose_material), (~nose, o.body_material)):
        for group, held in ((sel & ~fixed, False), (sel & fixed, True)):
            if not group.any():
                continue
            part = np.nonzero(group)[0]
            if o.governing_panels and not held:
                part = part[governing(loads.q[:, part], t, thick[part], o.governing_panels)]
            elif o.governing_panels:
                part = part[:1]  # a wall held at one temperature: every held panel of a material is alike
            stack = tps_stack(o, mat, thick[part])
            if held:
                wall = np.full((t.size, part.size), o.leeward_temperature_K)
                res = solve_conduction(stack, t, surface_temperature=wall, **kw)
            else:
                res = march(o, stack, t, loads.q[:, part], loads.s[:, part])
            surf[part], back[part] = res.max_surface_temperature, res.max_back_temperature
            received = loads.q[:, part] - loads.s[:, part] * res.surface_temperature
            peak[part], load[part] = received.max(axis=0), np.trapezoid(received, t, axis=0)
    return _PanelMarch(surf, back, peak, load)


def _size_zones(options, loads: _Loads, nose, load, thick) -> tuple[int, bool, tuple[float, ...]]:
    """Size the body insulation per heat-load zone (equal panel counts by heat load) on each zone's most
    heated panel; writes the zone thicknesses into ``thick``."""
    o = options
    body = np.nonzero(~nose)[0]
    order = body[np.argsort(load[body])]
    zones = np.array_split(order, min(o.zones, order.size))
    worst = np.array([z[-1] for z in zones])
    sizing = size_insulation(
        lambda th: tps_stack(o, o.body_material, th),
        loads.time,
        loads.q[:, worst],
        o.structure_limit_K,
        bounds=(0.002, UNSIZED_THICKNESS),
        hot_wall_slope=loads.s[:, worst],
        initial_temperature=o.initial_temperature_K,
        scheme=o.conduction_scheme,
    )
    for z, th in zip(zones, sizing.thickness, strict=True):
        thick[z] = th
    return len(zones), bool(sizing.feasible.all()), tuple(float(th) for th in sizing.thickness)


def _cabin(mesh, options, loads: _Loads, nose, thick):
    """003 §4(c): the cabin contents behind the lower-surface structure nearest ``lower_surface_x_m``."""
    o = options
    lower = np.nonzero((mesh.normals[:, 2] < -0.7) & ~nose)[0]
    if o.cabin is None or not lower.size:
        return None, None, None
    j = lower[np.argmin(np.abs(mesh.centroids[lower, 0] - o.lower_surface_x_m))]
    th = thick[j] if np.isfinite(thick[j]) else o.body_thickness_m
    res = march(o, tps_stack(o, o.body_material, th), loads.time, loads.q[:, [j]], loads.s[:, [j]])
    cabin_t = o.cabin.temperature_rise(loads.time, res.back_temperature[:, 0])
    return cabin_t, res.surface_temperature[:, 0], res.back_temperature[:, 0]


def design_tps(mesh: Mesh, heat: PanelHeating, options: TPSOptions) -> TPSDesign:
    """The TPS of ``mesh`` for the panel heating ``heat`` of one trajectory (see the module docstring)."""
    o = options
    loads = _on_conduction_grid(heat, o)
    t = loads.time
    windward = heat.windward.any(axis=0)
    nose = nose_zone(mesh, o, windward)
    stag = march(o, tps_stack(o, o.nose_material, o.nose_thickness_m), t, loads.q_stag[:, None],
                 loads.s_stag[:, None])  # fmt: skip
    # the heating the nose wall received: q₀ − s T_w at its own temperature
    q_stag_wall = loads.q_stag - loads.s_stag * stag.surface_temperature[:, 0]
    thick = tps_thickness(mesh, o, windward, nose)
    # 000 §3.5: leeward panels (leeward at every time) may be held at a fixed wall temperature instead
    fixed = ~windward if o.leeward_temperature_K is not None else np.zeros_like(nose)
    panels = _march_panels(mesh, o, loads, nose, fixed, thick)
    zones, feasible, zone_thickness = (
        _size_zones(o, loads, nose, panels.load, thick) if o.size else (0, None, ())
    )
    cabin_t, lower_surface, lower_structure = _cabin(mesh, o, loads, nose, thick)
    counted = np.nan_to_num(thick, nan=UNSIZED_THICKNESS)
    checks = tuple(
        MaterialCheck(
            m.name,
            float(np.nanmax(panels.surface[sel])) if sel.any() else math.nan,
            m.max_temperature,
            float(mesh.areas[sel].sum()),
            tps_mass(mesh.areas[sel], counted[sel], m.density),
        )
        for sel, m in ((nose, o.nose_material), (~nose, o.body_material))
    )
    return TPSDesign(
        time=t,
        thickness=thick,
        nose=nose,
        fixed_temperature=fixed,
        peak_heat_flux=panels.peak,
        heat_load=panels.load,
        max_surface_temperature=panels.surface,
        max_structure_temperature=panels.back,
        stagnation_temperature=stag.surface_temperature[:, 0],
        peak_stagnation_heat_flux=float(q_stag_wall.max()),
        peak_stagnation_cold_wall_heat_flux=float(
            (loads.q_stag - loads.s_stag * heat.wall_temperature).max()
        ),
        stagnation_heat_load=float(np.trapezoid(q_stag_wall, t)),
        materials=checks,
        options=o,
        sized_zones=zones,
        sizing_feasible=feasible,
        zone_thickness=zone_thickness,
        cabin_temperature=cabin_t,
        lower_surface_temperature=lower_surface,
        lower_structure_temperature=lower_structure,
    )
