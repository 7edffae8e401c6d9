"""``python -m srbdesign`` and the ``srbdesign`` console script run the command-line tool.

``srbdesign --version`` alone is answered here, before the command line (typer and every
command's module) is imported: it prints what the typer option prints
(:func:`srbdesign.cli._version`; tests/cli/test_startup.py compares the two). Everything else
goes to :func:`srbdesign.cli.main`.

The command-line process runs numpy's OpenBLAS on one thread unless the environment says
otherwise (docs/performance.md, "What a command imports"): OpenBLAS starts a thread per core
when numpy is imported, which costs a command more than its arithmetic, and srbdesign's
numerics call no BLAS routine (the C kernel, element-wise numpy, ``einsum`` without BLAS), so
no number depends on it. Set here, in the entry point of the tool (its worker processes
inherit it), never on importing the library.

It also collects cyclic garbage every 100 000 new container objects rather than 700: a
command's start-up makes some 45 000 (modules, classes, functions), nearly all kept to the end,
and the collector tracing them again and again (60-70 collections) took 5-10 % of a command's
time. Garbage is still collected (at most 100 000 young objects wait: a few MB); no output
depends on when.
"""

import gc
import os
import sys

#: the collector's first threshold in the command-line process (CPython's default is 700)
GC_THRESHOLD = 100_000

#: the variables OpenBLAS reads its thread count from, in its order: one given is obeyed
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")


def main() -> None:
    """Console-script entry point."""
    if sys.argv[1:] == ["--version"]:
        from srbdesign import __version__

        sys.stdout.write(f"srbdesign {__version__}\n")
        return
    if not any(name in os.environ for name in BLAS_THREAD_VARIABLES):
        os.environ["OPENBLAS_NUM_THREADS"] = "1"  # before numpy is imported (by the command)
    gc.set_threshold(GC_THRESHOLD, *gc.get_threshold()[1:])
    from srbdesign.cli import main as cli_main

    cli_main()


if __name__ == "__main__":
    main()
