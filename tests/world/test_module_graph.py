"""The world layer's modules import each other without a cycle, function-level imports too."""

from __future__ import annotations

import ast
from pathlib import Path

import antnav.world

WORLD = Path(antnav.world.__file__).parent


def _imports() -> dict[str, set[str]]:
    graph = {}
    for path in WORLD.rglob("*.py"):
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            else:
                continue
            deps |= {n for n in names if n.startswith("antnav.world.")}
        parts = path.relative_to(WORLD).with_suffix("").parts
        name = ".".join(("antnav.world", *parts)).removesuffix(".__init__")
        graph[name] = deps
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    done: set[str] = set()

    def visit(node: str, path: list[str]) -> list[str] | None:
        if node in path:
            return [*path[path.index(node) :], node]
        if node in done:
            return None
        for dep in sorted(graph.get(node, ())):
            found = visit(dep, [*path, node])
            if found:
                return found
        done.add(node)
        return None

    for start in sorted(graph):
        found = visit(start, [])
        if found:
            return found
    return None


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_world_modules_import_each_other_without_a_cycle():
    graph = _imports()
    assert {"antnav.world.assembly", "antnav.world.worlds"} <= set(graph)
    assert "antnav.world.mjcf.conventions" in graph["antnav.world.assembly"]
    assert _cycle(graph) is None
