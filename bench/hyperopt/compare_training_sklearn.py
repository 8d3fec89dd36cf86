#!/usr/bin/python3
"""Side by side, in one run: hyper-parameter training of ILoSA's reference kernel
(C·RBF_ARD + White, the algorithm page's bounds and start, 20 restarts) by scikit-learn's
GaussianProcessRegressor (L-BFGS-B, one BLAS thread) and by `ilosa gp-train` with each backend
(the whole machine: restarts on all cores, one BLAS thread each), on the same 3-D trajectory
(bench/gp/trajectory.hpp). Prints both LMLs, evaluations and the time ratio, then the GFLOP/s of
one N = 1000 objective evaluation against the machine's dgemm rate (bench/gp/gp_bench).

Usage: bench/hyperopt/compare_training_sklearn.py [--build build/release] [--sizes 200,1000]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402
import threadpoolctl  # noqa: E402
from sklearn.gaussian_process import GaussianProcessRegressor  # noqa: E402
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def trajectory(n):
    s = np.arange(n) / (n - 1)
    X = np.column_stack([0.4 + 0.3 * s, 0.25 * np.sin(3.0 * s), 0.35 + 0.1 * np.cos(5.0 * s)])
    ahead = np.minimum(np.arange(n) + 2, n - 1)
    return X, X[ahead] - X


def sklearn_training(X, Y):
    kernel = (ConstantKernel(0.01, (5e-4, 0.04)) * RBF([0.1] * 3, (0.025, 0.2))
              + WhiteKernel(2.5e-4, (1e-4, 5e-4)))
    evaluations = [0]
    gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-10, n_restarts_optimizer=20, random_state=0)
    original = gp.log_marginal_likelihood

    def counted(theta=None, eval_gradient=False, clone_kernel=True):
        evaluations[0] += 1
        return original(theta, eval_gradient, clone_kernel)

    gp.log_marginal_likelihood = counted
    start = time.perf_counter()
    gp.fit(X, Y)
    return gp.log_marginal_likelihood_value_, time.perf_counter() - start, evaluations[0]


def ilosa_training(build, csv, optimizer):
    exe = os.path.join(ROOT, build, "apps", "ilosa")
    out = subprocess.run([exe, "gp-train", "--data", csv, "--inputs", "x,y,z", "--outputs", "dx,dy,dz",
                          "--kernel", "ilosa", "--optimizer", optimizer, "--restarts", "20", "--seed", "0"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def objective_rate(build):
    exe = os.path.join(ROOT, build, "bench", "gp", "gp_bench")
    out = subprocess.run([exe, "--benchmark_filter=BM_DenseMatmul/1000|BM_ExactLmlWithGradient/1000",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    rates = {b["name"].split("/")[0]: (b["flops"], b["real_time"]) for b in json.loads(out)["benchmarks"]}
    return rates


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build/release")
    parser.add_argument("--sizes", default="200,1000")
    args = parser.parse_args()
    with threadpoolctl.threadpool_limits(1):
        print("python BLAS:", "; ".join(f"{i['internal_api']} {i.get('version')} ({i['num_threads']} thread)"
                                        for i in threadpoolctl.threadpool_info()))
        print(f"{'N':>5} {'who':>12} {'LML':>14} {'evals':>6} {'seconds':>8} {'speed-up':>9}")
        for n in (int(s) for s in args.sizes.split(",")):
            X, Y = trajectory(n)
            lml, seconds, evals = sklearn_training(X, Y)
            print(f"{n:>5} {'scikit-learn':>12} {lml:14.6f} {evals:>6} {seconds:8.2f}")
            with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
                f.write("x,y,z,dx,dy,dz\n")
                for row in np.hstack([X, Y]):
                    f.write(",".join(repr(float(v)) for v in row) + "\n")
            try:
                for optimizer in ("nlopt-lbfgs", "ceres-lbfgs"):
                    d = ilosa_training(args.build, f.name, optimizer)
                    verdict = "ok" if d["lml"] >= lml - 1e-4 * abs(lml) else "WORSE LML"
                    print(f"{n:>5} {optimizer:>12} {d['lml']:14.6f} {d['evaluations']:>6} {d['seconds']:8.2f} "
                          f"{seconds / d['seconds']:8.1f}x  {verdict} (cached {d.get('cached_evaluations', 0)})")
            finally:
                os.unlink(f.name)
    rates = objective_rate(args.build)
    gemm, lml = rates["BM_DenseMatmul"][0], rates["BM_ExactLmlWithGradient"]
    print(f"N = 1000 objective (LML + gradient): {lml[1]:.1f} ms, {lml[0] / 1e9:.1f} GFLOP/s counted as N^3 "
          f"against dgemm {gemm / 1e9:.1f} GFLOP/s ({100 * lml[0] / gemm:.0f} %)")


if __name__ == "__main__":
    sys.exit(main())
