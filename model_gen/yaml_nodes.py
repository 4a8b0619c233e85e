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

# A model file has a few thousand values; aliases can make a small file expand to billions
# (each level of ten aliases to the one before multiplies by ten).
_MAX_VALUES = 100_000

# The plain decimal numbers of YAML 1.2's core schema. PyYAML (YAML 1.1) also reads 010 as 8,
# 0x1F, 0b101, 1_000 and 1:30 (= 90, base 60) as numbers: a model file means none of them.
_DECIMAL = re.compile(r"^[-+]?(?:0|[1-9][0-9]*)(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?\Z|^[-+]?\.[0-9]+(?:[eE][-+]?[0-9]+)?\Z")
# .inf / .nan are numbers too; model.py refuses them with its own message.
_SPECIAL = re.compile(r"^[-+]?\.(?:inf|Inf|INF)\Z|^\.(?:nan|NaN|NAN)\Z")

_DEFAULT_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}

# YAML 1.1 (PyYAML) reads 1e-3 or 5e-05 as text: a float needs a dot and a signed exponent
# there. Plain scalars of this form are numbers in YAML 1.2 and here.
_FLOAT_12 = re.compile(r"^[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)[eE][-+]?[0-9]+$")


def _convert(node, field, path, depth=0, count=None):
    line = node.start_mark.line + 1
    where = field if len(field) <= 80 else field[:80] + "..."
    if depth > _MAX_DEPTH:
        raise ModelError(path, line, where or "yaml", f"nested deeper than {_MAX_DEPTH} levels (a recursive alias?)")
    if count is None:
        count = [0]
    count[0] += 1
    if count[0] > _MAX_VALUES:
        raise ModelError(path, line, where or "yaml", f"more than {_MAX_VALUES} values (aliases that expand without end?)")
    if isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and node.tag not in _DEFAULT_TAGS:
        raise ModelError(path, line, where or "yaml", f"tags ({node.tag}) are not supported")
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
            out[key] = _convert(value_node, sub, path, depth + 1, count)
        return Node(out, line, field)
    if isinstance(node, yaml.SequenceNode):
        return Node([_convert(v, f"{field}[{i}]", path, depth + 1, count) for i, v in enumerate(node.value)], line, field)
    # Scalars: let the safe constructor decide the type (int, float, str, bool, null).
    try:
        value = _scalar(node)
    except (yaml.YAMLError, ValueError, TypeError, OverflowError) as exc:
        message = getattr(exc, "problem", None) or str(exc)
        raise ModelError(path, line, field or "yaml", f"cannot read the value '{node.value}': {message}") from None
    if isinstance(value, str) and node.style is None and _FLOAT_12.match(value):
        value = float(value)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        text = node.value
        if not (_DECIMAL.match(text) or _SPECIAL.match(text)):
            raise ModelError(path, line, where or "yaml", f"'{text}' is not a plain decimal number (write e.g. 10, 0.5 or 1.0e-3)")
        if value == 0 and re.search(r"[1-9]", re.split(r"[eE]", text)[0]):
            raise ModelError(path, line, where or "yaml", f"'{text}' is too small for a double (it reads as 0)")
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
    except UnicodeDecodeError as exc:
        raise ModelError(path, None, "file", f"not UTF-8 text (byte {exc.start})") from None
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
