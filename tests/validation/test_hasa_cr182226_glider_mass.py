"""Seed 000's configuration (B), total mass 12,105 kg, against the HASA lifting-body set of
:mod:`reentry.mass.glider` on the ``glider`` family at (B)'s dimensions (data/reentry_glider_mdo).

000's own relations (its Ref. [8]) are unavailable, so this is a report, not a reproduction. The HASA set
(body, winglets, TPS at HASA's unit mass over the whole wetted area, landing gear, hydraulics, avionics,
electrical; no payload, crew systems or propellant, which 000 does not give) closes at about 2.6 t, about
a fifth of 000's 12,105 kg: 000's vehicle carries some 9.5 t that this set does not model (its TPS is
sized on the trajectory and may be thick, and a crewed or payload-carrying glider carries cabin,
equipment and reaction-control propellant). The test prints the breakdown and the difference and bounds
the HASA total between 15 % and 35 % of 000's, so a change of the model that moves it is seen.
"""

import csv
from pathlib import Path

from reentry.geometry.families import vehicle_geometry
from reentry.geometry.vehicle import vehicle_from_mesh
from reentry.mass import close_vehicle_mass

DATA = Path(__file__).parent / "data" / "reentry_glider_mdo" / "config_b.csv"


def _config_b() -> dict[str, float]:
    lines = [ln for ln in DATA.read_text().splitlines() if not ln.startswith("#")]
    return {r["quantity"]: float(r["value"]) for r in csv.DictReader(lines)}


def test_config_b_mass_difference_reported_and_bounded():
    b = _config_b()
    p = {k: b[k] for k in ("length_m", "height_m", "span_m", "nose_radius_m", "winglet_bent_deg")}
    mesh, q = vehicle_geometry("glider", p)
    closure = close_vehicle_mass(vehicle_from_mesh("000 B", "glider", p, mesh, q), guess=b["total_mass_kg"])
    ref = b["total_mass_kg"]
    m = closure.gross_mass
    print(f"\n000 configuration (B): HASA set {m:.0f} kg vs 000 {ref:.0f} kg ({m / ref - 1.0:+.1%})")
    for row in closure.breakdown.table():
        print(f"  {row['name']:28s} {row['mass_kg']:8.1f}  {row['source']}")
    assert abs(closure.residual) < 1e-9
    assert 0.15 * ref < closure.gross_mass < 0.35 * ref
    assert all(row["source"] for row in closure.breakdown.table())
