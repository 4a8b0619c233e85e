#!/usr/bin/env python3
"""Markdown table of a cfik_bench_worst_case JSON run (docs/timing.md, "Host times").

  build/release/bench/cfik_bench_worst_case --benchmark_repetitions=5 \\
      --benchmark_report_aggregates_only=true --benchmark_format=json > wc.json
  bench/worst_case/bench_table.py wc.json

One row per benchmark (arm x entry point x family): the median aggregate of the mean time per
call and of the counters p50_us, p99_us, max_us (single calls, nearest rank) and iters. Standard
library only (runs with Debian's /usr/bin/python3 and any python3).
"""
import argparse
import json
import sys


def fmt_time_us(us):
    """Three significant digits, in the unit a reader expects (us below 1 ms, ms above)."""
    if us >= 1000.0:
        return f"{us / 1000.0:.3g} ms"
    return f"{us:.3g} us"


def fmt_iters(n):
    return f"{n:.0f}" if n >= 100 else f"{n:.3g}"


def to_us(value, unit):
    return value * {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[unit]


def rows(doc):
    out = []
    for b in doc.get("benchmarks", []):
        if b.get("aggregate_name") != "median":
            continue
        # BM_WorstCase/<arm>/<entry>/<family>_median
        parts = b["run_name"].split("/")
        if len(parts) < 4 or parts[0] != "BM_WorstCase":
            continue
        arm, entry, family = parts[1], parts[2], "/".join(parts[3:])
        out.append({
            "arm": arm, "entry": entry, "family": family,
            "calls": int(round(b.get("calls_per_family", 0))),
            "mean_us": to_us(b["real_time"], b["time_unit"]),
            "p50_us": b.get("p50_us", float("nan")),
            "p99_us": b.get("p99_us", float("nan")),
            "max_us": b.get("max_us", float("nan")),
            "iters": b.get("iters", float("nan")),
        })
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("json", help="cfik_bench_worst_case --benchmark_format=json output")
    args = ap.parse_args()
    try:
        with open(args.json, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        print(f"bench_table.py: {args.json}: {e}", file=sys.stderr)
        return 2
    table = rows(doc)
    if not table:
        print(f"bench_table.py: {args.json}: no BM_WorstCase median aggregates "
              "(run with --benchmark_repetitions=N and --benchmark_report_aggregates_only=true)",
              file=sys.stderr)
        return 2
    ctx = doc.get("context", {})
    print(f"<!-- {ctx.get('date', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
          f"load {ctx.get('load_avg', '?')} -->")
    print("| arm | entry | family | calls in family | mean per call | single call p50 "
          "| single call p99 | single call max | iterations per call |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|")
    for r in table:
        print(f"| {r['arm']} | {r['entry']} | {r['family']} | {r['calls']} | {fmt_time_us(r['mean_us'])} "
              f"| {fmt_time_us(r['p50_us'])} | {fmt_time_us(r['p99_us'])} | {fmt_time_us(r['max_us'])} "
              f"| {fmt_iters(r['iters'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
