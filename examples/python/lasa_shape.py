#!/usr/bin/python3
"""A LASA handwriting shape learned as a GP dynamical system from Python: fit, print the
metrics, and (if Debian's python3-matplotlib is installed) plot the demonstrations, the
reproductions and the learned field. The numbers do not need matplotlib.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 examples/python/lasa_shape.py
           [data/lasa/Angle.csv] [--plot angle.png] [--restarts 5] [--grid 5]
"""
import argparse
import os
import sys

import numpy as np

import ilosa

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("shape", nargs="?", default=os.path.join(ROOT, "data", "lasa", "Angle.csv"))
    parser.add_argument("--plot", help="write a figure here (needs matplotlib)")
    parser.add_argument("--restarts", type=int, default=5, help="hyper-parameter search restarts")
    parser.add_argument("--grid", type=int, default=5, help="convergence map: grid x grid starts (0: none)")
    args = parser.parse_args()

    # The recipe of docs/lasa.md with fewer restarts and a coarse convergence map: seconds.
    fit = ilosa.lasa.fit(args.shape, config={"restarts": args.restarts,
                                             "convergence_grid": args.grid, "figures": False})
    m = fit.metrics
    print(f"{fit.name}: {len(fit.demonstrations)} demonstrations, kernel {fit.kernel}")
    print(f"  LML {fit.training['log_marginal_likelihood']:.2f} after {fit.training['evaluations']} "
          f"evaluations ({fit.training['seconds']:.2f} s)")
    print(f"  DTW {m['dtw_mm']:.1f} mm, SEA {m['sea_mm2']:.0f} mm^2, Vrms {m['vrms_mm_per_s']:.1f} mm/s, "
          f"end error {m['end_error_mm']:.2f} mm")

    if args.plot:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed (Debian: python3-matplotlib); no figure", file=sys.stderr)
            return 0
        demos = np.vstack(fit.demonstrations)
        lo, hi = demos.min(axis=0), demos.max(axis=0)
        gx, gy = np.meshgrid(np.linspace(lo[0], hi[0], 25), np.linspace(lo[1], hi[1], 25))
        grid = np.column_stack([gx.ravel(), gy.ravel()])
        v = fit.velocity(grid)
        fig, ax = plt.subplots(figsize=(6, 6))
        ax.streamplot(gx, gy, v[:, 0].reshape(gx.shape), v[:, 1].reshape(gx.shape), color="0.7")
        for d in fit.demonstrations:
            ax.plot(d[:, 0], d[:, 1], "k.", markersize=1)
        for r in fit.reproductions:
            ax.plot(r[:, 0], r[:, 1], "r-")
        ax.set_title(f"{fit.name}: demonstrations (black), reproductions (red)")
        ax.set_aspect("equal")
        fig.savefig(args.plot, dpi=120)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
