"""ilosa.Learner: trained, corrected, saved and loaded from Python, it gives the same model files
and commands as the C++ command line (`ilosa train`, `ilosa replay`) on the same files."""
import csv
import os
import subprocess

import numpy as np
import pytest

import ilosa
from conftest import run_without_the_gil

REPLAY_COLUMNS = ["t", "ax", "ay", "az", "kx", "ky", "kz", "var", "fx", "fy", "fz", "n_data", "modified"]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


@pytest.fixture
def files(root, tmp_path):
    return {"demo": os.path.join(root, "data", "reference-replay", "demo.csv"),
            "events": os.path.join(root, "data", "reference-replay", "events.csv"), "dir": tmp_path}


def cli_train(cli, demo, out, preset="reference"):
    subprocess.run([cli, "train", "--demo", demo, "--out", str(out), "--preset", preset], check=True,
                   capture_output=True)


def cli_replay(cli, model, events, out, save=None):
    command = [cli, "replay", "--model", str(model), "--events", events, "--out", str(out)]
    if save:
        command += ["--save", str(save)]
    subprocess.run(command, check=True, capture_output=True)
    header, values = read_csv(out)
    assert header == REPLAY_COLUMNS
    return values


def assert_same_file(a, b):
    """Byte-equal files: the module and the `ilosa` program run the same code on the same BLAS
    (OpenBLAS; cmake/IlosaCeresBlas.cmake keeps Ceres's ATLAS out of both), so the same training
    and corrections give the same bits, not just the same numbers to round-off."""
    with open(a, "rb") as fa, open(b, "rb") as fb:
        left, right = fa.read(), fb.read()
    if left != right:
        first = next(i for i, (x, y) in enumerate(zip(left, right)) if x != y) if len(left) == len(right) \
            else min(len(left), len(right))
        pytest.fail(f"{a} and {b} differ at byte {first}: "
                    f"{left[max(0, first - 40):first + 40]!r} vs {right[max(0, first - 40):first + 40]!r}")


def first_blas_library(path):
    """The first library the ELF file needs that provides BLAS or LAPACK symbols: the one the
    dynamic linker binds the file's dgemm_ and dpotrf_ to."""
    dynamic = subprocess.run(["readelf", "-d", str(path)], check=True, capture_output=True,
                             text=True).stdout
    needed = [line.split("[")[1].rstrip("]") for line in dynamic.splitlines() if "(NEEDED)" in line]
    blas = [n for n in needed if any(n.startswith(p) for p in
                                     ("libopenblas", "libblas", "liblapack", "libatlas", "libf77blas",
                                      "libsatlas", "libtatlas", "libcblas", "libmkl"))]
    assert blas, f"{path} needs no BLAS: {needed}"
    return blas[0]


def test_the_module_and_the_program_bind_the_same_blas(cli):
    # Model files are byte-equal only if both run the same BLAS and LAPACK code.
    assert first_blas_library(ilosa._ilosa.__file__) == "libopenblas.so.0"
    assert first_blas_library(cli) == "libopenblas.so.0"


def as_matrix(replayed):
    assert list(replayed) == REPLAY_COLUMNS
    return np.column_stack([replayed[c] for c in REPLAY_COLUMNS])


def test_train_gives_the_model_file_of_the_command_line(cli, files):
    learner = ilosa.Learner(preset="reference")
    summary = learner.train(files["demo"])
    assert summary["optimized"] and summary["samples"] == learner.size == 80
    learner.save(files["dir"] / "python.json")
    cli_train(cli, files["demo"], files["dir"] / "cli.json")
    assert_same_file(files["dir"] / "python.json", files["dir"] / "cli.json")
    # An array with the CSV's columns trains the same learner.
    demo = np.loadtxt(files["demo"], delimiter=",", skiprows=1)
    from_array = ilosa.Learner(preset="reference")
    from_array.train([demo])
    assert from_array.to_dict() == learner.to_dict()


def test_corrected_saved_and_loaded_learner_commands_like_the_command_line(cli, files):
    d = files["dir"]
    cli_train(cli, files["demo"], d / "model.json")
    learner = ilosa.Learner.load(str(d / "model.json"))
    assert learner.trained and learner.config["optimizer_restarts"] == 20
    # Replay from Python equals `ilosa replay` on the same files (12 significant digits in CSV).
    expected = cli_replay(cli, d / "model.json", files["events"], d / "cli_out.csv", d / "cli_corrected.json")
    replayed = as_matrix(learner.replay(files["events"], out=str(d / "py_out.csv")))
    np.testing.assert_allclose(replayed, expected, rtol=1e-9, atol=1e-12)
    assert_same_file(d / "py_out.csv", d / "cli_out.csv")
    learner.save(str(d / "py_corrected.json"))
    assert_same_file(d / "py_corrected.json", d / "cli_corrected.json")

    # Corrections from Python's command/correct, then saved: the command line replays the saved
    # model exactly as Python replays the one in memory.
    corrected = ilosa.Learner.load(str(d / "model.json"))
    x = np.array([0.55, 0.05, 0.33])
    for step in range(30):
        command = corrected.command(x)
        assert command.attractor_position.shape == (3,) and command.variance > 0
        result = corrected.correct(x, [0.8, 0.0, -0.3] if step % 3 else [0, 0, 0])
        assert result["feedback"] == (step % 3 != 0)
        x = x + 0.2 * command.attractor_distance
    assert corrected.counters["feedback_steps"] == 20
    corrected.save(str(d / "corrected.json"))
    cli_replay(cli, d / "corrected.json", files["events"], d / "corrected_out.csv")
    ilosa.Learner.load(str(d / "corrected.json")).replay(files["events"], out=str(d / "loaded_out.csv"))
    assert_same_file(d / "loaded_out.csv", d / "corrected_out.csv")
    # The learner in memory updated its factorisation point by point while it was corrected; the
    # loaded one factorised its data afresh, so these two agree to round-off only.
    in_memory = as_matrix(corrected.replay(files["events"]))
    np.testing.assert_allclose(in_memory, read_csv(d / "corrected_out.csv")[1], rtol=1e-9, atol=1e-12)


def test_command_matches_replay_and_takes_an_orientation(files):
    learner = ilosa.Learner(preset="reference")
    learner.train([files["demo"]])
    events = np.loadtxt(files["events"], delimiter=",", skiprows=1)
    replayed = as_matrix(learner.replay(events[:1]))
    fresh = ilosa.Learner(preset="reference")
    fresh.train([files["demo"]])
    command = fresh.command(events[0, 1:4])
    np.testing.assert_allclose(command.attractor_distance, replayed[0, 1:4], rtol=1e-12)
    np.testing.assert_allclose(command.stiffness, replayed[0, 4:7], rtol=1e-12)
    assert command.variance == pytest.approx(replayed[0, 7], rel=1e-12)
    np.testing.assert_allclose(command.stabilizing_force, replayed[0, 8:11], rtol=1e-12, atol=1e-15)
    q = fresh.command(events[0, 1:4], orientation=[0.0, 1.0, 0.0, 0.0]).orientation
    assert np.linalg.norm(q) == pytest.approx(1.0)


def test_bad_input_is_a_value_error_naming_the_field(files, tmp_path):
    with pytest.raises(ValueError, match="add_point_threshold"):
        ilosa.Learner({"add_point_threshold": 1.5})
    with pytest.raises(ValueError, match="nosuch_field"):
        ilosa.Learner({"nosuch_field": 1})
    with pytest.raises(ValueError, match="preset"):
        ilosa.Learner("nosuch-preset")
    learner = ilosa.Learner()
    with pytest.raises(ValueError, match="not trained"):
        learner.command([0.5, 0.0, 0.3])
    with pytest.raises(ValueError, match=r"demonstrations\[0\]: expected columns"):
        learner.train([np.zeros((10, 4))])
    with pytest.raises(ValueError, match="no such file|cannot|does not exist|open"):
        learner.train(["/nonexistent/demo.csv"])
    learner.train(files["demo"])
    with pytest.raises(ValueError, match="x: expected 3 entries, got 2"):
        learner.command([0.5, 0.0])
    with pytest.raises(ValueError, match="orientation: must be a unit quaternion"):
        learner.command([0.5, 0.0, 0.3], orientation=[1, 1, 1, 1])
    with pytest.raises(ValueError, match=r"u: the input must be in \[-1, 1\]"):
        learner.correct([0.5, 0.0, 0.3], [2.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="events: expected 8 columns"):
        learner.replay(np.zeros((3, 5)))
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "ilosa-learner-model", "version": 2')
    with pytest.raises(ValueError, match="broken.json"):
        ilosa.Learner.load(str(broken))


def test_train_and_replay_release_the_gil(files):
    # Enough restarts that training lasts a while (about 0.2 s here; 25 ms with the preset's 20,
    # too short to tell on a loaded machine).
    learner = ilosa.Learner({"optimizer_restarts": 400}, preset="reference")
    run_without_the_gil(lambda: learner.train(files["demo"]), "training")
    assert learner.trained
    # The events 600 times over: about 0.3 s of CPU time (a replay of 150 took 45 ms at times).
    events = np.loadtxt(files["events"], delimiter=",", skiprows=1)
    replayed = run_without_the_gil(lambda: learner.replay(np.vstack([events] * 600)), "replaying")
    assert len(replayed["t"]) == 600 * len(events)


def test_bad_config_file_gives_the_command_lines_message(cli, files):
    bad = files["dir"] / "bad.yaml"
    bad.write_text("add_point_threshold: 1.5\n")
    done = subprocess.run([cli, "train", "--demo", files["demo"], "--config", str(bad), "--out",
                           str(files["dir"] / "m.json")], capture_output=True, text=True)
    assert done.returncode == 2
    with pytest.raises(ValueError) as error:
        ilosa.Learner(str(bad))
    # InvalidInput's message, as the command line prints it after its "ilosa: error: ".
    assert done.stderr.strip() == "ilosa: error: " + str(error.value)
    assert "add_point_threshold" in str(error.value) and "1.5" in str(error.value)
