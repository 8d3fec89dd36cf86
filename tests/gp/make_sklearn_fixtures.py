#!/usr/bin/python3
"""Writes tests/gp/fixtures/sklearn_gp.json: an independent implementation's (scikit-learn's)
log marginal likelihood, its gradient, predictive means and variances for fixed hyper-parameters,
and trained optima (L-BFGS-B, 20 restarts) for the ILoSA reference kernel.

Run with Debian's python3 (python3-sklearn):  /usr/bin/python3 tests/gp/make_sklearn_fixtures.py
The C++ tests (tests/gp/sklearn_agreement_test.cpp, tests/hyperopt training tests) read the file.
"""
import json
import os
import sys

import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lasa(shape, demos=(0, 1)):
    data = np.loadtxt(os.path.join(ROOT, "data", "lasa", shape + ".csv"), delimiter=",", skiprows=1)
    rows = []
    for d in demos:
        demo = data[data[:, 0] == d]
        rows.append(demo[100::10])  # the authors' notebook: every 10th sample from the 100th
    rows = np.vstack(rows)
    return rows[:, 2:4] / 1000.0, rows[:, 4:6] / 1000.0  # mm -> m, mm/s -> m/s


def trajectory_3d():
    demo = np.loadtxt(os.path.join(ROOT, "data", "reference-replay", "demo.csv"), delimiter=",",
                      skiprows=1)
    x = demo[:, 1:4]
    s = 2
    ahead = np.vstack([x[s:], np.repeat(x[-1:], s, axis=0)])
    return x, ahead - x  # attractor-distance targets, step s = 2 (algorithm page §3)


def sk_kernel(kind, c, ls, noise, bounds):
    c_b, l_b, n_b = bounds
    base = (RBF(length_scale=ls, length_scale_bounds=l_b) if kind == "rbf"
            else Matern(length_scale=ls, length_scale_bounds=l_b, nu=1.5))
    return ConstantKernel(c, constant_value_bounds=c_b) * base + WhiteKernel(noise, noise_level_bounds=n_b)


def our_spec(kind, c, ls, noise, bounds):
    c_b, l_b, n_b = bounds
    fmt = lambda v: repr(float(v))
    ls_list = ",".join(fmt(v) for v in np.atleast_1d(ls))
    return (f"const(value={fmt(c)},bounds=[{fmt(c_b[0])},{fmt(c_b[1])}])*{kind}(ard,length_scale=[{ls_list}],"
            f"bounds=[{fmt(l_b[0])},{fmt(l_b[1])}])+white(noise={fmt(noise)},bounds=[{fmt(n_b[0])},{fmt(n_b[1])}])")


ILOSA_BOUNDS = ((5e-4, 0.04), (0.025, 0.2), (1e-4, 5e-4))
WIDE_BOUNDS = ((1e-6, 10.0), (1e-3, 10.0), (1e-8, 1.0))


def fixed_case(name, X, Y, kind, c, ls, noise, bounds):
    kernel = sk_kernel(kind, c, ls, noise, bounds)
    gp = GaussianProcessRegressor(kernel=kernel, optimizer=None, alpha=1e-10, normalize_y=False)
    gp.fit(X, Y)
    lml, grad = gp.log_marginal_likelihood(gp.kernel_.theta, eval_gradient=True)
    X_star = np.vstack([X[::7] + 0.003, X[::11] - 0.01])
    mean, std = gp.predict(X_star, return_std=True)
    return {
        "name": name, "kernel_spec": our_spec(kind, c, ls, noise, bounds), "jitter": 1e-10,
        "X": X.tolist(), "Y": Y.tolist(), "X_star": X_star.tolist(),
        "lml": float(lml), "lml_gradient": np.asarray(grad).tolist(),
        "mean": np.asarray(mean).reshape(len(X_star), -1).tolist(),
        # scikit-learn's std includes the white noise (not the jitter): latent + noise
        "variance_with_noise": (np.asarray(std) ** 2).reshape(len(X_star), -1)[:, 0].tolist(),
    }


def trained_case(name, X, Y, kind, bounds):
    kernel = sk_kernel(kind, 0.01, np.full(X.shape[1], 0.1), 2.5e-4, bounds)
    gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-10, n_restarts_optimizer=20, random_state=0)
    gp.fit(X, Y)
    return {"name": name, "kernel_spec": our_spec(kind, 0.01, np.full(X.shape[1], 0.1), 2.5e-4, bounds),
            "X": X.tolist(), "Y": Y.tolist(), "lml": float(gp.log_marginal_likelihood_value_),
            "theta_log": gp.kernel_.theta.tolist()}


def main():
    X3, Y3 = trajectory_3d()
    Xa, Ya = lasa("Angle")
    Xs, Ys = lasa("Sshape")
    fixed = [
        fixed_case("trajectory3d-ilosa-start", X3, Y3, "rbf", 0.01, [0.1, 0.1, 0.1], 2.5e-4, ILOSA_BOUNDS),
        fixed_case("trajectory3d-ilosa-optimum", X3, Y3, "rbf", 5e-4, [0.2, 0.2, 0.2], 1e-4, ILOSA_BOUNDS),
        fixed_case("trajectory3d-ard", X3, Y3, "rbf", 0.02, [0.05, 0.12, 0.08], 3e-4, ILOSA_BOUNDS),
        fixed_case("lasa-angle-matern32", Xa, Ya, "matern32", 1e-3, [0.01, 0.02], 1e-6, WIDE_BOUNDS),
        fixed_case("lasa-sshape-rbf", Xs, Ys, "rbf", 5e-4, [0.015, 0.01], 1e-6, WIDE_BOUNDS),
    ]
    trained = [
        trained_case("trajectory3d-ilosa", X3, Y3, "rbf", ILOSA_BOUNDS),
        trained_case("lasa-angle-ilosa", Xa, Ya, "rbf", ILOSA_BOUNDS),
        trained_case("lasa-sshape-ilosa", Xs, Ys, "rbf", ILOSA_BOUNDS),
    ]
    out = {"generator": "tests/gp/make_sklearn_fixtures.py", "sklearn_version": sklearn.__version__,
           "numpy_version": np.__version__, "fixed": fixed, "trained": trained}
    path = os.path.join(ROOT, "tests", "gp", "fixtures", "sklearn_gp.json")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, indent=1)
    os.replace(tmp, path)
    print(f"wrote {path}: {len(fixed)} fixed, {len(trained)} trained cases", file=sys.stderr)


if __name__ == "__main__":
    main()
