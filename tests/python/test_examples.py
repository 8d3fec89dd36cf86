"""The examples of examples/python/ run and print their numbers without matplotlib (hidden from
them here, even where Debian's python3-matplotlib is installed)."""
import os
import subprocess
import sys

import ilosa

# sys.modules[name] = None makes `import matplotlib` raise ImportError, as if not installed.
WITHOUT_MATPLOTLIB = ("import runpy, sys; sys.modules['matplotlib'] = None; "
                      "sys.argv = sys.argv[1:]; runpy.run_path(sys.argv[0], run_name='__main__')")


def run_example(root, name, *args, cwd):
    path = os.path.join(root, "examples", "python", name)
    # The package this test imported, wherever it is (the build tree or an install).
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(ilosa.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [package_parent] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    done = subprocess.run([sys.executable, "-c", WITHOUT_MATPLOTLIB, path, *args], cwd=cwd,
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout, done.stderr


def test_lasa_shape_prints_its_metrics_without_matplotlib(root, tmp_path):
    # No restarts and no convergence map (the example's defaults: 5 and 5 x 5): the same code.
    out, err = run_example(root, "lasa_shape.py", "--restarts", "0", "--grid", "0", "--plot",
                           str(tmp_path / "angle.png"), cwd=tmp_path)
    assert out.startswith("Angle: 7 demonstrations, kernel const(")
    assert "DTW " in out and "end error" in out
    assert "matplotlib is not installed" in err and not (tmp_path / "angle.png").exists()


def test_unplug_experiment_prints_its_summary(root, tmp_path):
    out, _ = run_example(root, "unplug_experiment.py", "--out", str(tmp_path / "unplug"),
                         cwd=tmp_path)
    assert out.startswith("experiment A-unplug: 1 run(s) in ")
    assert "goal_error_m" in out and "the learned model at its first sample" in out
