"""``size`` with the slope and the friction both fixed (eq 10 not solved), and the beta-search
trace by property case.

Sources: the paper's Section 3.2.1 and Figure 11 (the largest beta whose eq (16) peak stays
within 0.0822 g for theta_u = 0, theta_l = 3 deg, F_D = 550 N on 1 t, R = 0.1 m, d = 0.0105 m,
R_m = 0.005, T_g = 1 s); the core's own search (``find_max_beta``) as the second road.
"""

from __future__ import annotations

import csv
import json
import math

import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core.beta_search import find_max_beta
from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import make_bearing
from srbdesign.report.figures import beta_trace_lines
from srbdesign.units import G

runner = CliRunner()

FIG11 = ["--target", "0.0822", "--theta-u", "0", "--theta-l", "3", "--friction", "550", "--mass", "1000",
         "--arc-radius", "0.1", "--arc-range", "0.0105", "--roller-mass-ratio", "0.005", "--period", "1"]


def size_json(*args):
    r = runner.invoke(app, ["size", *map(str, args), "--no-out", "--json"])
    assert r.exit_code == 0, r.output
    return json.loads(r.stdout), r.stderr


@pytest.mark.parametrize("A_g, beta_paper", [(0.2, 0.45), (0.3, 0.24), (0.4, 0.16), (0.6, 0.10)])
def test_figure_11_read_out_through_the_cli(A_g, beta_paper):
    """Figure 11: eq (10) of the fixed bearing is 0.08225 g, above the 0.0822 g target, yet the
    paper's betas meet it. Through the CLI: a warning naming the excess, and beta
    - within the figure's read-out resolution of the paper's value (+-0.02: 0.45, 0.24, 0.16, 0.10),
    - equal to the core's search on the same bearing and excitation (the same bisection: exact),
    - the largest: the nearest run above it misses the target, within the bisection tolerance."""
    doc, err = size_json("--pga", A_g, *FIG11)
    assert doc["eq10"]["solved"] == "none"
    excess = doc["constant_acceleration_g"] - 0.0822
    assert excess == pytest.approx(0.5 * math.radians(3) + 550 / (1000 * G) - 0.0822, rel=1e-12)
    assert f"exceeds the target 0.0822 g by {excess:.2g} g" in " ".join(err.split())
    assert doc["beta"] == pytest.approx(beta_paper, abs=0.02)
    b = make_bearing(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005)
    core = find_max_beta(b, Harmonic(A_g * G, 1.0), 0.0822 * G)
    assert doc["beta"] == core.beta
    trace = doc["beta_search"]["trace"]
    assert doc["peak_acceleration_g"] <= 0.0822
    above = min(t["beta"] for t in trace if not t["feasible"] and t["beta"] > doc["beta"])
    assert 0 < above - doc["beta"] <= doc["beta_search"]["beta_tol"]


def test_both_fixed_above_target_at_upper_friction_is_searched_not_refused():
    """theta_l = 5 deg, mu* = 0.0561, HI = 1.2: eq (10) at upper-bound friction is 0.111 g > 0.1 g.
    Nothing is solved, so the beta search over the property cases decides: a design whose every
    case meets the target, with a warning naming the excess (formerly refused)."""
    doc, err = size_json("--pga", 0.4, "--target", 0.1, "--theta-u", 0, "--theta-l", 5,
                         "--friction-ratio", 0.0561, "--friction-bounds", "0.85,1.2")
    flat = " ".join(err.split())
    excess = 0.5 * math.radians(5) + 1.2 * 0.0561 - 0.1
    assert "at upper-bound friction (1.2 x F_D)" in flat and f"by {excess:.2g} g" in flat
    assert all(c["peak_acceleration_g"] <= 0.1 for c in doc["cases"]) and doc["beta"] > 0


def test_refusal_stays_where_eq10_is_solved():
    """Slope solved at upper-bound friction 1.8 x 0.0561 = 0.101 g > 0.1 g: still refused."""
    r = runner.invoke(app, ["size", "--pga", "0.4", "--target", "0.1", "--friction-bounds", "0.85,1.8",
                            "--no-out"])
    assert r.exit_code == 1 and "upper-bound friction" in r.stderr


@pytest.fixture(scope="module")
def bounded():
    return size_json("--pga", 0.4, "--target", 0.1, "--friction-bounds", "0.85,1.2")[0]


def test_trace_rows_name_their_case(bounded):
    """Every trace row names its property case; each beta tried appears once per case run there,
    and at the design beta every case was run (the envelope the design rests on)."""
    trace = bounded["beta_search"]["trace"]
    names = {c["name"] for c in bounded["cases"]}
    assert names == {"nominal", "friction-lo", "friction-hi"}
    assert {t["case"] for t in trace} == names
    pairs = [(t["beta"], t["case"]) for t in trace]
    assert len(pairs) == len(set(pairs))
    assert {t["case"] for t in trace if t["beta"] == bounded["beta"]} == names


def test_trace_lines_and_envelope(bounded):
    """One line per case sorted by beta; the envelope at each beta where every case ran is the
    largest of them, and at the design beta it is the governing case's peak (exact)."""
    trace = bounded["beta_search"]["trace"]
    lines, env = beta_trace_lines(trace)
    assert set(lines) == {"nominal", "friction-lo", "friction-hi"}
    for rows in lines.values():
        assert [p["beta"] for p in rows] == sorted(p["beta"] for p in rows)
    for beta, acc, disp in env:
        at = [t for t in trace if t["beta"] == beta]
        assert len(at) == 3
        assert acc == max(t["peak_acceleration_g"] for t in at)
        assert disp == max(t["peak_displacement_m"] for t in at)
    gov = next(c for c in bounded["cases"] if c["name"] == bounded["governing"]["acceleration"])
    assert dict((b, a) for b, a, _ in env)[bounded["beta"]] == gov["peak_acceleration_g"]


def test_summary_in_words_and_governs_column():
    """The summary says the feasible interval in words and puts what each case governs in its own
    column (no "- .." interval, no "(governs ...)" squeezed into the case name)."""
    r = runner.invoke(app, ["size", "--pga", "0.4", "--target", "0.1", "--no-out"])
    assert r.exit_code == 0
    out = r.stdout
    assert "feasible: beta up to 0.2937 (target 0.1 g); no capacity given" in out
    assert "(governs" not in out and "- .." not in out
    row = next(line for line in out.splitlines() if line.startswith("│ nominal"))
    assert row.split("│")[-2].strip().startswith("acceleration,")   # the governs column, last
    r = runner.invoke(app, ["size", "--pga", "0.4", "--target", "0.1", "--capacity", "0.025", "--no-out"])
    assert r.exit_code == 0 and "feasible: beta from " in r.stdout and "(capacity 0.025 m) up to 0.2937" in r.stdout


def test_batch_csv_has_the_case_column(tmp_path):
    """The batch runner's beta-search CSV carries the case of every row, as the JSON does."""
    cfg = tmp_path / "c.yaml"
    cfg.write_text("name: c\njobs:\n  - name: size\n    kind: size\n    pga: 0.4\n    target: 0.1\n"
                   "    friction_bounds: [0.85, 1.2]\n")
    r = runner.invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out"), "--jobs", "1", "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads((tmp_path / "out" / "jobs" / "size.json").read_text())
    with open(tmp_path / "out" / "tables" / "size_beta_search.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert [r["case"] for r in rows] == [t["case"] for t in doc["beta_search"]["trace"]]
    md = (tmp_path / "out" / "report.md").read_text()
    assert any(line.startswith("| run | beta | case |") for line in md.splitlines()), md
