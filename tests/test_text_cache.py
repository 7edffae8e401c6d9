"""The text caches of srbdesign.report.agg_text kept between processes (docs/performance.md).

Source of truth: matplotlib's own ``FigureCanvasAgg``; every comparison is exact (bytes), since
each cached value is one matplotlib computed, written and read back unchanged.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np

_DRAW = r"""
import sys
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from srbdesign.report import agg_text

def pixels(canvas_class):
    fig = Figure(figsize=(6, 3), dpi=120)
    canvas = canvas_class(fig)
    ax = fig.subplots()
    for i in range(6):
        ax.plot([0, 1, 2], [i, i + 1, i * 0.5], label=f"curve {i}: beta = {0.05 * i:.3g}")
    ax.set_xlabel("relative displacement x_u [m]")
    ax.set_ylabel("absolute acceleration [g]")
    ax.set_title("a title, rotated labels too")
    ax.tick_params(axis="x", labelrotation=30)
    ax.legend(fontsize=8)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba()).copy()

ours = pixels(agg_text.Canvas)
np.save(sys.argv[1], ours)
if len(sys.argv) > 2:
    np.save(sys.argv[2], pixels(FigureCanvasAgg))
print(agg_text._DISK["dirty"], len(agg_text._GLYPHS), len(agg_text._SHAPES), len(agg_text._EXTENTS))
"""


def _draw(tmp_path, cache, *outs):
    env = dict(os.environ, SRBDESIGN_TEXT_CACHE=str(cache))
    res = subprocess.run([sys.executable, "-c", _DRAW, *map(str, outs)], capture_output=True, text=True,
                         check=True, env=env, cwd=tmp_path)
    dirty, glyphs, shapes, extents = res.stdout.split()
    return dirty == "True", int(glyphs), int(shapes), int(extents)


def test_a_second_process_draws_matplotlibs_pixels_from_the_file(tmp_path):
    """A process that drew writes its extents, shapes and glyph bitmaps to the cache file at
    its end; a second process (fresh interpreter) takes every one of them from that file (it
    computes none: nothing is left to write, and the file is not rewritten) and draws the
    pixels matplotlib's own canvas draws, byte for byte. Exact: the values are matplotlib's,
    written as JSON and raw bytes and read back unchanged."""
    cache = tmp_path / "text-cache.bin"
    first = _draw(tmp_path, cache, tmp_path / "first.npy", tmp_path / "plain.npy")
    assert first[0] and first[1] > 50  # values computed, glyphs cached
    written = cache.read_bytes()
    assert written.startswith(b"srbdesign text cache")
    second = _draw(tmp_path, cache, tmp_path / "second.npy")
    assert second == (False, first[1], first[2], first[3])  # each value from the file, none computed
    assert cache.read_bytes() == written  # nothing new: not rewritten
    plain = np.load(tmp_path / "plain.npy")
    assert np.array_equal(np.load(tmp_path / "first.npy"), plain)
    assert np.array_equal(np.load(tmp_path / "second.npy"), plain)


def test_a_stale_or_damaged_file_is_ignored(tmp_path):
    """The file is read only when written for the same settings and font files: a truncated
    file, another header (an rcParam of text changed), a font file whose size or time changed,
    and a foreign file are each ignored (the caches start empty), with no error."""
    import matplotlib

    from srbdesign.report import agg_text

    cache = tmp_path / "text-cache.bin"
    _draw(tmp_path, cache, tmp_path / "first.npy")
    data = cache.read_bytes()
    assert agg_text._read(cache) is not None  # the file as written is read

    cut = tmp_path / "cut.bin"
    cut.write_bytes(data[:-10])
    assert agg_text._read(cut) is None

    foreign = tmp_path / "foreign.bin"
    foreign.write_bytes(b"not a cache\n" + data)
    assert agg_text._read(foreign) is None

    head, _, rest = data.partition(b"\n")
    line, _, blob = rest.partition(b"\n")
    body = json.loads(line)
    font = next(iter(body["files"]))
    body["files"][font] = [body["files"][font][0] + 1, body["files"][font][1]]
    moved = tmp_path / "moved.bin"
    moved.write_bytes(head + b"\n" + json.dumps(body).encode() + b"\n" + blob)
    assert agg_text._read(moved) is None

    old = matplotlib.rcParams["text.antialiased"]
    try:
        matplotlib.rcParams["text.antialiased"] = not old
        assert agg_text._read(cache) is None
    finally:
        matplotlib.rcParams["text.antialiased"] = old
    assert agg_text._read(cache) is not None


def test_keys_are_written_and_read_back_equal():
    """The file names each key by its JSON text: tuples, None, floats, booleans and FreeType's
    load flags read back equal and hash equal (the in-memory caches are looked up with them)."""
    from matplotlib.backends.backend_agg import get_hinting_flag

    from srbdesign.report import agg_text

    key = ("0.25", (("sans-serif",), "normal", "normal", 400, "normal", 10.0, None, "dejavusans"), 120,
           get_hinting_flag(), None, True, -0.1)
    back = agg_text._dec(json.loads(agg_text._key(key)))
    assert back == key and hash(back) == hash(key)
    assert type(back[3]) is type(key[3])


_TITLE = r"""
import os, sys
from matplotlib.figure import Figure
from srbdesign.report import agg_text

agg_text.MAX_FILE_GLYPHS = int(os.environ["CAP"])
fig = Figure(figsize=(4, 2), dpi=100)
canvas = agg_text.Canvas(fig)
fig.suptitle(sys.argv[1])
canvas.draw()
"""


def _file_glyphs(cache) -> int:
    data = cache.read_bytes()
    start = data.index(b"\n") + 1
    body = json.loads(data[start:data.index(b"\n", start)])
    return sum(len(t) for t in body["glyphs"].values())


def test_the_file_keeps_the_union_of_the_runs_under_its_cap(tmp_path):
    """A run that adds a few glyphs to a file keeps the file's own: the cap applies to the
    union written, not to the file counted twice (once as read at the start, once as re-read at
    the end; a reviewer's case: the file shrank from 77 to 31 glyphs). Past the cap a run writes
    its own entries alone, and at most the cap of its glyphs. Exact integer counts."""
    cache = tmp_path / "text-cache.bin"
    env = dict(os.environ, SRBDESIGN_TEXT_CACHE=str(cache), CAP="40000")

    def run(title: str, cap: int) -> int:
        subprocess.run([sys.executable, "-c", _TITLE, title], check=True, cwd=tmp_path,
                       env=dict(env, CAP=str(cap)))
        return _file_glyphs(cache)

    first = run("The quick brown fox jumps over the lazy dog, twice over", 40000)
    union = run("xyz 123 QZ", first + 20)  # a few new glyphs: the union fits
    assert union > first
    alone = run("#%&", first)  # the union is past the cap: this run's entries alone
    assert 0 < alone <= first and alone < union
    capped = run("Pack my box with five dozen liquor jugs", 5)  # its own glyphs past the cap
    assert capped == 5


_CHANGED = r"""
import sys
from matplotlib.figure import Figure
from matplotlib.font_manager import findfont
from srbdesign.report import agg_text

fig = Figure(figsize=(4, 2), dpi=100)
canvas = agg_text.Canvas(fig)
fig.suptitle("a title")
canvas.draw()
used = findfont(fig.texts[0].get_fontproperties())
state = agg_text._file_state
agg_text._file_state = lambda f: [0, 0] if f == used else state(f)  # the font file replaced now
agg_text.save_caches()
"""


def test_a_font_changed_during_the_run_writes_no_file(tmp_path):
    """The values a process computed are its fonts' as they were when it read the file (their
    size and modification time taken then): a font file replaced while it ran (a package
    upgrade mid-batch) leaves the file unwritten, so no value of the old font is stamped with
    the new one's state. Exact: the file is absent."""
    cache = tmp_path / "text-cache.bin"
    subprocess.run([sys.executable, "-c", _CHANGED], check=True, cwd=tmp_path,
                   env=dict(os.environ, SRBDESIGN_TEXT_CACHE=str(cache)))
    assert not cache.exists()
    subprocess.run([sys.executable, "-c", _CHANGED.replace("[0, 0] if f == used else ", "")], check=True,
                   cwd=tmp_path, env=dict(os.environ, SRBDESIGN_TEXT_CACHE=str(cache)))
    assert cache.exists()  # the same run with the fonts unchanged writes it
