"""Mass model of seed 001's hypersonic experimental vehicle (family ``hypersonic_xv``): HASA structure
relations (NASA CR-182226, :mod:`reentry.mass.hasa`) with 001 §II.B's modifications — subsystems at 10 %
of gross, the PCTJ engine mass given (001's "simplified design calculation" is not published), the gross
mass closed by fixed point (001 closes it as an optimizer equality; :func:`reentry.mass.gross_residual`).

How 001's geometry enters (read from 001 Tables 3–4; see the validation test for the numbers):
- fuselage: HASA body relation on the fuselage's wetted area (mesh tags ``fuselage_*`` and ``base``),
  L = l_f, D_be = √(4 w_f h_f / π);
- wing: HASA wing relation on the exposed planform of the family's trapezoid (area, aspect ratio of the
  exposed span, taper, mid-chord sweep, t/c);
- vertical tails: HASA's per-tail relation, each tail 6.5 % of the wing's theoretical (centre-line) area —
  001's "13 % of the main wing" read against HASA's reference-area convention; the exposed-area reading
  gives half of 001's tail masses;
- tank: mass per propellant volume, 23.6 kg/m³ of LH2 (001's four vehicles all have tank = propellant/3
  at 70.8 kg/m³); TPS: HASA's area S_b/2 + S_w times a unit mass (001's rows are this area times
  7.8–7.95 kg/m²; the HASA reprint default 1.5 lb/ft² = 7.32 kg/m² is used unless given).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry.errors import InputError
from reentry.geometry.families import get_family
from reentry.geometry.vehicle import Vehicle
from reentry.mass import hasa
from reentry.mass.breakdown import MassItem
from reentry.mass.model import Component, MassModel, at_cg_of, check_inputs, shell_placement
from reentry.mass.properties import point_mass, solid_box

_HASA = "HASA, Harloff & Berkowitz, NASA CR-182226 (1988)"

#: Liquid hydrogen at its normal boiling point, 70.8 kg/m³ (NIST webbook, para-H2 saturated liquid).
LH2_DENSITY = 70.8
#: Tank mass per propellant volume implied by 001 Tables 3–4 (tank / propellant = 0.333 at LH2 density).
TANK_UNIT_MASS_001 = LH2_DENSITY / 3.0


@dataclass(frozen=True)
class HypersonicInputs:
    """Inputs of the 001 model (SI).

    propellant_mass : loaded LH2 [kg] (001: from the trajectory); engine_mass : all PCTJ engines [kg]
    max_thrust : total maximum air-breathing thrust [N] (001 design variable, for the thrust structure)
    ultimate_load_factor : N [-] (001's maximum normal load factor is a design variable it does not report;
    5.0 is the HASASimp reprint's default; 001's two-engine wing rows imply 4.3–5.6)
    max_dynamic_pressure : 50 kPa (001 trajectory constraint)
    subsystem_fraction : 0.10 of gross (001 §II.B); structure_factor : HASA technology factor [-]
    propellant_density, tank_unit_mass [kg/m³]; tps_unit_mass [kg/m²]; payload_mass [kg]
    """

    propellant_mass: float
    engine_mass: float
    max_thrust: float
    ultimate_load_factor: float = 5.0
    max_dynamic_pressure: float = 50e3
    subsystem_fraction: float = 0.10
    structure_factor: float = 1.0
    propellant_density: float = LH2_DENSITY
    tank_unit_mass: float = TANK_UNIT_MASS_001
    tps_unit_mass: float = hasa.HASA_TPS_UNIT_MASS
    payload_mass: float = 0.0

    def __post_init__(self) -> None:
        positive = ("ultimate_load_factor", "max_dynamic_pressure", "structure_factor", "propellant_density")
        given = ("propellant_mass", "engine_mass", "max_thrust", "payload_mass")
        check_inputs(self, positive, (*given, "tank_unit_mass", "tps_unit_mass"))
        if not 0.0 <= self.subsystem_fraction < 0.5:
            raise InputError("subsystem_fraction", f"must be in [0, 0.5), got {self.subsystem_fraction}")


@dataclass(frozen=True)
class WingPlanform:
    """Exposed trapezoidal wing (both panels): area [m²], exposed span [m], aspect ratio, taper,
    mid-chord sweep [rad], and the theoretical area extended to the centre line [m²]."""

    area: float
    span: float
    aspect_ratio: float
    taper: float
    mid_chord_sweep: float
    theoretical_area: float


def wing_planform(p) -> WingPlanform:
    """The ``hypersonic_xv`` family's wing (root chord c_w at the fuselage side, leading-edge sweep Λ,
    semispan and taper parameters) as the HASA wing relation needs it."""
    cr = p.wing_root_chord_m
    ct = p.wing_taper * cr
    b = p.wing_semispan_ratio * cr
    tan_le = math.tan(math.radians(p.wing_sweep_deg))
    area = b * (cr + ct)
    span = 2.0 * b
    mid = math.atan(tan_le + (ct - cr) / (2.0 * b))
    half_body = 0.5 * p.fuselage_width_m
    c0 = cr + half_body * (cr - ct) / b  # leading and trailing edges extended to the centre line
    return WingPlanform(area, span, span * span / area, p.wing_taper, mid, area + half_body * (cr + c0))


def _geometry(vehicle: Vehicle):
    if vehicle.mesh is None:
        raise InputError(
            "vehicle", f"mass model hypersonic_xv needs the family mesh; {vehicle.name!r} has none"
        )
    return get_family("hypersonic_xv").parse(vehicle.parameters), vehicle.mesh


def _structure(p, mesh, x: HypersonicInputs, gross: float) -> list[Component]:
    wing = wing_planform(p)
    s_body = mesh.area_of("fuselage_lower", "fuselage_upper", "base")
    d_be = math.sqrt(4.0 * p.fuselage_width_m * p.fuselage_height_m / math.pi)
    empty = max(gross - x.propellant_mass, 1e-6)
    m_body = hasa.body_mass(
        p.fuselage_length_m, d_be, s_body, x.ultimate_load_factor, x.max_dynamic_pressure, x.structure_factor
    )
    m_wing = hasa.wing_mass(
        empty, x.ultimate_load_factor, wing.area, wing.aspect_ratio, wing.taper, p.thickness_ratio,
        wing.mid_chord_sweep, x.structure_factor,
    )  # fmt: skip
    m_tail = 2.0 * hasa.vertical_tail_mass(0.5 * p.tail_area_ratio * wing.theoretical_area)
    wings = ("wing_right", "wing_left", "elevon_right", "elevon_left")
    return [
        Component(
            MassItem(
                "fuselage", m_body, "structure", f"{_HASA}: body W = 0.341 [(L N/D)^0.15 q^0.16 S^1.05]"
            ),
            shell_placement("fuselage", m_body, mesh, ("fuselage_lower", "fuselage_upper", "base")),
        ),
        Component(
            MassItem("wing", m_wing, "structure", f"{_HASA}: wing, exposed planform"),
            shell_placement("wing", m_wing, mesh, wings),
        ),
        Component(
            MassItem("vertical tail", m_tail, "structure", f"{_HASA}: W = 5.0 S^1.09 per tail"),
            shell_placement("vertical tail", m_tail, mesh, ("tail_right", "tail_left")),
        ),
    ]


def _propulsion(p, mesh, x: HypersonicInputs) -> list[Component]:
    lf = p.fuselage_length_m
    if p.engine_count and "engine" in mesh.tag_names:
        c = mesh.centroids[mesh.tag_mask("engine", "engine_inlet", "engine_exit")]
        lo, hi = c.min(axis=0), c.max(axis=0)
        center, sides = 0.5 * (lo + hi), np.maximum(hi - lo, 0.0)
    else:
        center, sides = np.array([p.engine_station * lf + 0.5 * p.engine_length_m, 0.0, 0.0]), np.zeros(3)
    m_ts = hasa.thrust_structure_mass(airbreathing_thrust=x.max_thrust)
    m_tank = hasa.tank_mass(x.propellant_mass / x.propellant_density, x.tank_unit_mass)
    tank_at = shell_placement("tank", 1.0, mesh, ("fuselage_lower", "fuselage_upper")).position
    return [
        Component(
            MassItem(
                "PCTJ engines", x.engine_mass, "propulsion", "given (001: simplified design calculation)"
            ),
            solid_box("PCTJ engines", x.engine_mass, center, sides),
        ),
        Component(
            MassItem("thrust structure", m_ts, "structure", f"{_HASA}: W = 0.00625 T + 69 (air-breathing)"),
            point_mass("thrust structure", m_ts, center),
        ),
        Component(
            MassItem(
                "tank", m_tank, "structure", "rho_tank V_prop (HASA form; rho_tank from 001 Tables 3-4)"
            ),
            point_mass("tank", m_tank, tank_at),
        ),
        Component(
            MassItem("propellant", x.propellant_mass, "propellant", "given (001: trajectory)"),
            point_mass("propellant", x.propellant_mass, tank_at),
        ),
    ]


def _tps(p, mesh, x: HypersonicInputs, tps_items: tuple[MassItem, ...]) -> list[Component]:
    if tps_items:
        return [Component(i, shell_placement(i.name, i.mass, mesh)) for i in tps_items]
    wing = wing_planform(p)
    s_body = mesh.area_of("fuselage_lower", "fuselage_upper", "base")
    m = x.tps_unit_mass * hasa.tps_area(s_body, wing.area)
    tags = ("fuselage_lower", "wing_right", "wing_left", "elevon_right", "elevon_left")
    return [
        Component(
            MassItem("thermal protection system", m, "tps", f"{_HASA}: W_ins (S_b/2 + S_w)"),
            shell_placement("thermal protection system", m, mesh, tags),
        )
    ]


def hypersonic_components(
    vehicle: Vehicle, x: HypersonicInputs, gross: float, tps_items: tuple[MassItem, ...]
) -> tuple[Component, ...]:
    """001's component rows at gross mass ``gross`` [kg] (see the module docstring for each relation)."""
    p, mesh = _geometry(vehicle)
    rows = _structure(p, mesh, x, gross) + _propulsion(p, mesh, x) + _tps(p, mesh, x, tps_items)
    lf = p.fuselage_length_m
    m_gear = hasa.landing_gear_mass(gross)
    rows.append(
        Component(
            MassItem("landing gear", m_gear, "structure", f"{_HASA}: W = 0.00916 W_g^1.124"),
            point_mass("landing gear", m_gear, [0.6 * lf, 0.0, -0.5 * p.fuselage_height_m]),
        )
    )
    if x.payload_mass > 0.0:
        rows.append(Component(MassItem("payload", x.payload_mass, "payload", "given"),
                              point_mass("payload", x.payload_mass, [0.5 * lf, 0.0, 0.0])))  # fmt: skip
    rows.append(
        at_cg_of("subsystems", x.subsystem_fraction * gross, "subsystems", "001 §II.B: 10 % of gross", rows)
    )
    return tuple(rows)


HYPERSONIC_XV_MASS = MassModel(
    "hypersonic_xv",
    HypersonicInputs,
    hypersonic_components,
    True,
    "HASA (NASA CR-182226) with 001 §II.B's modifications: subsystems 10 % of gross, PCTJ mass given",
)
