"""CSV tables: a ``# srbdesign ...`` marker line, a header and one row per mapping (keys not
among the columns ignored; None written as an empty field), written atomically."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Iterable, Mapping, Sequence

from srbdesign.io.files import MARKER, atomic_open


def write_table(path: Path, note: str, columns: Sequence[str], rows: Iterable[Mapping],
                lineterminator: str = "\r\n") -> None:
    """Write ``rows`` under the marker line ``# <marker>: <note>`` (see
    :func:`srbdesign.io.files.atomic_open`). ``lineterminator`` ends the header and the rows
    (the marker line ends with ``\\n``)."""
    with atomic_open(path, newline="") as fh:
        fh.write(f"# {MARKER}: {note}\n")
        w = csv.DictWriter(fh, fieldnames=list(columns), extrasaction="ignore",
                           lineterminator=lineterminator)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})
