"""``python -m srbdesign`` and the ``srbdesign`` console script run the command-line tool.

``srbdesign --version`` alone is answered here, before the command line (typer and every
command's module) is imported: it prints what the typer option prints
(:func:`srbdesign.cli._version`; tests/cli/test_startup.py compares the two). Everything else
goes to :func:`srbdesign.cli.main`.
"""

import sys


def main() -> None:
    """Console-script entry point."""
    if sys.argv[1:] == ["--version"]:
        from srbdesign import __version__

        sys.stdout.write(f"srbdesign {__version__}\n")
        return
    from srbdesign.cli import main as cli_main

    cli_main()


if __name__ == "__main__":
    main()
