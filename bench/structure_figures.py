"""Print the package's structure figures (issue "one step of structure").

Modules over 500 lines, functions over 100 lines, modules per folder, and the
exception classes defined in antnav/ with the root each derives from (its first
base outside the package, e.g. ``ValueError``). Reads the sources with ``ast``;
runs nothing of the package. Usage: ``python bench/structure_figures.py [ROOT]``.
"""

from __future__ import annotations

import ast
import sys
from collections import Counter
from pathlib import Path

MODULE_LINES = 500
FUNCTION_LINES = 100
FOLDER_MODULES = 20


def _functions(tree: ast.AST):
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node


def _base_names(node: ast.ClassDef) -> list[str]:
    names = []
    for base in node.bases:
        if isinstance(base, ast.Name):
            names.append(base.id)
        elif isinstance(base, ast.Attribute):
            names.append(base.attr)
    return names


def main(root: Path) -> None:
    files = sorted(root.rglob("*.py"))
    big_modules, long_functions = [], []
    per_folder: Counter[str] = Counter()
    classes: dict[str, list[str]] = {}
    where: dict[str, str] = {}
    for path in files:
        text = path.read_text()
        lines = len(text.splitlines())
        rel = path.relative_to(root.parent)
        per_folder[str(rel.parent)] += 1
        if lines > MODULE_LINES:
            big_modules.append((lines, str(rel)))
        tree = ast.parse(text)
        for fn in _functions(tree):
            length = fn.end_lineno - fn.lineno + 1
            if length > FUNCTION_LINES:
                long_functions.append((length, f"{rel}:{fn.name}"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef):
                classes[node.name] = _base_names(node)
                where[node.name] = str(rel)

    def is_exception(name: str, seen=()) -> bool:
        if name.endswith(("Error", "Exception", "Warning")) and name not in classes:
            return True
        return any(b not in seen and is_exception(b, (*seen, name)) for b in classes.get(name, []))

    def root_of(name: str) -> str:
        # The package's own topmost exception class on the first-base chain.
        bases = [b for b in classes.get(name, []) if b in classes]
        return root_of(bases[0]) if bases else name

    exceptions = sorted(n for n in classes if is_exception(n) and n not in ("Warning",))
    roots = Counter(root_of(n) for n in exceptions)
    print(f"modules over {MODULE_LINES} lines: {len(big_modules)}")
    for lines, name in sorted(big_modules, reverse=True):
        print(f"  {lines:5d}  {name}")
    print(f"functions over {FUNCTION_LINES} lines: {len(long_functions)}")
    for lines, name in sorted(long_functions, reverse=True):
        print(f"  {lines:5d}  {name}")
    print(f"folders (modules each; goal at most {FOLDER_MODULES}):")
    for folder, count in sorted(per_folder.items()):
        flag = "  over" if count > FOLDER_MODULES else ""
        print(f"  {count:3d}  {folder}{flag}")
    print(f"exception classes: {len(exceptions)}, distinct roots in the package: {len(roots)}")
    for name in exceptions:
        print(f"  {name:28s} {where[name]:40s} root {root_of(name)} (bases {classes[name]})")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "antnav"))
