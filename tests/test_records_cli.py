"""``srbdesign records list|show|spectrum`` through typer's CliRunner."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from records_fixtures import BAD, EXAMPLES, GOOD, require_peer_dir
from srbdesign.cli import app

runner = CliRunner()


def invoke(*args):
    return runner.invoke(app, ["records", *map(str, args)])


def test_help():
    result = invoke("--help")
    assert result.exit_code == 0
    for command in ("list", "show", "spectrum"):
        assert command in result.stdout


def test_usage_error_is_exit_2():
    assert invoke("show").exit_code == 2


def test_list_json_in_an_empty_directory(tmp_path):
    result = invoke("list", "--records-dir", tmp_path, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["total"] == 66 and doc["available"] == 0
    assert doc["records"][6]["id"] == "FF-7" and doc["records"][6]["available"] is False


def test_list_table(tmp_path):
    (tmp_path / "FF-7.yaml").write_text("dt: 0.01\nunits: g\nacceleration: [0.0, 0.152]\n")
    result = invoke("list", "--records-dir", tmp_path)
    assert result.exit_code == 0, result.output
    assert "FF-7.yaml" in result.stdout and "NF-41" in result.stdout
    assert "PGA [g]" in result.stdout  # not eaten as rich markup
    assert f"1 of 66 records available in {tmp_path}" in result.stdout.replace("\n", " ")


@pytest.mark.shared
def test_list_shared():
    peer = require_peer_dir()
    doc = json.loads(invoke("list", "--records-dir", peer, "--json").stdout)
    assert doc["available"] == 42


def test_show_json_of_a_file():
    result = invoke("show", EXAMPLES / "pulse.yaml", "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["npts"] == 101 and doc["dt_s"] == 0.01
    assert doc["pga_g"] == pytest.approx(0.3) and doc["pgv_mps"] == pytest.approx(0.9365, abs=1e-4)
    assert doc["warnings"] == []


def test_show_human_and_plot(tmp_path):
    out = tmp_path / "rec.png"
    result = invoke("show", GOOD / "old_generation.AT2", "--plot", out)
    assert result.exit_code == 0, result.output
    assert "NPTS" in result.stdout and "0.005" in result.stdout and "DT [s]" in result.stdout
    assert out.stat().st_size > 1000


def test_show_scaled():
    doc = json.loads(invoke("show", EXAMPLES / "pulse.yaml", "--scale-pga", "0.6", "--json").stdout)
    assert doc["pga_g"] == pytest.approx(0.6) and doc["scale_factor"] == pytest.approx(2.0)


def test_show_extra_values_warns_on_stderr():
    result = invoke("show", GOOD / "extra_values.AT2", "--json")
    assert result.exit_code == 0
    assert "Warning: " in result.stderr and "NPTS=10 but 12 values read" in result.stderr
    assert json.loads(result.stdout)["npts"] == 10


@pytest.mark.shared
def test_show_ff7_shared():
    peer = require_peer_dir()
    result = invoke("show", "FF-7", "--records-dir", peer, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert (doc["npts"], doc["dt_s"]) == (2200, 0.02)
    assert doc["pga_g"] == pytest.approx(0.1518, abs=1e-4)
    assert doc["pgv_mps"] == pytest.approx(0.291, abs=1e-3)
    assert doc["metadata"]["station"] == "Yermo Fire Station"


@pytest.mark.shared
def test_show_nf1_warns_about_processing():
    peer = require_peer_dir()
    result = invoke("show", "NF-1", "--records-dir", peer)
    assert result.exit_code == 0
    assert ("Warning: NF-1: computed PGA 1.219 g differs from the paper's Table 3 value 1.129 g by "
            "8.0 %: this file is likely a different processing of the same record") in result.stderr


def test_show_missing_id_is_exit_1_with_instructions(tmp_path):
    result = invoke("show", "FF-11", "--records-dir", tmp_path)
    assert result.exit_code == 1
    assert result.stderr.startswith("Error: FF-11 (Northridge 1994, LA - Hollywood Stor FF 360): no record file in")
    assert "expected FF-11_*.AT2 or FF-11.AT2 or FF-11.yaml" in result.stderr
    assert "https://ngawest2.berkeley.edu, free registration" in result.stderr
    assert "Traceback" not in result.output


@pytest.mark.parametrize("name, fragment", [
    ("bad_npts_line.AT2", ":4: expected 'NPTS= n, DT= dt SEC', found 'NUMBER OF POINTS 5, STEP .01'"),
    ("too_few_values.AT2", ": NPTS=12 but 10 values read"),
    ("binary.AT2", ":2: binary content"),
    ("yaml_value_text.yaml", ":6: acceleration[1]: '1.0e3' is not a number"),
])
def test_show_bad_file_is_exit_1(name, fragment):
    result = invoke("show", BAD / name)
    assert result.exit_code == 1
    assert result.stderr.startswith(f"Error: {BAD / name}{fragment}"), result.stderr
    assert "Traceback" not in result.output


def test_spectrum_json_and_plot(tmp_path):
    out = tmp_path / "spec.png"
    result = invoke("spectrum", EXAMPLES / "pulse.yaml", EXAMPLES / "sine-burst.yaml",
                    "--n-periods", "20", "--json", "--plot", out)
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["damping"] == 0.05 and len(doc["periods_s"]) == 20
    assert [r["name"] for r in doc["records"]] == ["pulse", "sine-burst"]
    assert len(doc["records"][0]["psa_g"]) == 20
    # the burst is near resonance at T = 0.5 s: its peak PSA is several times its PGA
    assert max(doc["records"][1]["psa_g"]) > 3 * doc["records"][1]["pga_g"]
    assert out.stat().st_size > 1000


def test_spectrum_table():
    result = invoke("spectrum", EXAMPLES / "sine-burst.yaml", "--damping", "0.02")
    assert result.exit_code == 0, result.output
    assert "sine-burst" in result.stdout and "T=0.5 s" in result.stdout


def test_spectrum_bad_damping_is_exit_1():
    result = invoke("spectrum", EXAMPLES / "pulse.yaml", "--damping", "1.5")
    assert result.exit_code == 1
    assert "Error: --damping = 1.5: expected a ratio of critical damping in [0, 1)" in result.stderr


def test_spectrum_set_reports_missing(tmp_path):
    (tmp_path / "NF-9.yaml").write_text("dt: 0.01\nunits: g\nacceleration: [0.0, 0.798, 0.0]\n")
    result = invoke("spectrum", "near-fault", "--records-dir", tmp_path, "--json", "--n-periods", "5")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert [r["name"] for r in doc["records"]] == ["NF-9"] and len(doc["missing"]) == 40
    assert "Warning: near-fault: 1 of 41 records available" in result.stderr


def test_bad_plot_name_is_exit_1(tmp_path):
    result = invoke("show", EXAMPLES / "pulse.yaml", "--plot", tmp_path / "x.pdf")
    assert result.exit_code == 1 and "expected a .png or .svg file name" in result.stderr
