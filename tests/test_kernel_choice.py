"""Which integrator kernel runs: SRBDESIGN_KERNEL, and the one-time note for the slow fallback."""

from __future__ import annotations

import re
import shutil
import subprocess
import sysconfig

import pytest

from srbdesign.core import Harmonic, _kernel, make_bearing, simulate
from srbdesign.errors import SrbdesignError


@pytest.fixture
def no_c_kernel(monkeypatch):
    """Pretend the C extension was not built (as after an install without a compiler)."""
    monkeypatch.setattr(_kernel, "c_kernel_error", lambda: "the compiled kernel is not built")
    monkeypatch.setattr(_kernel, "_noted_slow", False)


def test_forced_python_is_silent(monkeypatch, capsys):
    monkeypatch.setenv(_kernel.ENV, "python")
    monkeypatch.setattr(_kernel, "_noted_slow", False)
    assert _kernel.backend() == "python"
    assert capsys.readouterr().err == ""


def test_fallback_says_so_once_and_how_to_get_the_fast_kernel(monkeypatch, capsys, no_c_kernel):
    monkeypatch.delenv(_kernel.ENV, raising=False)
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)
    h = Harmonic(3.0, 1.0, 1.0, 3.0, samples_per_cycle=50)
    simulate(b, h)
    simulate(b, h)
    err = capsys.readouterr().err
    assert err.count("slow Python integrator kernel") == 1
    assert "pip install --force-reinstall" in err


def test_forced_c_without_the_extension_is_an_error(monkeypatch, no_c_kernel):
    monkeypatch.setenv(_kernel.ENV, "c")
    with pytest.raises(SrbdesignError, match="SRBDESIGN_KERNEL=c but the compiled kernel is not built"):
        _kernel.backend()


def test_unknown_choice_is_an_error(monkeypatch):
    monkeypatch.setenv(_kernel.ENV, "fortran")
    with pytest.raises(SrbdesignError, match="SRBDESIGN_KERNEL='fortran': expected 'c', 'python' or 'auto'"):
        _kernel.backend()


@pytest.fixture
def fresh_load(monkeypatch):
    """Forget the loaded kernel so that the next call loads (and checks) the library again."""
    for name, value in (("_c_function", None), ("_c_harmonic", None), ("_c_error", None),
                        ("_noted_slow", False)):
        monkeypatch.setattr(_kernel, name, value)
    monkeypatch.delenv(_kernel.ENV, raising=False)


def stale_library(tmp_path, source: str) -> str:
    """A shared library built from ``source`` (a stand-in for an old _ckernel*.so), or skip."""
    cc = shutil.which(sysconfig.get_config_var("CC").split()[0] if sysconfig.get_config_var("CC") else "cc")
    if cc is None:
        pytest.skip("no C compiler to build a stand-in stale library")
    src, lib = tmp_path / "old.c", tmp_path / "_ckernel.abi3.so"
    src.write_text(source)
    subprocess.run([cc, "-shared", "-fPIC", str(src), "-o", str(lib)], check=True)
    return str(lib)


def test_stale_version_falls_back_naming_the_file(monkeypatch, capsys, fresh_load):
    """A library built for another interface version is never called: the Python kernel runs,
    and the one note names the stale file and how to rebuild it."""
    if _kernel.c_kernel_error() is not None:
        pytest.skip("the C kernel is not built")
    path = _kernel.extension_path()
    monkeypatch.setattr(_kernel, "_c_function", None)
    monkeypatch.setattr(_kernel, "ABI_VERSION", _kernel.ABI_VERSION + 1)
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)
    h = Harmonic(3.0, 1.0, 1.0, 3.0, samples_per_cycle=50)
    simulate(b, h)
    simulate(b, h)
    assert _kernel.backend() == "python"
    err = capsys.readouterr().err
    assert err.count("slow Python integrator kernel") == 1
    assert f"{path} is a stale build of the C kernel" in err
    assert f"this srbdesign needs {_kernel.ABI_VERSION}" in err
    assert "python setup.py build_ext --inplace" in err


def test_stale_library_without_version_is_refused_under_forced_c(monkeypatch, tmp_path, fresh_load):
    """An old build (before srb_abi_version existed; its srb_integrate would read the structs
    with another layout) is refused with SRBDESIGN_KERNEL=c, naming the file."""
    lib = stale_library(tmp_path, "int srb_integrate(void *p, void *r) { return 0; }\n"
                                  "int srb_integrate_harmonic(void *p, void *h, void *r) { return 0; }\n")
    monkeypatch.setattr(_kernel, "extension_path", lambda module="srbdesign.core._ckernel": lib)
    monkeypatch.setenv(_kernel.ENV, "c")
    with pytest.raises(SrbdesignError, match=rf"SRBDESIGN_KERNEL=c but {re.escape(lib)} is a stale build "
                                             r"of the C kernel \(no srb_abi_version"):
        _kernel.backend()


def test_struct_size_mismatch_is_stale(monkeypatch, tmp_path, fresh_load):
    """The right version number but another struct layout (a forgotten version bump) is stale too."""
    lib = stale_library(tmp_path, "#include <stdint.h>\n"
                                  "int srb_integrate(void *p, void *r) { return 0; }\n"
                                  "int srb_integrate_harmonic(void *p, void *h, void *r) { return 0; }\n"
                                  f"int64_t srb_abi_version(void) {{ return {_kernel.ABI_VERSION}; }}\n"
                                  "int64_t srb_struct_size(int64_t which) { return 8; }\n")
    monkeypatch.setattr(_kernel, "extension_path", lambda module="srbdesign.core._ckernel": lib)
    assert "srb_problem is 8 bytes there" in _kernel.c_kernel_error()
    assert _kernel.backend() == "python"
