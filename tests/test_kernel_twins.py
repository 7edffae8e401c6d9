"""The Python kernel twins carry the C kernel's function names.

The Python kernels (``_pykernel``, ``_pyharmonic``, ``_pystop``, ``_pypreslip``, ``_pyvertical``
and their leaves ``_pycommon``, ``_pytaylor``) port the C kernel (``_ckernel.c`` and its
``*.inc.c`` fragments) statement by statement, and stay bit-identical to it
(tests/verification/test_kernel_agreement.py). A reader who finds ``slip_restart`` in C looks for
``slip_restart`` in Python: this parses every function definition of the C sources and holds that
each has a Python function or method of that name (a leading underscore, Python's module-private
mark, allowed), except the few listed below with the reason each has none.
"""

import ast
import re
from pathlib import Path

import pytest

CORE = Path(__file__).resolve().parents[1] / "srbdesign" / "core"
TWINS = ("_pykernel", "_pyharmonic", "_pystop", "_pypreslip", "_pyvertical", "_pycommon", "_pytaylor")

#: the exported entry points: the C library's symbols carry its ``srb_`` prefix, the Python twins
#: (called by the dispatcher ``_kernel`` with the same arguments) do not
ENTRY_POINTS = {"srb_integrate": "integrate", "srb_integrate_harmonic": "integrate_harmonic",
                "srb_integrate_vertical": "integrate_vertical"}

#: C functions without a Python function of their own, and why
NO_TWIN = {
    "srb_abi_version": "the library's ABI check; the Python side is kernel_contract.ABI_VERSION",
    "srb_struct_size": "the library's struct-size check, read by _kernel on load",
    "srb_vertical_struct_size": "the library's struct-size check, read by _kernel on load",
    "py_max": "C's spelling of Python's builtin max (the NaN rule of max(a, b))",
    "py_min": "C's spelling of Python's builtin min",
    "note_max": "inside Result.note_peak (the running peaks of |v| and |x'' + f|)",
    "advance": "inline in each Python loop: snap, then Result.note_peak and push_row",
    "end_substep": "inline in each Python loop: advance, apply_event, then Result.stopped",
    "start_result": "Result's constructor and the first push_row",
    "preslip_record": "inline in _pykernel.integrate: preslip_restart returns the new mode and "
                      "zone as values, so the loop calls it and preslip_motion itself",
    "poly_and_slope": "C fuses poly_at and its derivative in one loop (dpoly_at in Python)",
    "poly_block": "poly_rows: numpy evaluates all of a sub-step's rows at once, not 8 at a time",
    "scaled_problem": "the constructor of _pyvertical._Scaled",
    "s_at": "inline in _pyvertical.integrate_vertical (S[i] + s1 (t - ti), as f is in every loop)",
}

#: a function definition: return type, name, parameters, then its body's brace (prototypes end
#: in ``;`` and are not matched)
C_DEFINITION = re.compile(r"^(?:static |SRB_EXPORT )?(?:inline )?(?:const )?[a-z_0-9]+ \*?([a-z_0-9]+)\([^;{]*?\)\s*\{",
                          flags=re.MULTILINE)


def _c_functions() -> set[str]:
    sources = sorted(CORE.glob("_ckernel*.c"))
    if not sources:
        pytest.skip(f"no C sources in {CORE} (an installed wheel)")
    return {name for path in sources for name in C_DEFINITION.findall(path.read_text())}


def _python_functions() -> set[str]:
    """Module-level functions and classes' methods of the twins."""
    names = set()
    for module in TWINS:
        for node in ast.parse((CORE / f"{module}.py").read_text()).body:
            if isinstance(node, ast.FunctionDef):
                names.add(node.name)
            elif isinstance(node, ast.ClassDef):
                names |= {m.name for m in node.body if isinstance(m, ast.FunctionDef)}
    return names


def test_every_c_function_has_a_python_twin_of_its_name():
    c, python = _c_functions(), _python_functions()
    missing = sorted(name for name in c - NO_TWIN.keys()
                     if ENTRY_POINTS.get(name, name) not in python and f"_{name}" not in python)
    assert missing == []


def test_the_exceptions_are_current():
    """Each listed exception is a C function that indeed has no twin of its name: a twin that
    gains the name, or a C function that goes, takes its entry out (the list only shrinks)."""
    c, python = _c_functions(), _python_functions()
    stale = sorted(name for name in NO_TWIN if name not in c or name in python or f"_{name}" in python)
    assert stale == []
    assert {ENTRY_POINTS[n] for n in ENTRY_POINTS if n in c} <= python


def test_the_parse_finds_the_kernel():
    """The definition pattern finds functions of every fragment (an empty parse would pass the
    tests above trivially), and no prototype."""
    c = _c_functions()
    assert {"srb_integrate", "stick_step", "apply_event", "poly_peak", "harmonic_slip", "stop_event",
            "preslip_event", "vertical_arc", "quad_roots"} <= c
    assert len(c) > 70
