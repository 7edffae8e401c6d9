"""The one YAML loader of srbdesign: ``safe_load`` semantics, duplicate keys rejected,
every parse problem reported with the file and the line (records, designs, configs)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import yaml

from srbdesign.budgets import check_file_size
from srbdesign.errors import ConfigError

#: most nodes that aliases (``*name``) may add to a document once expanded: a few shared blocks
#: are fine, an alias bomb (anchors nested to expand into billions of nodes) is refused
MAX_ALIAS_NODES = 100_000


class UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate (and unhashable) mapping keys, and aliases that
    expand beyond :data:`MAX_ALIAS_NODES` nodes (or into themselves)."""

    def __init__(self, stream):
        super().__init__(stream)
        self._expanded: dict[int, int] = {}
        self._alias_nodes = 0
        self._open_anchors: set[str] = set()

    def compose_node(self, parent, index):
        event = self.peek_event()
        if isinstance(event, yaml.events.AliasEvent):
            if event.anchor in self._open_anchors:
                raise yaml.composer.ComposerError(
                    None, None, f"alias *{event.anchor} refers to a block that contains it "
                    "(a recursive structure)", event.start_mark)
            node = self.anchors.get(event.anchor)
            if node is not None:
                self._alias_nodes += _expanded_size(node, self._expanded)
                if self._alias_nodes > MAX_ALIAS_NODES:
                    raise yaml.composer.ComposerError(
                        None, None, f"aliases expand to more than {MAX_ALIAS_NODES} nodes "
                        f"(at *{event.anchor}); refusing a YAML alias bomb", event.start_mark)
            return super().compose_node(parent, index)
        anchor = getattr(event, "anchor", None)
        if anchor is None:
            return super().compose_node(parent, index)
        self._open_anchors.add(anchor)
        try:
            return super().compose_node(parent, index)
        finally:
            self._open_anchors.discard(anchor)


def _expanded_size(node: Any, memo: dict[int, int]) -> int:
    """Nodes of the (complete) ``node`` with every alias expanded (memoised: linear in the
    composed graph)."""
    key = id(node)
    if key not in memo:
        total = 1
        if isinstance(node, yaml.SequenceNode):
            total += sum(_expanded_size(v, memo) for v in node.value)
        elif isinstance(node, yaml.MappingNode):
            total += sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
        memo[key] = total
    return memo[key]


def _construct_unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                None, None, f"unhashable key {key!r}", key_node.start_mark) from None
        line = key_node.start_mark.line + 1
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r} (first at line {seen[key]})", key_node.start_mark)
        seen[key] = line
    return loader.construct_mapping(node, deep=deep)


UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_unique_mapping)

if getattr(yaml, "__with_libyaml__", False):
    from yaml.cyaml import CParser

    class PackagedDataLoader(CParser, yaml.constructor.SafeConstructor, yaml.resolver.Resolver):
        """:class:`UniqueKeyLoader` on libyaml's parser (the same ``safe_load`` constructor and
        resolver, duplicate keys rejected) for srbdesign's own package data: its scanner is
        C, about ten times faster; it has no alias guard, which data shipped with the package
        does not need. ``tests/test_records_catalog.py`` compares the two on the catalog."""

        def __init__(self, stream):
            CParser.__init__(self, stream)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)

    PackagedDataLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_unique_mapping)
else:  # PyYAML built without libyaml
    PackagedDataLoader = UniqueKeyLoader  # type: ignore[misc]


def parse_yaml(text: str, fail: Callable[[str, int | None], Exception], *,
               packaged: bool = False) -> tuple[Any, Any]:
    """YAML text -> (data, root node); problems raise ``fail(message, line)``. ``packaged``:
    srbdesign's own package data (the record catalog), read by :class:`PackagedDataLoader`."""
    try:
        loader = (PackagedDataLoader if packaged else UniqueKeyLoader)(text)
    except yaml.YAMLError as exc:  # e.g. ReaderError: a character YAML does not accept
        raise fail(f"invalid YAML: {exc}", None) from None
    try:
        node = loader.get_single_node()
        data = loader.construct_document(node) if node is not None else None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise fail(f"invalid YAML: {exc.problem or exc}", mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise fail(f"invalid YAML: {exc}", None) from None
    except RecursionError:
        raise fail("invalid YAML: nested too deeply", None) from None
    except (ValueError, TypeError, OverflowError) as exc:
        # e.g. a timestamp such as 2001-13-45 that PyYAML recognises but cannot build
        raise fail(f"invalid YAML value: {exc}", None) from None
    finally:
        loader.dispose()
    return data, node


def key_lines(node: Any, path: str = "") -> dict[str, int]:
    """Line (1-based) of every key path in a composed YAML tree: ``jobs[2].bearing.theta_l``."""
    out: dict[str, int] = {}
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            if isinstance(key_node, yaml.ScalarNode):
                sub = f"{path}.{key_node.value}" if path else str(key_node.value)
                out[sub] = key_node.start_mark.line + 1
                out.update(key_lines(value_node, sub))
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            sub = f"{path}[{i}]"
            out[sub] = item.start_mark.line + 1
            out.update(key_lines(item, sub))
    return out


def line_of(lines: dict[str, int], path: str) -> int | None:
    """Line of ``path`` or of its nearest ancestor in ``lines`` (a missing key: its mapping)."""
    while path:
        if path in lines:
            return lines[path]
        cut = max(path.rfind("."), path.rfind("["))
        path = path[:cut] if cut > 0 else ""
    return None


def load_yaml_with_lines(path: str | Path) -> tuple[Any, dict[str, int]]:
    """Read a YAML file (designs, configs): ``(data, {key path: line})``; every problem is a
    ConfigError with file and line."""
    p = Path(path)

    def fail(message: str, line: int | None) -> ConfigError:
        return ConfigError(f"{p}{f':{line}' if line else ''}: {message}")

    try:
        if p.is_file():
            check_file_size(p, p.stat().st_size)
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{p}: file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{p}: cannot read ({exc})") from None
    data, node = parse_yaml(text, fail)
    return data, key_lines(node)


def dump_yaml(data: Any) -> str:
    """``data`` (plain Python: dicts, lists, numbers, text) as block-style YAML, keys in their
    order, lines up to 100 characters (design files)."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=False, width=100)
