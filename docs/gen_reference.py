"""Write the generated pages of the documentation: the case-file reference from the pydantic schemas, the
command-line reference from the argparse parser and one page per package from its module docstrings.

Run before ``mkdocs build`` (``make docs`` does): ``python docs/gen_reference.py [DOCS_DIR]``. The pages
are written under ``DOCS_DIR/reference/`` and ``DOCS_DIR/packages/`` (default: ``docs/pages``, the
``docs_dir`` of ``docs/mkdocs.yml``).
"""

from __future__ import annotations

import argparse
import ast
import re
import sys
import types
import typing
from pathlib import Path

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from reentry.cli.main import _parser
from reentry.config.schema import CaseFile

ROOT = Path(__file__).resolve().parent / "pages"
SOURCE = Path(__file__).resolve().parents[1] / "src" / "reentry"

#: the packages with a page, in reading order, with a one-line role
PACKAGES = {
    "geometry": "meshes, vehicle families and the `Vehicle`",
    "atmosphere": "standard and exponential atmospheres",
    "planet": "Earth, gravity and coordinates",
    "aero": "pressure methods, friction, panel methods, databases, trim",
    "cfd": "OpenFOAM cases for a high-fidelity check",
    "trajectory": "equations of motion, integrators, results",
    "thermal": "heating, conduction, TPS design",
    "mass": "mass models and closure",
    "corridor": "the entry flight corridor",
    "guidance": "guidance laws",
    "control": "trim along the path and attitude control",
    "mdo": "evaluation of a design, studies, optimizers",
}

# a unit in brackets at the end of a description, or named by a key's suffix
_BRACKET = re.compile(r"\[([^\[\],]+)\]")
_SUFFIX_UNITS = {
    "_deg": "deg",
    "_m": "m",
    "_m_s": "m/s",
    "_m_s2": "m/s²",
    "_kg": "kg",
    "_kg_m3": "kg/m³",
    "_K": "K",
    "_s": "s",
    "_Pa": "Pa",
    "_g": "g",
    "_deg_s": "deg/s",
    "_m2": "m²",
    "_W_m2": "W/m²",
    "_J_kgK": "J/(kg K)",
    "_W_mK": "W/(m K)",
}


def unit_of(name: str, info: FieldInfo) -> str:
    """The unit of a key: the last bracket of its description, else its name's suffix, else ``—``."""
    found = _BRACKET.findall(info.description or "")
    if found:
        return found[-1]
    for suffix in sorted(_SUFFIX_UNITS, key=len, reverse=True):
        if name.endswith(suffix):
            return _SUFFIX_UNITS[suffix]
    return "—"


_SIGNS = {"gt": ">", "ge": "≥", "lt": "<", "le": "≤", "min_length": "length ≥", "max_length": "length ≤"}


def _items_bounds(annotation) -> str:
    """Bounds on the items of a list or tuple key (``list[Angle]``): ``each ≥ -360, ≤ 360``."""
    for arg in typing.get_args(annotation):
        if typing.get_origin(arg) is typing.Annotated:
            inner = bounds_of(FieldInfo.from_annotation(arg))
            if inner != "—":
                return f"each {inner}"
        elif typing.get_args(arg):
            found = _items_bounds(arg)
            if found:
                return found
    return ""


def bounds_of(info: FieldInfo) -> str:
    """The numeric and length bounds pydantic enforces on a key, e.g. ``> 0, ≤ 1``."""
    signs = _SIGNS
    parts = []
    if not info.metadata and info.annotation is not None:
        found = _items_bounds(info.annotation)
        if found:
            return found
    for meta in info.metadata:
        for attr, sign in signs.items():
            value = getattr(meta, attr, None)
            if value is not None:
                parts.append(f"{sign} {value:g}" if isinstance(value, float) else f"{sign} {value}")
    return ", ".join(parts) or "—"


def default_of(info: FieldInfo) -> str:
    if info.is_required():
        return "**required**"
    if info.default_factory is not None:
        value = info.default_factory()
    else:
        value = info.default
    if value is PydanticUndefined:
        return "—"
    if isinstance(value, BaseModel):
        return "(table)"
    return f"`{value!r}`"


def type_of(annotation) -> str:
    """A short readable type: ``float``, ``str | None``, one of literal values."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Literal:
        return "one of " + ", ".join(f"`{a}`" for a in args)
    if origin in (typing.Union, types.UnionType):
        return " | ".join(type_of(a) for a in args)
    if origin is typing.Annotated:
        return type_of(args[0])
    if origin is not None:
        inner = ", ".join(type_of(a) for a in args)
        return f"{getattr(origin, '__name__', str(origin))}[{inner}]"
    if annotation is type(None):
        return "none"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return "table"
    return getattr(annotation, "__name__", str(annotation))


def nested_models(annotation) -> list[tuple[type[BaseModel], str]]:
    """The tables a key holds: (model, how it is written: ``""`` table, ``"[]"`` array of tables,
    ``".<name>"`` a table of tables)."""
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [(annotation, "")]
    if origin in (typing.Union, types.UnionType, typing.Annotated):
        return [m for a in args for m in nested_models(a)]
    if origin is list and args:
        return [(m, "[]") for m, _ in nested_models(args[0])]
    if origin is dict and len(args) == 2:
        return [(m, ".<name>") for m, _ in nested_models(args[1])]
    return []


def _cell(text: str) -> str:
    return " ".join(text.split()).replace("|", "\\|")


def model_section(model: type[BaseModel], key: str, out: list[str], seen: set[str]) -> None:
    """One table of a model's keys under heading ``[key]``, then its nested tables."""
    if key in seen:
        return
    seen.add(key)
    doc = (model.__doc__ or "").strip()
    out += [f"## `[{key}]`" if key else "## top level", ""]
    if doc:
        out += [" ".join(doc.split()), ""]
    out += ["| key | type | unit | default | bounds | description |", "|---|---|---|---|---|---|"]
    children = []
    for name, info in model.model_fields.items():
        sub = nested_models(info.annotation)
        full = f"{key}.{name}" if key else name
        row = [
            f"`{full}`",
            type_of(info.annotation),
            unit_of(name, info),
            default_of(info),
            bounds_of(info),
            info.description or ("see below" if sub else ""),
        ]
        out.append("| " + " | ".join(_cell(c) for c in row) + " |")
        children += [(m, full + suffix) for m, suffix in sub]
    out.append("")
    for m, k in children:
        model_section(m, k, out, seen)


def case_file_page() -> str:
    out = [
        "# Case-file reference",
        "",
        "Generated from the pydantic schemas of `reentry.config` by `docs/gen_reference.py`; do not edit.",
        "Every key with a unit says so in its name (`alpha_deg`, `nose_radius_m`); unknown keys, NaN and",
        "infinity are errors. `[a.b]` is a TOML table, `[[a.b]]` (written `a.b[]` here) an array of tables.",
        "",
    ]
    model_section(CaseFile, "", out, set())
    return "\n".join(out)


def _subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def _help_of(parser: argparse.ArgumentParser, name: str) -> str:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for choice in action._choices_actions:
                if choice.dest == name:
                    return choice.help or ""
    return ""


def _option_row(action: argparse.Action) -> str | None:
    if isinstance(action, argparse._HelpAction | argparse._VersionAction):
        return None
    names = ", ".join(f"`{s}`" for s in action.option_strings) or f"`{action.metavar or action.dest}`"
    takes = action.nargs != 0
    value = "" if not takes else (action.metavar or action.dest.upper())
    if takes and action.choices and not action.metavar:
        value = "{" + ",".join(map(str, action.choices)) + "}"
    if isinstance(value, tuple):
        value = " ".join(value)
    if action.nargs in ("*", "+") and takes:
        value += " …"
    default = action.default
    shown = "" if default in (None, False, argparse.SUPPRESS) or not takes else f"`{default}`"
    help_text = (action.help or "") % {"default": default} if action.help else ""
    return (
        "| " + " | ".join(_cell(c) for c in (names, f"`{value}`" if value else "", shown, help_text)) + " |"
    )


def cli_page() -> str:
    root = _parser()
    out = [
        "# Command-line reference",
        "",
        "Generated from the argparse parser of `reentry.cli.main` by `docs/gen_reference.py`; do not edit.",
        "`reentry COMMAND --help` prints the same.",
        "",
    ]
    for name, sub in _subcommands(root).items():
        out += [f"## `reentry {name}`", ""]
        text = _help_of(root, name) or sub.description or ""
        if text:
            out += [_cell(text), ""]
        out += ["```text", sub.format_usage().strip(), "```", ""]
        rows = [r for r in map(_option_row, sub._actions) if r]
        if rows:
            out += ["| argument | value | default | description |", "|---|---|---|---|", *rows, ""]
    return "\n".join(out)


def _docstring(path: Path) -> str:
    return ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""


def _markdown(doc: str) -> str:
    """Sphinx roles (``:func:`x```) as code; RST double backticks already read as markdown code."""
    return re.sub(r":(?:func|class|mod|meth|attr|data):`~?([^`]+)`", r"`\1`", doc)


def package_page(name: str, role: str) -> str:
    folder = SOURCE / name
    out = [f"# `reentry.{name}` — {role}", ""]
    init = folder / "__init__.py"
    if init.exists():
        out += [_markdown(_docstring(init)), ""]
    out += [
        "Generated from the module docstrings by `docs/gen_reference.py`: each states what the module",
        "computes, its validity range and its references.",
        "",
    ]
    for path in sorted(folder.rglob("*.py")):
        if path.name == "__init__.py" or path.name.startswith("_"):
            continue
        doc = _docstring(path)
        if doc:
            module = ".".join(path.relative_to(SOURCE.parent).with_suffix("").parts)
            out += [f"## `{module}`", "", _markdown(doc), ""]
    return "\n".join(out)


def generate(docs: Path = ROOT) -> list[Path]:
    """Write the generated pages under ``docs``; return their paths."""
    pages = {
        docs / "reference" / "case-file.md": case_file_page(),
        docs / "reference" / "cli.md": cli_page(),
    }
    for name, role in PACKAGES.items():
        if (SOURCE / name).is_dir():
            pages[docs / "packages" / f"{name}.md"] = package_page(name, role)
    for path, text in pages.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text.rstrip() + "\n", encoding="utf-8")
    return list(pages)


if __name__ == "__main__":
    for p in generate(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT):
        print(p)
