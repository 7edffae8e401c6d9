"""One type per option on the command line. Each command states its flags' Python types in typed
aliases (srbdesign/cli: ``Annotated[Optional[float], option("mass")]``, mypy-checked), one alias
per command where commands declare a flag their own way (``size --pga`` required, ``verify
--period`` with its default shown); this holds every declaration of an option's flag to the type
the option-property tests expect typer to hand over."""

from __future__ import annotations

import typer

from srbdesign.cli import app
from srbdesign.options import OPTIONS, boolean
from test_option_properties import CLI_TYPES, NO_FLAG

#: the click type name typer makes of each Python type of CLI_TYPES
CLICK_TYPE = {float: "float", int: "int", str: "str"}
#: flags a command spells otherwise than their option (as tests/cli/test_help.py RESPELLED)
RESPELLED = {("records", "floor", "--period"): "floor_period",
             ("records", "floor", "--damping"): "floor_damping"}


def _declared_types() -> dict[str, set[tuple[str, bool]]]:
    """Per option, the (click type name, on/off flag) of its flag on every command that takes it."""
    by_flag = {o.flag: o.name for o in OPTIONS.values()}
    seen: dict[str, set[tuple[str, bool]]] = {}

    def walk(cmd, path):
        for param in getattr(cmd, "params", ()):
            for flag in getattr(param, "opts", ()):
                name = RESPELLED.get((*path, flag), by_flag.get(flag))
                if name is None:  # no option's flag (--json, --out, ...)
                    continue
                seen.setdefault(name, set()).add((param.type.name, bool(getattr(param, "is_flag", False))))
        for sub_name, sub in getattr(cmd, "commands", {}).items():
            walk(sub, (*path, sub_name))

    walk(typer.main.get_command(app), ())
    return seen


def test_every_flag_of_an_option_has_one_type_the_property_tests_expect():
    """Source: tests/test_option_properties.py ``CLI_TYPES`` (what typer hands over for a typed
    value; the rest floats), a ``boolean`` option an on/off flag, ``--target-spectrum`` a path.
    Exact: type names compared, on every command that takes the flag."""
    seen = _declared_types()
    # every option was reached, but those no command has a flag for
    assert set(seen) == set(OPTIONS) - {name for _, name in NO_FLAG}
    expected = {name: {("boolean", True) if OPTIONS[name].check is boolean
                       else ("path", False) if name == "target_spectrum"
                       else (CLICK_TYPE[CLI_TYPES.get(name, float)], False)}
                for name in seen}
    # the one option of two meanings: verify --vertical a switch (each record X takes its X-up
    # file), analyze record --vertical FILE (test_option_properties ELSEWHERE)
    expected["vertical"] = {("boolean", True), ("str", False)}
    assert seen == expected
