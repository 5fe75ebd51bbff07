"""Mass properties from component placement: centre of gravity and inertia tensor.

Each component is a point mass or a simple homogeneous solid (box, cylinder, thin rectangular plate) at a
position in the vehicle frame (x aft from the nose, y starboard, z up; metres). The vehicle's inertia tensor
about its centre of gravity is the sum of each solid's own tensor about its centroid and the parallel-axis
term m (|r|² E − r rᵀ), r the solid's offset from the vehicle's centre of gravity.

Closed forms (homogeneous solids about their centroid): box of sides a, b, c: I_xx = m (b² + c²)/12 and
cyclically; solid cylinder of radius R, length h along its axis: I_axis = m R²/2, I_transverse =
m (3R² + h²)/12; thin plate of sides a, b in its plane: the box with c = 0. (Any dynamics text, e.g.
Meriam & Kraige, *Engineering Mechanics: Dynamics*, Appendix B.)
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.errors import InputError

_AXES = {"x": 0, "y": 1, "z": 2}


def _vector(name: str, value: ArrayLike) -> NDArray[np.float64]:
    v = np.asarray(value, dtype=float)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InputError(name, f"expected three finite coordinates [m], got {value!r}")
    return v


def _positive(name: str, value: float) -> float:
    if not (math.isfinite(value) and value >= 0.0):
        raise InputError(name, f"must be a finite non-negative length [m], got {value}")
    return float(value)


@dataclass(frozen=True)
class Placement:
    """Where a component sits: ``name`` (the :class:`MassItem` it places), its mass [kg], centroid
    ``position`` [m], shape (3,), and its own inertia tensor about that centroid [kg m²], shape (3, 3)."""

    name: str
    mass: float
    position: NDArray[np.float64]
    inertia: NDArray[np.float64]

    def __post_init__(self) -> None:
        if not (math.isfinite(self.mass) and self.mass >= 0.0):
            raise InputError(self.name, f"placed mass must be finite and non-negative, got {self.mass}")
        object.__setattr__(self, "position", _vector(f"{self.name}.position", self.position))
        inertia = np.asarray(self.inertia, dtype=float)
        if inertia.shape != (3, 3) or not np.all(np.isfinite(inertia)):
            raise InputError(f"{self.name}.inertia", "expected a finite 3 x 3 tensor [kg m²]")
        object.__setattr__(self, "inertia", inertia)


def point_mass(name: str, mass: float, position: ArrayLike) -> Placement:
    """A point mass [kg] at ``position`` [m]."""
    return Placement(name, mass, _vector(name, position), np.zeros((3, 3)))


def solid_box(name: str, mass: float, center: ArrayLike, sides: ArrayLike) -> Placement:
    """A homogeneous box of ``sides`` (a, b, c) [m] along x, y, z centred at ``center`` [m]."""
    a, b, c = (_positive(f"{name}.sides", s) for s in np.asarray(sides, dtype=float).reshape(3))
    inertia = mass / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    return Placement(name, mass, _vector(name, center), inertia)


def thin_plate(name: str, mass: float, center: ArrayLike, sides: ArrayLike, normal: str = "z") -> Placement:
    """A thin homogeneous rectangular plate [m] normal to axis ``normal`` ("x", "y" or "z"): the box with
    zero thickness along that axis; ``sides`` gives the two in-plane sides in axis order."""
    if normal not in _AXES:
        raise InputError("normal", f"expected 'x', 'y' or 'z', got {normal!r}")
    s = list(np.asarray(sides, dtype=float).reshape(2))
    s.insert(_AXES[normal], 0.0)
    return solid_box(name, mass, center, s)


def solid_cylinder(
    name: str, mass: float, center: ArrayLike, radius: float, length: float, axis: str = "x"
) -> Placement:
    """A homogeneous solid cylinder of ``radius`` and ``length`` [m] along ``axis`` centred at ``center``."""
    if axis not in _AXES:
        raise InputError("axis", f"expected 'x', 'y' or 'z', got {axis!r}")
    r, h = _positive(f"{name}.radius", radius), _positive(f"{name}.length", length)
    transverse = mass * (3.0 * r * r + h * h) / 12.0
    diag = np.full(3, transverse)
    diag[_AXES[axis]] = 0.5 * mass * r * r
    return Placement(name, mass, _vector(name, center), np.diag(diag))


@dataclass(frozen=True)
class MassProperties:
    """Total mass [kg], centre of gravity [m] shape (3,), inertia tensor about it [kg m²] shape (3, 3)."""

    mass: float
    cg: NDArray[np.float64]
    inertia: NDArray[np.float64]

    @property
    def principal_moments(self) -> NDArray[np.float64]:
        """Principal moments of inertia [kg m²], ascending."""
        return np.linalg.eigvalsh(self.inertia)


def mass_properties(placements: Iterable[Placement]) -> MassProperties:
    """Centre of gravity and inertia tensor about it of the placed components (parallel-axis sum)."""
    placed = tuple(placements)
    m = np.array([p.mass for p in placed], dtype=float)
    total = float(m.sum()) if placed else 0.0
    if total <= 0.0:
        raise InputError("placements", "no placed mass: the centre of gravity is undefined")
    r = np.array([p.position for p in placed])
    cg = (m[:, None] * r).sum(axis=0) / total
    d = r - cg
    own = np.sum([p.inertia for p in placed], axis=0)
    # parallel-axis term Σ m (|d|² E − d dᵀ)
    shift = np.einsum("i,i", m, np.einsum("ij,ij->i", d, d)) * np.eye(3) - np.einsum("i,ij,ik->jk", m, d, d)
    return MassProperties(total, cg, own + shift)
