#!/usr/bin/env python3
"""Two builds' Google Benchmark programs side by side, in one run.

    bench/compare_builds.py OLD_BUILD NEW_BUILD [--rounds 4] [--repetitions 3]
        [learners/learners_bench:BM_Command$ gp/gp_bench:BM_ExactGpStep/1000$ ...]

Each PROGRAM:FILTER (a path under <build>/bench and a --benchmark_filter) runs on both builds
in ABBA order: old, new, new, old, for every round. Done that way, a drift of the machine's speed
over the minutes of the run falls on both sides alike. If the two builds ran one after the other,
the second would always lose on a machine that slows down as it warms up, by 20-40 % here. The
table gives each benchmark's median and minimum real time over all repetitions, and new/old.
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys

DEFAULT_BENCHMARKS = [
    "learners/learners_bench:BM_Command$",
    "learners/learners_bench:BM_Correct/pseudo_inverse$",
    "gp/gp_bench:BM_ExactGpStep/1000$",
    "gp/gp_bench:BM_ExactLmlWithGradient/1000$",
    "gp/kernel_contraction_bench:BM_ContractCrossGradients/0$",
    "gp/kernel_contraction_bench:BM_Cross/2$",
]
UNIT_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def run(build, program, pattern, repetitions):
    """Real times (µs) of every repetition of the benchmarks `pattern` selects."""
    path = pathlib.Path(build) / "bench" / program
    if not path.exists():
        sys.exit(f"compare_builds: {path} does not exist (build the benchmarks of {build})")
    out = subprocess.run(
        [str(path), f"--benchmark_filter={pattern}", f"--benchmark_repetitions={repetitions}",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    times = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "iteration":
            times.setdefault(b["run_name"], []).append(b["real_time"] * UNIT_US[b["time_unit"]])
    if not times:
        sys.exit(f"compare_builds: '{pattern}' selects no benchmark of {program}")
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old_build")
    parser.add_argument("new_build")
    parser.add_argument("benchmarks", nargs="*", default=DEFAULT_BENCHMARKS,
                        help="PROGRAM:FILTER, e.g. learners/learners_bench:BM_Command$")
    parser.add_argument("--rounds", type=int, default=4, help="ABBA rounds per benchmark")
    parser.add_argument("--repetitions", type=int, default=3, help="repetitions per program run")
    args = parser.parse_intermixed_args()
    if args.rounds < 1 or args.repetitions < 1:
        sys.exit("compare_builds: --rounds and --repetitions must be >= 1")

    specs = [spec.partition(":") for spec in args.benchmarks]
    for spec, (program, sep, pattern) in zip(args.benchmarks, specs):
        if not sep or not program or not pattern:
            sys.exit(f"compare_builds: '{spec}' is not PROGRAM:FILTER")
    print(f"{'benchmark':40s} {'old median':>12s} {'new median':>12s} {'new/old':>8s} "
          f"{'old min':>11s} {'new min':>11s}   n")
    for program, _, pattern in specs:
        samples = {"old": {}, "new": {}}
        for _ in range(args.rounds):
            for side in ("old", "new", "new", "old"):
                build = args.old_build if side == "old" else args.new_build
                for name, times in run(build, program, pattern, args.repetitions).items():
                    samples[side].setdefault(name, []).extend(times)
        for name in sorted(samples["old"]):
            old, new = samples["old"][name], samples["new"].get(name, [])
            if not new:
                print(f"{name:40s} only in the old build")
                continue
            ratio = statistics.median(new) / statistics.median(old)
            print(f"{name:40s} {statistics.median(old):10.1f}us {statistics.median(new):10.1f}us "
                  f"{ratio:8.3f} {min(old):9.1f}us {min(new):9.1f}us {len(old):3d}")


if __name__ == "__main__":
    main()
