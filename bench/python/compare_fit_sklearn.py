#!/usr/bin/python3
"""GaussianProcess.fit against scikit-learn 1.2's GaussianProcessRegressor.fit, side by side in
one script: ILoSA's reference kernel (C*RBF_ARD + White, the algorithm page's bounds and start),
the same restarts, on the 3-D trajectory of bench/gp/trajectory.hpp at N = 1000 (target: >= 10x
faster at an equal or better LML). scikit-learn runs with one BLAS thread (threadpoolctl), ours
with one BLAS thread and its restarts on --threads threads (1 and all cores are both reported).

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python/compare_fit_sklearn.py
           [--n 1000] [--restarts 20]
"""
import argparse
import os
import sys
import time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402
import threadpoolctl  # noqa: E402
from sklearn.gaussian_process import GaussianProcessRegressor  # noqa: E402
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel  # noqa: E402

import ilosa  # noqa: E402
from python_overhead import trajectory  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--restarts", type=int, default=20)
    args = parser.parse_args()
    X, Y = trajectory(args.n)
    with threadpoolctl.threadpool_limits(1):
        kernel = (ConstantKernel(0.01, (5e-4, 0.04)) * RBF([0.1] * 3, (0.025, 0.2))
                  + WhiteKernel(2.5e-4, (1e-4, 5e-4)))
        start, cpu = time.perf_counter(), time.process_time()
        theirs = GaussianProcessRegressor(kernel, alpha=1e-10, n_restarts_optimizer=args.restarts,
                                          random_state=0).fit(X, Y)
        sklearn_s, sklearn_cpu = time.perf_counter() - start, time.process_time() - cpu
        sklearn_lml = theirs.log_marginal_likelihood_value_
        print(f"N = {args.n}, {args.restarts} restarts")
        # Wall time, and CPU time summed over threads (a fair measure on a busy machine, where
        # wall time also counts the time other processes hold the cores).
        print(f"{'who':<28} {'LML':>14} {'wall s':>8} {'cpu s':>8} {'speed-up wall':>13} {'cpu':>6}")
        print(f"{'scikit-learn':<28} {sklearn_lml:14.6f} {sklearn_s:8.2f} {sklearn_cpu:8.2f}")
        worst = float("inf")
        for optimizer in ("nlopt-lbfgs", "ceres-lbfgs"):
            for threads in sorted({1, os.cpu_count() or 1}):
                start, cpu = time.perf_counter(), time.process_time()
                ours = ilosa.GaussianProcess("ilosa").fit(X, Y, optimizer=optimizer,
                                                          restarts=args.restarts, seed=0,
                                                          threads=threads)
                seconds, cpu_s = time.perf_counter() - start, time.process_time() - cpu
                lml = ours.log_marginal_likelihood_value_
                ok = lml >= sklearn_lml - 1e-6 * abs(sklearn_lml)
                speedup = sklearn_s / seconds
                worst = min(worst, speedup if ok else 0.0)
                print(f"{optimizer + f' threads={threads}':<28} {lml:14.6f} {seconds:8.2f} {cpu_s:8.2f} "
                      f"{speedup:12.1f}x {sklearn_cpu / cpu_s:5.1f}x  {'ok' if ok else 'WORSE LML'} "
                      f"({ours.training_['evaluations']} evaluations)")
    print(f"smallest wall-time speed-up at equal or better LML: {worst:.1f}x (target 10x)")
    return 0 if worst >= 10 else 1


if __name__ == "__main__":
    sys.exit(main())
