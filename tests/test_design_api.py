"""The typed Python API (STYLE.md: library first): the three-line example of docs/api.md runs; results are
frozen; ``to_dict()`` is exactly the CLI's JSON; no function changes the design it is given."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

import srbdesign
from records_fixtures import SHARED, require_peer_dir
from srbdesign.cli import app

ROOT = Path(__file__).resolve().parents[1]


def _cli_json(*args: str) -> dict:
    result = CliRunner().invoke(app, [*args, "--json"])
    return json.loads(result.stdout)


@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4)


def test_size_is_typed_frozen_and_its_dict_is_the_cli_json(design):
    assert isinstance(design, srbdesign.Design) and isinstance(design.bearing, srbdesign.BearingSpec)
    with pytest.raises(dataclasses.FrozenInstanceError):
        design.beta = 0.0  # type: ignore[misc]
    # the design example of Section 4: theta_l = 5 deg, F_D = 550 N per SRB (eq 10)
    assert design.theta_l_deg == 5.0 and design.F_D_N == pytest.approx(550.0, rel=2e-3)
    assert design.beta_search.runs == len(design.beta_search.trace) > 2
    cli = _cli_json("size", "--pga", "0.4", "--target", "0.1", "--mass", "4000", "--srbs", "4", "--no-out")
    assert json.loads(json.dumps(design.to_dict())) == cli


def test_design_round_trips_through_its_document(design):
    assert srbdesign.Design.from_dict(design.to_dict()) == design


def test_docs_api_example_runs(design):
    """The example of docs/api.md, as written there (records from ../shared)."""
    peer = require_peer_dir()
    text = (ROOT / "docs" / "api.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    code = code.replace('"../shared/records/peer"', repr(str(peer)))
    space: dict = {}
    exec(compile(code, "docs/api.md", "exec"), space)
    check = space["check"]
    assert isinstance(check, srbdesign.Verification)
    assert [r.id for r in check.records] == ["FF-7", "FF-24"]
    assert isinstance(check.records[0].R_a_pct, float) and isinstance(check.passed, bool)


def test_docs_api_pair_example_runs():
    """The second example of docs/api.md (pairs scaled on RotD100), after the first, as written
    there (records from ../shared); skips where the shared pairs are absent."""
    pairs_dir = SHARED / "records" / "pairs"
    if not (pairs_dir / "PAIRS.tsv").is_file():
        pytest.skip(f"horizontal pairs not found at {pairs_dir}")
    peer = require_peer_dir()
    text = (ROOT / "docs" / "api.md").read_text()
    code = "\n".join(re.findall(r"```python\n(.*?)```", text, re.S)[:2])
    code = code.replace('"../shared/records/peer"', repr(str(peer))).replace(
        '"../shared/records/pairs"', repr(str(pairs_dir)))
    space: dict = {}
    exec(compile(code, "docs/api.md", "exec"), space)
    check = space["pair_check"]
    assert isinstance(check, srbdesign.Verification) and len(check.angles_deg) == 12
    assert [r.id for r in check.records] == ["FF-12+FF-12-pair", "FF-17+FF-17-pair"]
    assert [r.scale_factor for r in check.records] == list(check.scaling.factors.values())
    assert check.to_dict()["scaling"]["min_mean_ratio"] == pytest.approx(1.0, abs=1e-12)


def test_verify_dict_is_the_cli_json_and_the_design_is_not_changed(design, tmp_path):
    peer = require_peer_dir()
    before = design.to_dict()
    check = srbdesign.verify(design, ["FF-7", "FF-24", "NF-9"], records_dir=peer, adjust=True)
    assert design.to_dict() == before  # verify_design once edited its input
    assert check.adjust.needed and check.design.beta == check.adjust.beta < design.beta
    assert check.design.harmonic_check is None and "verify --adjust" in check.design.sizing_before_changes["note"]
    path = tmp_path / "design.yaml"
    from srbdesign.design.design_file import write_design

    write_design(design.to_dict(), path)
    cli = _cli_json("verify", "--design", str(path), "--records", "FF-7", "FF-24", "NF-9",
                    "--records-dir", str(peer), "--adjust")
    ours = json.loads(json.dumps(dataclasses.replace(check, design_source=str(path)).to_dict()))
    assert ours == cli
