"""US Standard Atmosphere 1976 against the standard's own tables (NOAA-S/T 76-1562, Part 4).

Reference data: tests/validation/data/us76/ (see its README for which table each column came from).
Tolerances are the issue's: relative 1e-3 below 86 km, 1e-2 from 86 to 1000 km.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from reentry.atmosphere import US76_ATMOSPHERE

DATA = Path(__file__).parent / "data" / "us76"


def _rows(name: str) -> list[dict[str, str]]:
    with (DATA / name).open() as fh:
        return list(csv.DictReader(fh))


TABLE_I = _rows("table_I.csv")
TABLE_II_III = _rows("table_II_III.csv")


def _tol(z_km: float) -> float:
    return 1e-3 if z_km < 86.0 else 1e-2


def test_table_i_covers_enough_altitudes():
    z = [float(r["altitude_km"]) for r in TABLE_I]
    assert len(z) >= 20 and min(z) == 0.0 and max(z) == 1000.0
    assert sum(v > 86 for v in z) >= 10


@pytest.mark.parametrize("row", TABLE_I, ids=lambda r: f"{r['altitude_km']}km")
def test_us76_table_i_temperature_pressure_density(row):
    z_km = float(row["altitude_km"])
    s = US76_ATMOSPHERE(z_km * 1e3)
    tol = _tol(z_km)
    pairs = (("temperature", "temperature_K"), ("pressure", "pressure_Pa"), ("density", "density_kg_m3"))
    for field, key in pairs:
        ref = float(row[key])
        got = float(getattr(s, field))
        assert got == pytest.approx(ref, rel=tol), f"{field} at {z_km} km: {got} vs table {ref}"


_II_FIELDS = {
    "molar_mass_kg_kmol": ("molar_mass", 1e-3),
    "number_density_m3": ("number_density", 1.0),
    "mean_free_path_m": ("mean_free_path", 1.0),
    "speed_of_sound_m_s": ("speed_of_sound", 1.0),
    "viscosity_Pa_s": ("viscosity", 1.0),
}


@pytest.mark.parametrize("row", TABLE_II_III, ids=lambda r: f"{r['altitude_km']}km")
def test_us76_tables_ii_iii_derived_quantities(row):
    z_km = float(row["altitude_km"])
    s = US76_ATMOSPHERE(z_km * 1e3)
    checked = 0
    for key, (field, scale) in _II_FIELDS.items():
        if row[key]:
            ref = float(row[key]) * scale
            assert float(getattr(s, field)) == pytest.approx(ref, rel=_tol(z_km)), key
            checked += 1
    assert checked >= 1


def test_us76_species_boundary_values_table_9():
    """At 86 km the diffusion model starts from Table 9's number densities; H is fixed at 500 km."""
    sp = US76_ATMOSPHERE.species(np.array([86e3, 500e3]))
    assert sp.N2[0] == pytest.approx(1.129794e20, rel=1e-9)
    assert sp.O[0] == pytest.approx(8.6e16, rel=1e-9)
    assert sp.O2[0] == pytest.approx(3.030898e19, rel=1e-9)
    assert sp.Ar[0] == pytest.approx(1.351400e18, rel=1e-9)
    assert sp.He[0] == pytest.approx(7.5817e14, rel=1e-9)
    assert sp.H[1] == pytest.approx(8.0e10, rel=1e-6)


def test_us76_composition_trend():
    """N2 dominates near 100 km, atomic O by 300 km, He then H at the top (the standard's Fig. 2 trend)."""
    sp = US76_ATMOSPHERE.species(np.array([100e3, 300e3, 1000e3]))
    assert sp.N2[0] > sp.O[0]
    assert sp.O[1] > sp.N2[1]
    assert sp.H[2] > sp.O[2]
    assert np.allclose(sp.total[1:], (sp.N2 + sp.O + sp.O2 + sp.Ar + sp.He + sp.H)[1:])
