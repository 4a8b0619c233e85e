"""Polynomials over named C++ scalars with constant folding.

This is how the generated code exploits the model's constants: a coefficient that is 0 drops
its term, one that is +-1 drops the multiplication, and products of constants are folded at
generation time. Anything non-trivial is bound once to a named `const S` local.
"""

_ZERO_TOL = 1e-13


def _snap(x):
    if abs(x) < _ZERO_TOL:
        return 0.0
    for v in (1.0, -1.0):
        if abs(x - v) < _ZERO_TOL:
            return v
    return x


def literal(x):
    """A C++ literal of the scalar type S."""
    x = _snap(x)
    if x == int(x) and abs(x) < 1e6:
        return f"S({int(x)})"
    return f"S({x!r})"


class Poly:
    """sum(coef * prod(vars)); monomials are sorted tuples of names, () is the constant."""

    __slots__ = ("terms",)

    def __init__(self, terms=None):
        self.terms = {}
        for mono, coef in (terms or {}).items():
            coef = _snap(coef)
            if coef != 0.0:
                self.terms[mono] = coef

    @staticmethod
    def const(x):
        return Poly({(): x})

    @staticmethod
    def var(name):
        return Poly({(name,): 1.0})

    def is_const(self):
        return all(m == () for m in self.terms)

    def value(self):
        return self.terms.get((), 0.0)

    def is_trivial(self):
        """A constant, or +-var: cheap enough to inline wherever it is used."""
        if self.is_const():
            return True
        if len(self.terms) != 1:
            return False
        (mono, coef), = self.terms.items()
        return len(mono) == 1 and abs(coef) == 1.0

    def __add__(self, other):
        out = dict(self.terms)
        for mono, coef in other.terms.items():
            out[mono] = out.get(mono, 0.0) + coef
        return Poly(out)

    def __mul__(self, other):
        out = {}
        for m1, c1 in self.terms.items():
            for m2, c2 in other.terms.items():
                mono = tuple(sorted(m1 + m2))
                out[mono] = out.get(mono, 0.0) + c1 * c2
        return Poly(out)

    def scaled(self, k):
        return Poly({m: c * k for m, c in self.terms.items()})

    def code(self):
        if not self.terms:
            return "S(0)"
        parts = []
        # Deterministic order: higher degree first, then by name, constant last.
        for mono in sorted(self.terms, key=lambda m: (-len(m), m)):
            coef = self.terms[mono]
            sign = "-" if coef < 0 else "+"
            mag = abs(coef)
            if not mono:
                body = literal(mag)
            elif mag == 1.0:
                body = " * ".join(mono)
            else:
                body = " * ".join((literal(mag),) + mono)
            parts.append((sign, body))
        first_sign, first = parts[0]
        text = ("-" if first_sign == "-" else "") + first
        for sign, body in parts[1:]:
            text += f" {sign} {body}"
        return text


class Emitter:
    """Collects `const S name = expr;` lines, binding non-trivial polynomials to names."""

    def __init__(self):
        self.lines = []

    def bind(self, name, poly):
        if poly.is_trivial():
            return poly
        self.lines.append(f"const S {name} = {poly.code()};")
        return Poly.var(name)

    def raw(self, line):
        self.lines.append(line)
