#!/usr/bin/env python3
"""Exit 0 if two summary.json files hold the same runs and the same metrics.

Usage: compare_summaries.py A B. Groups, run counts, failed counts and every metric's mean,
std and n must be equal, except the metrics that measure the computer rather than the robot
(wall-clock times, which differ between any two executions)."""
import json
import math
import sys

TIMING_METRICS = {"training_s"}


def same(x, y):
    if x is None or y is None:
        return x is None and y is None
    return x == y or (math.isnan(x) and math.isnan(y))


def main(a_path, b_path):
    a, b = json.load(open(a_path)), json.load(open(b_path))
    problems = []
    for key in ("experiment", "runs_expected", "runs_found", "complete"):
        if a.get(key) != b.get(key):
            problems.append(f"{key}: {a.get(key)} vs {b.get(key)}")
    ga, gb = a["variants"], b["variants"]
    if set(ga) != set(gb):
        problems.append(f"groups differ: only in A {sorted(set(ga) - set(gb))}, "
                        f"only in B {sorted(set(gb) - set(ga))}")
    compared = 0
    for group in sorted(set(ga) & set(gb)):
        x, y = ga[group], gb[group]
        for key in ("runs", "failed"):
            if x[key] != y[key]:
                problems.append(f"{group}.{key}: {x[key]} vs {y[key]}")
        metrics = (set(x["metrics"]) | set(y["metrics"])) - TIMING_METRICS
        for m in sorted(metrics):
            mx, my = x["metrics"].get(m), y["metrics"].get(m)
            if mx is None or my is None:
                problems.append(f"{group}.{m}: present in one summary only")
                continue
            for field in ("mean", "std", "n"):
                if not same(mx[field], my[field]):
                    problems.append(f"{group}.{m}.{field}: {mx[field]!r} vs {my[field]!r}")
            compared += 1
    if problems:
        print(f"{a_path} and {b_path} differ:")
        for p in problems[:40]:
            print("  " + p)
        return 1
    print(f"equal: {len(ga)} groups, {compared} metrics (ignoring {sorted(TIMING_METRICS)})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
