"""Read a TOML case file and validate it into a :class:`~reentry.config.schema.CaseFile`, turning every
problem into one :class:`~reentry.config.errors.CaseFileError` line."""

from __future__ import annotations

import difflib
import tomllib
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from reentry.config.errors import CaseFileError
from reentry.config.schema import CaseFile


def load_case(path: str | Path) -> CaseFile:
    """Load and validate a case file; raise :class:`CaseFileError` (one line) on any problem."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise CaseFileError(str(path), "", f"cannot read file ({exc.strerror})") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise CaseFileError(str(path), "", "not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as exc:
        raise CaseFileError(str(path), "", f"invalid TOML: {exc}") from None
    except RecursionError:
        raise CaseFileError(str(path), "", "invalid TOML: arrays or tables nested too deeply") from None
    return parse_case(data, str(path))


def parse_case(data: dict[str, Any], source: str = "<case>") -> CaseFile:
    """Validate an already-parsed mapping."""
    try:
        return CaseFile.model_validate(data)
    except ValidationError as exc:
        raise validation_error(exc, source) from None
    except (OverflowError, RecursionError) as exc:
        # a number beyond any float, or nesting beyond the validator's depth: a bad file, not a bug
        what = "a number too large" if isinstance(exc, OverflowError) else "values nested too deeply"
        raise CaseFileError(source, "", f"{what} ({exc})") from None


def _key_path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _model_at(loc: tuple[Any, ...], root: type[BaseModel] = CaseFile) -> type[BaseModel] | None:
    """The pydantic model class that holds the key at ``loc`` (for listing allowed keys)."""
    model: type[BaseModel] | None = root
    for part in loc[:-1]:
        if model is None or isinstance(part, int):
            return None
        field = model.model_fields.get(str(part))
        if field is None:
            return None
        ann = field.annotation
        candidates = [ann, *getattr(ann, "__args__", ())]
        model = next((a for a in candidates if isinstance(a, type) and issubclass(a, BaseModel)), None)
    return model


def _description(loc: tuple[Any, ...], root: type[BaseModel] = CaseFile) -> str | None:
    model = _model_at(loc, root)
    if model is None or not loc:
        return None
    field = model.model_fields.get(str(loc[-1]))
    return field.description if field else None


#: the parts of a pydantic error location that name a union branch or validator, not a key of the file
_BRANCHES = ("list[", "tuple[", "dict[", "function-", "literal[")
#: branch names matched whole: a prefix match would take the key ``integration`` for the branch ``int``
_WHOLE_BRANCHES = ("bool", "int", "float", "str", "none", "lax-or-strict", "json-or-python")


def _is_branch(part: str) -> bool:
    return part.startswith(_BRANCHES) or part in _WHOLE_BRANCHES or part.startswith(("int[", "float["))


def _quoted(value: Any, limit: int = 60) -> str:
    """A bad value as the message quotes it: at most ``limit`` characters."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 1]}… ({len(text)} characters)"


def validation_error(
    exc: ValidationError, source: str, root: type[BaseModel] = CaseFile, prefix: tuple[Any, ...] = ()
) -> CaseFileError:
    """One :class:`CaseFileError` line for a pydantic error of model ``root`` found at key ``prefix`` of a
    file (e.g. a family's parameters at ``("vehicle", "parameters")``)."""
    errors = exc.errors(include_url=False)
    err = errors[0]
    loc = tuple(p for p in err["loc"] if not (isinstance(p, str) and _is_branch(p)))
    # a union's branches each report the same key: one problem, said once
    errors = [
        e for e in errors if tuple(p for p in e["loc"] if not (isinstance(p, str) and _is_branch(p))) != loc
    ]
    errors.insert(0, err)
    key = _key_path(prefix + loc)
    kind = err["type"]
    if kind == "extra_forbidden":
        model = _model_at(loc, root)
        names = list(model.model_fields) if model else []
        close = difflib.get_close_matches(str(loc[-1]) if loc else "", names, n=3, cutoff=0.6)
        shown = ", ".join(names[:12]) + (f", … ({len(names)} keys)" if len(names) > 12 else "")
        msg = "unknown key" + (f" (allowed here: {shown})" if names else "")
        if close:
            msg = f"unknown key; did you mean {' or '.join(close)}?"
    elif kind == "missing":
        desc = _description(loc, root)
        msg = "missing required key" + (f" ({desc})" if desc else "")
    else:
        msg = err["msg"].removeprefix("Value error, ")
        if "input" in err and not isinstance(err["input"], dict):
            msg += f", got {_quoted(err['input'])}"
        desc = _description(loc, root) if kind != "literal_error" else None
        if desc:
            msg += f"; expected {desc}"
    more = len(errors) - 1
    if more:
        msg += f" (and {more} more problem{'s' if more > 1 else ''})"
    return CaseFileError(source, key, msg)
