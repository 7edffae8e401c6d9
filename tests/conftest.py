"""Shared fixtures: the paper's Table 1 bearing, the shared PEER records, a fixed-width CLI."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

# rich/typer output at a fixed width so CLI text assertions are stable
os.environ["COLUMNS"] = "120"
os.environ.setdefault("NO_COLOR", "1")
# the text caches of the figures are not kept in the user's cache folder between test processes
# (tests/test_text_cache.py names its own files): each test draws from what it computes
os.environ.setdefault("SRBDESIGN_TEXT_CACHE", "0")

from hypothesis import settings

from records_fixtures import require_peer_dir

# property tests (hypothesis): the same derandomised cases on every run by default, so whether a
# commit passes never depends on which random cases a run drew; HYPOTHESIS_PROFILE=explore draws
# new random cases each run to look for failures, whose cases then become an @example
settings.register_profile("ci", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture
def shared_peer_dir() -> Path:
    """``../shared/records/peer`` (the 42 PEER AT2 files); skips, naming the path, if absent."""
    return require_peer_dir()


@pytest.fixture
def table1_kwargs() -> dict:
    """Table 1 of the paper: m = 1 t, theta_u = 0, theta_l = 3 deg, F_D = 550 N, R = 0.1 m, d = 0.0105 m."""
    return dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105)
