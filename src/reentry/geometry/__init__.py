"""Panel meshes, mesh files, primitives and the parametric vehicle families."""

from reentry.geometry.families import (
    FAMILIES,
    FAMILY_NAMES,
    GeometryQuantities,
    ReferenceOverride,
    build_family,
    get_family,
    vehicle_geometry,
    vehicle_mesh,
)
from reentry.geometry.io import read_mesh, read_vtu_fields, write_mesh
from reentry.geometry.mesh import Mesh, MeshError, Reference, merge, rotation_matrix

__all__ = [
    "FAMILIES",
    "FAMILY_NAMES",
    "GeometryQuantities",
    "Mesh",
    "MeshError",
    "Reference",
    "ReferenceOverride",
    "build_family",
    "get_family",
    "merge",
    "read_mesh",
    "read_vtu_fields",
    "rotation_matrix",
    "vehicle_geometry",
    "vehicle_mesh",
    "write_mesh",
]
