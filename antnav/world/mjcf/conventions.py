"""MJCF conventions of a world: which geom is which object class, the floor (MODEL R5, R9).

The conventions of a world file (``antnav/models/worlds/*.xml`` and a user's own file):

- lengths in metres at the scale of MODEL R1 (1 u = 0.1 m);
- each geom's object class (MODEL R5) comes from its default class: the geom's ``class``, else
  the ``childclass`` of its nearest body that has one, counting every class it is nested in;
  a class named ``repulsive`` or ``attractive`` decides. Without one, the geom's name (else its
  body's name) decides by prefix: ``wall``, ``obstacle``, ``repulsive`` / ``target``,
  ``attractive``. Never the colour;
- targets are mocap bodies, one target per body (MODEL R8); repulsive objects are static;
- every object crosses the robot's sensor plane; the floor is a plane geom; other geoms must be
  visual only (``contype="0" conaffinity="0"``);
- three start poses ``<custom><numeric name="start_K" data="x y heading"/>``, K = 0, 1, 2,
  x and y in metres, heading in degrees counter-clockwise from +x (MODEL R9).

Both the assembly (:mod:`antnav.world.assembly`) and the world loader
(:mod:`antnav.world.worlds`) read them from here.
"""

from __future__ import annotations

from pathlib import Path

from dm_control import mjcf

from antnav.world.arenas import build_arena
from antnav.world.errors import WorldError
from antnav.world.families import FamilyParams

__all__ = [
    "ATTRACTIVE",
    "ATTRACTIVE_PREFIXES",
    "REPULSIVE",
    "REPULSIVE_PREFIXES",
    "classify",
    "is_floor",
    "object_class",
    "read_mjcf",
]

REPULSIVE = "repulsive"
ATTRACTIVE = "attractive"
REPULSIVE_PREFIXES = ("repulsive", "wall", "obstacle")
ATTRACTIVE_PREFIXES = ("attractive", "target")


def read_mjcf(path: Path | FamilyParams):
    """A world's dm_control ``mjcf`` tree: a family's, built from its parameters (MODEL R25),
    or a world file's, parsed; any failure names the file."""
    if isinstance(path, FamilyParams):
        return build_arena(path)
    try:
        return mjcf.from_path(str(path))
    except Exception as error:  # lxml, schema and attribute errors all mean: not usable MJCF
        raise WorldError(f"{path}: cannot read the MJCF: {error}") from error


def _class_names(element) -> list[str]:
    """Default-class names that apply to a geom, nearest first (its class, then its parents)."""
    dclass = element.dclass
    node = element.parent
    while dclass is None and node is not None and node.tag == "body":
        dclass = node.childclass
        node = node.parent
    names = []
    while dclass is not None and dclass.tag == "default":
        if dclass.dclass is not None:
            names.append(dclass.dclass)
        dclass = dclass.parent
    return names


def _prefix_class(name: str | None) -> str | None:
    if not name:
        return None
    lowered = name.lower()
    if lowered.startswith(REPULSIVE_PREFIXES):
        return REPULSIVE
    if lowered.startswith(ATTRACTIVE_PREFIXES):
        return ATTRACTIVE
    return None


def object_class(geom) -> str | None:
    """Object class of a world geom from its default class or name, never its colour (MODEL R5).

    Returns ``"repulsive"``, ``"attractive"`` or None (floor, visual geoms).
    """
    for name in _class_names(geom):
        if name in (REPULSIVE, ATTRACTIVE):
            return name
    by_name = _prefix_class(geom.name)
    if by_name is None and geom.parent.tag == "body":
        by_name = _prefix_class(geom.parent.name)
    return by_name


def classify(root, path: Path) -> list[tuple[object, str | None]]:
    """Every world geom with its class (MODEL R5); unclassifiable collidable geoms are an error."""
    result = []
    for geom in root.find_all("geom"):
        cls = object_class(geom)
        if cls is None and not is_floor(geom) and not _is_visual(geom):
            label = geom.name or f"an unnamed geom in body {geom.parent.name!r}"
            raise WorldError(
                f"{path}: geom {label} is neither repulsive nor attractive: give it (or its "
                f"body) class 'repulsive' or 'attractive', or a name starting with one of "
                f"{', '.join(REPULSIVE_PREFIXES + ATTRACTIVE_PREFIXES)}; "
                f"or make it visual only with contype='0' conaffinity='0'"
            )
        result.append((geom, cls))
    return result


def _resolved(geom, attribute: str):
    """A geom attribute as MuJoCo resolves it: the geom's own, else its default classes'."""
    value = getattr(geom, attribute)
    if value is not None:
        return value
    dclass = geom.dclass
    node = geom.parent
    while dclass is None and node is not None and node.tag == "body":
        dclass = node.childclass
        node = node.parent
    while dclass is not None and dclass.tag == "default":
        if dclass.geom is not None and getattr(dclass.geom, attribute) is not None:
            return getattr(dclass.geom, attribute)
        dclass = dclass.parent
    root_default = geom.root.default
    if root_default.geom is not None and getattr(root_default.geom, attribute) is not None:
        return getattr(root_default.geom, attribute)
    return None


def is_floor(geom) -> bool:
    """True for a plane geom: the floor (or another plane), never an object."""
    return _resolved(geom, "type") == "plane"


def _is_visual(geom) -> bool:
    contype = _resolved(geom, "contype")
    conaffinity = _resolved(geom, "conaffinity")
    return contype == 0 and conaffinity == 0
