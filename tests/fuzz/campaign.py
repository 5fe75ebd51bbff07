"""The fuzz campaign's commands: which example files each takes, the fast settings it runs with, and
one mutated run through :func:`reentry.cli.main.main` (shared by the tests and ``bench_fuzz.py``)."""

from __future__ import annotations

import random
import re
from pathlib import Path

from mutate import mutate

#: command -> (example folders it takes, extra command-line arguments)
COMMANDS = {
    "geometry": (("vehicles",), ["--json"]),
    "aero": (("vehicles",), ["--mach", "5", "--alpha", "0:10:5", "--json"]),
    "simulate": (("cases",), ["--json"]),
    "heating": (("cases",), ["--json"]),
}
#: the short flight of the fuzzed simulate and heating runs [s]
SHORT_FLIGHT_S = 60.0


def _short(text: str) -> str:
    """A case file's text with its flight cut to :data:`SHORT_FLIGHT_S` and a coarse conduction step."""
    text = re.sub(r"(?m)^time_max_s\s*=.*$", "", text)
    text = re.sub(r"(?m)^time_step_s\s*=.*$", "", text)
    if re.search(r"(?m)^\[mission.stop\]", text):
        text = re.sub(r"(?m)^\[mission.stop\]$", f"[mission.stop]\ntime_max_s = {SHORT_FLIGHT_S}", text)
    else:
        text += f"\n[mission.stop]\ntime_max_s = {SHORT_FLIGHT_S}\n"
    if re.search(r"(?m)^\[thermal\]", text):
        text = re.sub(r"(?m)^\[thermal\]$", "[thermal]\ntime_step_s = 5.0", text)
    return text


def prepared_texts(examples: Path, command: str) -> list[tuple[Path, str]]:
    """(path, text) of every example file the command takes, with fast settings for flights."""
    folders, _ = COMMANDS[command]
    out = []
    for folder in folders:
        for p in sorted(q for q in (examples / folder).glob("*.toml") if not q.name.startswith("fuzz_")):
            text = p.read_text()
            if command in ("simulate", "heating"):
                if "[mission]" not in text or "[vehicle]" not in text:
                    continue
                text = _short(text)
            out.append((p, text))
    return out


def outcome(command: str, path: Path, text: str, rng: random.Random, k: int, main, capsys):
    """One mutated copy of ``text`` beside ``path`` (so relative files resolve) through ``command``:
    (exit status, stdout, stderr)."""
    target = path.with_name(f"fuzz_{k % 5}_{path.name}")
    target.write_bytes(mutate(text, rng))
    _, extra = COMMANDS[command]
    code = main([command, str(target), *extra])
    out = capsys.readouterr()
    return code, out.out, out.err
