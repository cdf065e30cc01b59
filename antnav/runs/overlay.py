"""Suite files as overlays: ``extends = "table1"`` lays a file's keys over another suite's.

A suite file may name the suite it extends, by shipped name (``"table1"``,
``"physics/table1_dynamic"``: a file of the shipped suites' folder) or by a path ending in
``.toml`` (relative to the extending file). Its own keys then go over the base's: tables
merge key by key (at every depth), anything else (a string, a number, an array) replaces the
base's value, and ``name`` and ``description`` are never inherited: they say what this file
runs (an overlay without a name is named by its file; one without a description is
described as the suite it extends and the keys it sets).
A base may extend another in turn.

What a suite file resolves to is plain suite data (no ``extends``), the only form the suite
validation (:func:`antnav.runs.suite.suite_from_data`) and a suite's output folder
(suite.toml, suite.json) ever see, so a folder written from a file before overlays existed
resumes from the overlay that replaced the file.
"""

from __future__ import annotations

from pathlib import Path

import antnav
from antnav.toml_file import FileError, read_toml
from antnav.toml_text import dumps
from antnav.world.vocabulary import is_world_path

#: The key naming the suite a file extends.
EXTENDS = "extends"
#: Keys a file never inherits from the suite it extends.
OWN_KEYS = ("name", "description")
#: Where a wheel keeps the shipped suites, inside the package.
PACKAGED_DIR = "suites"


def suites_folder() -> Path | None:
    """The folder holding the shipped suites: the package's copy (a wheel), else the
    checkout's ``tasks/`` (an editable install or the source tree); None when neither."""
    package = Path(antnav.__file__).resolve().parent
    if (package / PACKAGED_DIR).is_dir():
        return package / PACKAGED_DIR
    checkout = package.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "tasks").is_dir():
        return checkout / "tasks"
    return None


def merged(base: dict, over: dict) -> dict:
    """``over`` laid on ``base``: tables merge key by key at every depth, any other value
    of ``over`` (arrays included) replaces the base's. Neither argument is changed."""
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = value
    return out


def base_path(path: Path, value, error: type[FileError]) -> Path:
    """The file ``extends = value`` of suite file ``path`` names (see the module docstring);
    ``error(path, "extends", ...)`` when it is no string or names no file."""
    if not isinstance(value, str) or not value.strip():
        raise error(path, EXTENDS, f"expected a suite name or a .toml path, got {value!r}")
    if value.endswith(".toml"):
        found = Path(value) if Path(value).is_absolute() else path.parent / value
        if not found.is_file():
            raise error(path, EXTENDS, f"no such file {value!r} (relative to {path.parent})")
        return found
    folder = suites_folder()
    found = None if folder is None else folder / f"{value}.toml"
    if found is None or not found.is_file():
        where = "no shipped suites here" if folder is None else f"no {value}.toml in {folder}"
        raise error(
            path, EXTENDS, f"no shipped suite {value!r} ({where}; a file is named by its .toml)"
        )
    return found


def resolved_data(path: Path | str, error: type[FileError]) -> dict:
    """The suite data of file ``path`` with its ``extends`` chain resolved (no ``extends``
    left); ``error`` (a :class:`FileError` naming the file and key) for an unreadable file,
    a base that cannot be found, or a chain that comes back to a file it passed."""
    path = Path(path)
    data = read_toml(path, error)
    seen = [path.resolve()]
    layers = [data]
    where = path
    while EXTENDS in layers[-1]:
        base = base_path(where, layers[-1][EXTENDS], error)
        if base.resolve() in seen:
            chain = " -> ".join(p.name for p in [*seen, base.resolve()])
            raise error(path, EXTENDS, f"the suites extend one another in a circle: {chain}")
        seen.append(base.resolve())
        base_data = _anchored(read_toml(base, error), base)
        for own in OWN_KEYS:  # the file's own, never inherited
            base_data.pop(own, None)
        layers.append(base_data)
        where = base
    out: dict = {}
    for layer in reversed(layers):
        out = merged(out, layer)
    out.pop(EXTENDS, None)
    if len(layers) > 1 and "description" not in data:
        sets = ", ".join(sorted(k for k in data if k != EXTENDS))
        out["description"] = f"Extends {data[EXTENDS]!r}, setting {sets or 'nothing'}."
    return out


def _anchored(data: dict, path: Path) -> dict:
    """A base's world files made absolute, so that they name the same file from the
    extending suite's folder (a world path is relative to the file that names it)."""
    world = data.get("world")
    if isinstance(world, str | list):
        entries = world if isinstance(world, list) else [world]
        anchored = [
            str((path.parent / w).resolve())
            if isinstance(w, str) and is_world_path(w) and not Path(w).is_absolute()
            else w
            for w in entries
        ]
        data = {**data, "world": anchored if isinstance(world, list) else anchored[0]}
    return data


def resolved_text(path: Path | str, error: type[FileError]) -> str:
    """The text a suite's output folder keeps as suite.toml: the file itself, or, for an
    overlay, its resolved data as TOML (never ``extends``: the folder stands alone)."""
    path = Path(path)
    data = read_toml(path, error)
    if EXTENDS not in data:
        return path.read_text()
    header = f"{path.name} resolved: the suite it extends with its own keys laid over."
    return dumps(resolved_data(path, error), header)
