#!/usr/bin/env python3
"""kill -9 during `ilosa train`, `run` and `sweep`: every file left behind is either the old
complete one or a new complete one, `sweep --resume` finishes with the summary of an
uninterrupted sweep, and two sweeps writing into one folder at once do no harm.

Usage: crash_safety_test.py ILOSA [SEED] [train|run|sweep …]. The kill moments are drawn from SEED (printed), the
number of kills is fixed, and every process this test starts is killed when it ends."""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ILOSA = os.path.abspath(sys.argv[1])
SEED = int(sys.argv[2]) if len(sys.argv) > 2 else 7
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEMO = os.path.join(ROOT, "data", "reference-replay", "demo.csv")
rng = random.Random(SEED)
started = []


def start(*args, cwd):
    process = subprocess.Popen([ILOSA, *args], cwd=cwd, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE)
    started.append(process)
    return process


def run(*args, cwd):
    process = start(*args, cwd=cwd)
    _, err = process.communicate(timeout=600)
    assert process.returncode == 0, f"ilosa {' '.join(args)}: exit {process.returncode}: {err.decode()}"


def timed(*args, cwd):
    begin = time.monotonic()
    run(*args, cwd=cwd)
    return time.monotonic() - begin


def kill_after(process, seconds):
    try:
        process.wait(timeout=seconds)
    except subprocess.TimeoutExpired:
        process.send_signal(signal.SIGKILL)
        process.wait()


def assert_complete_files(folder):
    """Every JSON file parses and every CSV has whole rows: no half-written file anywhere."""
    checked = 0
    for dirpath, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(dirpath, name)
            if ".tmp." in name:
                continue  # a killed writer's temporary file, never read (removed on the next write)
            if name.endswith(".json"):
                with open(path) as f:
                    json.load(f)
                checked += 1
            elif name.endswith(".csv"):
                with open(path) as f:
                    lines = f.read().split("\n")
                assert lines[-1] == "", f"{path}: the last line is cut"
                width = lines[0].count(",")
                assert all(line.count(",") == width for line in lines[1:-1]), f"{path}: a cut row"
                checked += 1
    return checked


def without_timings(summary):
    """A summary's numbers that do not depend on how long the machine took."""
    for group in summary["variants"].values():
        # training_s is the wall time of hyper-parameter training; the rest is simulated time.
        for key in [k for k in group["metrics"] if "wall" in k or k == "training_s"]:
            del group["metrics"][key]
    return summary


def differences(a, b, path=""):
    """The paths at which two JSON values differ, for a failure message."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for key in sorted(set(a) | set(b)):
            out += differences(a.get(key), b.get(key), f"{path}.{key}")
        return out
    return [] if a == b else [f"{path}: {a!r} vs {b!r}"]


def train_is_atomic(work):
    model = os.path.join(work, "model.json")
    run("train", "--demo", DEMO, "--out", model, "--preset", "reference", cwd=work)
    with open(model, "rb") as f:
        old = f.read()
    seconds = timed("train", "--demo", DEMO, "--out", model, cwd=work)
    with open(model, "rb") as f:
        new = f.read()
    assert old != new, "the two trainings should give different models"
    kills = 6
    for k in range(kills):
        with open(model, "wb") as f:
            f.write(old)
        moment = rng.uniform(0.0, 1.2 * seconds)
        kill_after(start("train", "--demo", DEMO, "--out", model, cwd=work), moment)
        with open(model, "rb") as f:
            left = f.read()
        assert left in (old, new), f"kill {k} at {moment:.2f} s left a model that is neither"
    run("train", "--demo", DEMO, "--out", model, cwd=work)
    stale = [n for n in os.listdir(work) if n.startswith("model.json.tmp.")]
    assert not stale, f"temporary files of killed writers left after a complete write: {stale}"
    print(f"train: {kills} kills within {1.2 * seconds:.2f} s, the model always old or new")


def sweep_config(work):
    with open(os.path.join(ROOT, "experiments", "A-unplug.yaml")) as f:
        text = f.read()
    path = os.path.join(work, "sweep.yaml")
    with open(path, "w") as f:
        f.write(text + "sweep:\n  learner.stabilizer: [variance-gradient, none]\n")
    return path


def sweep_resumes(work):
    config = sweep_config(work)
    reference = os.path.join(work, "uninterrupted")
    seconds = timed("sweep", config, "--quick", "--jobs", "1", "--out", reference, cwd=work)
    with open(os.path.join(reference, "summary.json")) as f:
        expected = without_timings(json.load(f))
    interrupted = os.path.join(work, "interrupted")
    kills = 3
    for k in range(kills):
        moment = rng.uniform(0.1 * seconds, 0.9 * seconds)
        kill_after(start("sweep", config, "--quick", "--jobs", "1", "--resume", "--out",
                         interrupted, cwd=work), moment)
        assert_complete_files(interrupted)
    run("sweep", config, "--quick", "--jobs", "1", "--resume", "--out", interrupted, cwd=work)
    checked = assert_complete_files(interrupted)
    with open(os.path.join(interrupted, "summary.json")) as f:
        resumed = without_timings(json.load(f))
    assert resumed == expected, ("the resumed sweep's summary differs from the uninterrupted one: "
                                 + "; ".join(differences(resumed, expected)[:10]))
    print(f"sweep: {kills} kills, resumed to the uninterrupted summary ({checked} files complete)")

    shared = os.path.join(work, "shared")
    first = start("sweep", config, "--quick", "--jobs", "1", "--resume", "--out", shared, cwd=work)
    second = start("sweep", config, "--quick", "--jobs", "1", "--resume", "--out", shared, cwd=work)
    for process in (first, second):
        _, err = process.communicate(timeout=600)
        assert process.returncode == 0, f"concurrent sweep: exit {process.returncode}: {err.decode()}"
    assert_complete_files(shared)
    with open(os.path.join(shared, "summary.json")) as f:
        shared_summary = without_timings(json.load(f))
    assert shared_summary == expected, ("two writers changed the summary: "
                                        + "; ".join(differences(shared_summary, expected)[:10]))
    print("sweep: two processes writing into one folder gave the uninterrupted summary")


def run_is_atomic(work):
    config = os.path.join(ROOT, "experiments", "A-unplug.yaml")
    out = os.path.join(work, "run")
    seconds = timed("run", config, "--quick", "--out", os.path.join(work, "run-reference"), cwd=work)
    kills = 3
    for _ in range(kills):
        shutil.rmtree(out, ignore_errors=True)
        kill_after(start("run", config, "--quick", "--out", out, cwd=work),
                   rng.uniform(0.0, seconds))
        if os.path.isdir(out):
            assert_complete_files(out)
    print(f"run: {kills} kills, every file left complete")


def main():
    print(f"crash-safety test, seed {SEED}")
    work = tempfile.mkdtemp(prefix="ilosa-crash-")
    try:
        parts = sys.argv[3:] or ["train", "run", "sweep"]
        if "train" in parts:
            train_is_atomic(work)
        if "run" in parts:
            run_is_atomic(work)
        if "sweep" in parts:
            sweep_resumes(work)
    finally:
        for process in started:
            if process.poll() is None:
                process.kill()
                process.wait()
        shutil.rmtree(work, ignore_errors=True)
    print("crash-safety test: all checks held")


if __name__ == "__main__":
    main()
