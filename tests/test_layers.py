"""The layer boundary of STYLE.md: core numerics never import the CLI, YAML or plotting."""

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
    """Run-time check of the integrator, sizing and spectra (numba is no dependency any more:
    issue 10; the spectrum is numpy)."""
    code = (
        "import sys, srbdesign.core, srbdesign.core.integrator, srbdesign.core.sizing,"
        " srbdesign.core.spectrum;"
        "bad=[m for m in ('typer','rich','matplotlib','click','yaml','numba') if m in sys.modules];"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
