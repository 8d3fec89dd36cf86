#!/usr/bin/python3
"""The Python call overhead of the control-step calls: GaussianProcess.predict_point and
Learner.command timed from Python, minus the same C++ call timed in a C++ loop on the same
object (target: <= 5 us per call). Both in thread CPU time.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python/python_overhead.py [--n 500]
"""
import argparse
import os
import sys
import time
import timeit

import numpy as np

import ilosa

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def trajectory(n):
    """The 3-D trajectory of bench/gp/trajectory.hpp and bench/hyperopt/compare_training_sklearn.py."""
    s = np.arange(n) / (n - 1)
    X = np.column_stack([0.4 + 0.3 * s, 0.25 * np.sin(3.0 * s), 0.35 + 0.1 * np.cos(5.0 * s)])
    ahead = np.minimum(np.arange(n) + 2, n - 1)
    return X, X[ahead] - X


def per_call(function, repeats):
    """The best of 5 runs of `repeats` calls, in seconds of this thread's CPU time per call (the
    C++ side is timed the same way), so that a busy machine's descheduling counts on neither."""
    return min(timeit.repeat(function, number=repeats, repeat=5, timer=time.thread_time)) / repeats


def report(name, python_s, cpp_s):
    overhead = python_s - cpp_s
    verdict = "ok" if overhead <= 5e-6 else "ABOVE TARGET"
    print(f"{name:<40} {python_s * 1e6:9.2f} {cpp_s * 1e6:9.2f} {overhead * 1e6:9.2f}  {verdict}")
    return overhead


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=500, help="GP training samples")
    parser.add_argument("--repeats", type=int, default=20000)
    args = parser.parse_args()
    print(f"{'call':<40} {'python us':>9} {'C++ us':>9} {'overhead':>9}")

    X, Y = trajectory(args.n)
    gp = ilosa.GaussianProcess("ilosa").fit(X, Y, optimizer=None)
    x = X[args.n // 3] + 1e-3
    x_list = list(x)
    worst = 0.0
    cpp = min(gp._time_predict_point(x, args.repeats) for _ in range(5))
    worst = max(worst, report(f"GaussianProcess.predict_point N={args.n}",
                              per_call(lambda: gp.predict_point(x), args.repeats), cpp))
    report(f"  ... with a list input", per_call(lambda: gp.predict_point(x_list), args.repeats), cpp)

    learner = ilosa.Learner(preset="reference")
    learner.train(os.path.join(ROOT, "data", "reference-replay", "demo.csv"))
    p = learner.database["positions"][20] + 1e-3
    q = learner.database["orientations"][20].copy()
    cpp = min(learner._time_command(p, q, args.repeats) for _ in range(5))
    worst = max(worst, report(f"Learner.command N={learner.size}",
                              per_call(lambda: learner.command(p, q), args.repeats), cpp))
    report("  ... and reading attractor + stiffness",
           per_call(lambda: (lambda c: (c.attractor_position, c.stiffness))(learner.command(p, q)),
                    args.repeats), cpp)
    print(f"largest overhead: {worst * 1e6:.2f} us (target 5 us)")
    return 0 if worst <= 5e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
