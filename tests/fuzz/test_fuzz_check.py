"""Fuzzed case files through ``reentry check`` (seeded): every one either validates (exit 0) or is refused
with one line on stderr (exit 2) — never a traceback, an internal error, or a line echoing a megabyte."""

from __future__ import annotations

import functools
import random
import sys
from pathlib import Path

import reentry.cli.main as cli
from reentry.cli.main import main

sys.path.insert(0, str(Path(__file__).parent))
from mutate import mutate

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").rglob("*.toml"))
RUNS = 2000


def test_fuzzed_example_files_through_check(tmp_path, capsys, monkeypatch):
    # one parser for the 2,000 runs: building it (16 subparsers, gettext look-ups) was half of this test's
    # 10 CPU-s, and it is the same parser for every input; parsing and the command run as in main
    monkeypatch.setattr(cli, "_parser", functools.cache(cli._parser))
    rng = random.Random(20261217)
    texts = [p.read_text() for p in EXAMPLES]
    assert len(texts) >= 20
    outcomes = {0: 0, 2: 0}
    for k in range(RUNS):
        src = rng.randrange(len(texts))
        path = tmp_path / f"case_{k % 7}.toml"
        path.write_bytes(mutate(texts[src], rng))
        code = main(["check", str(path)])
        out = capsys.readouterr()
        assert code in (0, 2), (EXAMPLES[src].name, out.err)
        if code == 2:
            lines = out.err.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith("reentry: error:"), (EXAMPLES[src].name, out.err)
            assert len(lines[0]) <= 600, lines[0][:200]
        outcomes[code] += 1
    assert outcomes[0] > 50 and outcomes[2] > 500  # both outcomes really exercised
