"""The record of a study run in SQLite: every evaluation written as it completes, so a killed run resumes
without re-evaluating anything recorded.

Points are keyed by the exact bits of their design vector; the run remembers the study's fingerprint and
seed and refuses to resume a different study (its records would be stale).
"""

from __future__ import annotations

import sqlite3
from collections.abc import Iterator, Sequence
from pathlib import Path

from reentry.errors import InputError
from reentry.mdo.study import StudyRecord, record_from_json, record_to_json

SCHEMA = """
CREATE TABLE IF NOT EXISTS run (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations (
    point TEXT PRIMARY KEY,
    seq INTEGER NOT NULL,
    generation INTEGER NOT NULL,
    feasible INTEGER NOT NULL,
    reason TEXT,
    seconds REAL NOT NULL,
    record TEXT NOT NULL
);
"""


def point_key(x: Sequence[float]) -> str:
    """The exact bits of a design vector (``float.hex``): equal keys, equal points."""
    return ",".join(float(v).hex() for v in x)


class Recorder:
    """An open run record. ``meta``: what identifies the run (study fingerprint, seed, algorithm…);
    opening an existing file with other meta is refused, with the first difference named."""

    def __init__(self, path: str | Path, meta: dict[str, str], resume: bool = False) -> None:
        self.path = Path(path)
        if self.path.exists() and not resume:
            raise InputError("output", f"{self.path} exists: resume it (--resume) or choose another folder")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.db = sqlite3.connect(self.path)
        # write-ahead log, synced at checkpoints: a commit survives a kill of the process (not a power cut)
        self.db.execute("PRAGMA journal_mode=WAL")
        self.db.execute("PRAGMA synchronous=NORMAL")
        self.db.executescript(SCHEMA)
        old = dict(self.db.execute("SELECT key, value FROM run").fetchall())
        if old:
            for k, v in meta.items():
                if old.get(k) != v:
                    raise InputError(
                        "resume",
                        f"{self.path} records another run ({k} {old.get(k)!r}, now {v!r}); not resumed",
                    )
        else:
            self.db.executemany("INSERT INTO run VALUES (?, ?)", sorted(meta.items()))
            self.db.commit()
        self._cache = {
            k: record_from_json(r) for k, r in self.db.execute("SELECT point, record FROM evaluations")
        }

    def __len__(self) -> int:
        return len(self._cache)

    def get(self, x: Sequence[float]) -> StudyRecord | None:
        return self._cache.get(point_key(x))

    def add(self, rec: StudyRecord, generation: int) -> None:
        """Write one evaluation now (committed: a kill after this loses nothing of it)."""
        key = point_key(rec.x)
        if key in self._cache:
            return
        self.db.execute(
            "INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?)",
            (
                key,
                len(self._cache),
                generation,
                int(rec.feasible),
                rec.reason,
                rec.seconds,
                record_to_json(rec),
            ),
        )
        self.db.commit()
        self._cache[key] = rec

    def cached(self) -> Iterator[StudyRecord]:
        """The records held in memory (all of the run's, in no particular order)."""
        return iter(self._cache.values())

    def records(self) -> Iterator[StudyRecord]:
        for (text,) in self.db.execute("SELECT record FROM evaluations ORDER BY seq"):
            yield record_from_json(text)

    def meta(self) -> dict[str, str]:
        return dict(self.db.execute("SELECT key, value FROM run").fetchall())

    def close(self) -> None:
        self.db.close()


def open_record(path: str | Path) -> tuple[dict[str, str], list[StudyRecord]]:
    """Meta and records of a finished or running run file (read only)."""
    p = Path(path)
    if not p.is_file():
        raise InputError("run", f"{p} is not a run record")
    try:
        db = sqlite3.connect(f"file:{p}?mode=ro", uri=True)
        meta = dict(db.execute("SELECT key, value FROM run").fetchall())
        recs = [record_from_json(t) for (t,) in db.execute("SELECT record FROM evaluations ORDER BY seq")]
    except sqlite3.DatabaseError as exc:
        raise InputError("run", f"{p} is not a reentry run record ({exc})") from None
    db.close()
    return meta, recs
