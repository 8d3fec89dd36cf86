#!/usr/bin/env python3
"""Compares an `ilosa replay` output with a reference output (same columns) and prints the
largest deviation per quantity against the tolerances of the reference-replay check.
Exit code 1 if a tolerance is exceeded. Usage: compare_replay.py OURS.csv REFERENCE.csv"""
import csv
import sys

TOLERANCES = {"a": 1e-4, "k": 1.0, "var": 1e-6, "f": 0.05}


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    ours, ref = read(sys.argv[1]), read(sys.argv[2])
    if len(ours) != len(ref):
        print(f"row count differs: {len(ours)} vs {len(ref)}")
        return 1
    worst = {}
    exact_mismatches = 0
    for a, b in zip(ours, ref):
        for key in ("ax", "ay", "az", "kx", "ky", "kz", "var", "fx", "fy", "fz"):
            group = key if key == "var" else key[0]
            worst[group] = max(worst.get(group, 0.0), abs(float(a[key]) - float(b[key])))
        exact_mismatches += int(a["n_data"] != b["n_data"]) + int(a["modified"] != b["modified"])
    names = {"a": "attractor (m)", "k": "stiffness (N/m)", "var": "variance", "f": "force (N)"}
    ok = exact_mismatches == 0
    for group, tol in TOLERANCES.items():
        verdict = "ok" if worst[group] <= tol else "EXCEEDS"
        ok = ok and worst[group] <= tol
        print(f"  max |ours - authors' code| {names[group]:>16}: {worst[group]:.3g} (tolerance {tol:g}) {verdict}")
    print(f"  n_data / modified mismatches: {exact_mismatches} of {2 * len(ref)}")
    print(f"  {len(ref)} events: {'matches the authors public code' if ok else 'DIFFERS from the authors public code'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
