"""Which integrator kernel runs: SRBDESIGN_KERNEL, and the one-time note for the slow fallback."""

from __future__ import annotations

import pytest

from srbdesign.core import Harmonic, make_bearing, simulate
from srbdesign.core import _kernel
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
