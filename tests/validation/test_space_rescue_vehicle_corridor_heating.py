"""003 (space-rescue vehicle, 7000 kg, R_n 0.35 m): corridor shape (Figs. 3–5) and the guided entry's
temperatures (Fig. 9, §7) against the paper's figures.

Paper: the 1800 K stagnation boundary "only just" fits at 7000 kg, the corridor widens at lower mass and
closes for a much smaller nose radius; the guided entry holds the stagnation temperature within about
2 % of 1800 K, the g load below 1.1 g apart from a ~3 % excursion, the lower-surface reference point
below 1200 K, the structure near 470 K and the cabin contents rise about 4 °C at landing, less at lower
wing loading (Fig. 10); crossrange 2150 km.
Measured here (recorded in the issue note), with 003 eq. (4.3)'s 1 − h_w/h_0 at the wall temperature,
the temperature boundary from the surface balance with conduction into the RCC stack (003 §3 with its
§4 models) and the glide boundary of the eastward entry on the rotating Earth (003's trajectory model):
the corridor is open at its narrowest by 7 % (limit drag / glide drag 1.07 at 6.1 km/s); it closes
(0.92) with the radiative-equilibrium boundary, (0.84) on a non-rotating Earth and (0.91) with a 0.3 m
nose. Guided entry (−1.5°): the conduction-coupled nose 1781–1807 K along the boundary, 1837 K (+2.1 %)
just after the pull-out; 1.109 g; lower-surface structure 475 K (+1 %); cabin +2.6 K at landing;
crossrange from the original orbital plane 2134 km (-0.8 %; 2622 km from the initial great circle on
the rotating Earth).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from reentry.cases.heating import run_corridor, run_heating
from reentry.config import load_case
from reentry.planet import EARTH
from reentry.planet.coordinates import spherical_to_ecef, velocity_to_ecef
from reentry.thermal.heating import transition_length
from reentry.trajectory.result import deorbit_coast

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"


@pytest.fixture(scope="module")
def guided():
    case = load_case(CASES / "entry_003_guided.toml")
    return case, run_corridor(case, CASES), run_heating(case, CASES)


def _band(c):
    """narrowest ratio of the stagnation boundary's drag to the glide drag at 5 km/s to the entry speed"""
    high = (c.speed > 5000.0) & (c.speed < c.speed[-1])
    return (c.drag[c.boundary("temperature", "stagnation")] / c.lower_drag)[high].min()


def _with(case, **parts):
    return case.model_copy(update={k: getattr(case, k).model_copy(update=v) for k, v in parts.items()})


def test_corridor_shape_figs_3_to_5(guided):
    case, c, _ = guided
    # temperature bounds the band at high speed, the 1.1 g load at low speed (003 Figs. 3-4); at the
    # entry speed itself (no time yet to conduct heat) the lower-surface point binds
    limiting = np.array([b.label for b in c.limiting])
    assert np.all(limiting[(c.speed > 5500.0) & (c.speed < c.speed[-1])] == "stagnation 1800 K")
    assert np.all(limiting[c.speed < 4500.0] == "1.1 g")
    # "only just possible to meet the 1800 K temperature limit with the assumed nose radius of 0.35 m"
    assert c.feasible.all()
    band = _band(c)
    assert band > 1.0 and band < 1.25  # open, by less than a quarter of the glide drag
    # "for a much smaller radius ... no available flight corridor"
    small = run_corridor(_with(case, vehicle={"parameters": {"nose_radius_m": 0.2}}), CASES)
    assert _band(small) < 1.0 and not small.feasible.all()
    # lower wing loading widens it (003 Fig. 5 against Fig. 4: "significantly increased"; §3)
    assert _band(run_corridor(_with(case, vehicle={"mass_kg": 5000.0}), CASES)) > 1.3 * _band(c)
    assert run_corridor(_with(case, vehicle={"mass_kg": 3000.0}), CASES).feasible.all()
    # radiative equilibrium alone (no heat conducted into the 0.2 m RCC stack) is stricter: it closes
    radiative = run_corridor(_with(case, thermal={"corridor_conduction": False}), CASES)
    key = c.boundary("temperature", "stagnation")
    assert np.all(c.drag[key] >= radiative.drag[key] * (1 - 1e-9))
    assert _band(radiative) < 1.0 < _band(c)
    # the eastward entry's Coriolis and centrifugal relief lowers the glide boundary: without it, closed
    still = run_corridor(_with(case, planet={"rotation": False}), CASES)
    assert _band(still) < 0.85 * _band(c) and not still.feasible.all()


def test_guided_entry_temperatures_fig_9(guided):
    _, _, h = guided
    tr = h.trajectory
    assert tr.stop_reason == "altitude floor"  # flown to landing
    # the conduction-coupled nose (003 Fig. 9a: within about 2 % of 1800 K) along the boundary after
    # the pull-out, and over the whole flight within a few percent
    v = np.interp(h.tps.time, tr.time, tr.speed)
    along = h.tps.stagnation_temperature[(v > 5000.0) & (v < 7000.0)]
    assert np.all(np.abs(along / 1800.0 - 1.0) < 0.02)
    assert h.summary()["peak_stagnation_temperature_K"] == pytest.approx(1800.0, rel=0.03)
    assert tr.load_factor.max() < 1.1 * 1.03  # 003: below 1.1 g apart from a ~3 % excursion
    assert h.summary()["lower_surface_structure_max_K"] == pytest.approx(470.0, rel=0.10)
    # the Fig. 9(b, c) histories: the structure lags the surface and peaks later
    assert h.tps.lower_structure_temperature.max() == pytest.approx(
        h.summary()["lower_surface_structure_max_K"]
    )
    assert np.argmax(h.tps.lower_structure_temperature) > np.argmax(h.tps.lower_surface_temperature)
    # 003 §7(c): the reference point stays below its 1200 K limit, "comfortably" while laminar, and a
    # late rise from transition stays below it too. Ours: 1138 K laminar; transition at 2.1 km/s on the
    # blunt-body edge state (the case's Re_tr, see test_lower_surface_transition_003_s7c), a jump from
    # 674 K to 1165 K. (With 003 §4(a)'s oblique-shock state and Re_tr = 1e6: 1570 K at 3.5 km/s.)
    lower = h.tps.lower_surface_temperature
    laminar = lower[v > 4000.0].max()
    assert laminar < 1200.0
    assert lower[v < 4000.0].max() > laminar
    assert lower.max() < 1200.0  # through transition
    # paper: about 4 °C, at landing; ours 2.6 K (same order; our cabin insulation and contents are
    # assumed values, 003's Table 2 is not in the text)
    assert h.summary()["cabin_temperature_rise_K"] == pytest.approx(4.0, rel=0.5)
    assert np.argmax(h.tps.cabin_temperature) >= h.tps.cabin_temperature.size - 2  # still rising at landing
    # paper 2150 km "from the original orbital plane" (003 §3, its inertial-frame model): ours 2134 km
    # (-0.8 %) from the orbit's plane; 2622 km (+22 %) from the initial great circle on the rotating
    # Earth, which turns some 490 km under the eastward path in its 2885 s
    assert abs(tr.orbit_plane_crossrange(EARTH)[-1]) == pytest.approx(2150e3, rel=0.15)
    assert abs(tr.summary()["crossrange_m"]) == pytest.approx(2150e3, rel=0.25)


def test_lower_surface_transition_003_s7c(guided):
    """003 §7(c): "at 4200 s an increase in the lower-surface temperature occurs, although to a value below
    the limiting value of 1200 K, as a result of transition"; §4(a): Re_tr = 1e6 on "local surface
    conditions ... calculated using oblique shock theory (with γ = 1.4) based on the angle of attack of
    the flat lower surface", x_T from the transition point.

    That oblique-shock edge cannot give §7(c) on a flight that meets 003's other results (measured on
    this flight, 4.5 m point, temperatures from the TPS march unless marked):
    - it turns the point turbulent at 3490 s from deorbit, 3.50 km/s, 50.2 km, α 28.3°, where the
      freestream Re_x is 9.6e5: the edge/freestream unit Reynolds ratio of an oblique shock is 1.1–1.7
      at 20–28°, so no reading of the angle or of the viscosity law (μ ∝ T^0.76 against Sutherland:
      +23–26 % at 1800–2000 K) moves it far; peak 1570 K;
    - the turbulent forms exceed 1200 K (radiative equilibrium) above 2.45 km/s whatever x_T (x_T = 4.5 m:
      1340 K at 3.45 km/s, 1194 K at 2.49 km/s); x_T = Re_tr μ1/(ρ1 V1) as §4(a) writes it, 1333 K;
      a virtual origin, no rise at all (913 → 828 K). The point must stay laminar to about 2.1 km/s:
      oblique-shock Re_tr 3e6, 4e6, 4.5e6, 5e6 give 1329, 1236, 1189, 1148 K;
    - the flight: the reference drag 0.8, 0.97, 1.0 of the way to the 1.1 g boundary: transition at
      3.48, 3.51, 3.51 km/s, 1562–1577 K (the band is 1–2 km of altitude there; at 1.1 g it is denser);
    - the α schedule (the glide density goes as 1/C_L): 40° held down to 4, 3, 2.5, 2 km/s: transition
      at 2.98, 2.53, 2.25, 1.97 km/s, 1386, 1221, 1107, 995 K, but crossrange 1855, 1641, 1562, 1545 km
      (003: 2150) and 1.12, 1.14, 1.155, 1.215 g; [15, 20, 35, 40, 40]° at [1, 2, 3, 5, 8] km/s: 2.80
      km/s, 1320 K, 1872 km. Only schedules that give up a quarter of the crossrange get below 1200 K.
    003's own times place the transition near 2 km/s: 550 s after the 1.1 g at the end of the
    temperature-limiting phase (3650 s) and 250 s before its g excess at a regime boundary (4450 s; the
    first below the hypersonic model is Mach 4): on this flight 1.98 km/s and 2.22 km/s (oblique-shock
    Re_tr 5.5e6 and 4.3e6 there).
    The cause is the edge state of 003's blunt vehicle (R_n 0.35 m, blunt leading edges): 4.5 m is 13
    nose radii, inside the entropy layer of the bow shock's near-normal part, so the boundary-layer edge
    has the normal shock's entropy at the oblique shock's surface pressure (the "normal-shock entropy"
    edge); its unit Reynolds number is 4.2 (3.5 km/s) to 4.8–5.0 (2.1–2.5 km/s) times lower. With 003's
    Re_tr = 1e6 on it: transition at 3788 s, 2.11 km/s, 38.8 km, 520 s after the limit phase (003: 550
    s), 224 s before Mach 4 (003: 250 s before 4450 s); the point jumps from 674 K to 1165 K (003: a rise
    to below 1200 K); structure 475 K (003: 470 K). The case file
    names that edge (``[thermal] transition_edge``) with 003's Re_tr; as an oblique-shock Re_tr the same
    transition on this flight would be 4.8e6 (within 1 s).
    """
    case, _, h = guided
    tr = h.trajectory
    th = case.thermal
    x = th.lower_surface_x_m
    # the case: 003's Re_tr = 1e6 on the blunt-body edge state
    assert th.transition_reynolds == 1.0e6 and th.transition_edge == "normal_shock_entropy"
    i = _turbulent_from(tr, x, th.transition_reynolds, edge=th.transition_edge)
    assert abs(tr.time[i] - tr.time[_turbulent_from(tr, x, 4.8e6)]) < 10.0
    # 003 §4(a)'s own edge with 1e6 would have it at 3.5 km/s, some 300 s earlier
    k = _turbulent_from(tr, x, 1.0e6)
    assert tr.speed[k] > 3000.0 and tr.time[k] < tr.time[i] - 200.0
    # near 2 km/s, where 003's times put it
    assert 1800.0 < tr.speed[i] < 2400.0
    # the rise at transition, to below the 1200 K limit
    lower, t = h.tps.lower_surface_temperature, h.tps.time
    before = np.interp(tr.time[i] - 4.0, t, lower)
    after = lower[(t >= tr.time[i]) & (t < tr.time[i] + 60.0)].max()
    assert after - before > 300.0
    assert after < 1200.0


def test_lower_wing_loading_lowers_the_cabin_rise_fig_10(guided):
    # 003 Fig. 10: reducing the wing loading reduces the cabin temperature rise (shorter hot exposure,
    # higher glide); 3000 kg against the 7000 kg baseline
    case, _, h = guided
    light = case.model_copy(update={"vehicle": case.vehicle.model_copy(update={"mass_kg": 3000.0})})
    rise = run_heating(light, CASES).summary()["cabin_temperature_rise_K"]
    assert 0.0 < rise < h.summary()["cabin_temperature_rise_K"]


def _coast(tr):
    """The deorbit coast of the flight (its times from deorbit): see test_times_from_deorbit_figs_9_and_11."""
    r0 = spherical_to_ecef(tr.radius[0], tr.longitude[0], tr.latitude[0])
    v0 = velocity_to_ecef(
        tr.speed[0], tr.flight_path_angle[0], tr.heading[0], tr.longitude[0], tr.latitude[0]
    )
    v0 = v0 + np.cross([0.0, 0.0, EARTH.rotation_rate], r0)
    gamma = np.arcsin(np.dot(r0, v0) / (np.linalg.norm(r0) * np.linalg.norm(v0)))
    return deorbit_coast(EARTH, 400e3, tr.altitude[0], gamma)


def _turbulent_from(tr, x, reynolds, edge="oblique_shock"):
    """Index of the first sample at which the flat lower surface (inclination α) is turbulent at ``x``."""
    x_tr = transition_length(tr.density, tr.speed, tr.temperature, tr.alpha, reynolds, edge=edge)
    return int(np.nonzero(x_tr < x)[0][0])


def test_times_from_deorbit_figs_9_and_11(guided):
    """003 quotes times from deorbit (§7(c), (d)): the stagnation temperature held near its limit for about
    1000 s, falling after 3200 s as the g limit takes over; about 1.1 g at 3650 s, "which roughly
    coincides with the end of the temperature-limiting phase"; the lower-surface rise from transition at
    4200 s; a g excess at 4450 s, still in flight.
    Here the deorbit is a retrograde burn on a 400 km circular orbit (the ISS's; 003 gives none) onto an
    ellipse meeting the 120 km interface at the entry's inertial flight-path angle (−1.43°), coast in
    closed form: 110 m/s, 1784 s (1623 s from 350 km, 1838 s from 420 km). Measured: limit phase
    2306–3268 s from deorbit (962 s); 1.05 g at 3243 s, 1.06 g at 3650 s; transition on the lower surface
    at 3787 s (003: 4200 s), 519 s after the limit phase (003: 550 s after its 3650 s); Mach 4 at 4011 s;
    landing 4669 s.
    The "1.1 g about 450 s after the temperature phase" of the issue is the gap between 003's two
    placements of one event, the g limit taking over from the temperature limit: after 3200 s (§7(c))
    and at 3650 s "which roughly coincides with the end of the temperature-limiting phase" (§7(d)). Ours
    coincides: the load is within 5 % of 1.1 g 25 s before the held phase ends and stays at 1.01–1.08 g;
    1.1 g itself comes at 4106 s because the reference drag lies 0.9 of the way (geometrically) from the
    glide drag to the 1.1 g drag. Flying that reference at 0.97 or 1.0 of the way: 1.1 g at 4058 s or
    3188 s, but the nose peaks at 1846 K or 1852 K (+2.6 %, +2.9 %), and the transition still at 3.5 km/s
    on 003's oblique-shock edge (the band between glide and 1.1 g is 1–2 km of altitude there)."""
    case, _, h = guided
    tr = h.trajectory
    coast = _coast(tr)
    t = coast.from_deorbit(h.tps.time)
    held = t[np.abs(h.tps.stagnation_temperature / 1800.0 - 1.0) < 0.02]
    assert held[-1] == pytest.approx(3200.0, rel=0.05)
    assert held[-1] - held[0] == pytest.approx(1000.0, rel=0.10)
    g = np.interp(3650.0, coast.from_deorbit(tr.time), tr.load_factor)
    assert g == pytest.approx(1.1, rel=0.05)
    assert coast.from_deorbit(tr.time[-1]) > 4450.0
    # the g limit takes over as the temperature limit lets go: within 5 % of 1.1 g within a minute of the
    # held phase's end (003 §7(d): "roughly coincides")
    near = coast.from_deorbit(tr.time[np.nonzero(tr.load_factor > 0.95 * 1.1)[0][0]])
    assert abs(near - held[-1]) < 60.0
    # the lower-surface transition 550 s after the end of the temperature-limiting phase (003: 3650 s to
    # 4200 s), a few hundred seconds before the Mach 4 boundary of the aerodynamic model (003: its g
    # excess at a regime boundary at 4450 s)
    th = case.thermal
    i = _turbulent_from(tr, th.lower_surface_x_m, th.transition_reynolds, edge=th.transition_edge)
    turbulent = coast.from_deorbit(tr.time[i])
    assert turbulent - held[-1] == pytest.approx(550.0, rel=0.15)
    mach4 = coast.from_deorbit(tr.time[np.nonzero(tr.mach < 4.0)[0][0]])
    assert 100.0 < mach4 - turbulent < 400.0
