"""``reentry`` command line.

Conventions for every command: a human table by default, ``--json`` for machines, SI units with the
unit in each column or key name, degrees only where the name says ``_deg``; a user error (bad file, bad
value: any :class:`reentry.errors.ReentryError`) prints one line ``reentry: error: ...`` on stderr and
exits with status 2. Anything else is a bug and surfaces with its traceback.

Commands live in modules by family (:mod:`.geometry`, :mod:`.aero`, :mod:`.flight`, :mod:`.thermal`);
each registers its subparsers with ``set_defaults(func=...)``. Their numerical imports happen inside
the commands, so ``reentry --version`` and ``--help`` load no numerical library.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from reentry import __version__
from reentry.cli import aero, flight, geometry, study, thermal
from reentry.cli.common import EXIT_USER_ERROR
from reentry.errors import ReentryError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="reentry", description="Conceptual design of re-entry vehicles.")
    p.add_argument("--version", action="version", version=f"reentry {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for module in (geometry, aero, flight, thermal, study):
        module.register(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_USER_ERROR
    try:
        return args.func(args)
    except ReentryError as exc:
        print(f"reentry: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR


if __name__ == "__main__":
    raise SystemExit(main())
