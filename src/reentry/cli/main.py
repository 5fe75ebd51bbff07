"""``reentry`` command line.

Conventions for every command: a human table by default, ``--json`` for machines, SI units with the
unit in each column or key name, degrees only where the name says ``_deg``; a user error (bad file, bad
value: any :class:`reentry.errors.ReentryError`) prints one line ``reentry: error: ...`` on stderr and
exits with status 2; an unexpected error prints one line ``reentry: internal error: ...`` naming the
file its traceback was written to and exits with status 1; Ctrl-C exits 130; warnings are printed once
each, after the result or the error line, never before it.

Commands live in modules by family (:mod:`.geometry`, :mod:`.aero`, :mod:`.flight`, :mod:`.thermal`);
each registers its subparsers with ``set_defaults(func=...)``. Their numerical imports happen inside
the commands, so ``reentry --version`` and ``--help`` load no numerical library.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import traceback
import warnings
from collections.abc import Sequence
from pathlib import Path

from reentry import __version__
from reentry.cli import aero, flight, geometry, study, thermal, trajopt
from reentry.cli.common import EXIT_USER_ERROR
from reentry.errors import ReentryError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="reentry", description="Conceptual design of re-entry vehicles.")
    p.add_argument("--version", action="version", version=f"reentry {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for module in (geometry, aero, flight, thermal, study, trajopt):
        module.register(sub)
    return p


EXIT_INTERNAL = 1
EXIT_INTERRUPTED = 130


def _warnings(caught: list[warnings.WarningMessage]) -> None:
    """Each distinct warning of the run as one line on stderr (after the result or the error line)."""
    seen = set()
    for w in caught:
        text = " ".join(str(w.message).split())
        if text not in seen:
            seen.add(text)
            print(f"reentry: warning: {text[:300]}", file=sys.stderr)


def _internal_error(exc: BaseException) -> int:
    """An unexpected error: one line naming it and where its full traceback was written (exit 1)."""
    log = Path(tempfile.gettempdir()) / f"reentry-error-{os.getpid()}.log"
    try:
        log.write_text("".join(traceback.format_exception(exc)))
        where = f"traceback in {log}"
    except OSError:
        where = "traceback not written"
    msg = " ".join(str(exc).split())[:200]
    print(f"reentry: internal error: {type(exc).__name__}: {msg} ({where})", file=sys.stderr)
    return EXIT_INTERNAL


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_USER_ERROR
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        try:
            code = args.func(args)
        except ReentryError as exc:
            print(f"reentry: error: {' '.join(str(exc).split())}", file=sys.stderr)
            code = EXIT_USER_ERROR
        except KeyboardInterrupt:
            print(
                "reentry: interrupted (finished work is kept where the command records it)", file=sys.stderr
            )
            return EXIT_INTERRUPTED
        except BrokenPipeError:
            # the reader went away (``| head``): say nothing more, as command-line tools do
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 0
        except Exception as exc:
            code = _internal_error(exc)
    _warnings(caught)
    return code


if __name__ == "__main__":
    raise SystemExit(main())
