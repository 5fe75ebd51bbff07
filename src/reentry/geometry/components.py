"""Components of multi-part vehicles (fins, wings, boxes) and their union into one closed surface.

Parts are closed meshes that overlap; :func:`union` joins them with a robust mesh boolean (manifold3d)
so that the vehicle is one closed, outward-oriented triangulated surface without interior panels. Each
input panel's tag survives the union (manifold3d carries a per-triangle ``face_id``, which we set per input
panel, so that manifold3d 4 does not merge whole coplanar regions of a tag; see :func:`union`).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reentry.geometry.mesh import Mesh, MeshError, Reference, merge
from reentry.geometry.primitives import grid_panels, naca_symmetric_thickness

FloatArray = NDArray[np.float64]


def _unit(v: ArrayLike) -> FloatArray:
    a = np.asarray(v, dtype=float)
    n = np.linalg.norm(a)
    if n == 0.0:
        raise MeshError("zero direction vector")
    return a / n


def fin(
    root_leading_edge: ArrayLike,
    chord_direction: ArrayLike,
    span_direction: ArrayLike,
    root_chord: float,
    tip_chord: float,
    span: float,
    sweep: float,
    thickness_ratio: float,
    *,
    root_extension: float = 0.0,
    root_extension_direction: ArrayLike | None = None,
    n_chord: int = 12,
    n_span: int = 6,
    tag: str = "fin",
) -> Mesh:
    """A closed, straight-tapered fin or wing panel with a NACA 00tt section.

    The root section's leading edge is at ``root_leading_edge``; chords run along ``chord_direction``,
    the span along ``span_direction`` (made orthogonal to the chord), the thickness along chord x span.
    The leading edge is swept back by ``sweep`` [rad]. ``root_extension`` [m] prolongs the root inward
    (against the span direction, or along ``root_extension_direction``, e.g. into the body along its
    inward normal, which stays inside the body whatever the fin's deflection) so that the fin overlaps
    the body it is joined to.
    Flat caps close root and tip; the trailing edge is sharp.
    """
    for name, v in (("root_chord", root_chord), ("tip_chord", tip_chord), ("span", span)):
        if not (math.isfinite(v) and v > 0.0):
            raise MeshError(f"fin {tag}: {name} must be positive, got {v}")
    if not 0.0 < thickness_ratio < 0.5:
        raise MeshError(f"fin {tag}: thickness_ratio must be between 0 and 0.5, got {thickness_ratio}")
    c = _unit(chord_direction)
    s = np.asarray(span_direction, dtype=float)
    s = _unit(s - (s @ c) * c)
    n = np.cross(c, s)
    le0 = np.asarray(root_leading_edge, dtype=float)
    lx, lz = _naca_loop(thickness_ratio, n_chord)
    etas = np.linspace(0.0, 1.0, n_span + 1)
    tan_sweep = math.tan(sweep)
    sections = []
    if root_extension > 0.0:
        d = -s if root_extension_direction is None else _unit(root_extension_direction)
        le = le0 + root_extension * d
        sections.append(le + np.outer(lx * root_chord, c) + np.outer(lz * root_chord, n))
    for eta in etas:
        chord = root_chord + (tip_chord - root_chord) * eta
        le = le0 + eta * span * s + eta * span * tan_sweep * c
        sections.append(le + np.outer(lx * chord, c) + np.outer(lz * chord, n))
    return _closed_loft(sections, tag)


def _naca_loop(thickness_ratio: float, n_chord: int) -> tuple[FloatArray, FloatArray]:
    """Unit-chord NACA 00tt section as one closed loop (x/c, z/c), 2 ``n_chord`` points: trailing edge,
    upper surface, leading edge, lower surface (the trailing edge shared by both surfaces)."""
    beta = np.linspace(0.0, np.pi, n_chord + 1)
    xc = 0.5 * (1.0 - np.cos(beta))  # cosine spacing, dense at both edges
    yt = naca_symmetric_thickness(xc, thickness_ratio)
    lx = np.concatenate([xc[::-1], xc[1:-1]])
    lz = np.concatenate([yt[::-1], -yt[1:-1]])
    return lx, lz


def _closed_loft(sections: Sequence[FloatArray], tag: str) -> Mesh:
    """Closed, outward-oriented surface through convex section loops of equal size (each (n, 3)): a
    quadrilateral grid between consecutive loops, and flat fan caps from the centres of the end loops."""
    n_sections = len(sections)
    pts = np.concatenate(sections)
    n_loop = sections[0].shape[0]
    side = grid_panels(n_sections, n_loop, wrap_cols=True)
    centres = [pts[:n_loop].mean(axis=0), pts[-n_loop:].mean(axis=0)]
    i0, i1 = pts.shape[0], pts.shape[0] + 1
    j = np.arange(n_loop)
    jn = (j + 1) % n_loop
    last = (n_sections - 1) * n_loop
    root_cap = np.stack([np.full(n_loop, i0), jn, j], axis=1)
    tip_cap = np.stack([np.full(n_loop, i1), last + j, last + jn], axis=1)
    verts = np.concatenate([pts, centres])
    panels = np.concatenate(
        [
            side,
            np.concatenate([root_cap, root_cap[:, 2:]], axis=1),
            np.concatenate([tip_cap, tip_cap[:, 2:]], axis=1),
        ]
    )
    mesh = Mesh.from_panels(verts, panels, tag).welded(1e-10)
    if not mesh.is_consistently_oriented:
        # caps wound against the side grid: flip them
        k = side.shape[0]
        p = mesh.panels.copy()
        p[k:] = p[k:, ::-1]
        mesh = Mesh(mesh.vertices, p, mesh.tag_ids, mesh.tag_names)
    return mesh if mesh.volume > 0.0 else mesh.flipped()


def flip_slivers(mesh: Mesh, relative_area: float = 1e-9, max_rounds: int = 10) -> Mesh:
    """Remove zero-area (needle or cap) triangles of a closed triangle mesh.

    A sliver (u, v, w) with w on its longest edge u–v is flipped with the neighbour (v, u, x) into
    (u, x, w) and (x, v, w): the surface, its closure and its orientation are unchanged. Where that flip
    would duplicate an existing edge, the sliver's shortest edge is collapsed instead (its two vertices
    merged; the two triangles on that edge disappear), which moves the surface by that edge's length.
    """
    if not mesh.is_triangle.all():
        raise MeshError("flip_slivers needs a triangle mesh")
    tris = mesh.panels[:, :3].copy()
    tags = mesh.tag_ids.copy()
    v = mesh.vertices
    for _ in range(max_rounds):
        p = v[tris]
        area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
        bad = np.nonzero(area <= relative_area * area.mean())[0]
        if bad.size == 0:
            break
        # tiny triangles (every edge negligible): collapse them to a point first
        edges = np.linalg.norm(p - np.roll(p, -1, axis=1), axis=2)
        tiny = bad[edges[bad].max(axis=1) < 1e-5 * np.median(edges)]
        if tiny.size:
            target = np.arange(v.shape[0])
            for k in tiny:
                t = target[tris[k]]
                for q in t[1:]:
                    target[target == q] = t[0]
            tris = target[tris]
            keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])
            tris, tags = tris[keep], tags[keep]
            continue
        owner = {
            (int(a), int(b)): k
            for k, t in enumerate(tris)
            for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))
        }
        done: set[int] = set()
        collapse: list[int] = []
        for k in bad:
            if k in done:
                continue
            t = tris[k]
            lengths = [np.linalg.norm(v[t[(i + 1) % 3]] - v[t[i]]) for i in range(3)]
            i = int(np.argmax(lengths))
            a, b, w = int(t[i]), int(t[(i + 1) % 3]), int(t[(i + 2) % 3])
            n = owner.get((b, a))
            if n is None or n in done:
                continue
            x = int(next(q for q in tris[n] if q not in (a, b)))
            if (x, w) in owner or (w, x) in owner:
                collapse.append(k)  # the flipped edge exists already: flipping would make it non-manifold
                continue
            for t_old in (tris[k], tris[n]):
                for e in ((t_old[0], t_old[1]), (t_old[1], t_old[2]), (t_old[2], t_old[0])):
                    owner.pop((int(e[0]), int(e[1])), None)
            tris[k] = (a, x, w)
            tris[n] = (x, b, w)
            for idx in (k, n):
                t_new = tris[idx]
                for e in ((t_new[0], t_new[1]), (t_new[1], t_new[2]), (t_new[2], t_new[0])):
                    owner[(int(e[0]), int(e[1]))] = idx
            done.update((k, n))
        if collapse:
            tris, tags = _collapse_shortest_edges(v, tris, tags, collapse)
    return Mesh(v, tris, tags, mesh.tag_names, mesh.reference)


def _collapse_shortest_edges(
    v: FloatArray, tris: NDArray[np.intp], tags: NDArray[np.intp], slivers: list[int]
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Merge the two vertices of each sliver's shortest edge and drop the triangles left degenerate."""
    target = np.arange(v.shape[0])
    for k in slivers:
        t = target[tris[k]]
        lengths = [np.linalg.norm(v[t[(i + 1) % 3]] - v[t[i]]) for i in range(3)]
        i = int(np.argmin(lengths))
        a, b = int(t[i]), int(t[(i + 1) % 3])
        if a != b:
            target[target == b] = a
    tris = target[tris]
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])
    return tris[keep], tags[keep]


def _boolean_union(m3, solids_in: Sequence[tuple[Mesh, NDArray[np.intp]]]):
    """manifold3d union of triangulated parts, ``face_id`` given per input triangle; the output mesh."""
    solids = []
    for tri, face in solids_in:
        solid = m3.Manifold(
            m3.Mesh64(
                vert_properties=np.array(tri.vertices, dtype=np.float64, order="C"),
                tri_verts=np.array(tri.panels[:, :3], dtype=np.uint64, order="C"),
                face_id=np.asarray(face, dtype=np.uint64),
            )
        )
        if solid.status() != m3.Error.NoError:
            raise MeshError(
                f"union: part with tags {tri.tag_names} is not a valid closed solid ({solid.status()})"
            )
        solids.append(solid)
    return m3.Manifold.batch_boolean(solids, m3.OpType.Add).to_mesh64()


def _union_inputs(parts: Sequence[Mesh]):
    """The parts triangulated, with each triangle's input panel (numbered across the parts) and tag
    index into the union's tag names."""
    if not parts:
        raise MeshError("union: no parts")
    names: list[str] = []
    tris, panel_of, tag_of = [], [], []
    n_faces = 0
    for part in parts:
        if not part.is_closed:
            raise MeshError("union: every part must be a closed mesh")
        ids = []
        for t in part.tag_names:
            if t not in names:
                names.append(t)
            ids.append(names.index(t))
        tri = part.triangulated()
        tris.append(tri)
        # triangulated() keeps the panels' order and appends each quadrilateral's second triangle
        panel_of.append(
            np.concatenate([np.arange(part.n_panels), np.nonzero(~part.is_triangle)[0]]) + n_faces
        )
        tag_of.append(np.asarray(ids, dtype=np.intp)[tri.tag_ids])
        n_faces += part.n_panels
    return names, tris, panel_of, tag_of, n_faces


def union(
    parts: Sequence[Mesh],
    reference: Reference | None = None,
    symmetric: bool = False,
    mirror_tags: dict[str, str] | None = None,
    z_mirror_tags: dict[str, str] | None = None,
) -> Mesh:
    """Boolean union of closed parts into one closed triangulated surface, keeping each panel's tag.

    Computed in double precision by manifold3d; the zero-area triangles that can appear where surfaces
    cross are removed by edge flips (:func:`flip_slivers`), which keep the surface closed. With
    ``symmetric`` (parts mirror-symmetric about y = 0) the result is made exactly symmetric by
    :func:`symmetrized` (kept as computed if that fails); with ``z_mirror_tags`` too (parts also
    mirror-symmetric about z = 0, tags renamed by it on the mirrored half, e.g. a cruciform's fins) it is
    made symmetric about z = 0 first, so that at α = β = 0 no normal force comes from the triangulation.

    manifold3d merges and re-triangulates coplanar neighbours that share a ``face_id`` (version 4 does so
    over the whole surface, 3.x only where the boolean cuts). So that the input panels survive wherever
    no other part cuts them, whatever the version, the union runs twice: first with one id per input
    panel, which shows the panels the boolean cut; then with one id per input panel for the uncut ones
    and one per (tag, side of y = 0) for the cut ones, which lets the cut region be cleaned up as before
    without merging across the symmetry plane.
    """
    import manifold3d as m3

    names, tris, panel_of, tag_of, n_faces = _union_inputs(parts)
    panel = np.concatenate(panel_of)
    tag = np.concatenate(tag_of)
    tri_area = np.concatenate([t.areas for t in tris])
    first = _boolean_union(m3, list(zip(tris, panel_of, strict=True)))
    out_tri = np.asarray(first.tri_verts, dtype=np.intp)
    out_face = np.asarray(first.face_id, dtype=np.intp)
    p = np.asarray(first.vert_properties[:, :3], dtype=float)[out_tri]
    out_area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    n_in = np.bincount(panel, minlength=n_faces)
    n_out = np.bincount(out_face, minlength=n_faces)
    a_in = np.bincount(panel, tri_area, minlength=n_faces)
    a_out = np.bincount(out_face, out_area, minlength=n_faces)
    cut = (n_out > 0) & ((n_out != n_in) | (np.abs(a_out - a_in) > 1e-9 * a_in))
    # ids for the second pass: uncut panels keep their own; cut ones one per (tag, side of y = 0)
    centroid_y = np.concatenate([t.centroids[:, 1] for t in tris])
    side = (centroid_y > 0.0).astype(np.intp)
    key = np.where(cut[panel], n_faces + 2 * tag + side, panel)
    face_tag = np.zeros(n_faces + 2 * len(names), dtype=np.intp)
    face_tag[panel] = tag
    face_tag[n_faces + 2 * tag + side] = tag
    offsets = np.cumsum([0] + [t.n_panels for t in tris])
    out = _boolean_union(m3, [(t, key[offsets[i] : offsets[i + 1]]) for i, t in enumerate(tris)])
    verts = np.asarray(out.vert_properties[:, :3], dtype=float)
    fid = face_tag[np.asarray(out.face_id, dtype=np.intp)]
    used = sorted(set(fid.tolist()))
    remap = np.zeros(max(used) + 1, dtype=np.intp)
    remap[used] = np.arange(len(used))
    tris_out = np.asarray(out.tri_verts, dtype=np.intp)
    mesh = flip_slivers(Mesh(verts, tris_out, remap[fid], tuple(names[i] for i in used), reference))
    if symmetric:
        if z_mirror_tags is not None:
            mesh = symmetrized(mesh, z_mirror_tags, axis=2) or mesh
        sym = symmetrized(mesh, mirror_tags)
        if sym is not None:
            return sym
    return mesh


@dataclass(frozen=True)
class Assembly:
    """The closed parts of a multi-part vehicle in union order, each with the group of controls that moves
    it (``None``: a fixed part such as the body), and the arguments of their :func:`union`.

    :meth:`mesh` with every group is the vehicle; with fewer groups it is the vehicle without the other
    groups' parts, from which an aerodynamic database builds each group's contribution once per
    control setting of that group only (see :mod:`reentry.aero.database`).
    """

    parts: tuple[tuple[str | None, Mesh], ...]
    reference: Reference | None = None
    symmetric: bool = False

    @property
    def groups(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(g for g, _ in self.parts if g is not None))

    def mesh(self, groups: Collection[str] | None = None) -> Mesh:
        """Union of the fixed parts and the parts of ``groups`` (every group when None), in part order."""
        keep = [m for g, m in self.parts if g is None or groups is None or g in groups]
        return union(keep, self.reference, symmetric=self.symmetric)


def _panel_keys(mesh: Mesh) -> list[bytes]:
    """One key per panel: its tag and its corners' coordinates from the lexicographically smallest
    corner on, in the panel's own winding (equal keys: the same panel, bit for bit)."""
    corners = mesh.vertices[mesh.panels]  # (n, k, 3); quadrilaterals and triangles alike
    k = corners.shape[1]
    order = np.lexsort((corners[..., 2], corners[..., 1], corners[..., 0]), axis=-1)
    start = order[:, 0]
    rolled = np.take_along_axis(corners, ((start[:, None] + np.arange(k)) % k)[:, :, None], axis=1)
    tags = np.asarray(mesh.tags)
    return [t.encode() + r.tobytes() for t, r in zip(tags, rolled.reshape(rolled.shape[0], -1), strict=True)]


def panel_difference(a: Mesh, b: Mesh) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Masks of the panels of ``a`` that are not in ``b`` and of those of ``b`` not in ``a`` (same tag,
    same corners to the bit, same winding): what a part adds to and removes from a mesh it is joined to."""
    ka, kb = _panel_keys(a), _panel_keys(b)
    sa, sb = set(ka), set(kb)
    return np.array([k not in sb for k in ka], bool), np.array([k not in sa for k in kb], bool)


def changed_region(added: Mesh | None, removed: Mesh | None, tolerance: float = 1e-9) -> FloatArray:
    """Bounding box (2, 3) [m] of the surface that really differs between ``removed`` and ``added`` (the
    panels one mesh has and another has not, see :func:`panel_difference`): the pieces of one plane and
    tag that cover the same area with the same centroid in both are only triangulated differently and
    are left out. NaN where nothing differs."""
    parts = [(m, s) for m, s in ((added, 1.0), (removed, -1.0)) if m is not None]
    if not parts:
        return np.full((2, 3), np.nan)
    size = max(float(np.max(np.ptp(m.vertices, axis=0))) for m, _ in parts)
    keys, sums, scale, corners = [], [], [], []
    for m, sign in parts:
        n = m.normals
        offset = np.einsum("ij,ij->i", n, m.centroids) / size
        q = np.round(np.concatenate([n, offset[:, None]], axis=1) / tolerance**0.5).astype(np.int64)
        keys.append(np.concatenate([m.tag_ids[:, None] * 0 + _tag_codes(m)[:, None], q], axis=1))
        a = m.areas
        sums.append(sign * np.concatenate([a[:, None], a[:, None] * m.centroids / size], axis=1))
        scale.append(a)
        corners.append(m.vertices[m.panels].reshape(m.n_panels, -1, 3))
    key = np.concatenate(keys)
    _, group = np.unique(key, axis=0, return_inverse=True)
    group = group.reshape(-1)
    net = np.zeros((group.max() + 1, 4))
    np.add.at(net, group, np.concatenate(sums))
    total = np.bincount(group, np.concatenate(scale))
    differs = np.any(np.abs(net) > tolerance * np.maximum(total, 1e-300)[:, None], axis=1)[group]
    if not differs.any():
        return np.full((2, 3), np.nan)
    pts = np.concatenate(corners)[differs].reshape(-1, 3)
    return np.stack([pts.min(axis=0), pts.max(axis=0)])


def _tag_codes(mesh: Mesh) -> NDArray[np.int64]:
    """A number per panel for its tag name, the same in every mesh (a stable hash of the name)."""
    import zlib

    codes = np.array([zlib.crc32(t.encode()) for t in mesh.tag_names], dtype=np.int64)
    return codes[mesh.tag_ids]


def box(
    lower_corner: ArrayLike, size: ArrayLike, face_tags: dict[str, str] | None = None, divisions: int = 2
) -> Mesh:
    """Closed axis-aligned box; ``face_tags`` maps faces (``-x``, ``+x``, ``-y``, ``+y``, ``-z``, ``+z``)
    to tags (default ``box``). Each face is a ``divisions`` x ``divisions`` grid."""
    o = np.asarray(lower_corner, dtype=float)
    sx, sy, sz = (float(v) for v in size)
    if min(sx, sy, sz) <= 0.0:
        raise MeshError(f"box size must be positive, got {[sx, sy, sz]}")
    tags = {k: "box" for k in ("-x", "+x", "-y", "+y", "-z", "+z")}
    tags.update(face_tags or {})
    ex, ey, ez = np.array([sx, 0, 0.0]), np.array([0, sy, 0.0]), np.array([0, 0, sz])
    faces = [
        (o, ez, ey, "-x"),
        (o + ex, ey, ez, "+x"),
        (o, ex, ez, "-y"),
        (o + ey, ez, ex, "-y+"),
        (o, ey, ex, "-z"),
        (o + ez, ex, ey, "+z"),
    ]
    meshes = []
    for origin, u, v, key in faces:
        key = "+y" if key == "-y+" else key
        s, t = np.meshgrid(np.linspace(0, 1, divisions + 1), np.linspace(0, 1, divisions + 1), indexing="ij")
        pts = origin + s[..., None] * u + t[..., None] * v
        meshes.append(
            Mesh.from_panels(pts.reshape(-1, 3), grid_panels(divisions + 1, divisions + 1), tags[key])
        )
    return merge(meshes).welded(1e-9)


def symmetrized(
    mesh: Mesh, mirror_tags: dict[str, str] | None = None, tolerance: float = 1e-9, axis: int = 1
) -> Mesh | None:
    """Mirror image of the y >= 0 half of ``mesh`` joined to it (z >= 0 with ``axis`` 2), so that a
    nominally symmetric vehicle is exactly symmetric (a boolean union triangulates its two sides
    differently). On the mirrored half tags are renamed by ``mirror_tags`` (default: for y a ``right``
    suffix becomes ``left``; for z no renaming). None when the halves do not close (a panel crosses the
    symmetry plane)."""
    size = float(np.max(np.ptp(mesh.vertices, axis=0)))
    y = mesh.vertices[:, axis]
    v = mesh.vertices.copy()
    v[np.abs(y) <= tolerance * size, axis] = 0.0
    mesh = Mesh(v, mesh.panels, mesh.tag_ids, mesh.tag_names, mesh.reference)
    corner_y = v[mesh.panels, axis]
    right = np.all(corner_y >= 0.0, axis=1) & np.any(corner_y > 0.0, axis=1)
    crossing = np.any(corner_y > 0.0, axis=1) & np.any(corner_y < 0.0, axis=1)
    on_plane = np.all(corner_y == 0.0, axis=1)
    if crossing.any() or on_plane.any():
        return None
    half = mesh.subset(right)
    if mirror_tags is None and axis == 1:
        mirror_tags = {t: t[: -len("right")] + "left" for t in half.tag_names if t.endswith("right")}
    other = half.mirrored(axis).retagged(mirror_tags or {})
    out = merge([half, other], mesh.reference).welded(tolerance)
    if not (out.is_closed and out.is_consistently_oriented):
        return None
    order = [t for t in mesh.tag_names if t in out.tag_names] + [
        t for t in out.tag_names if t not in mesh.tag_names
    ]
    ids = np.array([order.index(t) for t in out.tag_names], dtype=np.intp)[out.tag_ids]
    return Mesh(out.vertices, out.panels, ids, tuple(order), out.reference)
