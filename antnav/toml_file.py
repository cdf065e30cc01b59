"""Input files in TOML (suites, studies): read once, keys checked by one rule.

Every problem is raised as the caller's error class (a :class:`FileError`: ``SuiteError``,
``StudyError``) naming the file and the key: ``(file)`` when it cannot be read, ``(syntax)``
when it is no TOML, else the dotted key (``search.trials``).
"""

from __future__ import annotations

import codecs
import tomllib
from pathlib import Path

from antnav.errors import AntnavError

__all__ = ["BOM_PROBLEM", "FileError", "check_table", "is_type", "read_toml", "type_name"]

_TYPE_NAMES = {
    str: "a string",
    int: "an integer",
    float: "a number",
    list: "a list",
    dict: "a table",
    bool: "true or false",
}


#: TOML forbids a byte-order mark; editors on some systems add one.
BOM_PROBLEM = (
    "starts with a UTF-8 byte-order mark (BOM, bytes EF BB BF), which TOML does not allow; "
    "save the file as UTF-8 without BOM"
)


class FileError(AntnavError, ValueError):
    """An input file is invalid; the message names the file and the key."""

    def __init__(self, path: Path | str, key: str, problem: str):
        self.path = Path(path)
        self.key = key
        self.problem = problem
        super().__init__(f"{path}: {key}: {problem}")


def read_toml(path: Path, error: type[FileError]) -> dict:
    """The parsed TOML of ``path``; ``error(path, "(file)" | "(syntax)", problem)`` when it
    cannot be read, starts with a byte-order mark, is no UTF-8 text, or is no valid TOML."""
    try:
        raw = Path(path).read_bytes()
        if raw.startswith(codecs.BOM_UTF8):
            raise error(path, "(file)", BOM_PROBLEM)
        return tomllib.loads(raw.decode("utf-8"))
    except OSError as problem:
        raise error(path, "(file)", f"cannot read: {problem.strerror or problem}") from None
    except UnicodeDecodeError as problem:
        raise error(
            path, "(file)", f"not a UTF-8 text file (byte {problem.start}: {problem.reason})"
        ) from None
    except tomllib.TOMLDecodeError as problem:
        raise error(path, "(syntax)", f"not valid TOML: {problem}") from None


def is_type(value, expected) -> bool:
    """Whether ``value`` is of ``expected`` (a type or a tuple of types); TOML's true and
    false are no integers."""
    types = expected if isinstance(expected, tuple) else (expected,)
    if isinstance(value, bool):
        return bool in types
    return isinstance(value, types)


def type_name(expected) -> str:
    """ "an integer", "a string or a list": ``expected`` in words."""
    types = expected if isinstance(expected, tuple) else (expected,)
    return " or ".join(_TYPE_NAMES.get(t, t.__name__) for t in types)


def check_table(
    table: dict,
    keys: dict,
    fail,
    where: str = "",
    required: tuple[str, ...] = (),
) -> None:
    """Every key of ``table`` known to ``keys`` (key -> type) and of its type, every
    ``required`` key present; else ``fail(key, problem)`` (which raises), the key dotted
    under ``where``."""
    prefix = f"{where}." if where else ""
    for key, value in table.items():
        if key not in keys:
            fail(f"{prefix}{key}", f"unknown key (known: {', '.join(sorted(keys)) or 'none'})")
        if not is_type(value, keys[key]):
            fail(f"{prefix}{key}", f"expected {type_name(keys[key])}, got {value!r}")
    for key in required:
        if key not in table:
            fail(f"{prefix}{key}", "missing (required)")
