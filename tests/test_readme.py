"""The README's promises: its top-level API example runs, its command table is one table (no blank line
inside) and every command it lists is one ``reentry`` accepts."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_readme_api_example_runs(monkeypatch, capsys):
    """The example run in this process from the repository root, as a user runs it there (a fresh
    interpreter's ``import reentry`` is test_top_level_api_is_lazy's)."""
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    (example,) = [b for b in blocks if "import reentry\n" in b]
    assert len(example.strip().splitlines()) <= 10
    monkeypatch.chdir(ROOT)
    exec(compile(example, "README.md", "exec"), {"__name__": "__main__"})
    assert "Mach threshold" in capsys.readouterr().out


def test_top_level_api_is_lazy():
    code = "import sys, reentry\nassert callable(reentry.fly)\nprint('numpy' in sys.modules)"
    r = subprocess.run(
        [sys.executable, "-c", "import sys, reentry; print('numpy' in sys.modules)"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert r.stdout.strip() == "False"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "True"


def test_command_table_is_one_table_of_real_commands():
    from reentry.cli.main import _parser

    section = README[README.index("| command | what it does |") :]
    table = section[: section.index("\n\n")].splitlines()
    assert all(line.startswith("|") for line in table)
    listed = {m.group(1) for line in table if (m := re.match(r"\| `reentry (\w+)", line))}
    sub = next(a for a in _parser()._actions if a.dest == "command")
    assert listed == set(sub.choices)  # every command listed, and only those that exist
    # each flag the table shows for a command is one its parser knows
    for line in table[2:]:
        m = re.match(r"\| `reentry (\w+) ([^`]*)`", line)
        if not m:
            continue
        known = {o for a in sub.choices[m.group(1)]._actions for o in a.option_strings}
        for flag in re.findall(r"(?<![\w-])(--?[a-z][\w-]*)", m.group(2)):
            assert flag in known, (m.group(1), flag)
