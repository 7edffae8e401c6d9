"""The paper's 66-record catalog and the look-up of records by ID, set, path and glob."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from records_fixtures import EXAMPLES, GOOD, PAPER_TABLES, at2_text, manifest_rows, require_peer_dir
from srbdesign.errors import InputError, RecordFormatError, RecordNotFoundError
from srbdesign.io import (
    catalog_by_id,
    load_catalog,
    records_dir,
    resolve_record,
    resolve_records,
)


def test_catalog_has_the_66_records_in_table_order():
    cat = load_catalog()
    assert len(cat) == 66
    assert [e.id for e in cat] == [f"FF-{i}" for i in range(1, 26)] + [f"NF-{i}" for i in range(1, 42)]
    assert {e.set for e in cat[:25]} == {"far-field"} and {e.set for e in cat[25:]} == {"near-fault"}
    assert catalog_by_id()["FF-7"].station == "Yermo Fire Station"
    assert catalog_by_id()["NF-1"].table == 3


@pytest.mark.shared
def test_catalog_matches_paper_tables_tsv():
    require_peer_dir()
    rows = list(csv.DictReader(PAPER_TABLES.open(encoding="utf-8"), delimiter="\t"))
    cat = load_catalog()
    assert len(rows) == len(cat)
    for row, e in zip(rows, cat):
        assert (e.id, e.set, e.earthquake, e.year, e.station, e.component) == (
            row["id"], row["set"], row["earthquake"], int(row["year"]), row["station"], row["component"])
        assert e.pga_g == float(row["pga_g"]) and e.pgv_mps == float(row["pgv_mps"])


@pytest.mark.shared
def test_catalog_peer_file_names_follow_manifest():
    require_peer_dir()
    by_id = catalog_by_id()
    for row in manifest_rows():
        peer = by_id[row["id"]].peer_file
        if row["id"] == "NF-7":  # MANIFEST's copy is named Rinaldi228.AT2; PEER calls it RSN1063
            assert peer == "RSN1063_NORTHR_RRS228.AT2"
        else:
            assert f"{row['id']}_{peer}" == row["file"]
    assert by_id["FF-24"].peer_file == "NST-N.AT2"
    assert by_id["NF-21"].peer_file == "TCU128-N.AT2"
    assert by_id["FF-11"].peer_file is None


def test_records_dir_precedence(monkeypatch, tmp_path):
    monkeypatch.delenv("SRBDESIGN_RECORDS", raising=False)
    assert records_dir(None).as_posix() == "records"
    monkeypatch.setenv("SRBDESIGN_RECORDS", str(tmp_path / "env"))
    assert records_dir(None) == tmp_path / "env"
    assert records_dir(tmp_path / "x") == tmp_path / "x"


@pytest.fixture
def rdir(tmp_path):
    """A records directory with FF-7 (<ID>_*.AT2), FF-2 (PEER name only), NF-1 (<ID>.yaml),
    FF-3 (<ID>.AT2) - all synthetic."""
    d = tmp_path / "recs"
    d.mkdir()
    (d / "FF-7_RSN900_LANDERS_YER360.AT2").write_text(at2_text([0.0, 0.152, -0.1, 0.0]))
    (d / "RSN169_IMPVALL.H_H-DLT352.AT2").write_text(at2_text([0.0, 0.35, 0.0]))
    (d / "FF-3.AT2").write_text(at2_text([0.0, -0.475, 0.0]))
    (d / "NF-1.yaml").write_text("dt: 0.01\nunits: g\nacceleration: [0.0, 1.129, 0.0]\n")
    return d


def test_id_lookup_in_every_naming_form(rdir):
    for ident, expected_file in [("FF-7", "FF-7_RSN900_LANDERS_YER360.AT2"),
                                 ("FF-2", "RSN169_IMPVALL.H_H-DLT352.AT2"),
                                 ("FF-3", "FF-3.AT2"), ("NF-1", "NF-1.yaml"), ("ff-7", None)]:
        rec = resolve_record(ident, records_dir=rdir)
        assert rec.name == ident.upper()
        if expected_file:
            assert rec.path.endswith(expected_file)
        assert rec.metadata["table_pga_g"] == catalog_by_id()[ident.upper()].pga_g
        assert rec.warnings == ()


def test_env_var_gives_the_directory(rdir, monkeypatch):
    monkeypatch.setenv("SRBDESIGN_RECORDS", str(rdir))
    assert resolve_record("FF-7").name == "FF-7"


def test_set_runs_what_is_available_and_names_the_rest(rdir):
    rs = resolve_records(["far-field"], records_dir=rdir)
    assert [r.name for r in rs.records] == ["FF-2", "FF-3", "FF-7"]  # catalog order
    assert len(rs.missing) == 22 and rs.missing[0] == "FF-1" and "FF-7" not in rs.missing
    (warning,) = rs.warnings
    assert warning.startswith(f"far-field: 3 of 25 records available in {rdir}; missing FF-1, FF-4,")
    assert "https://ngawest2.berkeley.edu" in warning


def test_order_kept_and_duplicates_dropped(rdir):
    rs = resolve_records(["NF-1", "FF-7", "far-field", str(rdir / "FF-3.AT2"), "NF-1"], records_dir=rdir)
    assert [r.name for r in rs.records] == ["NF-1", "FF-7", "FF-2", "FF-3"]


def test_all_set(rdir):
    rs = resolve_records(["all"], records_dir=rdir)
    assert [r.name for r in rs.records] == ["FF-2", "FF-3", "FF-7", "NF-1"]
    assert len(rs.missing) == 62


def test_missing_id_says_what_where_and_how(rdir):
    with pytest.raises(RecordNotFoundError) as info:
        resolve_records(["FF-4"], records_dir=rdir)
    msg = str(info.value)
    assert msg.startswith("FF-4 (Loma Prieta 1989, Gilroy Array #3 000): no record file in ")
    assert "expected FF-4_*.AT2 or FF-4.AT2 or FF-4.yaml or RSN767_LOMAP_G03000.AT2" in msg
    assert (f"download from PEER NGA-West2 (https://ngawest2.berkeley.edu, free registration) "
            f"and place it in {rdir} as FF-4_RSN767_LOMAP_G03000.AT2") in msg


def test_sources_name_tsmip_for_meinong_and_hualien():
    """NF-26 ... NF-41 (Meinong 2016, Hualien 2018) come from Taiwan's CWA strong-motion network
    TSMIP, not PEER NGA-West2 (paper Table 3; the PEER NGA-West2 database ends before 2016)."""
    cat = load_catalog()
    tsmip = [e.id for e in cat if e.source.name == "CWA TSMIP"]
    assert tsmip == [f"NF-{i}" for i in range(26, 42)]
    assert all(e.earthquake.startswith(("Meinong", "Hualien")) for e in cat if e.id in tsmip)
    assert {e.source.name for e in cat if e.id not in tsmip} == {"PEER NGA-West2"}
    assert all(e.peer_file is None for e in cat if e.id in tsmip)


def test_missing_tsmip_record_points_to_cwa(rdir):
    with pytest.raises(RecordNotFoundError) as info:
        resolve_records(["NF-34"], records_dir=rdir)
    msg = str(info.value)
    assert ("download from Taiwan's Central Weather Administration strong-motion network TSMIP "
            f"(https://gdms.cwa.gov.tw, free registration) and place it in {rdir} as NF-34.yaml") in msg
    assert "NGA-West2" not in msg


def test_set_warning_names_each_source(rdir):
    warning = resolve_records(["near-fault"], records_dir=rdir).warnings[0]
    peer, tsmip = warning.split(") and ")
    assert "missing NF-2, NF-3" in peer and "https://ngawest2.berkeley.edu" in peer and "NF-26" not in peer
    assert tsmip.startswith("NF-26, NF-27") and "https://gdms.cwa.gov.tw" in tsmip and "NF-25" not in tsmip


def test_catalog_is_package_data():
    """The catalog is read from the installed package (importlib.resources), and pyproject's
    package-data names it."""
    from importlib import resources
    from pathlib import Path

    assert resources.files("srbdesign").joinpath("data/catalog.yaml").is_file()
    pyproject = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    assert 'srbdesign = ["data/catalog.yaml"' in pyproject


def test_missing_directory_is_named(tmp_path):
    with pytest.raises(RecordNotFoundError, match="directory does not exist"):
        resolve_record("FF-7", records_dir=tmp_path / "nowhere")


def test_set_with_nothing_available_is_an_error(tmp_path):
    with pytest.raises(RecordNotFoundError, match="near-fault: none of the 41 records is available"):
        resolve_records(["near-fault"], records_dir=tmp_path)


@pytest.mark.parametrize("spec, fragment", [
    ("FF-99", "FF-99: unknown record ID; the catalog has FF-1 ... FF-25 and NF-1 ... NF-41"),
    ("XX-1", "XX-1: not a record ID"),
    ("no/such/file.AT2", "no/such/file.AT2: not a record ID"),
    ("nomatch*.AT2", "nomatch*.AT2: no record file (.AT2, .yaml) matches"),
])
def test_unknown_specs(tmp_path, spec, fragment):
    with pytest.raises(RecordNotFoundError) as info:
        resolve_records([spec], records_dir=tmp_path)
    assert fragment in str(info.value)


def test_unreadable_file_in_a_set_raises(rdir):
    (rdir / "FF-9_broken.AT2").write_text(at2_text([0.1, 0.2], npts=5))
    with pytest.raises(RecordFormatError, match=r"FF-9_broken.AT2: NPTS=5 but 2 values read"):
        resolve_records(["far-field"], records_dir=rdir)


def test_two_files_for_one_id_is_an_error(rdir):
    (rdir / "FF-7_other.AT2").write_text(at2_text([0.1]))
    with pytest.raises(InputError, match=r"several files match FF-7_\*.AT2"):
        resolve_record("FF-7", records_dir=rdir)


def test_path_and_glob(rdir, monkeypatch):
    rec = resolve_record(str(EXAMPLES / "pulse.yaml"))
    assert rec.name == "pulse" and "table_pga_g" not in rec.metadata
    rs = resolve_records([str(GOOD / "same_series*")])
    assert [r.name for r in rs.records] == ["same_series", "same_series", "same_series_cms2"]
    # a glob relative to the records directory; a file named like an ID gets the catalog's data
    monkeypatch.chdir(rdir.parent)
    rs = resolve_records(["FF-*.AT2"], records_dir=rdir)
    assert [r.name for r in rs.records] == ["FF-3", "FF-7"]
    assert rs.records[1].metadata["station"] == "Yermo Fire Station"


def test_resolve_record_wants_exactly_one(rdir):
    with pytest.raises(RecordNotFoundError, match="names 3 records"):
        resolve_record(str(GOOD / "same_series*"))


def test_pga_check_warns_above_three_percent(tmp_path):
    d = tmp_path / "r"
    d.mkdir()
    (d / "FF-7_x.AT2").write_text(at2_text([0.0, 0.147, 0.0]))  # 0.152 * 0.967: -3.3 %
    (d / "FF-3_x.AT2").write_text(at2_text([0.0, 0.465, 0.0]))  # 0.475: -2.1 %
    rs = resolve_records(["FF-7", "FF-3"], records_dir=d)
    assert rs.records[0].warnings == (
        "FF-7: computed PGA 0.147 g differs from the paper's Table 2 value 0.152 g by 3.3 %: this "
        "file is likely a different processing of the same record; results use the file's values",
    )
    assert rs.records[1].warnings == ()
    assert rs.warnings == list(rs.records[0].warnings)


def test_scale_pga(rdir):
    rs = resolve_records(["FF-7", "NF-1"], records_dir=rdir, scale_pga=0.4)
    assert [r.pga_g for r in rs.records] == pytest.approx([0.4, 0.4])
    assert rs.records[0].metadata["scale_factor"] == pytest.approx(0.4 / 0.152)
    with pytest.raises(InputError, match=r"^scale_pga = 0\.0: expected a positive acceleration"):
        resolve_records(["FF-7"], records_dir=rdir, scale_pga=0.0)


@pytest.mark.shared
def test_shared_all_set():
    peer = require_peer_dir()
    rs = resolve_records(["all"], records_dir=peer)
    assert len(rs.records) == 42 and len(rs.missing) == 24
    assert {r.name for r in rs.records} == {row["id"] for row in manifest_rows()}
    assert all(np.isfinite(r.pga_g) for r in rs.records)


def test_packaged_catalog_reader_gives_what_the_checked_reader_gives():
    """The packaged catalog is read with libyaml's parser (``parse_yaml(..., packaged=True)``,
    docs/performance.md): the same ``safe_load`` constructor and resolver, so the data must be
    equal to what the pure-Python UniqueKeyLoader builds, value for value (exact: both are the
    same Python objects' reprs); duplicate keys are still refused with their line."""
    from srbdesign.io.catalog import _read_catalog_text
    from srbdesign.io.yamlio import parse_yaml

    text, _ = _read_catalog_text()

    def fail(message, line):
        return ValueError(f"{line}: {message}")

    checked, _ = parse_yaml(text, fail)
    packaged, _ = parse_yaml(text, fail, packaged=True)
    assert packaged == checked and repr(packaged) == repr(checked)
    with pytest.raises(ValueError, match=r"^3: invalid YAML: duplicate key 'a' \(first at line 1\)"):
        parse_yaml("a: 1\nb: 2\na: 3\n", fail, packaged=True)
