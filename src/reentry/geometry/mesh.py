"""The surface panel mesh every aerodynamic, heating and mass computation runs on.

Frame: x from the nose towards the tail, y to starboard (right), z up; right-handed. Lengths in metres.

Panels are flat quadrilaterals or triangles stored uniformly as four vertex indices; a triangle repeats
its last vertex (``a, b, c, c``). With that convention one vectorized formula serves both kinds:
area vector = (p2 - p0) x (p3 - p1) / 2 (exact for a planar quad and for a triangle), centroid = area
weighted centroids of triangles (p0, p1, p2) and (p0, p2, p3). Vertex order is counter-clockwise seen
from outside, so normals point out of the body.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.errors import MeshError

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(frozen=True)
class Reference:
    """Aerodynamic reference quantities of a vehicle.

    area : S_ref [m^2]; length : l_ref [m] (pitching moments); span : b_ref [m] (rolling and yawing
    moments, defaults to l_ref); moment_point : moment reference point [m], shape (3,).
    """

    area: float
    length: float
    moment_point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    span: float | None = None

    def __post_init__(self) -> None:
        for key in ("area", "length"):
            v = getattr(self, key)
            if not (np.isfinite(v) and v > 0.0):
                raise MeshError(f"reference {key} must be a positive number, got {v}")
        if self.span is not None and not (np.isfinite(self.span) and self.span > 0.0):
            raise MeshError(f"reference span must be a positive number, got {self.span}")
        if len(self.moment_point) != 3 or not all(np.isfinite(self.moment_point)):
            raise MeshError(f"moment reference point must be 3 finite numbers, got {self.moment_point}")
        object.__setattr__(self, "moment_point", tuple(float(v) for v in self.moment_point))

    @property
    def span_or_length(self) -> float:
        return self.length if self.span is None else self.span


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Row-wise cross product of (M, 3) arrays (faster than np.cross for this shape)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def _as_panels(panels: ArrayLike) -> IntArray:
    p = np.asarray(panels)
    if p.ndim != 2 or p.shape[1] not in (3, 4):
        raise MeshError(f"panels must be an (M, 3) or (M, 4) array of vertex indices, got shape {p.shape}")
    if p.size and not np.issubdtype(p.dtype, np.integer):
        if not np.all(np.equal(np.mod(p, 1), 0)):
            raise MeshError("panel vertex indices must be integers")
    p = p.astype(np.intp)
    if p.shape[1] == 3:
        p = np.concatenate([p, p[:, 2:3]], axis=1)
    else:
        p = p.copy()
    # a quad with one repeated vertex is a triangle: rotate it into the (a, b, c, c) form
    for _ in range(3):
        rep = (p[:, 0] == p[:, 1]) | (p[:, 0] == p[:, 3]) | (p[:, 1] == p[:, 2])
        rep &= p[:, 2] != p[:, 3]
        if not np.any(rep):
            break
        p[rep] = np.roll(p[rep], 1, axis=1)
    # panels collapsed further (a, a, b, b) have zero area and are left to the degenerate check
    return p


@dataclass(frozen=True, eq=False)
class Mesh:
    """An immutable surface mesh of flat panels with per-panel tags.

    vertices : (N, 3) float [m]; panels : (M, 4) int (triangles repeat their last vertex);
    tag_ids : (M,) int indices into ``tag_names``; reference : optional :class:`Reference`.
    Derived per-panel arrays (``areas``, ``normals``, ``centroids``) are computed once and cached.
    """

    vertices: FloatArray
    panels: IntArray
    tag_ids: IntArray
    tag_names: tuple[str, ...]
    reference: Reference | None = None
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        v = np.array(self.vertices, dtype=float)
        if v.ndim != 2 or v.shape[1] != 3:
            raise MeshError(f"vertices must be an (N, 3) array, got shape {v.shape}")
        p = _as_panels(self.panels)
        if v.shape[0] == 0 or p.shape[0] == 0:
            raise MeshError("mesh is empty (no vertices or no panels)")
        if not np.all(np.isfinite(v)):
            bad = int(np.nonzero(~np.all(np.isfinite(v), axis=1))[0][0])
            raise MeshError(f"vertex {bad} has a NaN or infinite coordinate: {v[bad].tolist()}")
        if p.min() < 0 or p.max() >= v.shape[0]:
            raise MeshError(f"panel vertex index out of range 0..{v.shape[0] - 1}")
        t = np.asarray(self.tag_ids, dtype=np.intp).reshape(-1)
        if t.shape[0] != p.shape[0]:
            raise MeshError(f"{t.shape[0]} tags for {p.shape[0]} panels")
        names = tuple(str(n) for n in self.tag_names)
        if len(set(names)) != len(names):
            raise MeshError(f"tag names must be unique, got {names}")
        if t.size and (t.min() < 0 or t.max() >= len(names)):
            raise MeshError("tag index out of range of tag_names")
        v.setflags(write=False)
        p.setflags(write=False)
        t.setflags(write=False)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "panels", p)
        object.__setattr__(self, "tag_ids", t)
        object.__setattr__(self, "tag_names", names)

    # ---------------------------------------------------------------- construction helpers

    @classmethod
    def from_panels(
        cls,
        vertices: ArrayLike,
        panels: ArrayLike,
        tags: str | Sequence[str] | None = None,
        reference: Reference | None = None,
    ) -> Mesh:
        """Build from vertices, panels and a tag name per panel (or one name for all)."""
        p = np.asarray(panels)
        n = p.shape[0] if p.ndim == 2 else 0
        if tags is None or isinstance(tags, str):
            return cls(vertices, p, np.zeros(n, dtype=np.intp), (tags or "body",), reference)
        tags = list(tags)
        names = tuple(dict.fromkeys(tags))
        index = {name: i for i, name in enumerate(names)}
        return cls(vertices, p, np.array([index[t] for t in tags], dtype=np.intp), names, reference)

    def _derived(self, name: str, fn) -> FloatArray:
        if name not in self._cache:
            val = fn()
            if isinstance(val, np.ndarray):
                val.setflags(write=False)
            self._cache[name] = val
        return self._cache[name]

    # ---------------------------------------------------------------- per-panel geometry

    @property
    def n_panels(self) -> int:
        return int(self.panels.shape[0])

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def is_triangle(self) -> NDArray[np.bool_]:
        """True for triangular panels."""
        return self.panels[:, 2] == self.panels[:, 3]

    @property
    def corners(self) -> FloatArray:
        """Panel corner coordinates, shape (M, 4, 3)."""
        return self._derived("corners", lambda: self.vertices[self.panels])

    def _panel_geometry(self) -> dict[str, FloatArray]:
        """Area vectors, areas, unit normals and centroids in one vectorized pass.

        Each panel is split into triangles (p0, p1, p2) and (p0, p2, p3); their area vectors t1, t2 sum
        to the panel's (p2 - p0) x (p3 - p1) / 2, and the centroid is their area-weighted centroid.
        """
        if "areas" not in self._cache:
            v, p = self.vertices, self.panels
            p0, p1, p2, p3 = v[p[:, 0]], v[p[:, 1]], v[p[:, 2]], v[p[:, 3]]
            e1, e2, e3 = p1 - p0, p2 - p0, p3 - p0
            t1 = 0.5 * _cross(e1, e2)
            t2 = 0.5 * _cross(e2, e3)
            av = t1 + t2
            area = np.sqrt(np.einsum("ij,ij->i", av, av))
            safe = np.where(area > 0.0, area, 1.0)
            normal = av / safe[:, None]
            normal[area == 0.0] = 0.0
            w1 = np.einsum("ij,ij->i", t1, normal)
            w2 = np.einsum("ij,ij->i", t2, normal)
            w = w1 + w2
            ok = w != 0.0
            wsafe = np.where(ok, w, 1.0)
            # centroid = p0 + (w1 (e1 + e2) + w2 (e2 + e3)) / (3 w); a zero-area panel gets its corner mean
            c = p0 + (w1[:, None] * (e1 + e2) + w2[:, None] * (e2 + e3)) / (3.0 * wsafe[:, None])
            c[~ok] = ((p0 + p1 + p2 + p3) / 4.0)[~ok]
            for name, val in (("area_vectors", av), ("areas", area), ("normals", normal), ("centroids", c)):
                val.setflags(write=False)
                self._cache[name] = val
        return self._cache

    @property
    def area_vectors(self) -> FloatArray:
        """Area-weighted normals (p2 - p0) x (p3 - p1) / 2, shape (M, 3) [m^2]."""
        return self._panel_geometry()["area_vectors"]

    @property
    def areas(self) -> FloatArray:
        """Panel areas, shape (M,) [m^2]."""
        return self._panel_geometry()["areas"]

    @property
    def normals(self) -> FloatArray:
        """Outward unit normals, shape (M, 3) (zero for a zero-area panel)."""
        return self._panel_geometry()["normals"]

    @property
    def centroids(self) -> FloatArray:
        """Panel centroids (area centroid of the flat panel), shape (M, 3) [m]."""
        return self._panel_geometry()["centroids"]

    @property
    def tags(self) -> NDArray[np.str_]:
        """Tag name of each panel, shape (M,)."""
        return np.asarray(self.tag_names)[self.tag_ids]

    def tag_mask(self, *names: str) -> NDArray[np.bool_]:
        """Boolean mask of the panels carrying any of the given tags (unknown names are an error)."""
        unknown = [n for n in names if n not in self.tag_names]
        if unknown:
            raise MeshError(f"unknown tag {unknown[0]!r}; the mesh has {list(self.tag_names)}")
        ids = [self.tag_names.index(n) for n in names]
        return np.isin(self.tag_ids, ids)

    # ---------------------------------------------------------------- integral quantities

    @property
    def wetted_area(self) -> float:
        """Total surface area [m^2]."""
        return float(self.areas.sum())

    def area_of(self, *tags: str) -> float:
        """Area of the panels with the given tags [m^2]."""
        return float(self.areas[self.tag_mask(*tags)].sum())

    @property
    def volume(self) -> float:
        """Enclosed volume by the divergence theorem, (1/3) sum(c . A) [m^3] (closed meshes)."""
        return float(np.einsum("ij,ij->", self.centroids, self.area_vectors) / 3.0)

    @property
    def planform_area(self) -> float:
        """Area projected on the x–y plane, from the downward-facing panels [m^2].

        Exact for a surface that each vertical line crosses at most twice (bodies with a bottom), an
        upper bound on the silhouette otherwise.
        """
        az = self.area_vectors[:, 2]
        return float(-az[az < 0.0].sum())

    @property
    def bounding_box(self) -> FloatArray:
        """[[xmin, ymin, zmin], [xmax, ymax, zmax]] [m]."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])

    @property
    def length(self) -> float:
        """Extent along x [m]."""
        b = self.bounding_box
        return float(b[1, 0] - b[0, 0])

    # ---------------------------------------------------------------- topology checks

    def _edges(self) -> tuple[IntArray, IntArray]:
        """Directed panel edges (from, to), degenerate (repeated-vertex) edges left out."""
        p = self.panels
        a = p.reshape(-1)
        b = np.roll(p, -1, axis=1).reshape(-1)
        keep = a != b
        return a[keep], b[keep]

    def edge_report(self) -> tuple[int, int, int]:
        """(boundary edges, non-manifold edges, edges traversed the same way twice)."""
        a, b = self._edges()
        n = self.n_vertices
        und = np.minimum(a, b) * n + np.maximum(a, b)
        _, counts = np.unique(und, return_counts=True)
        boundary = int(np.sum(counts == 1))
        nonmanifold = int(np.sum(counts > 2))
        directed = a * n + b
        _, dcounts = np.unique(directed, return_counts=True)
        return boundary, nonmanifold, int(np.sum(dcounts > 1))

    @property
    def is_closed(self) -> bool:
        """Every edge is shared by exactly two panels."""
        boundary, nonmanifold, _ = self.edge_report()
        return boundary == 0 and nonmanifold == 0

    @property
    def is_consistently_oriented(self) -> bool:
        """No edge is traversed in the same direction by two panels."""
        return self.edge_report()[2] == 0

    def checked(
        self,
        *,
        require_closed: bool = True,
        degenerate: Literal["drop", "refuse"] = "drop",
        area_tolerance: float = 1e-12,
        orient: Literal["repair", "refuse"] = "repair",
    ) -> Mesh:
        """Return a mesh that passes the checks, or raise :class:`MeshError` saying which failed.

        - zero-area (degenerate) panels, relative to the mean panel area: dropped with a warning giving
          their count, or refused;
        - closed surface, if required: every edge shared by exactly two panels;
        - orientation: panels must be consistently oriented (refused otherwise); a closed mesh whose
          normals all point inward (negative volume) is flipped, or refused.
        """
        mesh = self
        a = mesh.areas
        bad = a <= area_tolerance * max(float(a.mean()), np.finfo(float).tiny)
        if np.any(bad):
            if degenerate == "refuse":
                first = int(np.argmax(bad))
                raise MeshError(f"{int(bad.sum())} degenerate (zero-area) panels, the first is panel {first}")
            warnings.warn(f"dropped {int(bad.sum())} degenerate (zero-area) panels", stacklevel=2)
            mesh = mesh.subset(~bad)
        boundary, nonmanifold, same_dir = mesh.edge_report()
        if require_closed and (boundary or nonmanifold):
            raise MeshError(
                f"mesh is not closed: {boundary} boundary edges, {nonmanifold} non-manifold edges"
            )
        if same_dir:
            raise MeshError(
                f"panel orientation is inconsistent: {same_dir} edges run the same way in two panels"
            )
        if require_closed and mesh.volume < 0.0:
            if orient == "refuse":
                raise MeshError("normals point inward (negative enclosed volume)")
            mesh = mesh.flipped()
        return mesh

    # ---------------------------------------------------------------- transformations

    def _with(
        self,
        vertices: FloatArray | None = None,
        panels: IntArray | None = None,
        reference: Reference | Literal["keep"] | None = "keep",
    ) -> Mesh:
        return Mesh(
            self.vertices if vertices is None else vertices,
            self.panels if panels is None else panels,
            self.tag_ids,
            self.tag_names,
            self.reference if reference == "keep" else reference,
        )

    def translated(self, offset: ArrayLike) -> Mesh:
        """Translate by ``offset`` [m]; the moment reference point moves with the body."""
        d = np.asarray(offset, dtype=float).reshape(3)
        ref = self.reference
        if ref is not None:
            ref = Reference(ref.area, ref.length, tuple(np.asarray(ref.moment_point) + d), ref.span)
        return self._with(self.vertices + d, reference=ref)

    def rotated(self, matrix: ArrayLike, center: ArrayLike = (0.0, 0.0, 0.0)) -> Mesh:
        """Rotate by a proper rotation matrix about ``center``."""
        r = np.asarray(matrix, dtype=float)
        if r.shape != (3, 3) or not np.allclose(r @ r.T, np.eye(3), atol=1e-9) or np.linalg.det(r) < 0:
            raise MeshError("rotation must be a proper 3x3 rotation matrix")
        c = np.asarray(center, dtype=float)
        ref = self.reference
        if ref is not None:
            mp = r @ (np.asarray(ref.moment_point) - c) + c
            ref = Reference(ref.area, ref.length, tuple(mp), ref.span)
        return self._with((self.vertices - c) @ r.T + c, reference=ref)

    def scaled(self, factor: float | ArrayLike) -> Mesh:
        """Scale about the origin by a factor (or per-axis factors); a negative product mirrors."""
        f = np.broadcast_to(np.asarray(factor, dtype=float), (3,))
        if np.any(f == 0.0) or not np.all(np.isfinite(f)):
            raise MeshError(f"scale factors must be finite and non-zero, got {f.tolist()}")
        panels = self.panels[:, ::-1] if np.prod(f) < 0 else None
        ref = self.reference
        if ref is not None and np.allclose(np.abs(f), abs(f[0])):
            s = abs(float(f[0]))
            span = None if ref.span is None else ref.span * s
            ref = Reference(ref.area * s**2, ref.length * s, tuple(np.asarray(ref.moment_point) * f), span)
        elif ref is not None:
            ref = None  # anisotropic scaling: reference quantities no longer meaningful
        return self._with(self.vertices * f, panels=panels, reference=ref)

    def mirrored(self, axis: int = 1) -> Mesh:
        """Mirror across the plane normal to ``axis`` (default y: the symmetry plane), keeping normals
        outward."""
        f = np.ones(3)
        f[axis] = -1.0
        return self.scaled(f) if self.reference is None else self.scaled(f)._with(reference=self.reference)

    def flipped(self) -> Mesh:
        """Reverse every panel's orientation (normals point the other way)."""
        return self._with(panels=self.panels[:, ::-1])

    def with_reference(self, reference: Reference | None) -> Mesh:
        return self._with(reference=reference)

    def retagged(self, mapping: dict[str, str]) -> Mesh:
        """Rename tags (several old names may map to one new name)."""
        new = [mapping.get(n, n) for n in self.tag_names]
        return Mesh.from_panels(self.vertices, self.panels, [new[i] for i in self.tag_ids], self.reference)

    def subset(self, mask: ArrayLike) -> Mesh:
        """The panels selected by a boolean mask or index array, unused vertices removed."""
        idx = np.arange(self.n_panels)[np.asarray(mask)]
        if idx.size == 0:
            raise MeshError("selection is empty")
        p = self.panels[idx]
        used, inverse = np.unique(p, return_inverse=True)
        tags = self.tag_ids[idx]
        keep_tags, tag_inv = np.unique(tags, return_inverse=True)
        names = tuple(self.tag_names[i] for i in keep_tags)
        return Mesh(self.vertices[used], inverse.reshape(p.shape), tag_inv, names, self.reference)

    def select(self, *tags: str) -> Mesh:
        """The sub-mesh of the panels with the given tags."""
        return self.subset(self.tag_mask(*tags))

    def triangulated(self) -> Mesh:
        """Split each quadrilateral along its (p0, p2) diagonal; triangles are kept."""
        tri = self.is_triangle
        p = self.panels
        t1 = p[:, [0, 1, 2]]
        t2 = p[~tri][:, [0, 2, 3]]
        panels = np.concatenate([t1, t2])
        tags = np.concatenate([self.tag_ids, self.tag_ids[~tri]])
        return Mesh(self.vertices, panels, tags, self.tag_names, self.reference)

    def welded(self, tolerance: float = 1e-9) -> Mesh:
        """Merge vertices closer than ``tolerance`` (relative to the bounding-box size)."""
        size = float(np.max(np.ptp(self.vertices, axis=0))) or 1.0
        q = np.round(self.vertices / (tolerance * size)).astype(np.int64)
        _, first, inverse = np.unique(q, axis=0, return_index=True, return_inverse=True)
        panels = inverse.reshape(-1)[self.panels]
        return Mesh(self.vertices[first], panels, self.tag_ids, self.tag_names, self.reference)

    def summary(self) -> dict:
        """Plain numbers for reports and ``reentry geometry --json``."""
        ref = self.reference
        tags = {}
        for i, name in enumerate(self.tag_names):
            sel = self.tag_ids == i
            tags[name] = {"panels": int(sel.sum()), "area_m2": float(self.areas[sel].sum())}
        return {
            "panels": self.n_panels,
            "vertices": self.n_vertices,
            "triangles": int(self.is_triangle.sum()),
            "quadrilaterals": int((~self.is_triangle).sum()),
            "wetted_area_m2": self.wetted_area,
            "volume_m3": self.volume,
            "planform_area_m2": self.planform_area,
            "bbox_m": self.bounding_box.tolist(),
            "closed": self.is_closed,
            "reference_area_m2": ref.area if ref else None,
            "reference_length_m": ref.length if ref else None,
            "reference_span_m": ref.span_or_length if ref else None,
            "moment_reference_m": list(ref.moment_point) if ref else None,
            "tags": tags,
        }


def merge(meshes: Iterable[Mesh], reference: Reference | None = None) -> Mesh:
    """Concatenate meshes (vertices are not welded; use :meth:`Mesh.welded`). Tags with the same name are
    joined. The reference is the given one, else the first mesh's."""
    meshes = list(meshes)
    if not meshes:
        raise MeshError("nothing to merge")
    names: list[str] = []
    verts, panels, tags = [], [], []
    offset = 0
    for m in meshes:
        remap = []
        for n in m.tag_names:
            if n not in names:
                names.append(n)
            remap.append(names.index(n))
        verts.append(m.vertices)
        panels.append(m.panels + offset)
        tags.append(np.asarray(remap, dtype=np.intp)[m.tag_ids])
        offset += m.n_vertices
    ref = reference if reference is not None else meshes[0].reference
    return Mesh(np.concatenate(verts), np.concatenate(panels), np.concatenate(tags), tuple(names), ref)


def rotation_matrix(axis: ArrayLike, angle: float) -> FloatArray:
    """Rotation matrix for a right-handed rotation of ``angle`` [rad] about ``axis`` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    nk = np.linalg.norm(k)
    if nk == 0.0 or not np.isfinite(nk):
        raise MeshError("rotation axis must be a non-zero finite vector")
    k = k / nk
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * kx + (1.0 - np.cos(angle)) * (kx @ kx)
