"""Writing output files safely (layer 0): to a temporary file beside the target, renamed over it only
once complete, so a kill during the write never destroys the previous good file; and a check, before
any work, that an output can be written at all."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

from reentry.errors import InputError


def check_writable(path: str | Path, name: str = "output") -> Path:
    """``path`` as a Path if a file can be created there (its folder exists and is writable), else a
    one-line :class:`InputError` naming it — to be called before a long computation, not after."""
    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    if p.is_dir():
        raise InputError(name, f"{p} is a folder, not a file")
    if not folder.is_dir():
        raise InputError(name, f"{p}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise InputError(name, f"{p}: folder {folder} is not writable")
    return p


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` to write to; on success it replaces ``path`` (an atomic
    rename), on failure it is removed and ``path`` is left as it was."""
    target = Path(path)
    tmp = target.with_name(f".{target.name}.{os.getpid()}.tmp{target.suffix}")
    try:
        yield tmp
        tmp.replace(target)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
