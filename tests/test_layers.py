"""The layer boundaries of STYLE.md, checked statically over every module.

Order (a module may import only its own layer and those below it):
units, errors, options, value_checks, budgets, exports < core < io < design < report < study < cli
(report sits below study because the batch runner writes the report and its figures).
typer/rich only in cli/, YAML only in io/, matplotlib only in report/; no module
imports another module's private ``_names``.

Names and circles (say it once above the core): a module's basename occurs once in the package,
except a ``cli/<command>.py`` and the step of the same name it calls; no import cycle, counting
function-local and TYPE_CHECKING imports; no source file (Python or C) over 600 lines; no
typer flag declared inline that ``srbdesign.options.OPTIONS`` defines, beyond today's list."""

import ast
import subprocess
import sys
from pathlib import Path

CORE = Path(__file__).resolve().parents[1] / "srbdesign" / "core"
FORBIDDEN = {"typer", "rich", "yaml", "matplotlib", "click", "srbdesign.cli", "srbdesign.io"}


def test_core_sources_import_no_cli_yaml_plotting_or_io():
    """Static check of every import statement under srbdesign/core."""
    for path in CORE.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for name in names:
                assert not any(name == f or name.startswith(f + ".") for f in FORBIDDEN), (path.name, name)


def test_core_loads_no_cli_yaml_plotting_or_numba_at_run_time():
    """Run-time check of the integrator, sizing and spectra (numba is no dependency: the
    spectrum is numpy)."""
    code = (
        "import sys, srbdesign.core, srbdesign.core.integrator, srbdesign.core.beta_search,"
        " srbdesign.core.spectrum;"
        "bad=[m for m in ('typer','rich','matplotlib','click','yaml','numba') if m in sys.modules];"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


PKG = CORE.parent
#: layer of each top-level name under srbdesign; a module outside these is an error
LAYERS = {"units": 0, "errors": 0, "options": 0, "value_checks": 0, "budgets": 0, "exports": 0, "core": 1, "io": 2, "design": 3, "report": 4,
          "study": 5, "cli": 6}
ONLY_IN = {"typer": ("cli",), "rich": ("cli",), "click": ("cli",), "yaml": ("io",),
           "matplotlib": ("report",)}


def _modules():
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG).with_suffix("")
        yield path, rel.parts


def _layer(parts) -> int:
    return LAYERS[parts[0]]


def test_every_module_has_a_layer():
    stray = ["/".join(parts) for _, parts in _modules()
             if parts not in (("__init__",), ("__main__",)) and parts[0] not in LAYERS]
    assert stray == []


def _imports(path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, []
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module, [a.name for a in node.names]


def test_every_module_imports_only_downward():
    bad = []
    for path, parts in _modules():
        if parts == ("__init__",) or parts == ("__main__",):
            continue  # the package's public API and entry point
        own = _layer(parts)
        for module, _names in _imports(path):
            if module == "srbdesign":
                names_layers = [0]  # __version__
            elif module.startswith("srbdesign."):
                names_layers = [_layer(module.split(".")[1:])]
            else:
                names_layers = []
            if any(layer > own for layer in names_layers):
                bad.append(f"{'/'.join(parts)} imports {module}")
    assert bad == []


def test_third_party_libraries_stay_in_their_layer():
    bad = []
    for path, parts in _modules():
        for module, _ in _imports(path):
            top = module.split(".")[0]
            if top in ONLY_IN and parts[0] not in ONLY_IN[top]:
                bad.append(f"{'/'.join(parts)} imports {top}")
    assert bad == []


def test_no_module_imports_private_names_of_another():
    bad = []
    for path, parts in _modules():
        for module, names in _imports(path):
            same_package = module.split(".")[:2] == ["srbdesign", parts[0]] and len(parts) > 1
            if module.startswith("srbdesign") and not same_package:
                bad += [f"{'/'.join(parts)}: {module}.{n}" for n in names if n.startswith("_")
                        and not n.startswith("__")]
    assert bad == []


def test_no_module_over_600_lines():
    """STYLE.md: no module over ~500 lines, 600 at most."""
    long = {"/".join(parts): n for path, parts in _modules()
            if (n := len(path.read_text().splitlines())) > 600}
    assert long == {}


#: The Python kernel twins import one way: the helpers they share are public names of the leaves
#: ``_pycommon`` (restoring force, event time) and ``_pytaylor`` (the twin of
#: ``_ckernel_taylor.inc.c``); ``_pystop`` and ``_pypreslip`` import only leaves (and preslip stop),
#: ``_pykernel`` imports them, ``_pyharmonic`` and ``_pyvertical`` import ``_pykernel``. No exemption.
#: C files over 600 lines awaiting a split: none left (the kernel's fragments, ``*.inc.c``, are
#: split along its seams, docs/kernel.md), and none may come back.
C_SPLIT_LATER: set[str] = set()


def test_basenames_are_unique_across_layers():
    """Each basename once, except ``cli/<command>.py`` and the step of that name (``cli/sweep.py``
    parses and prints, ``study/sweep.py`` computes): the pairing is total and predictable."""
    commands = {p.stem for p in (PKG / "cli").glob("*.py")} & set(_command_names())
    by_name: dict[str, list[str]] = {}
    for _path, parts in _modules():
        if parts[-1] not in ("__init__", "__main__"):
            by_name.setdefault(parts[-1], []).append("/".join(parts))
    repeated = {name: where for name, where in by_name.items() if len(where) > 1
                and not (name in commands and len(where) == 2 and f"cli/{name}" in where)}
    assert repeated == {}


def _command_names() -> list[str]:
    """The top-level commands of the CLI (``analyze``, ``records``, ``run``, ``size``, ...)."""
    import typer

    from srbdesign.cli import app

    return [name.replace("-", "_") for name in typer.main.get_command(app).commands]


def _module_names() -> dict[str, Path]:
    out = {}
    for path, parts in _modules():
        name = ".".join(("srbdesign", *parts))
        out[name.removesuffix(".__init__")] = path
    return out


def _import_graph() -> dict[str, set[str]]:
    """Every ``srbdesign`` import of every module, wherever it stands (function bodies and
    TYPE_CHECKING blocks included); ``from package import module`` counts as the module."""
    modules = _module_names()

    def owner(name: str) -> str:
        while name not in modules and "." in name:
            name = name.rsplit(".", 1)[0]
        return name

    graph: dict[str, set[str]] = {m: set() for m in modules}
    for name, path in modules.items():
        for node in ast.walk(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [owner(a.name) for a in node.names if a.name.startswith("srbdesign")]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
                    package = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                    base = f"{package}.{base}" if base else package
                if base.startswith("srbdesign"):
                    targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else owner(base)
                               for a in node.names]
            graph[name] |= {t for t in targets if t != name}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[set[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[set[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.add(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(component)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_cycles():
    cycles = _cycles(_import_graph())
    assert cycles == []


def test_the_cycle_finder_finds_a_cycle():
    """The check above can fail: a two-module and a three-module circle are found."""
    graph = {"a": {"b"}, "b": {"a"}, "c": {"d"}, "d": {"e"}, "e": {"c", "a"}, "f": set()}
    assert sorted(map(sorted, _cycles(graph))) == [["a", "b"], ["c", "d", "e"]]


def test_no_private_name_imported_from_another_module():
    """Also within one package (the rule above exempts same-package imports); importing a
    package's own private module (``from srbdesign.core import _kernel``) is not a private name."""
    modules = _module_names()
    bad = []
    for name, path in modules.items():
        for module, names in _imports(path):
            if module.startswith("srbdesign"):
                bad += [f"{name}: {module}.{n}" for n in names if n.startswith("_") and not n.startswith("__")
                        and f"{module}.{n}" not in modules]
    assert bad == []


def test_no_c_source_over_600_lines():
    long = {p.name: n for p in sorted((PKG / "core").glob("*.[ch]"))
            if p.name not in C_SPLIT_LATER and (n := len(p.read_text().splitlines())) > 600}
    assert long == {}


#: Flags that OPTIONS defines but a command still declares inline (each comes from
#: cli/common.option, with its one help text): none left, and none may come back.
INLINE_FLAGS_TODAY: dict[str, set[str]] = {}


def _inline_flags(path: Path) -> set[str]:
    """Names (``--x-y`` -> ``x_y``) of ``typer.Option("--x-y", ...)`` calls with a literal flag."""
    from srbdesign.options import OPTIONS

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "Option"
                and isinstance(node.func.value, ast.Name) and node.func.value.id == "typer"):
            for arg in node.args:
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str) and arg.value.startswith("--"):
                    name = arg.value[2:].replace("-", "_")
                    if name in OPTIONS:
                        found.add(name)
    return found


def test_no_new_inline_flag_that_options_defines():
    new = {p.name: sorted(extra) for p in sorted((PKG / "cli").glob("*.py"))
           if (extra := _inline_flags(p) - INLINE_FLAGS_TODAY.get(p.name, set()))}
    assert new == {}
    # and the list says what is left: a flag moved to OPTIONS leaves it
    stale = {name: sorted(left) for name, flags in INLINE_FLAGS_TODAY.items()
             if (left := flags - _inline_flags(PKG / "cli" / name))}
    assert stale == {}
