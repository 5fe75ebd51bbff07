"""Outputs written safely: the previous good file survives a write that fails half-way; an output that
cannot be written is refused before any work."""

from __future__ import annotations

import pytest

from reentry.errors import InputError
from reentry.files import atomic_path, check_writable


def test_a_failed_write_leaves_the_previous_file_whole(tmp_path):
    out = tmp_path / "db.nc"
    out.write_text("the previous good result")
    with pytest.raises(RuntimeError), atomic_path(out) as tmp:
        tmp.write_text("half a new res")
        raise RuntimeError("killed during the write")
    assert out.read_text() == "the previous good result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["db.nc"]  # no temporary left behind
    with atomic_path(out) as tmp:
        tmp.write_text("new")
    assert out.read_text() == "new"


def test_unwritable_outputs_are_refused_before_the_work(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        check_writable(tmp_path / "nonexistent" / "db.nc")
    with pytest.raises(InputError, match="is a folder"):
        check_writable(tmp_path)
    assert check_writable(tmp_path / "ok.nc") == tmp_path / "ok.nc"


def test_temporaries_of_killed_writers_are_removed_by_the_next_write(tmp_path):
    """A writer killed with kill -9 leaves its temporary (nothing can remove it then); the next successful
    write of the same file removes it, but not the temporary of a writer still running, nor other files."""
    import os
    import subprocess
    import sys

    out = tmp_path / "db.nc"
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True)
    dead_pid = int(dead.stdout)
    orphan = tmp_path / f".db.nc.{dead_pid}.tmp.nc"
    orphan.write_bytes(b"CDF\x01 torn")
    alive = tmp_path / f".db.nc.{os.getppid()}.tmp.nc"  # a writer that still runs
    alive.write_bytes(b"being written")
    other = tmp_path / ".other.nc.1.tmp.nc"
    other.write_bytes(b"another file's")
    with atomic_path(out) as tmp:
        tmp.write_text("new")
    assert out.read_text() == "new"
    assert not orphan.exists() and alive.exists() and other.exists()
