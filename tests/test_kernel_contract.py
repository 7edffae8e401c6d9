"""The C kernel's ``#define``s of the contract equal the Python side's (kernel_contract.py).

The codes are defined twice, once per language (the C file cannot import Python); this parses
``_ckernel.c`` and holds every ``EV_``/``STATUS_``/``END_`` code and ``SRB_ABI_VERSION`` equal to
:mod:`srbdesign.core.kernel_contract`, both ways: no code on one side only.
"""

import re
from pathlib import Path

from srbdesign.core import _kernel, kernel_contract

C_SOURCE = Path(kernel_contract.__file__).with_name("_ckernel.c")
PREFIXES = ("EV_", "STATUS_", "END_")


def _c_defines() -> dict[str, int]:
    found = re.findall(r"^#define\s+((?:EV|STATUS|END)_[A-Z_]+|SRB_ABI_VERSION)\s+(\d+)\b",
                       C_SOURCE.read_text(), flags=re.MULTILINE)
    return {name: int(value) for name, value in found}


def test_c_defines_equal_the_contract():
    c = _c_defines()
    assert c.pop("SRB_ABI_VERSION") == kernel_contract.ABI_VERSION
    python = {n: getattr(kernel_contract, n) for n in dir(kernel_contract) if n.startswith(PREFIXES)
              and n != "EVENT_NAMES"}
    assert c == python
    # the parse found the codes (an empty match on both sides would pass trivially)
    assert {"EV_STICK", "EV_STOP_RECONTACT", "STATUS_FULL", "END_STOP_FORCE"} <= c.keys()


def test_every_event_code_has_a_name_and_the_codes_are_distinct():
    events = {n: v for n, v in vars(kernel_contract).items() if n.startswith("EV_")}
    assert sorted(kernel_contract.EVENT_NAMES) == sorted(events.values())
    assert len(set(events.values())) == len(events)


def test_the_dispatcher_re_exports_the_contract():
    """Callers keep ``_kernel.EV_STICK``, ``_kernel.KernelResult``: the same objects, not copies."""
    for name in ("ABI_VERSION", "EVENT_NAMES", "STATUS_OK", "STATUS_STOPPED", "EV_STICK",
                 "KernelResult", "KernelState"):
        assert getattr(_kernel, name) is getattr(kernel_contract, name)
