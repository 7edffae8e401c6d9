"""MkDocs hook: the command reference, generated from the command line itself.

At every build the marker ``<!-- srbdesign-cli-reference -->`` in docs/cli.md is replaced by one
section per command, made from the click command behind the typer app
(``typer.main.get_command``): its help text, usage line and the help record of each argument and
option, the same strings that ``srbdesign COMMAND --help`` prints. So the reference cannot drift
from the CLI. (mkdocs-click would do this, but it checks for click's own classes, and typer now
ships a click of its own.)
"""

from __future__ import annotations

from collections.abc import Iterator

MARKER = "<!-- srbdesign-cli-reference -->"


def _text(text: str) -> str:
    """One Markdown line; brackets (units such as [kg]) escaped, so they are not links."""
    return " ".join(text.split()).replace("[", "\\[").replace("]", "\\]")


def _cell(text: str) -> str:
    return _text(text).replace("|", "\\|")


def _commands(command, ctx) -> Iterator[tuple[object, object]]:
    """Depth first, sub-commands in name order: (command, its context)."""
    yield command, ctx
    for name in sorted(getattr(command, "commands", {}) or {}):
        sub = command.commands[name]
        if sub.hidden:
            continue
        yield from _commands(sub, sub.make_context(name, [], parent=ctx, resilient_parsing=True))


def reference() -> str:
    """The Markdown of every command: heading, help, usage, arguments and options."""
    import typer

    from srbdesign.cli import app

    root = typer.main.get_command(app)
    lines: list[str] = []
    for command, ctx in _commands(root, root.make_context("srbdesign", [], resilient_parsing=True)):
        path = ctx.command_path
        depth = path.count(" ")
        lines += [f"##{'#' * min(depth, 1)} `{path}`", ""]
        if command.help:
            lines += [_text(para) + "\n" for para in command.help.split("\n\n")]
        lines += ["```text", command.get_usage(ctx), "```", ""]
        rows = [(p.param_type_name, p.get_help_record(ctx)) for p in command.get_params(ctx)]
        rows = [(kind, record) for kind, record in rows if record is not None]
        if rows:
            lines += ["| argument or option | kind | help |", "|---|---|---|"]
            lines += [f"| `{name}` | {kind} | {_cell(help_text)} |"
                      for kind, (name, help_text) in rows]
            lines.append("")
        subs = [name for name in sorted(getattr(command, "commands", {}) or {})
                if not command.commands[name].hidden]
        if subs:
            lines += ["Commands: " + ", ".join(f"`{path} {name}`" for name in subs), ""]
    return "\n".join(lines)


def on_page_markdown(markdown: str, page, config, files) -> str:
    """MkDocs event: fill in the marker (docs/cli.md holds it)."""
    if MARKER in markdown:
        markdown = markdown.replace(MARKER, reference())
    return markdown
