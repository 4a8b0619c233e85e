#!/usr/bin/env python3
"""Compare two outputs of the step program (host reference vs. a cross-compiled run).

Usage: compare_output.py REFERENCE CANDIDATE [--tol 1e-9] [--key-tol KEY=TOL ...]

Both files are "key token..." lines. Lines starting with '#' are target-only facts (stack use)
and are skipped. Every other line must have the same key and the same number of tokens; tokens
that are numbers must agree to |a - b| <= tol (absolute; the printed values are metres, radians
and Jacobian entries of order 1), other tokens (status names, indices) must be equal. Exit
status 0 when they agree, 1 with every difference listed otherwise, 2 on a usage error.
"""
import argparse
import math
import sys


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return [ln.split() for ln in f.read().splitlines() if ln.strip() and not ln.startswith("#")]


def number(tok):
    try:
        v = float(tok)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("reference")
    ap.add_argument("candidate")
    ap.add_argument("--tol", type=float, default=1e-9)
    ap.add_argument("--key-tol", action="append", default=[], metavar="KEY=TOL")
    args = ap.parse_args()
    key_tol = {}
    for kv in args.key_tol:
        k, _, t = kv.partition("=")
        key_tol[k] = float(t)

    ref, got = read(args.reference), read(args.candidate)
    problems = []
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
    for p in problems:
        print("compare_output:", p, file=sys.stderr)
    status = "DIFFER" if problems else "agree"
    print(f"compare_output: {status}: {len(ref)} lines, {compared} numbers, max |diff| {worst:.3g}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
