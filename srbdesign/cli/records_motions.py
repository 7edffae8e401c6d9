"""``srbdesign records floor`` and ``srbdesign records convert``: records as engineers prepare
them. Both write a YAML record (the schema of :mod:`srbdesign.io.yaml_record`, units g,
same dt) atomically, with the provenance in ``metadata``; ``verify`` then runs it like any record.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from srbdesign.cli.common import (  # rich, imported when a table is drawn
    ForceOpt,
    JsonOpt,
    RecordsDirOpt,
    Table,
    Text,
    command_boundary,
    console,
    option,
    parse_option,
    print_json,
    print_warnings,
)
from srbdesign.cli.motion_flags import (
    ColumnOpt,
    DtOpt,
    SkipRowsOpt,
    TimeColumnOpt,
    UnitsOpt,
    refuse_unused_text_options,
    text_options,
)

#: ``--out`` of both (floor's optional: without it the record is only printed; convert's required)
RECORD_OUT_HELP = "Write the record here (YAML, units g)."
#: ``floor``'s building mode: ``--period`` and ``--damping`` (options floor_period, floor_damping)
FloorPeriodOpt = Annotated[Optional[float], option("floor_period", flag="--period")]
FloorDampingOpt = Annotated[Optional[float], option("floor_damping", flag="--damping")]
ModesOpt = Annotated[Optional[str], option("modes")]


def _write(record, out: Path, force: bool, command: str) -> str | None:
    """Write ``record`` to ``out`` (YAML, g) unless a file srbdesign did not write is there."""
    from srbdesign.io.files import MARKER, guard_output
    from srbdesign.io.yaml_record import write_yaml_record

    note = guard_output(out, force=force, kind="record")
    write_yaml_record(record, out, comment=f"{MARKER}: {command}")
    return note


def _summary(record, ground, out: Path | None) -> dict:
    return {"name": record.name, "from": ground.name, "npts": record.npts, "dt_s": record.dt_s,
            "pga_g": record.pga_g, "ground_pga_g": ground.pga_g, "metadata": dict(record.metadata),
            "out": None if out is None else str(out)}


def _print(doc: dict, title: str) -> None:
    t = Table(title=title, show_header=False)
    t.add_column("field")
    t.add_column("value")
    labels = {"name": "name", "from": "from", "npts": "NPTS", "dt_s": "DT [s]", "pga_g": "PGA [g]",
              "ground_pga_g": "ground PGA [g]"}
    for key, label in labels.items():
        value = doc[key]
        t.add_row(Text(label), Text(f"{value:.6g}" if isinstance(value, float) else str(value)))
    for key in ("modes", "units", "source"):
        if key in doc["metadata"]:
            t.add_row(Text(key), Text(str(doc["metadata"][key])))
    console.print(t)
    console.print(f"wrote {doc['out']}" if doc["out"] else "no --out given: nothing written", highlight=False)


def _finish(record, source, out: Path | None, force: bool, command: str, as_json: bool, title: str) -> None:
    """Write ``record`` to ``out`` (if given), print the warnings, then the summary."""
    notes = list(source.warnings)
    if out is not None:
        notes += [n for n in [_write(record, out, force, command)] if n]
    print_warnings(notes)
    doc = _summary(record, source, out)
    if as_json:
        print_json(doc)
    else:
        _print(doc, title)


def floor_command(
    record: Annotated[str, typer.Argument(help="The ground record: an ID (FF-7), a file or a glob matching one file.")],
    period: FloorPeriodOpt = None,
    damping: FloorDampingOpt = None,
    modes: ModesOpt = None,
    out: Annotated[Optional[Path], typer.Option("--out", help=RECORD_OUT_HELP)] = None,
    records_dir: RecordsDirOpt = None,
    dt: DtOpt = None, time_column: TimeColumnOpt = None, column: ColumnOpt = None,
    units: UnitsOpt = None, skip_rows: SkipRowsOpt = None,
    force: ForceOpt = False,
    as_json: JsonOpt = False,
) -> None:
    """Floor motion a_g + sum_i G_i x_i'' of linear building modes under a ground record (one
    mode: its absolute acceleration), as a YAML record with the record's dt."""
    from srbdesign.design import floor_record, modes_from
    from srbdesign.io.lookup import resolve_record

    chosen = modes_from(parse_option("floor_period", period, "--period"),
                        parse_option("floor_damping", damping, "--damping"), None, modes)
    texts, given = text_options(dt, time_column, column, units, skip_rows)
    ground = resolve_record(record, records_dir=records_dir, text_options=texts)
    refuse_unused_text_options(given, [ground])
    _finish(floor_record(ground, chosen), ground, out, force, "srbdesign records floor", as_json,
            f"floor motion of {ground.name}")


def convert_command(
    file: Annotated[Path, typer.Argument(help="A column text record (.csv, .tsv, .txt, .dat), or any record file.")],
    out: Annotated[Path, typer.Option("--out", help=RECORD_OUT_HELP)],
    dt: DtOpt = None, time_column: TimeColumnOpt = None, column: ColumnOpt = None,
    units: UnitsOpt = None, skip_rows: SkipRowsOpt = None,
    force: ForceOpt = False,
    as_json: JsonOpt = False,
) -> None:
    """Convert a CSV/TSV/whitespace column record (or an AT2 file) to a YAML record in g."""
    from srbdesign.io.lookup import read_record

    texts, given = text_options(dt, time_column, column, units, skip_rows)
    rec = read_record(file, texts)
    refuse_unused_text_options(given, [rec])
    _finish(rec, rec, out, force, "srbdesign records convert", as_json, f"record {rec.name}")


def register(records_app: typer.Typer) -> None:
    """Add ``floor`` and ``convert`` to ``srbdesign records``."""
    records_app.command("floor")(command_boundary(floor_command))
    records_app.command("convert")(command_boundary(convert_command))
