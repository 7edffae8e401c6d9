"""Build of the compiled integrator kernel; the project metadata is in pyproject.toml.

``srbdesign/core/_ckernel.c`` is built as an extension module (loaded with ctypes by
:mod:`srbdesign.core._kernel`). No ``-ffast-math`` and no floating-point contraction: the
event logic of the kernel depends on IEEE semantics.
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "srbdesign.core._ckernel",
            ["srbdesign/core/_ckernel.c"],
            extra_compile_args=["-O3", "-std=c99", "-ffp-contract=off"],
        )
    ],
)
