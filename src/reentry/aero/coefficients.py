"""Flight conditions and aerodynamic coefficients.

Axes. Geometry frame: x aft from the nose, y starboard, z up. Body axes (the aerodynamicist's): x_b
forward, y_b starboard, z_b down, so x_b = −x, y_b = y, z_b = −z. Body coefficients: C_A (axial, positive
aft), C_Y (side, positive starboard), C_N (normal, positive up), C_l, C_m, C_n (roll, pitch, yaw about
x_b, y_b, z_b; C_m positive nose-up). Wind axes: C_D along the freestream, C_L = C_N cos α − C_A sin α,
C_S = C_A cos α sin β + C_Y cos β + C_N sin α sin β. Angle of attack α: nose up; sideslip β: wind
from starboard. The freestream flows along d = (cos α cos β, −sin β, sin α cos β) in the geometry frame.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.errors import InputError

if TYPE_CHECKING:
    from reentry.geometry.mesh import Reference

FloatArray = NDArray[np.float64]
BODY_KEYS = ("CA", "CY", "CN", "Cl", "Cm", "Cn")


def body_axes(sums: ArrayLike, reference: Reference) -> FloatArray:
    """Body-axis coefficients (..., 6) — C_A, C_Y, C_N, C_l, C_m, C_n — from force and moment sums over
    the freestream dynamic pressure in the geometry frame (..., 6) [m², m³] (x aft, y right, z up to x
    forward, y right, z down)."""
    s = np.asarray(sums, float)
    f = s[..., :3] / reference.area
    mom = s[..., 3:] / reference.area
    span = reference.span_or_length
    return np.stack(
        [
            f[..., 0],
            f[..., 1],
            f[..., 2],
            -mom[..., 0] / span,
            mom[..., 1] / reference.length,
            -mom[..., 2] / span,
        ],
        axis=-1,
    )


@dataclass(frozen=True)
class FlightConditions:
    """A batch of flight conditions, 1-D arrays of equal length n.

    mach; alpha, beta [rad]; altitude [m] (NaN where not given: needed only for skin friction).
    """

    mach: FloatArray
    alpha: FloatArray
    beta: FloatArray
    altitude: FloatArray

    def __post_init__(self) -> None:
        arrays = np.broadcast_arrays(
            *(np.asarray(getattr(self, f.name), dtype=float).reshape(-1) for f in fields(self))
        )
        names = [f.name for f in fields(self)]
        for name, a in zip(names, arrays, strict=True):
            if name != "altitude" and not np.all(np.isfinite(a)):
                raise InputError("", f"flight condition {name} contains NaN or inf")
            object.__setattr__(self, name, np.array(a, dtype=float))
        if np.any(self.mach <= 0.0):
            raise InputError("", f"Mach number must be positive, got {float(self.mach.min())}")

    @classmethod
    def grid(
        cls, mach: ArrayLike, alpha: ArrayLike, beta: ArrayLike = 0.0, altitude: ArrayLike = np.nan
    ) -> FlightConditions:
        """The Cartesian product of the given values, flattened (Mach varies slowest)."""
        m, a, b, h = np.meshgrid(
            *(np.atleast_1d(np.asarray(v, dtype=float)) for v in (mach, alpha, beta, altitude)), indexing="ij"
        )
        return cls(m.ravel(), a.ravel(), b.ravel(), h.ravel())

    @property
    def size(self) -> int:
        return int(self.mach.size)

    def flow_directions(self) -> FloatArray:
        """Unit freestream flow directions in the geometry frame, shape (n, 3)."""
        ca, sa, cb, sb = np.cos(self.alpha), np.sin(self.alpha), np.cos(self.beta), np.sin(self.beta)
        return np.stack([ca * cb, -sb, sa * cb], axis=1)


@dataclass(frozen=True)
class AeroCoefficients:
    """Coefficients for a batch of conditions (arrays of length n) about ``moment_point`` [m, geometry
    frame], with the reference area [m²], length [m] (pitch) and span [m] (roll, yaw)."""

    conditions: FlightConditions
    CA: FloatArray
    CY: FloatArray
    CN: FloatArray
    Cl: FloatArray
    Cm: FloatArray
    Cn: FloatArray
    reference_area: float
    reference_length: float
    reference_span: float
    moment_point: tuple[float, float, float]

    @property
    def CL(self) -> FloatArray:
        a = self.conditions.alpha
        return self.CN * np.cos(a) - self.CA * np.sin(a)

    @property
    def CD(self) -> FloatArray:
        a, b = self.conditions.alpha, self.conditions.beta
        return self.CA * np.cos(a) * np.cos(b) - self.CY * np.sin(b) + self.CN * np.sin(a) * np.cos(b)

    @property
    def CS(self) -> FloatArray:
        a, b = self.conditions.alpha, self.conditions.beta
        return self.CA * np.cos(a) * np.sin(b) + self.CY * np.cos(b) + self.CN * np.sin(a) * np.sin(b)

    @property
    def L_over_D(self) -> FloatArray:
        cd = self.CD
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(cd != 0.0, self.CL / cd, np.nan)

    @classmethod
    def from_body(
        cls, conditions: FlightConditions, body: ArrayLike, reference: Reference
    ) -> AeroCoefficients:
        """From body-axis coefficients (n, 6) in the order of ``BODY_KEYS``, about the reference point."""
        b = np.asarray(body, float)
        return cls(
            conditions,
            *(b[:, k] for k in range(6)),
            reference_area=reference.area,
            reference_length=reference.length,
            reference_span=reference.span_or_length,
            moment_point=tuple(float(v) for v in reference.moment_point),
        )

    def about(self, point: ArrayLike) -> AeroCoefficients:
        """The same coefficients with moments about another point [m, geometry frame] (002 eq. 9/13:
        M_new = M_ref + (r_ref − r_new) × F)."""
        p = np.asarray(point, dtype=float).reshape(3)
        d_geo = np.asarray(self.moment_point) - p
        d = np.array([-d_geo[0], d_geo[1], -d_geo[2]])  # to body axes
        fx, fy, fz = -self.CA, self.CY, -self.CN
        mx = d[1] * fz - d[2] * fy
        my = d[2] * fx - d[0] * fz
        mz = d[0] * fy - d[1] * fx
        return AeroCoefficients(
            self.conditions,
            self.CA,
            self.CY,
            self.CN,
            self.Cl + mx / self.reference_span,
            self.Cm + my / self.reference_length,
            self.Cn + mz / self.reference_span,
            self.reference_area,
            self.reference_length,
            self.reference_span,
            (float(p[0]), float(p[1]), float(p[2])),
        )

    def records(self) -> list[dict[str, float]]:
        """One dict per condition with the CLI/JSON keys (angles in degrees)."""
        c = self.conditions
        cols = {
            "mach": c.mach,
            "alpha_deg": np.degrees(c.alpha),
            "beta_deg": np.degrees(c.beta),
            "CL": self.CL,
            "CD": self.CD,
            "CS": self.CS,
            "CA": self.CA,
            "CN": self.CN,
            "CY": self.CY,
            "Cl": self.Cl,
            "Cm": self.Cm,
            "Cn": self.Cn,
            "L_over_D": self.L_over_D,
        }
        return [{k: float(v[i]) for k, v in cols.items()} for i in range(c.size)]
