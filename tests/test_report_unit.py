"""srbdesign.report directly (not through ``srbdesign run``): the Markdown and HTML of a small
report, and figures saved with the srbdesign marker in their metadata (so a rerun may replace
them, and a file srbdesign did not write is refused)."""

from types import SimpleNamespace

import numpy as np
import pytest

from srbdesign.errors import OutputExistsError
from srbdesign.io.files import MARKER
from srbdesign.report import document, figures


def _analyze_job(files=()):
    doc = {"bearing": {"model": "IRM-SRB", "constant_acceleration_g": 0.0524},
           "excitation": {"kind": "harmonic (eq 16)"}, "peak_acceleration_g": 0.123456,
           "peak_displacement_m": 0.0421, "left_arc_range": True, "residual_displacement_m": 0.001,
           "warnings": ["a <warning> | with markup"]}
    return SimpleNamespace(name="an-1", kind="analyze", status="ok", doc=doc, files=list(files),
                           passed=None, error=None)


def _cfg(tmp_path):
    return SimpleNamespace(title="Small study", name="small", description="",
                           path=tmp_path / "small.yaml")


def test_markdown_and_html_of_a_small_report(tmp_path):
    failed = SimpleNamespace(name="bad", kind="size", status="error", doc=None, files=[],
                             passed=None, error="pga: missing")
    blocks = document.build(_cfg(tmp_path), [_analyze_job(), failed])
    md = document.to_markdown(blocks)
    assert md.startswith("# Small study\n")
    assert "| peak absolute acceleration [g] | 0.12346 |" in md  # 5 decimals, as the table says
    assert "## bad (size): error" in md and "pga: missing" in md
    assert "- a <warning> | with markup" in md  # list items as written
    page = document.to_html(blocks, tmp_path, "Small study")
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    assert "<td>0.12346</td>" in page
    assert "&lt;warning&gt;" in page and "<warning>" not in page  # text is escaped


def test_markdown_escapes_pipes_in_table_cells():
    md = document.to_markdown([("table", ["a|b", "c"], [["1|2", "3"]])])
    assert md.splitlines()[:3] == ["| a\\|b | c |", "|---|---|", "| 1\\|2 | 3 |"]


def test_report_files_embed_the_figures(tmp_path):
    resp = SimpleNamespace(x=np.linspace(-0.01, 0.01, 50), v=np.linspace(0.1, -0.1, 50),
                           a_abs=np.linspace(-1.0, 1.0, 50))
    figures.plot_loops(tmp_path / "figures" / "an-1_loops.png", "loops", [("IRM-SRB", resp, "k")])
    jr = _analyze_job(files=["figures/an-1_loops.png"])
    md_path, html_path = document.write_report(_cfg(tmp_path), tmp_path, [jr])
    md = md_path.read_text()
    assert md.startswith(f"<!-- {MARKER} (srbdesign run) -->")
    assert "![an-1_loops](figures/an-1_loops.png)" in md
    assert 'src="data:image/png;base64,' in html_path.read_text()  # self-contained page


@pytest.mark.parametrize("suffix", [".png", ".svg"])
def test_figures_carry_the_marker_and_refuse_foreign_files(tmp_path, suffix):
    resp = SimpleNamespace(x=np.array([0.0, 0.01]), v=np.array([0.0, 0.1]), a_abs=np.array([0.0, 0.5]))
    path = figures.plot_loops(tmp_path / f"loops{suffix}", "loops", [("ARI-SRB", resp, "b")])
    assert MARKER.encode() in path.read_bytes()  # PNG Software text chunk / SVG Creator
    figures.plot_loops(path, "again", [("ARI-SRB", resp, "b")])  # ours: replaced
    foreign = tmp_path / f"theirs{suffix}"
    foreign.write_bytes(b"not ours")
    with pytest.raises(OutputExistsError):
        figures.plot_loops(foreign, "loops", [("ARI-SRB", resp, "b")])
    assert foreign.read_bytes() == b"not ours"
