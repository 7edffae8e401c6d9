"""The layer boundary of STYLE.md: core numerics never import the CLI, YAML or plotting."""

import subprocess
import sys


def test_core_imports_no_cli_yaml_or_plotting():
    code = (
        "import sys, srbdesign.core, srbdesign.core.integrator, srbdesign.core.sizing;"
        "bad=[m for m in ('typer','rich','yaml','matplotlib','click') if m in sys.modules];"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
