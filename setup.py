"""Build of the optional C integrator kernel; the project metadata is in pyproject.toml.

``srbdesign/core/_ckernel.c`` is built as a limited-API (abi3) extension: it uses no Python C
API at all (``srbdesign.core._kernel`` loads it with ctypes), so one wheel serves every
CPython >= 3.10 on a platform. The floating-point contract (IEEE double, no fused
multiply-add, no fast-math) is stated by pragmas in the source; the flags below say the same
to each compiler family. Where no compiler works the build says so and the install goes on
without the extension: srbdesign then runs the same algorithm in Python (slower).
"""

import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

#: floating-point contract per compiler family (see the pragmas in _ckernel.c)
FLAGS = {
    "msvc": ["/O2", "/fp:precise"],
    "unix": ["-O3", "-std=c99", "-ffp-contract=off", "-fno-fast-math"],
    "mingw32": ["-O3", "-std=c99", "-ffp-contract=off", "-fno-fast-math"],
}
#: speed only (GCC and Clang): unrolled, scalar loops. The kernel's loops are 4-30 iterations
#: long, where vector prologues cost more than they save (one exact harmonic run 0.91 -> 0.88
#: ms); neither changes a floating-point operation, so the bits are the same. A compiler that
#: refuses them builds without them.
SPEED_FLAGS = {"unix": ["-funroll-loops", "-fno-tree-vectorize"],
               "mingw32": ["-funroll-loops", "-fno-tree-vectorize"]}

FAILED = """
*** srbdesign: the C kernel could not be built ({error}).
*** The install goes on without it: srbdesign will use its Python kernel (same results, about
*** 100 times slower) and say so once on stderr. For the fast kernel install a C compiler
*** (gcc or clang; on Windows "Microsoft C++ Build Tools") and reinstall srbdesign.
"""


class OptionalBuildExt(build_ext):
    """build_ext with per-compiler flags that never fails the install."""

    def build_extension(self, ext):
        kind = self.compiler.compiler_type
        contract = FLAGS.get(kind, [])
        attempts = [contract + SPEED_FLAGS[kind], contract] if kind in SPEED_FLAGS else [contract]
        for i, flags in enumerate(attempts):
            ext.extra_compile_args = flags
            try:
                super().build_extension(ext)
                return
            except Exception as exc:  # any compiler or linker failure: without the speed flags,
                if i + 1 == len(attempts):  # then fall back to the Python kernel, loudly
                    print(FAILED.format(error=f"{type(exc).__name__}: {exc}"), file=sys.stderr)

    def run(self):
        try:
            super().run()
        except Exception as exc:  # no compiler found at all
            print(FAILED.format(error=f"{type(exc).__name__}: {exc}"), file=sys.stderr)

    def get_export_symbols(self, ext):
        # a ctypes library, not a Python module: export srb_integrate, not PyInit__ckernel
        return ext.export_symbols


setup(
    ext_modules=[
        Extension(
            "srbdesign.core._ckernel",
            ["srbdesign/core/_ckernel.c"],
            # the fragments _ckernel.c includes (definitions, one translation unit: *.inc.c,
            # docs/kernel.md), in its include order
            depends=[f"srbdesign/core/_ckernel_{name}.inc.c" for name in (
                "closed_form", "events", "record", "taylor", "harmonic", "stop", "vertical", "preslip")],
            export_symbols=["srb_integrate", "srb_integrate_harmonic", "srb_integrate_vertical",
                            "srb_abi_version", "srb_struct_size", "srb_vertical_struct_size"],
            py_limited_api=True,
        ),
        # the exact response-spectrum filter of a history with jumps (platform spectra)
        Extension(
            "srbdesign.core._cspectrum",
            ["srbdesign/core/_cspectrum.c"],
            export_symbols=["srb_history_spectrum", "srb_history_rotd100", "srb_spectrum_abi"],
            py_limited_api=True,
        ),
    ],
    cmdclass={"build_ext": OptionalBuildExt},
    options={"bdist_wheel": {"py_limited_api": "cp310"}},
)
