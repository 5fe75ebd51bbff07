"""Seeded mutations of TOML case files, as a hostile but realistic user makes them: deleted or renamed
keys, wrong types, 0, negatives, 1e300, 5e-324, NaN/inf, huge integers, deep nesting, empty arrays,
truncated files, invalid UTF-8."""

from __future__ import annotations

import random
import re

VALUES = ["0", "-1", "1e300", "-1e300", "5e-324", "nan", "inf", "-inf", "1" + "0" * 400, '"text"', "[]",
          "true", "{}", "[1, 2]", '"' + "x" * 5000 + '"', "[" * 300 + "]" * 300]  # fmt: skip

_ASSIGN = re.compile(r"^(\s*)([A-Za-z_][\w.-]*)(\s*=\s*)(.+)$")


def mutate(text: str, rng: random.Random) -> bytes:
    """One mutation of ``text``."""
    lines = text.splitlines()
    assigns = [i for i, line in enumerate(lines) if _ASSIGN.match(line)]
    kind = rng.randrange(9)
    if kind <= 3 and assigns:  # a value replaced
        i = rng.choice(assigns)
        m = _ASSIGN.match(lines[i])
        lines[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{rng.choice(VALUES)}"
    elif kind == 4 and assigns:  # a key deleted
        del lines[rng.choice(assigns)]
    elif kind == 5 and assigns:  # a key renamed
        i = rng.choice(assigns)
        m = _ASSIGN.match(lines[i])
        lines[i] = f"{m.group(1)}{m.group(2)}_x{m.group(3)}{m.group(4)}"
    elif kind == 6:  # truncated
        cut = rng.randrange(max(len(text), 1))
        return text[:cut].encode()
    elif kind == 7:  # invalid UTF-8 somewhere
        data = bytearray(text.encode())
        data.insert(rng.randrange(len(data) + 1), 0xFF)
        return bytes(data)
    elif assigns:  # a number scaled by a power of ten, or its sign flipped
        i = rng.choice(assigns)
        m = _ASSIGN.match(lines[i])
        try:
            v = float(m.group(4).split("#")[0])
            lines[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{v * rng.choice([-1, 1e3, 1e-3, 1e9])!r}"
        except ValueError:
            lines[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{rng.choice(VALUES)}"
    return "\n".join(lines).encode()
