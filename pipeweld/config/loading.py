"""Reading a configuration file: strict YAML (a key given twice is an error) to a Config."""

from __future__ import annotations

import copy
import dataclasses
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from pipeweld.config.job_config import Config, apply_overrides, config_from_dict
from pipeweld.exceptions import ConfigError, DuplicateKeyError
from pipeweld.resources import paper_config_path


def load_config(
    path: str | Path | None = None, overrides: Mapping[str, Any] | None = None
) -> Config:
    """Load a YAML configuration file and apply dotted-key overrides.

    Args:
        path: YAML file; ``None`` loads the paper's configuration.
        overrides: e.g. ``{"robot.density": 1180.0}``; values as parsed (a number field
            also takes a numeric string such as ``"1e-3"``).

    Returns:
        The validated configuration, named after the file's stem.

    Raises:
        ConfigError: on a missing or malformed file, an unknown key or a bad value.
    """
    if path is not None and not isinstance(path, (str, os.PathLike)):
        raise ConfigError("--config", path, "a path to a YAML file (a str or a Path)")
    if overrides is not None and not isinstance(overrides, Mapping):
        raise ConfigError("overrides", overrides, "a mapping of dotted keys to values")
    path = Path(path) if path is not None else paper_config_path()
    data = _read_yaml_mapping(path)
    if overrides:
        apply_overrides(data, overrides)
    return config_from_dict(data, name=path.stem)


class UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader that refuses a key given twice in one mapping.

    PyYAML keeps the last of two equal keys and drops the first without a word, so a
    user's ``density: 1000`` above a ``density: 2000`` (or a whole section given twice)
    would be lost. This loader checks every mapping as it constructs it: each key node's
    value against the keys before it in the same mapping, before the mapping is built.
    The merge key ``<<`` is YAML's own way to override and is left to PyYAML. Each
    mapping and list element knows its dotted path from the document's top (recorded
    when its parent is constructed, which PyYAML does first), so the error names
    ``robot.density``, not just ``density``.

    Args:
        stream: the YAML text.
        source: where it came from, for the error (``config.yaml``, ``--set robot.x``).
    """

    def __init__(self, stream: str, source: str) -> None:
        super().__init__(stream)
        self.source = source
        self._paths: dict[int, str] = {}  # id of a node -> its dotted path

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        """Check that no key of ``node`` repeats, then construct it as SafeLoader does.

        Raises:
            DuplicateKeyError: naming the dotted key and both lines.
        """
        path = self._paths.get(id(node), "")
        seen: dict[Any, int] = {}
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:  # SafeLoader refuses an unhashable key itself, with its line
                continue
            dotted = f"{path}.{key}" if path else str(key)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise DuplicateKeyError(self.source, dotted, seen[key], line)
            seen[key] = line
            self._paths[id(value_node)] = dotted
        return super().construct_mapping(node, deep=deep)

    def construct_sequence(self, node: yaml.SequenceNode, deep: bool = False) -> list[Any]:
        """Construct a list as SafeLoader does, its elements' paths recorded (``key[i]``)."""
        path = self._paths.get(id(node), "")
        for i, child in enumerate(node.value):
            self._paths[id(child)] = f"{path}[{i}]"
        return super().construct_sequence(node, deep=deep)


def load_user_yaml(text: str, source: str) -> Any:
    """Parse YAML that a user wrote (a config file, a sweep SPEC, a ``--set`` value).

    Every YAML the CLI reads from the user passes here: the same safe loader, and a
    key given twice in a mapping is an error instead of the last one winning.

    Args:
        text: the YAML text.
        source: where it came from, named in the errors (e.g. the file's name).

    Returns:
        The parsed data (None for an empty document).

    Raises:
        DuplicateKeyError: on a key given twice, naming the dotted key and both lines.
        ConfigError: naming ``source`` (and the line) when the text is not well-formed
            YAML, nests too deeply or holds an integer too long to convert.
    """
    loader = None
    try:
        loader = UniqueKeyLoader(text, source)  # its reader refuses control characters
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{source}{where}", problem, "well-formed YAML") from None
    except ConfigError:
        raise
    except (RecursionError, ValueError) as exc:  # deep nesting; an int of > 4300 digits
        raise ConfigError(source, str(exc)[:80], "well-formed YAML") from None
    finally:
        if loader is not None:
            loader.dispose()


def _read_yaml_mapping(path: Path) -> dict[str, Any]:
    """Read a UTF-8 YAML file whose top level is a mapping of sections.

    Raises:
        ConfigError: naming the file when it cannot be read, is not UTF-8 (with the
            byte offset), is not well-formed YAML, gives a key twice, or is empty, a
            list or a scalar.
    """
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError("--config", str(path), f"a readable YAML file ({exc.strerror})") from None
    except ValueError as exc:  # e.g. an embedded NUL in the path
        raise ConfigError("--config", str(path), f"a valid file name ({exc})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            "--config",
            str(path),
            f"UTF-8 text (byte {exc.start} is 0x{raw[exc.start]:02x}: {exc.reason})",
        ) from None
    data = load_user_yaml(text, path.name)
    sections = ", ".join(f.name for f in dataclasses.fields(Config) if f.name != "name")
    if data is None:
        raise ConfigError("--config", str(path), f"a mapping of sections ({sections}), not empty")
    if not isinstance(data, dict):
        kind = {list: "a list", str: "a string", bool: "true or false"}.get(type(data), "a number")
        raise ConfigError("--config", str(path), f"a mapping of sections ({sections}), not {kind}")
    return copy.deepcopy(data)


def parse_override(text: str) -> tuple[str, Any]:
    """Parse a ``key=value`` override from the CLI; the value is parsed as YAML, once.

    A quoted value stays a string (``structure.stations="'41'"`` is the string
    ``'41'``, which then fails the field's type check).

    Raises:
        ConfigError: when the text has no ``=``, the key is not dotted or the value is
            not YAML (a :class:`~pipeweld.exceptions.DuplicateKeyError` when a mapping
            in it gives a key twice).
    """
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or "." not in key:
        raise ConfigError("--set", text, "section.key=value, e.g. robot.density=1180")
    try:
        value = load_user_yaml(raw, f"--set {key}")
    except DuplicateKeyError:
        raise
    except ConfigError:
        raise ConfigError(key, raw[:80], "a YAML scalar or list") from None
    return key, value
