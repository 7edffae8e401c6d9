"""Design-file edits are honoured or refused, never ignored.

A sized design is written by srbdesign; the tests edit it as a user would (a value, a
misspelt key, a deleted key, a cut) and check that reading it either fails with an error
naming the key, or gives a design that carries the edited value."""

from __future__ import annotations

import math
import re

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from srbdesign.design import SizeOptions, load_design, size_design
from srbdesign.design.design_file import write_design
from srbdesign.design.design_keys import SIZING_BLOCKS
from srbdesign.errors import SrbdesignError

# the sizing run of the CLI examples (1 t, mu* 0.05, flat upper plate), T_g = 1 s
OPTS = SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0, friction_ratio=0.05, period=1.0)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    path = tmp_path_factory.mktemp("d") / "design.yaml"
    write_design(size_design(OPTS).to_dict(), path)
    return path.read_text()


def _write_edited(tmp_path, text, edit):
    """The file with ``edit(doc)`` applied, its header and (now stale) hash line kept."""
    lines = text.splitlines(keepends=True)
    doc = yaml.safe_load(text)
    edit(doc)
    p = tmp_path / "e.yaml"
    p.write_text("".join(lines[:2]) + yaml.safe_dump(doc, sort_keys=False) + lines[-1])
    return p


def _set(path):
    def edit(doc, value):
        *head, last = path
        for k in head:
            doc = doc[k]
        doc[last] = value
    return edit


@pytest.mark.parametrize("path, value, message", [
    (("bearing", "F_D_N"), 1100.0, r"bearing.F_D_N: 1100.0 disagrees with bearing.F_D_total_N = 490.5"),
    (("bearing", "mu_star"), 0.1, r"bearing.mu_star: 0.1 disagrees with bearing.F_D_total_N"),
    (("beta",), 0.3, r"line 11: beta: 0.3 disagrees with bearing.beta = "),
    (("bearing", "mass_kg"), 2000.0, r"bearing.mu_star: 0.05 disagrees with bearing.F_D_total_N = 490.5"),
])
def test_edits_are_refused_naming_both_keys(tmp_path, written, path, value, message):
    """The examples: each changed nothing before; now each names the key and its source."""
    p = _write_edited(tmp_path, written, lambda d: _set(path)(d, value))
    with pytest.raises(SrbdesignError, match=message):
        load_design(p)


def test_a_misspelt_key_is_refused_with_a_suggestion(tmp_path, written):
    p = _write_edited(tmp_path, written, lambda d: d["bearing"].update(mu_stra=0.1))
    with pytest.raises(SrbdesignError, match=r"bearing.mu_stra: unknown key \(did you mean 'mu_star'\?\)"):
        load_design(p)


def test_one_friction_form_edited_alone_is_honoured(tmp_path, written):
    """Friction given once (the other forms and the copies deleted) is the design's friction."""
    def edit(d):
        for k in ("F_D_total_N", "mu_star"):
            del d["bearing"][k]
        d["bearing"]["F_D_N"] = 1100.0
        for k in ("mu_star", "F_D_N", "F_D_total_N", "constant_acceleration_g"):
            del d[k]
    design = load_design(_write_edited(tmp_path, written, edit))
    assert design.model().F_D == 1100.0 and design.F_D_total_N == 1100.0
    # the sizing run described the old friction: it is set aside, not shown as this design's
    assert design.harmonic_check is None and "edited" in design.sizing_before_changes["note"]


def test_a_truncated_design_is_refused(tmp_path, written):
    p = tmp_path / "cut.yaml"
    p.write_bytes(written.encode()[:2048])
    with pytest.raises(SrbdesignError, match="truncated"):
        load_design(p)


def _leaves(doc, path=()):
    """Key paths of the scalar values a user may edit (lists left out)."""
    for k, v in doc.items():
        if isinstance(v, dict):
            yield from _leaves(v, path + (k,))
        elif not isinstance(v, list):
            yield path + (k,)


def _get(doc, path):
    for k in path:
        doc = doc[k]
    return doc


VALUES = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**6, 10**6),
                   st.booleans(), st.none(), st.text(max_size=5))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_random_edits_are_honoured_or_refused(tmp_path, written, data):
    """Property: any one edit (a value changed, scaled, deleted, or a key misspelt) either fails
    with a SrbdesignError (one Error line) or is carried by the design read back: the edited
    value is in its document (under sizing_before_changes for the sizing record)."""
    doc0 = yaml.safe_load(written)
    path = data.draw(st.sampled_from(sorted(_leaves(doc0))))
    kind = data.draw(st.sampled_from(["value", "scale", "delete", "rename"]))
    old = _get(doc0, path)
    if kind == "scale" and isinstance(old, float):
        new = old * data.draw(st.floats(0.5, 2.0))
    else:
        new = data.draw(VALUES)

    def edit(d):
        block = _get(d, path[:-1])
        if kind == "delete":
            del block[path[-1]]
        elif kind == "rename":
            block[path[-1] + "x"] = block.pop(path[-1])
        else:
            block[path[-1]] = new

    p = _write_edited(tmp_path, written, edit)
    try:
        design = load_design(p)
    except SrbdesignError as exc:
        assert str(exc).strip()
        return
    assert kind != "rename", f"{path}: a misspelt key was accepted"
    out = design.to_dict()
    if kind == "delete" or path[0] in ("srbdesign_design", "srbdesign_version"):
        return  # derived again from its source, or an optional record; the file's identity
        # (format 1, the version that wrote it) is checked but not part of the design
    base = out.get("sizing_before_changes", out) if path[0] in SIZING_BLOCKS else out
    got = _get(base, path)
    assert got == new or (isinstance(new, float) and math.isnan(new) and math.isnan(got)) \
        or (isinstance(new, int) and not isinstance(new, bool) and float(new) == got), (path, new, got)


def test_the_schema_lists_every_field_of_the_sizing_blocks():
    """design/design_keys.py derives the keys of the sizing blocks from their dataclasses: they
    are the fields (and the derived values to_dict writes), so that a new field is read back,
    not refused."""
    from dataclasses import MISSING, fields

    from srbdesign.design.design_keys import BLOCK_KEYS, OPTIONAL_BLOCK_KEYS
    from srbdesign.design.results import BetaSearch, BetaTrial, Eq10Result, HarmonicCheck

    for name, cls, extra in (("eq10", Eq10Result, ()), ("harmonic_check", HarmonicCheck, ("ground_velocity_mps",)),
                             ("beta_search", BetaSearch, ("runs",)),
                             ("beta_search.trace[]", BetaTrial, ())):
        assert set(BLOCK_KEYS[name]) == {f.name for f in fields(cls)} | set(extra), name
        assert {f.name for f in fields(cls) if f.default is not MISSING} <= set(OPTIONAL_BLOCK_KEYS)


def test_the_bearing_block_and_the_summary_are_the_dataclasses_fields():
    """The keys of a design's bearing block (options.DESIGN_BEARING_KEYS, which maps each to the
    option that checks it) are BearingSpec's fields, and the summary keys are the Design fields
    so marked, in the order the document writes them."""
    from dataclasses import fields

    from srbdesign.design.results import SUMMARY_KEYS, BearingSpec, Design
    from srbdesign.options import DESIGN_BEARING_KEYS, DESIGN_STOP_KEYS

    assert tuple(DESIGN_BEARING_KEYS) == tuple(f.name for f in fields(BearingSpec))
    assert set(DESIGN_STOP_KEYS) <= set(DESIGN_BEARING_KEYS)
    names = [f.name for f in fields(Design)]
    assert set(SUMMARY_KEYS) <= set(names) and SUMMARY_KEYS == (
        "theta_u_deg", "theta_l_deg", "mu_star", "F_D_N", "F_D_total_N", "constant_acceleration_g",
        "beta", "inertance_kg")
    doc = size_design(SizeOptions(pga=0.4, target=0.1)).to_dict()
    assert tuple(doc)[:len(SUMMARY_KEYS)] == SUMMARY_KEYS


def test_size_options_are_built_from_their_fields():
    """SizeOptions.from_options takes every field that is an option (the CLI's flags and a batch
    job's keys are named as the options) and leaves out the rest; the one field that is no
    option, samples_per_cycle, is passed by name."""
    from dataclasses import fields

    from srbdesign.design.sizing import OPTION_FIELDS
    from srbdesign.options import OPTIONS

    names = [f.name for f in fields(SizeOptions)]
    assert [n for n in names if n not in OPTION_FIELDS] == ["samples_per_cycle"]
    assert OPTION_FIELDS == tuple(n for n in names if n in OPTIONS and n != "samples_per_cycle")
    values = {n: float(k) for k, n in enumerate(OPTION_FIELDS)} | {"name": "job", "kind": "size"}
    opts = SizeOptions.from_options(values, samples_per_cycle=64)
    assert all(getattr(opts, n) == values[n] for n in OPTION_FIELDS) and opts.samples_per_cycle == 64
    assert SizeOptions.from_options({"pga": 0.4}) == SizeOptions(pga=0.4)


def test_the_schema_lists_every_key_of_the_design_check_blocks():
    """The inner keys of the design-check blocks (ASCE 7-16 Chapter 17) are the fields of the dataclasses
    and functions that write them; the required ones are those without a default."""
    import inspect
    from dataclasses import MISSING, fields

    from srbdesign.design import check_table as checks
    from srbdesign.design.design_keys import CHECK_BLOCK_KEYS

    keys, required = CHECK_BLOCK_KEYS["cases[]"]
    assert keys == tuple(f.name for f in fields(checks.CaseResult))
    assert required == sum(f.default is MISSING for f in fields(checks.CaseResult))
    row = inspect.signature(checks._row).parameters
    assert CHECK_BLOCK_KEYS["design_checks[]"] == (tuple(row), sum(p.default is p.empty for p in row.values()))
    case = checks.CaseResult("nominal", 1.0, 1.0, 0.1, 0.05, 10.0)
    assert tuple(checks.governing([case])) == CHECK_BLOCK_KEYS["governing"][0]


@pytest.mark.parametrize("block, edit, message", [
    ("restoring_force", lambda d: d["restoring_force"].update(reqired=0.025),
     "restoring_force.reqired: unknown key (did you mean 'required'?)"),
    ("cases", lambda d: d["cases"][0].update(peak_acceleraton_g=0.1),
     "cases[0].peak_acceleraton_g: unknown key (did you mean 'peak_acceleration_g'?)"),
    ("governing", lambda d: d["governing"].update(acceleraton="nominal"),
     "governing.acceleraton: unknown key (did you mean 'acceleration'?)"),
    ("design_checks", lambda d: d["design_checks"][0].update(limt=1),
     "design_checks[0].limt: unknown key (did you mean 'limit'?)"),
    ("beta_interval", lambda d: d.update(beta_interval=[0.1]),
     "beta_interval: got [0.1], expected [beta_min (or null), beta_max]"),
])
def test_misspelt_keys_inside_design_check_blocks_are_refused(tmp_path, written, block, edit, message):
    p = _write_edited(tmp_path, written, edit)
    with pytest.raises(SrbdesignError, match=re.escape(message)):
        load_design(p)


def test_the_schema_lists_every_top_level_key_srbdesign_writes(written):
    from srbdesign.design.design_keys import TOP_KEYS

    assert set(yaml.safe_load(written)) <= set(TOP_KEYS)


def test_hardware_inputs_survive_an_edit(tmp_path):
    """Review: gear radii and a given flywheel mass are the user's inputs, not sizing results; an
    edit (here target_g) or a changed beta keeps them, with eq (19) for the inertance now
    (b = (1/2) m_I gamma_m^2: flywheel mass x gamma^2 / 2 is b again, to round-off)."""
    from srbdesign.design.overrides import with_beta
    sized = size_design(SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0, friction_ratio=0.05,
                                    period=1.0, gear_radii=(0.1, 0.02, 0.02, 0.1), flywheel_mass=3.0))
    path = tmp_path / "g.yaml"
    write_design(sized.to_dict(), path)

    def edit(d):
        d["target_g"] = 0.2
    edited = load_design(_write_edited(tmp_path, path.read_text(), edit))
    assert "hardware" in edited.sizing_before_changes
    for design in (edited, with_beta(sized, 0.5, "beta changed")):
        hw, b = design.hardware, design.model().inertance
        assert hw["gear_radii_m"] == {"r_gw": 0.1, "r_rp": 0.02, "r_fp": 0.02, "r_fw": 0.1}
        assert hw["flywheel_mass_given_kg"] == 3.0 and hw["inertance_kg"] == pytest.approx(b, rel=1e-12)
        assert 0.5 * hw["flywheel_mass_kg"] * hw["gamma_m"] ** 2 == pytest.approx(b, rel=1e-12)
        assert 0.5 * 3.0 * hw["gamma_m_needed"] ** 2 == pytest.approx(b, rel=1e-12)
