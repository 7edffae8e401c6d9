"""Safe outputs and inputs: atomic writes, content-hash seals, YAML alias bombs and
file-size budgets. Each test states the failure it injects and what must survive it."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest

from srbdesign.errors import BudgetError, ConfigError, OutputExistsError, OutputWriteError
from srbdesign.io.files import MARKER, atomic_open, atomic_write, guard_output, seal, seal_state
from srbdesign.io.yamlio import MAX_ALIAS_NODES, load_yaml_with_lines


def test_atomic_write_replaces_and_leaves_no_temporary(tmp_path):
    p = tmp_path / "a.txt"
    atomic_write(p, "one\n")
    atomic_write(p, "two\n")
    assert p.read_text() == "two\n"
    assert [f.name for f in tmp_path.iterdir()] == ["a.txt"]


def test_a_failing_write_keeps_the_previous_file(tmp_path):
    """A disk that fills in the middle of a write (ENOSPC from the file object) leaves the old
    content byte for byte and no temporary file behind."""
    p = tmp_path / "design.yaml"
    atomic_write(p, "old content\n")
    with pytest.raises(OutputWriteError, match=r"design.yaml: cannot write \(No space left on device\)"):
        with atomic_open(p) as fh:
            fh.write("new, half written")
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    assert p.read_text() == "old content\n"
    assert sorted(f.name for f in tmp_path.iterdir()) == ["design.yaml"]


def test_a_failing_fsync_keeps_the_previous_file(tmp_path, monkeypatch):
    """ENOSPC can surface only at fsync (delayed allocation): the rename must not happen."""
    p = tmp_path / "t.csv"
    atomic_write(p, "old\n")

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputWriteError):
        atomic_write(p, "new\n")
    assert p.read_text() == "old\n" and len(list(tmp_path.iterdir())) == 1


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full on this system")
def test_dev_full_is_a_write_error_and_stays_a_device():
    with pytest.raises(OutputWriteError, match="/dev/full: cannot write"):
        atomic_write("/dev/full", "x" * 10000)
    assert not Path("/dev/full").is_file()


def test_an_unwritable_folder_is_a_write_error():
    with pytest.raises(OutputWriteError, match="cannot write"):
        atomic_write("/proc/srbdesign-no-such/x.yaml", "x\n")


def test_seal_detects_edits_and_truncation():
    text = seal("# written by srbdesign (test)\nsrbdesign_design: 1\nbeta: 0.5\n")
    data = text.encode()
    assert seal_state(data) == "sealed"
    assert seal_state(data.replace(b"0.5", b"0.3")) == "edited"
    # any cut that loses the last line is a truncation, whatever its length
    for n in range(len(data) - 66, len(data) - 1, 7):
        assert seal_state(data[:n]) == "truncated"
    assert seal_state(b"my notes: written by srbdesign\n") == "foreign"


def test_notes_mentioning_the_marker_are_not_replaced(tmp_path):
    """The words 'written by srbdesign' anywhere in a user's file do not make it srbdesign's."""
    p = tmp_path / "notes.yaml"
    p.write_text("todo: check the file written by srbdesign yesterday\n")
    with pytest.raises(OutputExistsError, match="not written by srbdesign"):
        guard_output(p)
    p.write_text(seal("# written by srbdesign\nsrbdesign_design: 1\n").replace("1\n#", "2\n#"))
    with pytest.raises(OutputExistsError, match="edited since"):
        guard_output(p)
    assert guard_output(p, force=True) == f"overwrote {p} (--force)"


BOMB = "".join(f"{c}: &{c} [{', '.join([f'*{p}'] * 9) if p else ', '.join(['x'] * 9)}]\n"
               for p, c in zip([None, *"abcdefgh"], "abcdefghi"))


def test_yaml_alias_bomb_is_refused_with_its_line(tmp_path):
    """9 levels of 9 aliases expand to 9**9 = 387 million nodes; refused at the alias that
    crosses the limit, before anything is expanded."""
    p = tmp_path / "bomb.yaml"
    p.write_text(BOMB)
    with pytest.raises(ConfigError, match=r"bomb.yaml:6: invalid YAML: aliases expand to more than"):
        load_yaml_with_lines(p)


def test_recursive_alias_is_refused(tmp_path):
    p = tmp_path / "r.yaml"
    p.write_text("jobs: &j [1, *j]\n")
    with pytest.raises(ConfigError, match=r"r.yaml:1: .*refers to a block that contains it"):
        load_yaml_with_lines(p)


def test_a_few_shared_blocks_are_fine(tmp_path):
    p = tmp_path / "ok.yaml"
    p.write_text("b: &b {mass: 1000, beta: 0.5}\njobs: [{bearing: *b}, {bearing: *b}]\n")
    data, lines = load_yaml_with_lines(p)
    assert data["jobs"][1]["bearing"]["beta"] == 0.5 and lines["jobs[1].bearing.beta"] == 1
    assert MAX_ALIAS_NODES >= 10_000  # room for a config sharing a block among many jobs


def test_file_size_budget_and_its_environment_variable(tmp_path, monkeypatch):
    p = tmp_path / "big.yaml"
    p.write_text("a: 1\n" + "# padding\n" * 200_000)  # 2 MB
    monkeypatch.setenv("SRBDESIGN_MAX_FILE_MB", "1")
    with pytest.raises(BudgetError, match=r"big.yaml: 2 MB, larger than the 1 MB .*SRBDESIGN_MAX_FILE_MB="):
        load_yaml_with_lines(p)
    monkeypatch.setenv("SRBDESIGN_MAX_FILE_MB", "3")
    assert load_yaml_with_lines(p)[0] == {"a": 1}
    monkeypatch.setenv("SRBDESIGN_MAX_FILE_MB", "lots")
    with pytest.raises(BudgetError, match=r"\$SRBDESIGN_MAX_FILE_MB = 'lots': expected a positive number"):
        load_yaml_with_lines(p)


def test_a_huge_sizing_run_is_refused_before_allocating(monkeypatch):
    """size --duration 1e9 (T_g = 1 s, 800 samples per cycle: 8e11 steps) ended in a MemoryError;
    it is refused by the work budget, naming the options typed and the variable that raises it."""
    from srbdesign.design import SizeOptions, size_design

    opts = SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0, friction_ratio=0.05,
                       period=1.0, duration=1e9)
    with pytest.raises(BudgetError, match=r"--duration 1e\+09 s .*--samples-per-cycle 800.*"
                                          r"SRBDESIGN_MAX_STEPS="):
        size_design(opts)


def test_only_a_file_of_the_same_kind_is_replaced(tmp_path):
    """Review: records floor --out d.yaml replaced a srbdesign design; a design replaces a design,
    a record a record, anything else of srbdesign's needs --force."""
    design, record = tmp_path / "d.yaml", tmp_path / "r.yaml"
    atomic_write(design, seal(f"# {MARKER} (srbdesign size)\nsrbdesign_design: 1\n"))
    atomic_write(record, f"# {MARKER}: srbdesign records floor\nname: r\ndt: 0.01\nacceleration: [0, 1]\n")
    assert "replaced" in guard_output(design, kind="design")
    assert "replaced" in guard_output(record, kind="record")
    with pytest.raises(OutputExistsError, match=r"d.yaml: a srbdesign design file, not a record file"):
        guard_output(design, kind="record")
    with pytest.raises(OutputExistsError, match=r"r.yaml: a srbdesign record file, not a design file"):
        guard_output(record, kind="design")
    assert guard_output(design, force=True, kind="record").startswith("replaced")
    assert guard_output(design).startswith("replaced")  # no kind (a JSON, a CSV): as before
