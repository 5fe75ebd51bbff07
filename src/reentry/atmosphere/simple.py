"""Exponential and tabulated atmospheres, interchangeable with US76 wherever an atmosphere is taken."""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from reentry import constants as c
from reentry.atmosphere.base import AtmosphereState, FloatArray, checked_altitude, state_from_thermo
from reentry.errors import InputError


@dataclass(frozen=True)
class ExponentialAtmosphere:
    """Isothermal exponential atmosphere rho = rho0 exp(-z / H).

    The temperature is the isothermal one consistent with the scale height, T = H g0 M / R*, unless
    given; pressure follows from the ideal-gas law. Defaults: rho0 = 1.225 kg/m^3, H = 7200 m.
    """

    density_sea_level: float = 1.225
    scale_height: float = 7200.0
    temperature: float | None = None
    molar_mass: float = c.US76_MOLAR_MASS_SEA_LEVEL
    altitude_range: tuple[float, float] = (-5000.0, 1_000_000.0)

    name = "exponential"

    def __post_init__(self) -> None:
        for key in ("density_sea_level", "scale_height", "molar_mass"):
            v = getattr(self, key)
            if not (np.isfinite(v) and v > 0.0):
                raise InputError("", f"exponential atmosphere: {key} must be a positive number, got {v}")
        if self.temperature is not None and not (np.isfinite(self.temperature) and self.temperature > 0):
            raise InputError(
                "", f"exponential atmosphere: temperature must be positive, got {self.temperature}"
            )

    @property
    def isothermal_temperature(self) -> float:
        """Temperature [K] used for p, a, mu."""
        if self.temperature is not None:
            return self.temperature
        return self.scale_height * c.G0 * self.molar_mass / c.US76_GAS_CONSTANT

    def __call__(self, altitude: ArrayLike, *, clamp: bool = False) -> AtmosphereState:
        z = checked_altitude(altitude, self.altitude_range, "the exponential atmosphere", clamp)
        rho = self.density_sea_level * np.exp(-z / self.scale_height)
        t = np.full_like(z, self.isothermal_temperature)
        p = rho * c.US76_GAS_CONSTANT * t / self.molar_mass
        return state_from_thermo(z, t, p, np.full_like(z, self.molar_mass), density=rho)


@dataclass(frozen=True)
class TabulatedAtmosphere:
    """An atmosphere given as a table against geometric altitude.

    Temperature and molar mass are interpolated linearly, pressure and density linearly in their
    logarithm (exact for an isothermal layer). Outside the table's altitudes it refuses, unless the
    caller asks to clamp.
    """

    altitude: FloatArray
    temperature: FloatArray
    pressure: FloatArray
    density: FloatArray
    molar_mass: FloatArray
    source: str = "table"
    _log_p: FloatArray = field(init=False, repr=False)
    _log_rho: FloatArray = field(init=False, repr=False)

    name = "table"

    def __post_init__(self) -> None:
        arrays = {}
        for key in ("altitude", "temperature", "pressure", "density", "molar_mass"):
            a = np.asarray(getattr(self, key), dtype=float)
            if a.ndim != 1:
                raise InputError("", f"{self.source}: column {key} must be one-dimensional")
            if not np.all(np.isfinite(a)):
                raise InputError("", f"{self.source}: column {key} contains NaN or inf")
            arrays[key] = a
        n = arrays["altitude"].size
        if n < 2:
            raise InputError("", f"{self.source}: a tabulated atmosphere needs at least 2 rows, got {n}")
        if any(a.size != n for a in arrays.values()):
            raise InputError("", f"{self.source}: all columns must have the same length")
        if np.any(np.diff(arrays["altitude"]) <= 0.0):
            raise InputError("", f"{self.source}: altitude_m must be strictly increasing")
        for key in ("temperature", "pressure", "density", "molar_mass"):
            if np.any(arrays[key] <= 0.0):
                raise InputError("", f"{self.source}: column {key} must be positive")
        for key, a in arrays.items():
            object.__setattr__(self, key, a)
        object.__setattr__(self, "_log_p", np.log(arrays["pressure"]))
        object.__setattr__(self, "_log_rho", np.log(arrays["density"]))

    @property
    def altitude_range(self) -> tuple[float, float]:
        return (float(self.altitude[0]), float(self.altitude[-1]))

    def __call__(self, altitude: ArrayLike, *, clamp: bool = False) -> AtmosphereState:
        z = checked_altitude(altitude, self.altitude_range, f"the tabulated atmosphere {self.source}", clamp)
        t = np.interp(z, self.altitude, self.temperature)
        m = np.interp(z, self.altitude, self.molar_mass)
        p = np.exp(np.interp(z, self.altitude, self._log_p))
        rho = np.exp(np.interp(z, self.altitude, self._log_rho))
        return state_from_thermo(z, t, p, m, density=rho)

    @classmethod
    def from_state(cls, state: AtmosphereState, source: str = "table") -> TabulatedAtmosphere:
        """Tabulate another atmosphere's state (e.g. US76 sampled at chosen altitudes)."""
        return cls(state.altitude, state.temperature, state.pressure, state.density, state.molar_mass, source)

    @classmethod
    def from_csv(cls, path: str | Path) -> TabulatedAtmosphere:
        """Read a CSV with a header row.

        Required columns: ``altitude_m``, ``temperature_K`` and at least one of ``pressure_Pa`` and
        ``density_kg_m3``; optional ``molar_mass_kg_mol`` (default: US76 sea-level air). The missing one of
        pressure/density follows from the ideal-gas law. Lines starting with ``#`` are comments.
        """
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as exc:
            raise InputError("", f"{path}: cannot read atmosphere table ({exc.strerror})") from None
        rows = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
        if not rows:
            raise InputError("", f"{path}: atmosphere table is empty")
        reader = csv.reader(rows)
        header = [h.strip() for h in next(reader)]
        known = {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3", "molar_mass_kg_mol"}
        unknown = [h for h in header if h not in known]
        if unknown:
            raise InputError("", f"{path}: unknown column {unknown[0]!r}; expected some of {sorted(known)}")
        for req in ("altitude_m", "temperature_K"):
            if req not in header:
                raise InputError("", f"{path}: missing column {req!r}")
        if "pressure_Pa" not in header and "density_kg_m3" not in header:
            raise InputError("", f"{path}: needs a pressure_Pa or a density_kg_m3 column")
        cols: dict[str, list[float]] = {h: [] for h in header}
        for lineno, row in enumerate(reader, start=2):
            if len(row) != len(header):
                raise InputError(
                    "", f"{path}: data row {lineno} has {len(row)} fields, expected {len(header)}"
                )
            for h, v in zip(header, row, strict=True):
                try:
                    cols[h].append(float(v))
                except ValueError:
                    msg = f"{path}: data row {lineno}, column {h}: {v.strip()!r} is not a number"
                    raise InputError("", msg) from None
        arr = {h: np.array(v) for h, v in cols.items()}
        m = arr.get("molar_mass_kg_mol", np.full_like(arr["altitude_m"], c.US76_MOLAR_MASS_SEA_LEVEL))
        t = arr["temperature_K"]
        if "pressure_Pa" in arr and "density_kg_m3" in arr:
            p, rho = arr["pressure_Pa"], arr["density_kg_m3"]
        elif "pressure_Pa" in arr:
            p = arr["pressure_Pa"]
            rho = p * m / (c.US76_GAS_CONSTANT * t)
        else:
            rho = arr["density_kg_m3"]
            p = rho * c.US76_GAS_CONSTANT * t / m
        return cls(arr["altitude_m"], t, p, rho, m, source=str(path))
