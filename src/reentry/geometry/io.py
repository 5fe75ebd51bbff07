"""Mesh files: STL (ASCII and binary) and OBJ through trimesh/meshio, Cart3D ``.tri`` (the format OpenVSP
exports; no maintained Python reader exists, so it is read here), and VTU with per-panel fields for
ParaView through meshio.

Tags: ASCII STL writes one named ``solid`` per tag and reads them back; OBJ one group (``g``) per tag
(meshio reads the geometry, the group names are taken from the face lines); Cart3D keeps integer component
IDs and VTU an integer ``tag`` cell array. VTU also names its tags inside the file, as field data: one
integer array ``tag:<name>`` holding that tag's id per tag (ParaView lists them under Field Data), beside
any scalars given as ``field_data`` (e.g. the Mach number and α of a C_p field). Cart3D keeps the names
in a ``FILE.tags`` text file beside it, as VTU files of before did (still read: field data first, then
the side file; without either, names come back as ``component_<id>`` / ``tag_<id>``). Binary STL
carries no tags (one tag ``body`` on reading). STL and Cart3D hold triangles only: quadrilaterals are
split in two on writing.
"""

from __future__ import annotations

import io as _io
import itertools
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from reentry.geometry.mesh import Mesh, MeshError, merge

FORMATS = ("stl", "obj", "tri", "vtu")


#: the family name of a vehicle given by its own mesh file
MESH_FAMILY = "mesh"
#: length units a mesh file may be in, and their size [m]
MESH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048, "in": 0.0254}


def vehicle_from_file(
    path: str | Path, units: str = "m", rotation: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> Mesh:
    """A user's vehicle surface from a mesh file, in metres and body axes (``rotation`` [rad] about x, y, z
    in that order), checked: closed, consistently oriented and pointing outward — an open, inverted or
    half-inverted surface is refused with the count of its bad edges (inclination methods on a
    half-inverted mesh give silently wrong coefficients)."""
    if units not in MESH_UNITS:
        raise MeshError(f"unknown mesh unit {units!r}; known: {', '.join(MESH_UNITS)}")
    mesh = read_mesh(path)
    if MESH_UNITS[units] != 1.0:
        mesh = mesh.scaled(MESH_UNITS[units])
    for axis, angle in enumerate(rotation):
        if angle:
            c, s_ = np.cos(angle), np.sin(angle)
            r = np.eye(3)
            i, j = [k for k in range(3) if k != axis]
            r[i, i], r[i, j], r[j, i], r[j, j] = c, -s_, s_, c
            mesh = mesh.rotated(r)
    try:
        return mesh.checked(require_closed=True, degenerate="drop", orient="refuse")
    except MeshError as exc:
        raise MeshError(f"{path}: {exc}") from None


def _format(path: Path, fmt: str | None) -> str:
    f = (fmt or path.suffix.lstrip(".")).lower()
    if f not in FORMATS:
        raise MeshError(f"{path}: unknown mesh format {f!r}; expected one of {', '.join(FORMATS)}")
    return f


def write_mesh(
    mesh: Mesh,
    path: str | Path,
    *,
    fmt: str | None = None,
    binary: bool = True,
    fields: Mapping[str, ArrayLike] | None = None,
    field_data: Mapping[str, float] | None = None,
) -> Path:
    """Write ``mesh`` to ``path`` (format from the suffix unless ``fmt``). ``binary`` selects binary STL;
    ``fields`` (VTU only) are per-panel arrays, shape (M,) or (M, k); ``field_data`` (VTU only) are
    named scalars of the whole file (units in the name: ``mach``, ``alpha_rad``)."""
    path = Path(path)
    f = _format(path, fmt)
    if (fields or field_data) and f != "vtu":
        raise MeshError(f"{path}: per-panel fields and field data can only be written to VTU")
    if f == "stl":
        _write_stl(mesh, path, binary)
    elif f == "obj":
        _write_obj(mesh, path)
    elif f == "tri":
        _write_tri(mesh, path)
    else:
        _write_meshio(mesh, path, "vtu", fields)
        _add_field_data(path, mesh.tag_names, field_data or {})
    return path


def read_mesh(path: str | Path, *, fmt: str | None = None) -> Mesh:
    """Read a mesh file; duplicated vertices (as STL stores them) are welded."""
    path = Path(path)
    f = _format(path, fmt)
    if not path.is_file():
        raise MeshError(f"{path}: no such file")
    try:
        if f == "stl":
            return _read_stl(path)
        if f == "tri":
            return _read_tri(path)
        if f == "obj":
            return _read_obj(path)
        return _read_meshio(path, f)
    except MeshError as exc:
        if str(path) in str(exc):
            raise
        raise MeshError(f"{path}: {exc}") from None
    except Exception as exc:  # library parsers raise many types; report one line naming the file
        raise MeshError(f"{path}: cannot read {f.upper()} mesh ({type(exc).__name__}: {exc})") from None


# ------------------------------------------------------------------------------------------ STL


def _write_stl(mesh: Mesh, path: Path, binary: bool) -> None:
    import trimesh

    tri = mesh.triangulated()
    if binary:
        tm = trimesh.Trimesh(tri.vertices, tri.panels[:, :3], process=False)
        path.write_bytes(trimesh.exchange.stl.export_stl(tm))
        return
    parts = []
    for i, name in enumerate(tri.tag_names):
        sub = tri.subset(tri.tag_ids == i)
        tm = trimesh.Trimesh(sub.vertices, sub.panels[:, :3], process=False)
        text = trimesh.exchange.stl.export_stl_ascii(tm)
        parts.append(
            text.replace("solid", f"solid {name}", 1).rstrip().removesuffix("endsolid") + f"endsolid {name}\n"
        )
    path.write_text("".join(parts))


def _check_stl(path: Path) -> None:
    """Refuse a file that is neither a binary STL (80-byte header, triangle count, 50 bytes a triangle)
    nor an ASCII one (``solid`` … ``facet``), before a parser guesses at it."""
    size = path.stat().st_size
    with path.open("rb") as fh:
        head = fh.read(512)
    if size >= 84:
        count = int.from_bytes(head[80:84], "little") if len(head) >= 84 else -1
        if size == 84 + 50 * count:
            return
    text = head.lstrip()
    if text[:5].lower() == b"solid" and (b"facet" in head or size < 512):
        try:
            head.decode("ascii")
            return
        except UnicodeDecodeError:
            pass
    raise MeshError(f"{path}: not an STL file (neither binary STL nor ASCII 'solid … facet')")


def _read_stl(path: Path) -> Mesh:
    import trimesh

    _check_stl(path)

    loaded = trimesh.load(str(path), file_type="stl", process=False, force=None)
    if isinstance(loaded, trimesh.Scene):
        if not loaded.geometry:
            raise MeshError(f"{path}: STL file holds no triangles")
        parts = [Mesh.from_panels(g.vertices, g.faces, name or "body") for name, g in loaded.geometry.items()]
        mesh = merge(parts)
    else:
        name = str(loaded.metadata.get("name") or "") if hasattr(loaded, "metadata") else ""
        if len(loaded.faces) == 0:
            raise MeshError(f"{path}: STL file holds no triangles")
        mesh = Mesh.from_panels(loaded.vertices, loaded.faces, name if name and name != path.stem else "body")
    return mesh.welded()


# ------------------------------------------------------------------------------------------ meshio


def _runs(is_tri: np.ndarray) -> list[tuple[int, int, bool]]:
    """Consecutive runs (start, stop, triangle?) of panels of one kind, so that cell blocks keep the order."""
    change = np.nonzero(np.diff(is_tri.astype(np.int8)))[0] + 1
    bounds = np.concatenate([[0], change, [is_tri.size]])
    return [(int(a), int(b), bool(is_tri[a])) for a, b in itertools.pairwise(bounds)]


def _write_meshio(mesh: Mesh, path: Path, fmt: str, fields: Mapping[str, ArrayLike] | None) -> None:
    import meshio

    runs = _runs(mesh.is_triangle)
    cells = [("triangle", mesh.panels[a:b, :3]) if tri else ("quad", mesh.panels[a:b]) for a, b, tri in runs]
    cell_data = {}
    if fmt == "vtu":
        data = {"tag": mesh.tag_ids, "area": mesh.areas, "normal": mesh.normals}
        for k, v in (fields or {}).items():
            arr = np.asarray(v, dtype=float)
            if arr.shape[0] != mesh.n_panels:
                raise MeshError(f"{path}: field {k!r} has {arr.shape[0]} values for {mesh.n_panels} panels")
            data[k] = arr
        cell_data = {k: [np.asarray(v)[a:b] for a, b, _ in runs] for k, v in data.items()}
    meshio.Mesh(mesh.vertices, cells, cell_data=cell_data).write(str(path), file_format=fmt)


def _read_meshio(path: Path, fmt: str) -> Mesh:
    import meshio

    m = meshio.read(str(path), file_format=fmt)
    panels, tag_ids = [], []
    tag_data = m.cell_data.get("tag")
    for k, block in enumerate(m.cells):
        if block.type not in ("triangle", "quad"):
            continue
        data = block.data if block.type == "quad" else np.concatenate([block.data, block.data[:, 2:]], axis=1)
        panels.append(data)
        ids = (
            np.asarray(tag_data[k]).astype(int).ravel() if tag_data is not None else np.zeros(len(data), int)
        )
        tag_ids.append(ids)
    if not panels:
        raise MeshError(f"{path}: holds no triangle or quadrilateral cells")
    ids = np.concatenate(tag_ids)
    default = [f"tag_{i}" for i in range(int(ids.max()) + 1)] if tag_data is not None else ["body"]
    inside = {int(v[0]): k[len(TAG_PREFIX) :] for k, v in m.field_data.items() if k.startswith(TAG_PREFIX)}
    if inside:
        names = [inside.get(i, n) for i, n in enumerate(default)]
    else:  # a file of before: names in the side file, if any
        names = _read_tag_names(path, default)
    return Mesh(m.points[:, :3], np.concatenate(panels), ids, tuple(names)).welded()


#: field-data arrays of a VTU file naming its tags: ``tag:<name>`` = the tag's integer id
TAG_PREFIX = "tag:"


def _add_field_data(path: Path, tag_names: tuple[str, ...], scalars: Mapping[str, float]) -> None:
    """Insert a ``FieldData`` block (the tag names, then ``scalars``) into a VTU file meshio wrote:
    meshio 5 writes no field data to VTU."""
    from xml.sax.saxutils import quoteattr

    def array(kind: str, name: str, value: str) -> str:
        head = f'<DataArray type="{kind}" Name={quoteattr(name)} NumberOfTuples="1" format="ascii">'
        return f"{head}{value}</DataArray>"

    rows = [array("Int64", f"{TAG_PREFIX}{n}", str(i)) for i, n in enumerate(tag_names)]
    rows += [array("Float64", k, repr(float(v))) for k, v in scalars.items()]
    text = path.read_text()
    head = "<UnstructuredGrid>"
    if head not in text:
        raise MeshError(f"{path}: unexpected VTU layout; cannot add field data")
    block = "\n".join(["<FieldData>", *rows, "</FieldData>"])
    path.write_text(text.replace(head, f"{head}\n{block}", 1))


def read_vtu_field_data(path: str | Path) -> dict[str, float]:
    """The named scalars of a VTU file (its field data other than the tag names)."""
    import meshio

    m = meshio.read(str(path), file_format="vtu")
    return {k: float(np.ravel(v)[0]) for k, v in m.field_data.items() if not k.startswith(TAG_PREFIX)}


def read_vtu_fields(path: str | Path) -> dict[str, np.ndarray]:
    """Per-panel fields of a VTU file, concatenated over its cell blocks (the panel order of
    :func:`write_mesh` and :func:`read_mesh`)."""
    import meshio

    m = meshio.read(str(path), file_format="vtu")
    return {k: np.concatenate([np.asarray(b) for b in blocks]) for k, blocks in m.cell_data.items()}


def _tags_file(path: Path) -> Path:
    return path.with_suffix(path.suffix + ".tags")


def _write_tag_names(path: Path, names: tuple[str, ...]) -> None:
    """Formats with integer tags only (Cart3D, VTU): reentry writes the names beside the file."""
    _tags_file(path).write_text("\n".join(names) + "\n")


def _read_tag_names(path: Path, default: list[str]) -> list[str]:
    side = _tags_file(path)
    if not side.is_file():
        return default
    written = side.read_text().split()
    return [written[i] if i < len(written) else n for i, n in enumerate(default)]


# ------------------------------------------------------------------------------------------ OBJ


def _write_obj(mesh: Mesh, path: Path) -> None:
    """Wavefront OBJ with one group (``g``) per tag; quadrilaterals stay quadrilaterals."""
    buf = _io.StringIO()
    buf.write("# written by reentry\n")
    np.savetxt(buf, mesh.vertices, fmt="v %.15g %.15g %.15g")
    for i, name in enumerate(mesh.tag_names):
        sel = mesh.tag_ids == i
        buf.write(f"g {name}\n")
        tri = sel & mesh.is_triangle
        quad = sel & ~mesh.is_triangle
        if tri.any():
            np.savetxt(buf, mesh.panels[tri][:, :3] + 1, fmt="f %d %d %d")
        if quad.any():
            np.savetxt(buf, mesh.panels[quad] + 1, fmt="f %d %d %d %d")
    path.write_text(buf.getvalue())


def _read_obj(path: Path) -> Mesh:
    """Geometry through meshio (its cell blocks follow the file's face order); the group (``g``) names,
    which meshio drops, from the face lines in the same order."""
    mesh = _read_meshio(path, "obj")
    tags: list[str] = []
    group = "body"
    for line in path.read_text().splitlines():
        if line.startswith("g "):
            group = line[2:].strip() or "body"
        elif line.startswith("f ") and len(line.split()) in (4, 5):
            tags.append(group)
    if len(tags) != mesh.n_panels or set(tags) == {"body"}:
        return mesh
    return Mesh.from_panels(mesh.vertices, mesh.panels, tags)


# ------------------------------------------------------------------------------------------ Cart3D


def _write_tri(mesh: Mesh, path: Path) -> None:
    """Cart3D surface triangulation: ``nVerts nTris``, vertices, 1-based triangles, component IDs."""
    tri = mesh.triangulated()
    buf = _io.StringIO()
    buf.write(f"{tri.n_vertices} {tri.n_panels}\n")
    np.savetxt(buf, tri.vertices, fmt="%.15g")
    np.savetxt(buf, tri.panels[:, :3] + 1, fmt="%d")
    np.savetxt(buf, tri.tag_ids + 1, fmt="%d")
    path.write_text(buf.getvalue())
    _write_tag_names(path, tri.tag_names)


def _read_tri(path: Path) -> Mesh:
    tokens = path.read_text().split()
    try:
        nv, nt = int(tokens[0]), int(tokens[1])
    except (IndexError, ValueError):
        raise MeshError(f"{path}: Cart3D .tri must start with 'nVerts nTris'") from None
    if nv <= 0 or nt <= 0:
        raise MeshError(f"{path}: Cart3D .tri declares {nv} vertices and {nt} triangles")
    need = 2 + 3 * nv + 3 * nt
    if len(tokens) < need:
        raise MeshError(f"{path}: Cart3D .tri is truncated ({len(tokens)} numbers, expected at least {need})")
    try:
        verts = np.array(tokens[2 : 2 + 3 * nv], dtype=float).reshape(nv, 3)
        tris = np.array(tokens[2 + 3 * nv : need], dtype=np.int64).reshape(nt, 3) - 1
        comp = (
            np.array(tokens[need : need + nt], dtype=np.int64)
            if len(tokens) >= need + nt
            else np.ones(nt, int)
        )
    except ValueError as exc:
        raise MeshError(f"{path}: Cart3D .tri holds a non-number ({exc})") from None
    if tris.min() < 0 or tris.max() >= nv:
        raise MeshError(f"{path}: triangle vertex index out of range 1..{nv}")
    ids, inverse = np.unique(comp, return_inverse=True)
    by_id = _read_tag_names(path, [f"component_{i}" for i in range(1, int(ids.max()) + 1)])
    names = [by_id[i - 1] if 0 < i <= len(by_id) else f"component_{i}" for i in ids]
    return Mesh(verts, tris, inverse, tuple(names)).welded()
