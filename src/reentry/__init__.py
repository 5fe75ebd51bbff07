"""reentry — conceptual design of reusable re-entry and hypersonic vehicles.

Layers (a module imports only from layers below it), see DESIGN.md:
0 ``constants``, ``units``; 1 ``atmosphere``, ``planet``, ``geometry``; 2 ``aero``, ``cfd``;
3 ``trajectory``, ``thermal``, ``mass``, ``corridor``; 4 ``guidance``, ``control``; 5 ``mdo``;
6 ``cli``, ``report``, ``cases``, ``config``.

The top-level API — :func:`load_case`, :func:`fly`, :func:`evaluate`, :func:`heat` (from
:mod:`reentry.cases.api`) and :class:`Vehicle` — is loaded on first use, so ``import reentry`` (and
``reentry --version``) loads no numerical library.
"""

from importlib import import_module

__version__ = "0.1.0"

#: public name → the module that defines it (imported on first access)
_API = {
    "load_case": "reentry.cases.api",
    "fly": "reentry.cases.api",
    "evaluate": "reentry.cases.api",
    "heat": "reentry.cases.api",
    "Vehicle": "reentry.geometry.vehicle",
}

__all__ = ["Vehicle", "__version__", "evaluate", "fly", "heat", "load_case"]


def __getattr__(name: str):
    if name in _API:
        return getattr(import_module(_API[name]), name)
    raise AttributeError(f"module 'reentry' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_API))
