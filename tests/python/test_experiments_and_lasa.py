"""ilosa.experiments.run (the unplug experiment's quick run, as `ilosa run`) and ilosa.lasa.fit
(a LASA shape, as `ilosa lasa`), both without the GIL."""
import json
import os
import subprocess

import numpy as np
import pytest

import ilosa
from conftest import run_without_the_gil


def test_unplug_quick_run_returns_the_summary_it_writes(root, tmp_path):
    config = os.path.join(root, "experiments", "A-unplug.yaml")
    out = tmp_path / "A"
    summary, runs = run_without_the_gil(
        lambda: ilosa.experiments.run(config, seed=1, quick=True, out=out, return_runs=True),
        "the experiment")
    with open(out / "summary.json") as f:
        assert json.load(f) == summary
    assert summary["experiment"] == "A-unplug"
    assert len(runs) == 1 and runs[0]["status"] == "ok" and runs[0]["seed"] == 1
    group = summary["variants"]["one-demo"]
    assert "goal_error_m" in group["metrics"]
    assert (out / "one-demo" / "seed-1" / "model.json").exists()
    # The run's saved model loads into a Learner.
    learner = ilosa.Learner.load(str(out / "one-demo" / "seed-1" / "model.json"))
    assert learner.trained


def test_experiment_dict_errors_name_the_field(tmp_path):
    config = {"name": "dict-unplug", "task": {"name": "unplug"},
              "learner": {"add_point_threshold": 1.5}, "seeds": [1]}
    with pytest.raises(ValueError, match="learner.add_point_threshold"):
        ilosa.experiments.run(config, out=str(tmp_path / "x"))
    with pytest.raises(ValueError, match="config: expected a config file path or a dict"):
        ilosa.experiments.run(42)
    with pytest.raises(ValueError, match="nosuch.yaml"):
        ilosa.experiments.run(str(tmp_path / "nosuch.yaml"))


def test_lasa_fit_matches_the_command_line(root, cli, tmp_path):
    shape = os.path.join(root, "data", "lasa", "Angle.csv")
    config = {"restarts": 1, "convergence_grid": 0, "figures": False}
    fit = run_without_the_gil(lambda: ilosa.lasa.fit(shape, config=config, out=tmp_path / "py"),
                              "the LASA fit")
    assert fit.name == "Angle" and len(fit.reproductions) == len(fit.demonstrations) == 7
    metrics = fit.metrics
    assert metrics["dtw_mm"] > 0 and np.isfinite(metrics["end_error_mm"])
    (tmp_path / "cfg.yaml").write_text("restarts: 1\nconvergence_grid: 0\nfigures: false\n")
    subprocess.run([cli, "lasa", "--data", shape, "--out", str(tmp_path / "cli"), "--config",
                    str(tmp_path / "cfg.yaml")], check=True, capture_output=True)
    with open(tmp_path / "cli" / "metrics.json") as f:
        cli_metrics = json.load(f)
    # The same code on the same BLAS (both bind OpenBLAS, see docs/python.md), one BLAS thread
    # in both (the LASA fit sets it): the same bits, in every metric but the measured times.
    def without_times(value):
        if isinstance(value, dict):
            return {k: without_times(v) for k, v in value.items() if "seconds" not in k}
        if isinstance(value, list):
            return [without_times(v) for v in value]
        return value

    with open(tmp_path / "py" / "metrics.json") as f:
        assert without_times(json.load(f)) == without_times(cli_metrics)
    for key in ("dtw_mm", "sea_mm2", "vrms_mm_per_s", "end_error_mm"):
        assert metrics[key] == cli_metrics[key], key
    assert (tmp_path / "py" / "reproductions.csv").read_bytes() == \
        (tmp_path / "cli" / "reproductions.csv").read_bytes()
    # The field at a demonstration's start points along its first recorded step.
    start = fit.demonstrations[0][0]
    v = fit.velocity(start[None, :])[0]
    step = fit.demonstrations[0][5] - start
    assert np.dot(v, step) > 0
    assert fit.variance(start[None, :])[0] >= 0
    with pytest.raises(ValueError, match="nosuch"):
        ilosa.lasa.fit(shape, config={"nosuch": 1})
    with pytest.raises(ValueError, match="X: expected 2 columns"):
        fit.velocity(np.zeros((2, 3)))
