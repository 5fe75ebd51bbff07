"""Materials library (``data/materials.toml``, each entry with its source): properties as functions of
temperature (constant or tabulated, linear between table points and held beyond them)."""

from __future__ import annotations

import functools
import tomllib
from dataclasses import dataclass
from importlib import resources

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.errors import ParameterError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Material:
    """name, density [kg/m^3], emissivity, maximum use temperature [K], source; conductivity [W/(m K)] and
    specific heat [J/(kg K)] as constants or (temperature table [K], values)."""

    name: str
    density: float
    emissivity: float
    max_temperature: float
    source: str
    conductivity_table: tuple[tuple[float, ...], tuple[float, ...]]
    specific_heat_table: tuple[tuple[float, ...], tuple[float, ...]]

    def conductivity(self, temperature: ArrayLike) -> FloatArray:
        t, v = self.conductivity_table
        return np.interp(temperature, t, v)

    def specific_heat(self, temperature: ArrayLike) -> FloatArray:
        t, v = self.specific_heat_table
        return np.interp(temperature, t, v)

    @property
    def constant(self) -> bool:
        return len(self.conductivity_table[0]) == 1 and len(self.specific_heat_table[0]) == 1

    @classmethod
    def constant_properties(
        cls,
        name: str,
        density: float,
        specific_heat: float,
        conductivity: float,
        emissivity: float = 0.85,
        max_temperature: float = np.inf,
    ) -> Material:
        for key, v in (
            ("density", density),
            ("specific_heat", specific_heat),
            ("conductivity", conductivity),
        ):
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"material {name}: {key} must be positive, got {v}")
        return cls(
            name,
            density,
            emissivity,
            max_temperature,
            "user",
            ((0.0,), (conductivity,)),
            ((0.0,), (specific_heat,)),
        )


@functools.cache
def _library() -> dict[str, Material]:
    with resources.files("reentry.thermal").joinpath("data/materials.toml").open("rb") as fh:
        raw = tomllib.load(fh)
    out = {}
    for name, d in raw.items():
        if "table_K" in d:
            t = tuple(d["table_K"])
            k = (t, tuple(d["conductivity_table"]))
            c = (t, tuple(d["specific_heat_table"]))
        else:
            k = ((0.0,), (d["conductivity"],))
            c = ((0.0,), (d["specific_heat"],))
        out[name] = Material(name, d["density"], d["emissivity"], d["max_temperature"], d["source"], k, c)
    return out


def material(name: str) -> Material:
    """A material of the library by name (RCC, carbon_carbon, HRSI, LI900, aluminium_2024, ...)."""
    lib = _library()
    if name not in lib:
        raise ParameterError("material", f"unknown material {name!r}; the library has {', '.join(lib)}")
    return lib[name]


def material_names() -> list[str]:
    return list(_library())
