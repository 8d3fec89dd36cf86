#!/usr/bin/python3
"""Side by side, in one run: the exact-GP control step (mean + variance + variance gradient)
done the way the authors' public ILoSA code does it (scikit-learn's GaussianProcessRegressor
.predict(return_std=True) plus numpy for the variance gradient) against this project's
predict_point (bench/gp/gp_bench, BM_ExactGpStep). One BLAS thread on both sides.

Usage: bench/gp/compare_step_sklearn.py [--build build/release] [--sizes 200,1000,2000]
"""
import argparse
import json
import os
import subprocess
import sys
import time

os.environ["OPENBLAS_NUM_THREADS"] = "1"
os.environ["OMP_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402
import threadpoolctl  # noqa: E402
from sklearn.gaussian_process import GaussianProcessRegressor  # noqa: E402
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def trajectory(n):
    """The same points as bench/gp/trajectory.hpp."""
    s = np.arange(n) / (n - 1)
    X = np.column_stack([0.4 + 0.3 * s, 0.25 * np.sin(3.0 * s), 0.35 + 0.1 * np.cos(5.0 * s)])
    ahead = np.minimum(np.arange(n) + 2, n - 1)
    return X, X[ahead] - X


def python_step_seconds(n, repeats):
    X, Y = trajectory(n)
    kernel = ConstantKernel(5e-4, "fixed") * RBF([0.1, 0.1, 0.1], "fixed") + WhiteKernel(1e-4, "fixed")
    gp = GaussianProcessRegressor(kernel=kernel, optimizer=None, alpha=1e-10).fit(X, Y)
    # The authors' code keeps K⁻¹ and computes the variance gradient with numpy:
    # dΣ/dx = −2 Σ_j (K⁻¹k*)_j ∂k*_j/∂x,  ∂k*_j/∂x_d = k*_j (ξ_jd − x_d)/ℓ_d².
    K_inv = np.linalg.inv(gp.kernel_(X) + 1e-10 * np.eye(n))
    ell2 = np.array([0.1, 0.1, 0.1]) ** 2
    queries = [X[(i * 37) % n] + np.array([0.003, -0.002, 0.001]) for i in range(64)]

    def step(x):
        mean, std = gp.predict(x[None, :], return_std=True)
        k_star = gp.kernel_.k1(X, x[None, :])[:, 0]
        dk = k_star[:, None] * (X - x) / ell2
        grad = -2.0 * dk.T @ (K_inv @ k_star)
        return mean, std, grad

    for x in queries[:8]:
        step(x)
    start = time.perf_counter()
    for i in range(repeats):
        step(queries[i % len(queries)])
    return (time.perf_counter() - start) / repeats


def cpp_step_seconds(build, sizes):
    exe = os.path.join(ROOT, build, "bench", "gp", "gp_bench")
    out = subprocess.run([exe, "--benchmark_filter=BM_ExactGpStep", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], check=True, capture_output=True, text=True,
                         env=dict(os.environ, OPENBLAS_NUM_THREADS="1")).stdout
    result = {}
    for b in json.loads(out)["benchmarks"]:
        n = int(b["name"].split("/")[1])
        if n in sizes:
            scale = {"us": 1e-6, "ms": 1e-3, "ns": 1e-9}[b["time_unit"]]
            result[n] = (b["real_time"] * scale, b.get("read_rate", 0.0))
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build/release")
    parser.add_argument("--sizes", default="200,1000,2000")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    with threadpoolctl.threadpool_limits(1):
        blas = [f"{i['internal_api']} {i.get('version')} ({i['num_threads']} thread)"
                for i in threadpoolctl.threadpool_info()]
        print("python BLAS:", "; ".join(blas))
        python = {n: python_step_seconds(n, repeats=max(50, 200000 // n)) for n in sizes}
    cpp = cpp_step_seconds(args.build, sizes)
    targets = {200: 10, 1000: 5, 2000: 4}
    print(f"{'N':>6} {'python (us)':>12} {'ilosa (us)':>11} {'speed-up':>9} {'target':>7} {'ilosa read rate':>16}")
    for n in sizes:
        py, (cc, rate) = python[n], cpp[n]
        print(f"{n:>6} {py * 1e6:12.1f} {cc * 1e6:11.1f} {py / cc:8.1f}x {targets.get(n, 0):>6}x {rate / 2**30:13.1f} GiB/s")


if __name__ == "__main__":
    sys.exit(main())
