#!/usr/bin/python3
"""GaussianProcess.fit against scikit-learn 1.2's GaussianProcessRegressor.fit, side by side in
one script: ILoSA's reference kernel (C*RBF_ARD + White, the algorithm page's bounds and start),
the same restarts, on the 3-D trajectory of bench/gp/trajectory.hpp at N = 1000 (target: >= 10x
faster at an equal or better LML).

Each side gets the same cores:
  1 core:    scikit-learn with one BLAS thread; ours with threads=1 and one BLAS thread.
  all cores: scikit-learn with its default, a BLAS thread per core (its restarts are sequential,
             so BLAS is where it can use them); ours with threads=cores (its restarts in
             parallel) and one BLAS thread per restart.
The machine may be shared, so every configuration runs --repeats times, round-robin (a burst of
load hits all of them alike), and the fastest wall time of each is compared; CPU time summed
over threads is reported beside it. The load average before and after is printed.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python/compare_fit_sklearn.py
           [--n 1000] [--restarts 20] [--repeats 3]
"""
import argparse
import os
import sys
import time

import numpy as np  # noqa: F401  (loads OpenBLAS, so that threadpoolctl sees it)
import threadpoolctl
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

import ilosa
from python_overhead import trajectory


def sklearn_fit(X, Y, restarts):
    kernel = (ConstantKernel(0.01, (5e-4, 0.04)) * RBF([0.1] * 3, (0.025, 0.2))
              + WhiteKernel(2.5e-4, (1e-4, 5e-4)))
    gp = GaussianProcessRegressor(kernel, alpha=1e-10, n_restarts_optimizer=restarts,
                                  random_state=0).fit(X, Y)
    return gp.log_marginal_likelihood_value_, ""


def ours_fit(X, Y, restarts, optimizer, threads):
    gp = ilosa.GaussianProcess("ilosa").fit(X, Y, optimizer=optimizer, restarts=restarts, seed=0,
                                            threads=threads)
    return gp.log_marginal_likelihood_value_, f"({gp.training_['evaluations']} evaluations)"


def timed(function, blas_threads):
    with threadpoolctl.threadpool_limits(blas_threads, user_api="blas"):
        start, cpu = time.perf_counter(), time.process_time()
        lml, note = function()
        return time.perf_counter() - start, time.process_time() - cpu, lml, note


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--restarts", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    X, Y = trajectory(args.n)
    cores = os.cpu_count() or 1
    budgets = [1] if cores == 1 else [1, cores]
    # (label, cores, BLAS threads, function)
    configs = []
    for budget in budgets:
        configs.append((f"scikit-learn BLAS={budget}", budget, budget,
                        lambda: sklearn_fit(X, Y, args.restarts)))
        for optimizer in ("nlopt-lbfgs", "ceres-lbfgs"):
            configs.append((f"{optimizer} threads={budget}", budget, 1,
                            lambda o=optimizer, t=budget: ours_fit(X, Y, args.restarts, o, t)))
    load_before = os.getloadavg()
    best = {}
    for _ in range(args.repeats):
        for label, _, blas, function in configs:
            wall, cpu, lml, note = timed(function, blas)
            if label not in best or wall < best[label][0]:
                best[label] = (wall, cpu, lml, note)
    load_after = os.getloadavg()

    print(f"N = {args.n}, {args.restarts} restarts, {cores} cores, best of {args.repeats}; "
          f"load average {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f} before, "
          f"{load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f} after")
    print(f"{'who':<28} {'LML':>14} {'wall s':>8} {'cpu s':>8} {'speed-up wall':>13} {'cpu':>6}")
    worst = float("inf")
    for budget in budgets:
        reference = f"scikit-learn BLAS={budget}"
        sk_wall, sk_cpu, sk_lml, _ = best[reference]
        print(f"{reference:<28} {sk_lml:14.6f} {sk_wall:8.2f} {sk_cpu:8.2f}")
        for label, config_budget, _, _ in configs:
            if config_budget != budget or label == reference:
                continue
            wall, cpu, lml, note = best[label]
            ok = lml >= sk_lml - 1e-6 * abs(sk_lml)
            speedup = sk_wall / wall
            worst = min(worst, speedup if ok else 0.0)
            print(f"{label:<28} {lml:14.6f} {wall:8.2f} {cpu:8.2f} {speedup:12.1f}x "
                  f"{sk_cpu / cpu:5.1f}x  {'ok' if ok else 'WORSE LML'} {note}")
    print(f"smallest wall-time speed-up at equal or better LML: {worst:.1f}x (target 10x)")
    return 0 if worst >= 10 else 1


if __name__ == "__main__":
    sys.exit(main())
