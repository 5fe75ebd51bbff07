"""Mass model of seed 004's two-stage launcher (family ``launcher``): the predetermined vehicle mass plus
the control subsystem — stabilizer fins (004 eq. 3) and vernier motors (004 eq. 4) — as 004 eq. 2 sums
them (Roshanian, Ebrahimi et al., Proc. IMechE G 228(4), 2014).

004 eq. 3, m = 5 S^1.05 with S the planform area of the four fins, states no units. Read in SI (kg, m²) it
gives 50 kg for Table 5's case 2 against the 331.8 kg listed; read in US units (lb, ft²) it gives 277 kg.
Table 5's three finned cases imply m = k S^1.05 with k between 28.3 and 33.0 kg/m^2.1 (case 3 and case 4
have equal areas within 0.4 % but masses 10 % apart, so no area-only law fits better than ±5 %); the
model's default is their log-mean, :data:`FIN_COEFFICIENT_TABLE5`. See the validation test for the numbers.

004 eq. 4, the vernier propellant 4 T_c t_b1 / (I_sp g0), does not give I_sp; the two thrust levels of
Table 5 (21,500 N → 2,085.4 kg and 20,125 N → 1,957.12 kg, propellant and nozzles) fix the slope,
I_sp = 278.9 s with t_b1 = 63.8 s (Table 1), and 19.89 kg of hardware per motor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from reentry.constants import G0
from reentry.errors import InputError
from reentry.geometry.families import get_family
from reentry.geometry.vehicle import Vehicle
from reentry.mass import hasa
from reentry.mass.breakdown import MassItem
from reentry.mass.model import Component, MassModel, check_inputs, shell_placement
from reentry.mass.properties import point_mass, solid_cylinder

_SRC = "Roshanian et al. 2014 (seed 004)"

#: eq. 3 read literally in SI [kg / m^2.1]
FIN_COEFFICIENT_SI = 5.0
#: eq. 3 read in lb and ft², in SI: 5 lb (ft²)^-1.05 [kg / m^2.1]
FIN_COEFFICIENT_US = 5.0 * hasa.LB / hasa.FT ** (2 * 1.05)
#: log-mean of m / S^1.05 over 004 Table 5's cases 2–4 [kg / m^2.1]
FIN_COEFFICIENT_TABLE5 = 30.78
#: vernier specific impulse implied by Table 5's two thrust levels [s]
VERNIER_ISP_TABLE5 = 278.9
#: vernier hardware (motor and nozzle) per motor implied by Table 5 [kg]
VERNIER_HARDWARE_TABLE5 = 19.89


def fin_planform_area(root_chord: float, span: float, sweep: float) -> float:
    """Planform area [m²] of one fin: trapezoid of root chord C_r [m], wetted semi-span [m], leading-edge
    sweep [rad], unswept trailing edge (tip chord C_r − span tan Λ; 004 Fig. 2, Table 4)."""
    tip = root_chord - span * math.tan(sweep)
    if not (root_chord > 0.0 and span >= 0.0 and tip >= 0.0):
        raise InputError("fin_span_m", f"fin of root chord {root_chord} m, span {span} m has no planform")
    return 0.5 * span * (root_chord + tip)


def stabilizer_mass(total_area: float, coefficient: float = FIN_COEFFICIENT_TABLE5) -> float:
    """Stabilizer-fin set [kg], 004 eq. 3: m = k S^1.05, S the planform area of all fins [m²]."""
    if not (math.isfinite(total_area) and total_area >= 0.0):
        raise InputError("total_area", f"must be a finite non-negative area [m²], got {total_area}")
    return coefficient * total_area**1.05


def vernier_mass(
    thrust: float,
    burn_time: float,
    count: int = 4,
    isp: float = VERNIER_ISP_TABLE5,
    hardware_per_motor: float = VERNIER_HARDWARE_TABLE5,
) -> float:
    """Vernier motors with their propellant [kg], 004 eq. 4: n T_c t_b1 / (I_sp g0) + n m_hw; thrust T_c
    of one motor [N], first-stage burn time t_b1 [s], I_sp [s]."""
    if not (thrust >= 0.0 and burn_time >= 0.0 and isp > 0.0 and count >= 0):
        raise InputError(
            "vernier_thrust", f"bad vernier inputs: T {thrust} N, t_b {burn_time} s, Isp {isp} s"
        )
    return count * (thrust * burn_time / (isp * G0) + hardware_per_motor)


@dataclass(frozen=True)
class LauncherInputs:
    """base_mass : 004's predetermined vehicle without control subsystem [kg] (Table 5: 50,754)
    vernier_thrust : T_c,1 per motor [N] (Table 5 cases 1–3: 21,500); burn_time : t_b1 [s] (Table 1: 63.8)
    vernier_count, vernier_isp [s], vernier_hardware [kg per motor]; fin_coefficient [kg / m^2.1]"""

    base_mass: float = 50_754.0
    vernier_thrust: float = 21_500.0
    burn_time: float = 63.8
    vernier_count: int = 4
    vernier_isp: float = VERNIER_ISP_TABLE5
    vernier_hardware: float = VERNIER_HARDWARE_TABLE5
    fin_coefficient: float = FIN_COEFFICIENT_TABLE5

    def __post_init__(self) -> None:
        check_inputs(
            self,
            positive=("vernier_isp", "fin_coefficient"),
            non_negative=("base_mass", "vernier_thrust", "burn_time", "vernier_count", "vernier_hardware"),
        )


def launcher_components(
    vehicle: Vehicle, x: LauncherInputs, gross: float, tps_items: tuple[MassItem, ...]
) -> tuple[Component, ...]:
    """004 eq. 2's rows: the predetermined vehicle, the fin set (eq. 3) and the verniers (eq. 4)."""
    p = get_family("launcher").parse(vehicle.parameters)
    length = p.nose_length_m + p.upper_stage_length_m + p.interstage_length_m + p.first_stage_length_m
    r1 = 0.5 * p.first_stage_diameter_m
    s = p.fin_count * fin_planform_area(p.fin_root_chord_m, p.fin_span_m, math.radians(p.fin_sweep_deg))
    m_fin = stabilizer_mass(s, x.fin_coefficient)
    m_v = vernier_mass(x.vernier_thrust, x.burn_time, x.vernier_count, x.vernier_isp, x.vernier_hardware)
    rows = [
        Component(
            MassItem("base vehicle", x.base_mass, "vehicle", f"{_SRC} Table 5 (predetermined test case)"),
            solid_cylinder("base vehicle", x.base_mass, [0.5 * length, 0.0, 0.0], r1, length, "x"),
        ),
        Component(
            MassItem("vernier motors", m_v, "control", f"{_SRC} eq. 4, Isp and hardware from Table 5"),
            point_mass("vernier motors", m_v, [length, 0.0, 0.0]),
        ),
    ]
    if p.fin_count and vehicle.mesh is not None and m_fin > 0.0:
        fins = tuple(f"fin_{k + 1}" for k in range(p.fin_count))
        place = shell_placement("stabilizer fins", m_fin, vehicle.mesh, fins)
    else:
        place = point_mass("stabilizer fins", m_fin, [length - 0.5 * p.fin_root_chord_m, 0.0, 0.0])
    rows.insert(
        1, Component(MassItem("stabilizer fins", m_fin, "control", f"{_SRC} eq. 3, k from Table 5"), place)
    )
    rows += [Component(i) for i in tps_items]
    return tuple(rows)


LAUNCHER_MASS = MassModel(
    "launcher",
    LauncherInputs,
    launcher_components,
    False,
    "004: predetermined vehicle + fins (eq. 3) + verniers (eq. 4)",
)
