"""The import rules of the design (DESIGN.md section 2; issue 12 item 7),
checked on the source with ``ast``, function-level imports included.

* The import graph of ``datcom_py``, ``parsers`` and ``comparisons`` has no
  cycle (``KNOWN_CYCLES`` lists the ones left, each with its reason).
* Model-level modules (``model``, ``results``, ``errors``, ``units``,
  ``namelists``, ``fortran_format``) import nothing of ours but each other;
  ``units`` and ``namelists`` are model level because the deck schema and
  the DIM conversion are part of what a deck means.
* ``geometry``, ``charts`` and ``methods`` never import ``report``,
  ``parsers``, ``comparisons`` or ``cli``; methods import only geometry,
  charts, atmosphere, units and errors of ours (and each other); geometry
  never imports methods.
* The engine never imports ``parsers``; the report never imports the
  engine; ``checks`` and the model level never import the report.
* ``parsers`` imports only the model level of ``datcom_py``; ``comparisons``
  never imports methods, geometry or charts; only ``datcom_py.cli`` ties
  the three packages together.
* No import inside a function, except of the heavy third-party modules
  kept off start-up (scipy, matplotlib, pandas, xarray) and the exceptions
  ``FUNCTION_LEVEL_EXCEPTIONS`` lists with their reasons. (The CLI's
  subcommand modules are loaded with ``importlib.import_module`` in
  ``datcom_py/cli/__init__.py``, which is not an import statement.)

Each list of exceptions may only shrink: an entry that no longer matches
the code fails the test, so it is removed when the code is fixed.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.support import REPO

PACKAGES = ("datcom_py", "parsers", "comparisons")
MODEL_LEVEL = {"datcom_py.model", "datcom_py.results", "datcom_py.errors", "datcom_py.units",
               "datcom_py.namelists", "datcom_py.fortran_format", "datcom_py"}
LOW = ("datcom_py.geometry", "datcom_py.charts", "datcom_py.methods")
FORBIDDEN_FOR_LOW = ("datcom_py.report", "parsers", "comparisons", "datcom_py.cli")
METHODS_MAY_IMPORT = ("datcom_py.geometry", "datcom_py.charts", "datcom_py.atmosphere", "datcom_py.units",
                      "datcom_py.errors", "datcom_py.methods")
HEAVY = ("scipy", "matplotlib", "pandas", "xarray")

# (module, what it imports) -> why it is allowed for now
METHOD_IMPORT_EXCEPTIONS = {
    "datcom_py.results": "the methods still mark printed columns with results.Flag (NDM/NA); "
                         "issue 12 item 2 gives them typed results instead",
}
# cycles left, as frozensets of modules -> why
KNOWN_CYCLES = {
    frozenset({"datcom_py.geometry.airfoils", "datcom_py.geometry.naca_classical"}):
        "airfoils.section_from_designation imports naca_classical, which builds airfoils.Section; "
        "outside the engine-layering change (geometry files), to be cut by moving the builder",
    frozenset({"datcom_py.stability.canonical_weights", "datcom_py.stability.weight_functions"}):
        "weight_functions.verdict imports canonical_weights, which imports its verdict names; "
        "outside the engine-layering change (stability files)",
}
# (module, imported module, or "*" for any) -> why a function-level import is left there
_OUTSIDE = "outside the engine-layering change; to hoist with that module's next change"
_CLI = ("a CLI subcommand module, reworked in parallel (exit-status contract); its imports run only "
        "when its command runs, which cli/__init__ already defers: to hoist after that merge")
FUNCTION_LEVEL_EXCEPTIONS = {
    ("datcom_py.checks", "datcom_py.units"): "the input checks are reworked in parallel; " + _OUTSIDE,
    ("datcom_py.checks", "datcom_py.flight"): "the input checks are reworked in parallel; " + _OUTSIDE,
    ("comparisons.validation.classical_wing", "datcom_py.errors"): _OUTSIDE,
    ("datcom_py.cli", "datcom_py"): "``--version`` reads datcom_py.__version__ (the package itself, "
                                    "already imported)",
    ("datcom_py.cli", "datcom_py.cli.run"): "a subcommand module, imported when the command line runs, "
                                            "not when datcom_py.cli is imported",
    ("datcom_py.cli", "datcom_py.errors"): _CLI.replace("a CLI subcommand module", "the CLI"),
    **{(f"datcom_py.cli.{name}", "*"): _CLI
       for name in ("check", "convert", "parity", "run", "sections", "stability", "validate")},
    ("datcom_py.results", "importlib"): "Results' export methods load datcom_py.export when called "
                                        "(results is model level, the export is not); " + _OUTSIDE,
    ("datcom_py.geometry.airfoils", "datcom_py.geometry.naca_classical"):
        "the airfoils <-> naca_classical cycle (KNOWN_CYCLES)",
    ("datcom_py.geometry.naca_six", "datcom_py.geometry.naca_classical"): _OUTSIDE,
    ("datcom_py.report.planform", "datcom_py.report.static"): _OUTSIDE,
    ("datcom_py.report.planform", "datcom_py.report.auxiliary"): _OUTSIDE,
    ("datcom_py.stability.analysis", "datcom_py.stability.linear"): _OUTSIDE,
    ("datcom_py.stability.linear", "dataclasses"): _OUTSIDE,
    ("datcom_py.stability.weight_functions", "datcom_py.stability.canonical_weights"):
        "the canonical_weights <-> weight_functions cycle (KNOWN_CYCLES)",
}


def _modules() -> dict[str, tuple[Path, bool]]:
    """module name -> (path, is a package)."""
    out = {}
    for package in PACKAGES:
        for path in sorted((REPO / package).rglob("*.py")):
            parts = list(path.relative_to(REPO).with_suffix("").parts)
            is_package = parts[-1] == "__init__"
            out[".".join(parts[:-1] if is_package else parts)] = (path, is_package)
    return out


MODULES = _modules()


def _top_level_nodes(tree: ast.Module) -> set[int]:
    """ids of the import statements run when the module is imported (its
    body, and the bodies of module-level if/try blocks)."""
    ids, stack = set(), list(tree.body)
    while stack:
        node = stack.pop()
        ids.add(id(node))
        if isinstance(node, (ast.If, ast.Try)):
            stack += node.body + node.orelse + getattr(node, "finalbody", [])
            for handler in getattr(node, "handlers", []):
                stack += handler.body
    return ids


def _targets(module: str, is_package: bool, node) -> set[str]:
    """The modules an import statement names: ``from a.b import c`` names
    ``a.b.c`` when that is a module of ours, else ``a.b``."""
    if isinstance(node, ast.Import):
        return {a.name for a in node.names}
    base = node.module or ""
    if node.level:
        parts = module.split(".") if is_package else module.split(".")[:-1]
        parts = parts[:len(parts) - node.level + 1]
        base = ".".join(parts + ([node.module] if node.module else []))
    return {f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names}


def _ours(name: str) -> str | None:
    """The nearest module of ours that ``name`` is or lies in, else None."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def _imports(module: str) -> list[tuple[str, bool]]:
    """(imported module, at function level) for every import statement."""
    path, is_package = MODULES[module]
    tree = ast.parse(path.read_text(), str(path))
    top = _top_level_nodes(tree)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            for target in _targets(module, is_package, node):
                out.append((target, id(node) not in top))
    return out


IMPORTS = {module: _imports(module) for module in MODULES}
GRAPH = {module: {_ours(t) for t, _ in imports if _ours(t) not in (None, module)}
         for module, imports in IMPORTS.items()}


def _under(name: str, prefixes) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def _ours_imported(module: str) -> set[str]:
    return {t for t, _ in IMPORTS[module] if t.split(".")[0] in PACKAGES}


def strongly_connected(graph: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected components of more than one module (Tarjan,
    iterative)."""
    index, low, on_stack, stack, found, counter = {}, {}, set(), [], [], [0]
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter[0]
                    counter[0] += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = set()
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.add(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(component)
    return found


def test_the_cycle_finder_finds_a_cycle_through_a_function_level_import():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert strongly_connected(graph) == [{"a", "b", "c"}]
    assert strongly_connected({"a": {"b"}, "b": set()}) == []


def test_the_import_graph_has_no_cycle():
    cycles = {frozenset(c) for c in strongly_connected(GRAPH)}
    unknown = [sorted(c) for c in cycles if c not in KNOWN_CYCLES]
    assert not unknown, f"import cycles (function-level imports counted): {unknown}"
    fixed = [sorted(c) for c in KNOWN_CYCLES if c not in cycles]
    assert not fixed, f"no longer cycles, remove them from KNOWN_CYCLES: {fixed}"


def test_the_engine_layers_have_no_cycle():
    engine = {m: {t for t in targets if _under(t, ("datcom_py.engine",))}
              for m, targets in GRAPH.items() if _under(m, ("datcom_py.engine",))}
    assert strongly_connected(engine) == []


def _function_level(module: str) -> set[str]:
    return {t for t, inside in IMPORTS[module] if inside and t.split(".")[0] not in HEAVY}


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_import_inside_a_function(module):
    """Imports inside functions hide cycles; only heavy third-party modules
    (kept off start-up) and the listed exceptions may be imported there."""
    if (module, "*") in FUNCTION_LEVEL_EXCEPTIONS:
        return
    bad = {t for t in _function_level(module) if (module, t) not in FUNCTION_LEVEL_EXCEPTIONS}
    assert not bad, f"{module} imports {sorted(bad)} inside a function: import at the top"


def test_every_function_level_exception_is_still_needed():
    stale = [key for key in FUNCTION_LEVEL_EXCEPTIONS if key[0] not in MODULES
             or not (_function_level(key[0]) if key[1] == "*" else key[1] in _function_level(key[0]))]
    assert not stale, f"remove from FUNCTION_LEVEL_EXCEPTIONS: {stale}"


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_run_downhill(module):
    imported = _ours_imported(module)
    if module in MODEL_LEVEL - {"datcom_py"}:
        bad = {n for n in imported if n not in MODEL_LEVEL}
    elif _under(module, ("datcom_py.methods",)):
        bad = {n for n in imported if not _under(n, METHODS_MAY_IMPORT) and n not in METHOD_IMPORT_EXCEPTIONS}
    elif _under(module, ("datcom_py.geometry",)):
        bad = {n for n in imported if _under(n, FORBIDDEN_FOR_LOW + ("datcom_py.methods", "datcom_py.engine"))}
    elif _under(module, LOW):
        bad = {n for n in imported if _under(n, FORBIDDEN_FOR_LOW + ("datcom_py.engine",))}
    elif _under(module, ("datcom_py.engine",)):
        bad = {n for n in imported if _under(n, ("parsers", "comparisons", "datcom_py.cli", "datcom_py.report"))}
    elif _under(module, ("datcom_py.report",)):
        bad = {n for n in imported if _under(n, ("datcom_py.engine", "parsers", "comparisons", "datcom_py.cli"))}
    elif module in ("datcom_py.checks", "datcom_py.flight"):
        bad = {n for n in imported if _under(n, ("datcom_py.report", "datcom_py.engine", "parsers",
                                                 "comparisons", "datcom_py.cli"))}
    elif _under(module, ("parsers",)):
        bad = {n for n in imported if n.startswith("datcom_py") and n not in MODEL_LEVEL}
    elif _under(module, ("comparisons",)):
        bad = {n for n in imported if _under(n, LOW + ("parsers", "datcom_py.cli"))}
    else:
        bad = set()
    assert not bad, f"{module} imports {sorted(bad)} against the design's import rules"


def test_every_method_import_exception_is_still_needed():
    used = {n for m in MODULES if _under(m, ("datcom_py.methods",)) for n in _ours_imported(m)}
    assert set(METHOD_IMPORT_EXCEPTIONS) <= used, "remove the unused METHOD_IMPORT_EXCEPTIONS"


def test_importing_the_package_and_cli_stays_light():
    """scipy, matplotlib and pandas are imported lazily, never at start-up."""
    import subprocess
    import sys

    code = ("import sys, datcom_py.cli, parsers.dcm, datcom_py.results, datcom_py.engine;"
            "print(','.join(m for m in ('scipy', 'matplotlib', 'pandas') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=REPO, check=True)
    assert out.stdout.strip() == ""
