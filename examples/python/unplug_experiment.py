#!/usr/bin/python3
"""The unplug experiment (the ILoSA paper's A) run from Python on the simulated Panda, as
`ilosa run experiments/A-unplug.yaml --quick --seed 1`, with its summary printed; then the
run's saved model loaded as a Learner and asked for one command.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 examples/python/unplug_experiment.py
           [--out out/python-unplug] [--full]
"""
import argparse
import os
import sys

import ilosa

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join("out", "python-unplug"))
    parser.add_argument("--full", action="store_true", help="every variant and seed (minutes)")
    args = parser.parse_args()
    config = os.path.join(ROOT, "experiments", "A-unplug.yaml")
    summary = ilosa.experiments.run(config, quick=not args.full, seed=None if args.full else 1,
                                    out=args.out)
    print(f"experiment {summary['experiment']}: {summary['runs_found']} run(s) in {args.out}")
    for group, result in sorted(summary["variants"].items()):
        print(f"  {group}:")
        for name in ("success_rate", "goal_error_m", "feedback_time_s", "data_efficiency", "demo_time_s"):
            if name in result["metrics"]:
                metric = result["metrics"][name]
                print(f"    {name:<18} {metric['mean']:.4g} ± {metric['std']:.2g}")
    model = os.path.join(args.out, "one-demo", "seed-1", "model.json")
    if os.path.exists(model):
        learner = ilosa.Learner.load(model)
        start = learner.database["positions"][0]
        command = learner.command(start)
        print(f"the learned model at its first sample {start.round(3)}: attractor distance "
              f"{command.attractor_distance.round(4)} m, stiffness {command.stiffness.round(0)} N/m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
