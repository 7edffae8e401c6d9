"""The layer boundaries of STYLE.md, checked statically over every module.

Order (a module may import only its own layer and those below it):
units, errors, options, budgets < core < io < design < report < study < cli
(report sits below study because the batch runner writes the report and its figures).
typer/rich only in cli/, YAML only in io/, matplotlib only in report/; no module
imports another module's private ``_names``."""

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
LAYERS = {"units": 0, "errors": 0, "options": 0, "budgets": 0, "core": 1, "io": 2, "design": 3, "report": 4,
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
