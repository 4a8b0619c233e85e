"""YAML loading that remembers where every value came from, for error messages with lines."""

import re

import yaml

from .errors import ModelError


class Node:
    """A YAML value plus its 1-based line, and the dotted path of the field it sits in."""

    __slots__ = ("value", "line", "field")

    def __init__(self, value, line, field):
        self.value = value
        self.line = line
        self.field = field


# Deeper than this is not a model file (and a recursive alias would never end).
_MAX_DEPTH = 64

# YAML 1.1 (PyYAML) reads 1e-3 or 5e-05 as text: a float needs a dot and a signed exponent
# there. Plain scalars of this form are numbers in YAML 1.2 and here.
_FLOAT_12 = re.compile(r"^[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)[eE][-+]?[0-9]+$")


def _convert(node, field, path, depth=0):
    line = node.start_mark.line + 1
    if depth > _MAX_DEPTH:
        where = field if len(field) <= 80 else field[:80] + "..."
        raise ModelError(path, line, where or "yaml", f"nested deeper than {_MAX_DEPTH} levels (a recursive alias?)")
    if isinstance(node, yaml.MappingNode):
        out = {}
        for key_node, value_node in node.value:
            key_line = key_node.start_mark.line + 1
            if not isinstance(key_node, yaml.ScalarNode):
                raise ModelError(path, key_line, field or "yaml", "a key must be plain text")
            key = key_node.value
            sub = f"{field}.{key}" if field else str(key)
            if key == "<<" and key_node.tag == "tag:yaml.org,2002:merge":
                raise ModelError(path, key_line, sub, "merge keys (<<) are not supported; write the fields out")
            if key in out:
                raise ModelError(path, key_line, sub, "given twice")
            out[key] = _convert(value_node, sub, path, depth + 1)
        return Node(out, line, field)
    if isinstance(node, yaml.SequenceNode):
        return Node([_convert(v, f"{field}[{i}]", path, depth + 1) for i, v in enumerate(node.value)], line, field)
    # Scalars: let the safe constructor decide the type (int, float, str, bool, null).
    try:
        value = _scalar(node)
    except (yaml.YAMLError, ValueError, TypeError, OverflowError) as exc:
        message = getattr(exc, "problem", None) or str(exc)
        raise ModelError(path, line, field or "yaml", f"cannot read the value '{node.value}': {message}") from None
    if isinstance(value, str) and node.style is None and _FLOAT_12.match(value):
        value = float(value)
    return Node(value, line, field)


def _scalar(node):
    loader = yaml.SafeLoader("")
    try:
        return loader.construct_object(node, deep=True)
    finally:
        loader.dispose()


def load(path):
    """Returns the root Node of the YAML file at `path`, or raises ModelError."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            text = f.read()
    except OSError as exc:
        raise ModelError(path, None, "file", f"cannot read: {exc.strerror}") from None
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except RecursionError:
        raise ModelError(path, None, "yaml", f"nested too deeply (more than {_MAX_DEPTH} levels is not a model)") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark else None
        raise ModelError(path, line, "yaml", str(getattr(exc, "problem", exc))) from None
    if root is None:
        raise ModelError(path, 1, "file", "empty model file")
    return _convert(root, "", path)
