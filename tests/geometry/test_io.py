from __future__ import annotations

import numpy as np
import pytest

from reentry.geometry.io import read_mesh, read_vtu_fields, write_mesh
from reentry.geometry.mesh import MeshError
from reentry.geometry.primitives import capsule, wedge

TAGS = ("heatshield", "shoulder", "afterbody", "base")


@pytest.mark.parametrize(
    ("name", "kwargs", "triangulates", "keeps_tags", "rtol"),
    [
        ("m.stl", {"binary": True}, True, False, 1e-6),  # binary STL stores float32 coordinates
        ("m.stl", {"binary": False}, True, True, 1e-9),
        ("m.obj", {}, False, True, 1e-9),
        ("m.tri", {}, True, True, 1e-9),
        ("m.vtu", {}, False, True, 1e-9),
    ],
)
def test_round_trip_keeps_panel_count_area_and_tags(tmp_path, name, kwargs, triangulates, keeps_tags, rtol):
    mesh = capsule(n_theta=24)
    ref = mesh.triangulated() if triangulates else mesh
    back = read_mesh(write_mesh(mesh, tmp_path / name, **kwargs))
    assert back.n_panels == ref.n_panels
    assert back.wetted_area == pytest.approx(ref.wetted_area, rel=rtol)
    assert back.volume == pytest.approx(ref.volume, rel=rtol)
    assert back.is_closed and back.is_consistently_oriented
    if keeps_tags:
        assert back.tag_names == TAGS
        for t in TAGS:
            assert back.area_of(t) == pytest.approx(ref.area_of(t), rel=rtol)
    else:
        assert back.tag_names == ("body",)


def test_vtu_fields_for_paraview(tmp_path):
    mesh = wedge()
    cp = np.linspace(0, 1, mesh.n_panels)
    q = np.stack([cp, 2 * cp], axis=1)
    path = write_mesh(mesh, tmp_path / "w.vtu", fields={"cp": cp, "heat_flux_W_m2": q})
    f = read_vtu_fields(path)
    np.testing.assert_allclose(f["cp"], cp)
    np.testing.assert_allclose(f["heat_flux_W_m2"], q)
    np.testing.assert_allclose(f["area"], mesh.areas)
    with pytest.raises(MeshError, match="has 3 values"):
        write_mesh(mesh, tmp_path / "x.vtu", fields={"cp": [1.0, 2.0, 3.0]})
    with pytest.raises(MeshError, match="only be written to VTU"):
        write_mesh(mesh, tmp_path / "x.stl", fields={"cp": cp})


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("a.tri", "3 1\n0 0 0\n1 0 0\n", "truncated"),
        ("b.tri", "x y\n", "must start with 'nVerts nTris'"),
        ("c.tri", "3 1\n0 0 0\n1 0 0\n0 1 0\n1 2 9\n", "index out of range"),
        ("d.tri", "3 1\n0 0 0\n1 0 nan\n0 1 0\n1 2 3\n", "NaN"),
        ("e.stl", "this is not an stl file at all", "e.stl"),
        ("f.obj", "v 0 0 0\nv 1 0 0\n", "f.obj"),
    ],
)
def test_malformed_files_give_one_line(tmp_path, name, text, message):
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(MeshError, match=message) as err:
        read_mesh(p)
    assert "\n" not in str(err.value)


def test_unknown_format_and_missing_file(tmp_path):
    with pytest.raises(MeshError, match="unknown mesh format 'ply'"):
        write_mesh(capsule(n_theta=8), tmp_path / "a.ply")
    with pytest.raises(MeshError, match="no such file"):
        read_mesh(tmp_path / "none.stl")


def test_vtu_names_its_tags_and_scalars_inside_the_file(tmp_path):
    from reentry.geometry.io import read_vtu_field_data

    mesh = capsule(n_theta=16)
    path = write_mesh(mesh, tmp_path / "c.vtu", field_data={"mach": 10.0, "alpha_rad": 0.5})
    assert not (tmp_path / "c.vtu.tags").exists()
    assert read_mesh(path).tag_names == mesh.tag_names
    assert read_vtu_field_data(path) == {"mach": 10.0, "alpha_rad": 0.5}
    with pytest.raises(MeshError, match="field data"):
        write_mesh(mesh, tmp_path / "c.obj", field_data={"mach": 10.0})


def test_vtu_of_before_reads_its_names_from_the_side_file(tmp_path):
    import re

    mesh = capsule(n_theta=16)
    path = write_mesh(mesh, tmp_path / "old.vtu")
    path.write_text(re.sub(r"<FieldData>.*?</FieldData>\n", "", path.read_text(), flags=re.S))
    assert "tag:" not in path.read_text()
    assert read_mesh(path).tag_names == ("tag_0", "tag_1", "tag_2", "tag_3")
    (tmp_path / "old.vtu.tags").write_text("\n".join(mesh.tag_names) + "\n")
    assert read_mesh(path).tag_names == mesh.tag_names
