"""The import graph between suspkit's packages, read from the sources (ast over
suspkit/, cli/ and web/, every import statement, function-level ones included;
those under ``if TYPE_CHECKING:`` are type names only and do not count).

A node is a package of suspkit (``suspkit.design``, ``suspkit.cli`` ...) or a
top-level module (``suspkit.vehicle``). No node may reach itself through the imports
of others, except through the cycles docs/architecture.md lists as remaining
(:data:`REMAINING`, each by the import that closes it): a new cycle fails here, and
so does a listed one that is gone (then strike it from the list and the docs)."""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"suspkit": "suspkit", "cli": "suspkit.cli", "web": "suspkit.web"}

#: (importing node, imported node) edges that close the remaining cycles, as listed in
#: docs/architecture.md ("Import graph").
REMAINING: set[tuple[str, str]] = set()


def modules() -> dict[str, Path]:
    """Module name -> file of every module of suspkit, the CLI and the viewer."""
    out = {}
    for folder, package in FOLDERS.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            parts = path.relative_to(ROOT / folder).with_suffix("").parts
            parts = parts[:-1] if parts[-1] == "__init__" else parts
            out[".".join((package, *parts))] = path
    return out


def node(module: str) -> str:
    """The graph node of a module: its package below suspkit, or the module itself."""
    return ".".join(module.split(".")[:2])


def imported(tree: ast.Module) -> list[str]:
    """Every module name an import statement names (``from a import b``: ``a.b`` and
    ``a``), outside ``if TYPE_CHECKING:`` blocks."""
    typing_only = {id(sub) for n in ast.walk(tree)
                   if isinstance(n, ast.If) and "TYPE_CHECKING" in ast.dump(n.test)
                   for sub in ast.walk(n)}
    names = []
    for n in ast.walk(tree):
        if id(n) in typing_only:
            continue
        if isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
            names += [f"{n.module}.{a.name}" for a in n.names] + [n.module]
        elif isinstance(n, ast.Import):
            names += [a.name for a in n.names]
    return names


def edges() -> dict[str, dict[str, set[str]]]:
    """node -> imported node -> the importing modules (the package ``suspkit`` itself,
    whose ``__init__`` only re-exports lazily, is no node)."""
    mods = modules()
    out: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
    for name, path in mods.items():
        source = node(name)
        for target in imported(ast.parse(path.read_text(encoding="utf-8"))):
            if target in mods and node(target) not in (source, "suspkit"):
                out[source][node(target)].add(name)
    return out


def cycles(graph: dict[str, dict[str, set[str]]]) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in list(graph):
        if v not in index:
            visit(v)
    return found


def test_no_cycle_between_packages_but_the_listed_ones():
    graph = edges()
    pruned = {a: {b: m for b, m in targets.items() if (a, b) not in REMAINING}
              for a, targets in graph.items()}
    found = cycles(pruned)
    detail = [f"{a} -> {b} ({', '.join(sorted(graph[a][b]))})"
              for component in found for a in component for b in component
              if b in pruned.get(a, {})]
    assert not found, "import cycles between packages:\n" + "\n".join(detail)


def test_every_listed_cycle_is_still_there():
    graph = edges()
    for a, b in REMAINING:
        assert b in graph.get(a, {}), f"{a} no longer imports {b}: strike it from REMAINING"
        assert any(a in component and b in component for component in cycles(graph)), \
            f"{a} -> {b} closes no cycle any more: strike it from REMAINING"


def test_the_walk_sees_a_function_level_import_and_skips_type_checking():
    tree = ast.parse("def f():\n    from suspkit.loads import kc\n"
                     "from typing import TYPE_CHECKING\n"
                     "if TYPE_CHECKING:\n    from suspkit.design import chain\n")
    assert "suspkit.loads.kc" in imported(tree)
    assert not any(name.startswith("suspkit.design") for name in imported(tree))
    assert cycles({"a": {"b": set()}, "b": {"c": set()}, "c": {"a": set()}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b": set()}, "b": {}}) == []
