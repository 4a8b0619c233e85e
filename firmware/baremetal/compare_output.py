#!/usr/bin/env python3
"""Compare two outputs of the step program (host reference vs. a cross-compiled run).

Usage: compare_output.py REFERENCE CANDIDATE [--tol 1e-11] [--key-tol KEY=TOL ...]

Both files are "key token..." lines. Lines starting with '#' are target-only facts (stack use)
and are skipped. Every other line must have the same key and the same number of tokens; tokens
that are numbers must agree to |a - b| <= tol (absolute; the printed values are metres, radians
and Jacobian entries of order 1, printed with 12 decimals, so the default 1e-11 allows a
difference in the last printed digit only), other tokens (status names, indices) must be equal.
A non-finite value on either side fails, even when both sides print the same: "nan", "inf" in
any spelling, and the console's "+big"/"-big" (|v| >= 9e6, inf included). An empty reference,
or a comparison that compared no number, fails too. Exit status 0 when they agree, 1 with every
difference listed otherwise, 2 on a usage error or an unreadable file.
"""
import argparse
import math
import sys

# What console.cpp prints for |v| >= 9e6 (inf included).
BIG = ("+big", "-big")


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return [ln.split() for ln in f.read().splitlines() if ln.strip() and not ln.startswith("#")]


def number(tok):
    """The token's value if it is a finite number, else None."""
    try:
        v = float(tok)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def non_finite(tok):
    """True for a token that stands for a non-finite or out-of-range value."""
    if tok.lower() in BIG:
        return True
    try:
        return not math.isfinite(float(tok))
    except ValueError:
        return False


def tolerance(text):
    """A finite tolerance >= 0: nan would pass every number (d > nan is false), inf any."""
    try:
        t = float(text)
    except ValueError:
        t = math.nan
    if not (math.isfinite(t) and t >= 0.0):
        raise ValueError(f"{text!r} is not a finite number >= 0")
    return t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("reference")
    ap.add_argument("candidate")
    ap.add_argument("--tol", type=tolerance, default=1e-11)
    ap.add_argument("--key-tol", action="append", default=[], metavar="KEY=TOL")
    args = ap.parse_args()
    key_tol = {}
    for kv in args.key_tol:
        k, sep, t = kv.partition("=")
        try:
            key_tol[k] = tolerance(t)
        except ValueError:
            sep = ""
        if not sep or not k:
            ap.error(f"--key-tol {kv!r}: expected KEY=TOL, TOL a finite number >= 0")

    try:
        ref, got = read(args.reference), read(args.candidate)
    except OSError as e:
        print(f"compare_output: {e}", file=sys.stderr)
        return 2
    problems = []
    if not ref:
        problems.append(f"reference {args.reference} has no line to compare")
    if len(ref) != len(got):
        problems.append(f"line count: reference {len(ref)}, candidate {len(got)}")
    worst = 0.0
    compared = 0
    for i, (r, g) in enumerate(zip(ref, got), start=1):
        if not r or not g or r[0] != g[0] or len(r) != len(g):
            problems.append(f"line {i}: '{' '.join(r)}' vs '{' '.join(g)}'")
            continue
        tol = key_tol.get(r[0], args.tol)
        for j, (a, b) in enumerate(zip(r[1:], g[1:]), start=1):
            if non_finite(a) or non_finite(b):
                problems.append(f"line {i} ({r[0]}) token {j}: '{a}' vs '{b}' (not finite)")
                continue
            x, y = number(a), number(b)
            if x is None or y is None:
                if a != b:
                    problems.append(f"line {i} ({r[0]}) token {j}: '{a}' vs '{b}'")
                continue
            compared += 1
            d = abs(x - y)
            worst = max(worst, d)
            if d > tol:
                problems.append(f"line {i} ({r[0]}) token {j}: {a} vs {b} (|diff| {d:.3g} > {tol:g})")
    if compared == 0:
        problems.append("no number was compared")
    for p in problems:
        print("compare_output:", p, file=sys.stderr)
    status = "DIFFER" if problems else "agree"
    print(f"compare_output: {status}: {len(ref)} lines, {compared} numbers, max |diff| {worst:.3g}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
