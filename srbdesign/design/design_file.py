"""Design files (``design.yaml``): written by ``srbdesign size``, read by ``verify`` and batch configs.

The first line marks the file as srbdesign's own (:data:`srbdesign.io.files.MARKER`) and the last
line holds a hash of the content before it (:func:`srbdesign.io.files.seal`). A later ``size``
replaces only such a file with its hash intact; an edited one is read as the user's input but never
overwritten without ``--force``; one whose hash line is missing (cut short) is refused.

The file is the document of a :class:`~srbdesign.design.results.Design`, so it lives with it: its
schema (:mod:`srbdesign.design.design_keys`) is derived from the design's dataclasses, and the
YAML and the sealed, atomic write come from io.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from srbdesign import __version__
from srbdesign.design.design_keys import FRICTION_KEYS, copy_problems, key_problems, set_aside_sizing
from srbdesign.errors import ConfigError
from srbdesign.io.files import HASH_TAG, MARKER, atomic_write, guard_output, seal, seal_state
from srbdesign.io.yamlio import dump_yaml, line_of, load_yaml_with_lines
from srbdesign.options import BEARING_KEYS, DESIGN_BEARING_KEYS, DESIGN_CHECK_KEYS, OPTIONS, POS_G, BadValue
from srbdesign.options import DESIGN_OPTIONAL_KEYS as STOP_KEYS

FORMAT_KEY = "srbdesign_design"
FORMAT_VERSION = 1



def write_design(doc: dict, path: str | Path, force: bool = False, command: str = "srbdesign size") -> str | None:
    """Write ``doc`` as YAML; return the note of :func:`guard_output` (replaced file) or None."""
    p = Path(path)
    note = guard_output(p, force=force, kind="design")
    body = {FORMAT_KEY: FORMAT_VERSION, "srbdesign_version": __version__, **doc}
    text = (f"# {MARKER} ({command}); `srbdesign verify --design {p.name}` reads it back.\n"
            "# Units: g, deg, N, kg, m, s. Edit with care: `verify` re-checks every value.\n")
    text += dump_yaml(_plain(body))
    atomic_write(p, seal(text))
    return note


def _plain(obj: Any) -> Any:
    """numpy scalars and tuples -> plain Python for safe_dump."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        return obj.item()
    return obj


def _check_design_checks(doc: dict) -> list[str]:
    """Check the property bounds and the capacity a design keeps (so verify uses the same)."""
    problems = []
    for key, option in DESIGN_CHECK_KEYS.items():
        if doc.get(key) is None:
            continue
        try:
            doc[key] = OPTIONS[option].check(doc[key])
        except BadValue as bad:
            problems.append(f"{key}: got {doc[key]!r}, expected {bad}")
    return problems


#: keys a design's ``bearing`` block must have (the others are derived)
REQUIRED_BEARING_KEYS = ("mass_kg", "theta_u_deg", "theta_l_deg", "arc_radius_m", "arc_range_m",
                         "roller_mass_ratio", "beta")


def _seal_state(p: Path) -> str:
    """The seal of a design file; a file srbdesign wrote ends with its content hash, and one
    without it was cut short (refused)."""
    try:
        state = seal_state(p.read_bytes())
    except OSError as exc:
        raise ConfigError(f"cannot read ({exc.strerror or exc})", p) from None
    if state == "truncated":
        raise ConfigError(
            f"the file is marked '{MARKER}' but its last line `# {HASH_TAG} ...` is missing: "
            "it is truncated (an interrupted copy or write); "
            "write it again with `srbdesign size` (if you wrote it yourself, delete its first "
            "comment line)", p)
    return state


def read_design(path: str | Path) -> dict:
    """Read and check a design file; every problem is listed (line, key path, value, expectation).

    The values are checked by the same table as batch configs (:data:`srbdesign.options.BEARING_KEYS`);
    unknown keys, and copies that disagree with their source, are refused
    (:mod:`srbdesign.design.design_keys`). A file edited since srbdesign wrote it is read as the
    user's input, its sizing blocks set aside under ``sizing_before_changes``.
    """
    p = Path(path)
    doc, lines = load_yaml_with_lines(p)
    state = _seal_state(p)
    if not isinstance(doc, dict):
        raise ConfigError("expected a mapping with a 'bearing' block (a file written by "
                          "`srbdesign size`)", p)
    problems = key_problems(doc, tuple(DESIGN_BEARING_KEYS))
    if doc.get(FORMAT_KEY, FORMAT_VERSION) != FORMAT_VERSION:
        problems.append(f"{FORMAT_KEY}: got {doc[FORMAT_KEY]!r}, expected {FORMAT_VERSION} (the "
                        "design-file format this srbdesign reads)")
    if not isinstance(doc.get("srbdesign_version", ""), str):
        problems.append(f"srbdesign_version: got {doc['srbdesign_version']!r}, expected the text "
                        "of the srbdesign version that wrote the file")
    b = doc.get("bearing")
    if not isinstance(b, dict):
        problems.append("bearing: missing (expected the block `srbdesign size` writes)")
    else:
        for key, option in DESIGN_BEARING_KEYS.items():
            check = BEARING_KEYS[option]
            if key not in b:
                if key in REQUIRED_BEARING_KEYS:
                    problems.append(f"bearing.{key}: missing (expected {check.expected})")
                continue
            if b[key] is None and key in FRICTION_KEYS + ("arc_radius_m", "arc_range_m") + STOP_KEYS:
                continue  # a form or a length left to be derived, or no end stop / pre-slip
            try:
                b[key] = check(b[key])
            except BadValue as bad:
                problems.append(f"bearing.{key}: got {b[key]!r}, expected {bad}")
        if not problems:
            b.setdefault("srbs", 1)
            if all(b.get(k) is None for k in FRICTION_KEYS):
                problems.append("bearing: no friction (expected F_D_total_N, F_D_N or mu_star)")
    for key in ("pga_g", "target_g"):
        what = "PGA demand" if key == "pga_g" else "acceleration target"
        if key not in doc:
            problems.append(f"{key}: missing (expected the design's {what} [g])")
            continue
        try:
            doc[key] = POS_G(doc[key])
        except BadValue as bad:
            problems.append(f"{key}: got {doc[key]!r}, expected {bad}")
    problems += _check_design_checks(doc)
    if not problems:
        problems = copy_problems(doc)
    if problems:
        located = []
        for msg in problems:
            line = line_of(lines, msg.split(":", 1)[0].strip())
            located.append(f"line {line}: {msg}" if line else msg)
        raise ConfigError(located, p)
    if state == "edited":
        doc = set_aside_sizing(doc, f"{p.name} was edited after srbdesign wrote it; these blocks "
                                    "describe the file as written")
    return doc
