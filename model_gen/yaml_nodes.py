"""YAML loading that remembers where every value came from, for error messages with lines."""

import yaml

from .errors import ModelError


class Node:
    """A YAML value plus its 1-based line, and the dotted path of the field it sits in."""

    __slots__ = ("value", "line", "field")

    def __init__(self, value, line, field):
        self.value = value
        self.line = line
        self.field = field


def _convert(node, field):
    line = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out = {}
        for key_node, value_node in node.value:
            key = key_node.value
            sub = f"{field}.{key}" if field else str(key)
            out[key] = _convert(value_node, sub)
        return Node(out, line, field)
    if isinstance(node, yaml.SequenceNode):
        return Node([_convert(v, f"{field}[{i}]") for i, v in enumerate(node.value)], line, field)
    # Scalars: let the safe constructor decide the type (int, float, str, bool, null).
    return Node(_scalar(node), line, field)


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
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark else None
        raise ModelError(path, line, "yaml", str(getattr(exc, "problem", exc))) from None
    if root is None:
        raise ModelError(path, 1, "file", "empty model file")
    return _convert(root, "")
