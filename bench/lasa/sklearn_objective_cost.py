#!/usr/bin/python3
"""scikit-learn's cost per evaluation of the training objective (log marginal likelihood with
gradient) on a LASA shape with the recipe of compare_lasa_sklearn.py (N = 630, C * Matern 3/2
(ARD) + White), at the same θ as bench/lasa/lasa_bench.cpp's BM_Objective, with one BLAS thread;
and, with --count, the number of objective evaluations of a whole fit (a counting wrapper around
scikit-learn's own L-BFGS-B call: scipy.optimize.minimize(..., method="L-BFGS-B", jac=True)).

Usage: bench/lasa/sklearn_objective_cost.py [--shape Angle] [--repeat 20] [--count]
"""
import argparse
import os
import sys
import time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402
import scipy.optimize  # noqa: E402
from sklearn.gaussian_process import GaussianProcessRegressor  # noqa: E402
from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_lasa_sklearn import DATA, load, training_set  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shape", default="Angle")
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--count", action="store_true")
    args = parser.parse_args()
    X, Y = training_set(load(os.path.join(DATA, args.shape + ".csv")))
    kernel = (ConstantKernel(1.0, (1e-5, 1e5)) * Matern([1.0, 1.0], (1e-5, 1e5), nu=1.5)
              + WhiteKernel(1.0, (1e-5, 1e5)))
    gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-10, optimizer=None).fit(X, Y)
    theta = np.log([1e-3, 0.03, 0.02, 1e-5])
    gp.log_marginal_likelihood(theta, eval_gradient=True)
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(args.repeat):
        gp.log_marginal_likelihood(theta, eval_gradient=True)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    print(f"{args.shape}: N = {len(X)}, objective + gradient {1e3 * wall / args.repeat:.2f} ms wall, "
          f"{1e3 * cpu / args.repeat:.2f} ms CPU per evaluation ({args.repeat} repeats)")
    if args.count:
        evaluations = []

        def counting(obj_func, initial_theta, bounds):
            result = scipy.optimize.minimize(obj_func, initial_theta, method="L-BFGS-B", jac=True,
                                             bounds=bounds)
            evaluations.append(result.nfev)
            return result.x, result.fun

        start = time.process_time()
        GaussianProcessRegressor(kernel=kernel, alpha=1e-10, n_restarts_optimizer=20, random_state=0,
                                 optimizer=counting).fit(X, Y)
        print(f"fit: {sum(evaluations)} evaluations over {len(evaluations)} starts "
              f"({np.mean(evaluations):.1f} per start, min {min(evaluations)}, max {max(evaluations)}), "
              f"{time.process_time() - start:.1f} s CPU")


if __name__ == "__main__":
    sys.exit(main())
