#!/usr/bin/python3
"""Side by side, in one run: the LASA GP dynamical system (position -> velocity) learned by
scikit-learn's GaussianProcessRegressor and by `ilosa lasa`, with the same recipe on the same
shapes: positions and velocities in SI (m, m/s), every 10th sample from the 100th of each
demonstration, C * Matern 3/2 (ARD) + White with scikit-learn's default start (1) and bounds
(1e-5, 1e5), 20 restarts, Euler roll-outs from each demonstration's first point with its own time
step for 1.5x its duration, stopping within 0.5 mm of the goal (the origin). The metrics are
computed here with the definitions of docs/lasa.md, for both (ours also from its metrics.json:
the two implementations are cross-checked on our reproductions).

scikit-learn runs with one BLAS thread (--sklearn-blas-threads N or "default" for OpenBLAS's own
choice; keep a separate --sklearn-cache per setting: the cache key does not include it); its fit time is reported as wall and CPU time, ours as
wall time of `ilosa lasa` (fit_seconds, restarts on --threads) and CPU time (fit_cpu_seconds).

scikit-learn takes 90-140 s per shape: --sklearn-cache FILE keeps its results (JSON, keyed by
shape and recipe) so that a second run only re-runs ours; --sklearn-only fills the cache,
--cached-only compares only the shapes already in it.

Usage: bench/lasa/compare_lasa_sklearn.py [--build build/release] [--shapes Angle,CShape]
         [--restarts 20] [--threads 2] [--sklearn-cache out/lasa-bench/sklearn.json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time



def blas_threads_from_argv():
    """--sklearn-blas-threads N|default, read before numpy loads OpenBLAS (which reads the
    environment once): 1 unless given; "default" leaves OpenBLAS its own choice (one per core)."""
    for i, a in enumerate(sys.argv):
        if a == "--sklearn-blas-threads" and i + 1 < len(sys.argv):
            return sys.argv[i + 1]
        if a.startswith("--sklearn-blas-threads="):
            return a.split("=", 1)[1]
    return "1"


BLAS_THREADS = blas_threads_from_argv()
if BLAS_THREADS != "default":
    os.environ["OPENBLAS_NUM_THREADS"] = BLAS_THREADS
    os.environ["OMP_NUM_THREADS"] = BLAS_THREADS

import numpy as np  # noqa: E402
import threadpoolctl  # noqa: E402
from sklearn.gaussian_process import GaussianProcessRegressor  # noqa: E402
from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "data", "lasa")
MM = 1e-3
FIRST, EVERY = 100, 10
GOAL_TOLERANCE_M = 0.5 * MM
DURATION_FACTOR = 1.5


def load(path):
    """Demonstrations as a list of (t [s], position [m], velocity [m/s])."""
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    demos = []
    for k in np.unique(d[:, 0]):
        r = d[d[:, 0] == k]
        demos.append((r[:, 1], r[:, 2:4] * MM, r[:, 4:6] * MM))
    return demos


def training_set(demos):
    X = np.vstack([p[FIRST::EVERY] for _, p, _ in demos])
    Y = np.vstack([v[FIRST::EVERY] for _, _, v in demos])
    return X, Y


def rollout(field, demo):
    t, p, _ = demo
    dt = t[1] - t[0]
    steps = int(np.floor(DURATION_FACTOR * (t[-1] - t[0]) / dt + 1e-9))
    x = p[0].copy()
    out = [x.copy()]
    for _ in range(steps):
        if np.linalg.norm(x) <= GOAL_TOLERANCE_M:
            break
        x = x + dt * field(x)
        out.append(x.copy())
    return np.array(out)


def dtw(a, b):
    """Mean point distance along the optimal DTW alignment (sum of Euclidean costs over the path
    that minimises it, divided by the path's length), by anti-diagonals."""
    n, m = len(a), len(b)
    c = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    D = np.full((n + 1, m + 1), np.inf)
    L = np.zeros((n + 1, m + 1))
    D[0, 0] = 0
    for s in range(2, n + m + 1):  # i + j = s, 1 <= i <= n, 1 <= j <= m
        i = np.arange(max(1, s - m), min(n, s - 1) + 1)
        j = s - i
        cand = np.stack([D[i - 1, j - 1], D[i - 1, j], D[i, j - 1]])
        lens = np.stack([L[i - 1, j - 1], L[i - 1, j], L[i, j - 1]])
        k = np.argmin(cand, axis=0)  # ties: diagonal first, then up, then left (as the C++)
        D[i, j] = c[i - 1, j - 1] + cand[k, np.arange(len(i))]
        L[i, j] = 1 + lens[k, np.arange(len(i))]
    return D[n, m] / L[n, m]


def resample(curve, n):
    """n points uniform in sample index (time) along the polyline."""
    s = np.linspace(0, len(curve) - 1, n)
    i = np.minimum(np.floor(s).astype(int), len(curve) - 2) if len(curve) > 1 else np.zeros(n, int)
    if len(curve) == 1:
        return np.repeat(curve, n, axis=0)
    f = (s - i)[:, None]
    return (1 - f) * curve[i] + f * curve[i + 1]


def triangle_area(a, b, c):
    return 0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def sea(reproduction, demo):
    """Swept error area: the reproduction resampled to the demonstration's sample count, the area
    of each quadrilateral (x_k, x_k+1, r_k+1, r_k) as two triangles, summed."""
    r = resample(reproduction, len(demo))
    x0, x1, r0, r1 = demo[:-1], demo[1:], r[:-1], r[1:]
    return float(np.sum(triangle_area(x0, x1, r1) + triangle_area(x0, r1, r0)))


def metrics(reproductions, demos, velocity_at):
    rows = []
    for rep, (t, p, v) in zip(reproductions, demos):
        rows.append({
            "dtw_mm": dtw(rep / MM, p / MM),
            "sea_mm2": sea(rep / MM, p / MM),
            "vrms_mm_per_s": float(np.sqrt(np.mean(np.sum((velocity_at(p) - v) ** 2, axis=1)))) / MM,
            "end_error_mm": float(np.linalg.norm(rep[-1])) / MM,
        })
    return {key: float(np.mean([r[key] for r in rows])) for key in rows[0]}, rows


def sklearn_shape(demos, restarts, seed):
    X, Y = training_set(demos)
    kernel = (ConstantKernel(1.0, (1e-5, 1e5)) * Matern([1.0, 1.0], (1e-5, 1e5), nu=1.5)
              + WhiteKernel(1.0, (1e-5, 1e5)))
    gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-10, n_restarts_optimizer=restarts, random_state=seed)
    wall, cpu = time.perf_counter(), time.process_time()
    gp.fit(X, Y)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    start = time.perf_counter()
    reproductions = [rollout(lambda x: gp.predict(x[None, :])[0], d) for d in demos]
    rollout_seconds = time.perf_counter() - start
    mean, _ = metrics(reproductions, demos, gp.predict)
    return dict(mean, fit_seconds=wall, fit_cpu_seconds=cpu, rollout_seconds=rollout_seconds,
                lml=float(gp.log_marginal_likelihood_value_), kernel=str(gp.kernel_), n=len(X),
                reproductions=[r.tolist() for r in reproductions])


def read_ours(out):
    with open(os.path.join(out, "metrics.json")) as f:
        m = json.load(f)
    rep = np.loadtxt(os.path.join(out, "reproductions.csv"), delimiter=",", skiprows=1)
    return m, [rep[rep[:, 0] == k][:, 2:4] * MM for k in np.unique(rep[:, 0])]


def ours_shape(build, csv, restarts, seed, threads, scipy_tolerances):
    exe = os.path.join(ROOT, build, "apps", "ilosa")
    with tempfile.TemporaryDirectory() as out:
        config = os.path.join(out, "config.yaml")
        with open(config, "w") as f:
            f.write(f"restarts: {restarts}\nseed: {seed}\nthreads: {threads}\n")
            if scipy_tolerances:  # scipy's L-BFGS-B defaults, which scikit-learn uses
                f.write("optimizer_function_tolerance: 2.220446049250313e-09\noptimizer_gradient_tolerance: 1e-05\n")
        subprocess.run([exe, "lasa", "--data", csv, "--out", out, "--config", config], check=True,
                       capture_output=True, text=True)
        return read_ours(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build/release")
    parser.add_argument("--shapes", default=",".join(sorted(f[:-4] for f in os.listdir(DATA) if f.endswith(".csv"))))
    parser.add_argument("--restarts", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--sklearn-cache", default="")
    parser.add_argument("--sklearn-only", action="store_true")
    parser.add_argument("--ours-from", default="",
                        help="read our results from an `ilosa lasa --all` output directory (default recipe) "
                             "instead of running ours again")
    parser.add_argument("--scipy-tolerances", action="store_true",
                        help="run ours with scikit-learn's stopping rules (ftol 2.2e-9, gtol 1e-5)")
    parser.add_argument("--sklearn-blas-threads", default="1",
                        help='BLAS threads of scikit-learn: a number or "default" (read before numpy loads)')
    parser.add_argument("--cached-only", action="store_true",
                        help="skip the shapes without scikit-learn results in --sklearn-cache")
    args = parser.parse_args()
    cache = {}
    if args.sklearn_cache and os.path.exists(args.sklearn_cache):
        with open(args.sklearn_cache) as f:
            cache = json.load(f)
    rows = []
    limit = None if BLAS_THREADS == "default" else int(BLAS_THREADS)
    with threadpoolctl.threadpool_limits(limit):
        print("python BLAS:", "; ".join(f"{i['internal_api']} {i.get('version')} ({i['num_threads']} threads)"
                                        for i in threadpoolctl.threadpool_info()), flush=True)
        header = (f"{'shape':>8} | {'DTW mm sk':>9} {'ours':>7} | {'SEA mm2 sk':>10} {'ours':>8} | "
                  f"{'Vrms sk':>7} {'ours':>7} | {'end mm sk':>9} {'ours':>6} | {'fit s sk':>8} {'cpu':>7} "
                  f"{'ours':>6} {'cpu':>6} | {'wall x':>6} {'cpu x':>6} | {'LML sk':>9} {'ours':>9} | xcheck")
        print(header, flush=True)
        for shape in args.shapes.split(","):
            csv = os.path.join(DATA, shape + ".csv")
            demos = load(csv)
            key = f"{shape}|restarts={args.restarts}|seed={args.seed}|first={FIRST}|every={EVERY}"
            if key not in cache and args.cached_only:
                print(f"{shape:>8} | skipped: no scikit-learn result cached", flush=True)
                continue
            if key not in cache:
                cache[key] = sklearn_shape(demos, args.restarts, args.seed)
                if args.sklearn_cache:
                    os.makedirs(os.path.dirname(os.path.abspath(args.sklearn_cache)), exist_ok=True)
                    with open(args.sklearn_cache + ".tmp", "w") as f:
                        json.dump(cache, f)
                    os.replace(args.sklearn_cache + ".tmp", args.sklearn_cache)
            sk = cache[key]
            if args.sklearn_only:
                print(f"{shape:>8} | sklearn DTW {sk['dtw_mm']:.3f} mm, fit {sk['fit_seconds']:.1f} s "
                      f"(cpu {sk['fit_cpu_seconds']:.1f} s), LML {sk['lml']:.2f}", flush=True)
                continue
            if args.ours_from:
                m, reps = read_ours(os.path.join(args.ours_from, shape))
                if m["config"]["restarts"] != args.restarts or m["config"]["seed"] != args.seed:
                    print(f"{shape:>8} | skipped: {args.ours_from} has another recipe", flush=True)
                    continue
            else:
                m, reps = ours_shape(args.build, csv, args.restarts, args.seed, args.threads, args.scipy_tolerances)
            # The same metric code on our reproductions must give our metrics.json's DTW and SEA.
            check, _ = metrics(reps, demos, lambda p: np.zeros_like(p))
            xcheck = max(abs(check["dtw_mm"] - m["dtw_mm"]) / max(m["dtw_mm"], 1e-9),
                         abs(check["sea_mm2"] - m["sea_mm2"]) / max(m["sea_mm2"], 1e-9))
            row = dict(shape=shape, sk=sk, ours=m)
            rows.append(row)
            print(f"{shape:>8} | {sk['dtw_mm']:9.3f} {m['dtw_mm']:7.3f} | {sk['sea_mm2']:10.1f} {m['sea_mm2']:8.1f} | "
                  f"{sk['vrms_mm_per_s']:7.2f} {m['vrms_mm_per_s']:7.2f} | {sk['end_error_mm']:9.3f} "
                  f"{m['end_error_mm']:6.3f} | {sk['fit_seconds']:8.1f} {sk['fit_cpu_seconds']:7.1f} "
                  f"{m['fit_seconds']:6.2f} {m['fit_cpu_seconds']:6.2f} | "
                  f"{sk['fit_seconds'] / m['fit_seconds']:6.1f} {sk['fit_cpu_seconds'] / m['fit_cpu_seconds']:6.1f} | "
                  f"{sk['lml']:9.2f} {m['lml']:9.2f} | {xcheck:.1e}", flush=True)
    if rows:
        def mean(who, key):
            return float(np.mean([r[who][key] for r in rows]))
        print(f"{'mean':>8} | {mean('sk', 'dtw_mm'):9.3f} {mean('ours', 'dtw_mm'):7.3f} | "
              f"{mean('sk', 'sea_mm2'):10.1f} {mean('ours', 'sea_mm2'):8.1f} | {mean('sk', 'vrms_mm_per_s'):7.2f} "
              f"{mean('ours', 'vrms_mm_per_s'):7.2f} | {mean('sk', 'end_error_mm'):9.3f} {mean('ours', 'end_error_mm'):6.3f} | "
              f"{mean('sk', 'fit_seconds'):8.1f} {mean('sk', 'fit_cpu_seconds'):7.1f} {mean('ours', 'fit_seconds'):6.2f} "
              f"{mean('ours', 'fit_cpu_seconds'):6.2f} | {mean('sk', 'fit_seconds') / mean('ours', 'fit_seconds'):6.1f} "
              f"{mean('sk', 'fit_cpu_seconds') / mean('ours', 'fit_cpu_seconds'):6.1f} |", flush=True)
        # "No worse" up to 0.1 %: the same optimum found by two optimisers differs in the last
        # digits of θ, and so do the roll-outs.
        ok_dtw = mean("ours", "dtw_mm") <= mean("sk", "dtw_mm") * (1 + 1e-3)
        ratio = mean("sk", "fit_cpu_seconds") / mean("ours", "fit_cpu_seconds")
        relative = mean("ours", "dtw_mm") / mean("sk", "dtw_mm") - 1
        print(f"targets: mean DTW no worse (0.1 %): {'met' if ok_dtw else 'NOT met'} ({relative:+.2e}); fit >= 20x faster (CPU time): "
              f"{'met' if ratio >= 20 else 'NOT met'} ({ratio:.1f}x)")


if __name__ == "__main__":
    sys.exit(main())
