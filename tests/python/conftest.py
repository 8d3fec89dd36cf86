"""Shared fixtures of the Python module's tests (run by CTest with the package on PYTHONPATH,
ILOSA_CLI pointing at the `ilosa` program and ILOSA_SOURCE_DIR at the checkout)."""
import os
import threading
import time

import numpy as np
import pytest

ROOT = os.environ.get("ILOSA_SOURCE_DIR",
                      os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
CLI = os.environ.get("ILOSA_CLI", os.path.join(ROOT, "build", "release", "apps", "ilosa"))
SANITIZED = os.environ.get("ILOSA_SANITIZED") == "1"


def lasa_training_set(shape, demos=(0, 1)):
    """The authors' notebook's LASA subset: every 10th sample from the 100th, mm -> m."""
    data = np.loadtxt(os.path.join(ROOT, "data", "lasa", shape + ".csv"), delimiter=",", skiprows=1)
    rows = np.vstack([data[data[:, 0] == d][100::10] for d in demos])
    return rows[:, 2:4] / 1000.0, rows[:, 4:6] / 1000.0


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def cli():
    if not os.path.exists(CLI):
        pytest.fail(f"the ilosa program is not at {CLI} (set ILOSA_CLI)")
    return CLI


def run_without_the_gil(function, what):
    """Runs function() on a worker thread while this thread ticks every millisecond, and returns
    its result. With the GIL held for the whole call, the loop would tick only before the call
    began and after it ended, never in its middle half: that is the failure. The call must last
    long enough to tell (> 50 ms)."""
    ticks, result, errors = [], [], []
    done = threading.Event()

    def work():
        try:
            result.append(function())
        except BaseException as e:  # re-raised on the test's thread
            errors.append(e)
        finally:
            done.set()

    worker = threading.Thread(target=work)
    start = time.perf_counter()
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    elapsed = time.perf_counter() - start
    if errors:
        raise errors[0]
    assert elapsed > 0.05, f"{what} was too quick to tell ({elapsed:.3f} s)"
    middle = [t for t in ticks if 0.25 * elapsed < t - start < 0.75 * elapsed]
    assert middle, f"no tick in the middle of {elapsed:.3f} s of {what} ({len(ticks)} ticks)"
    return result[0]
