"""Shared fixtures of the Python module's tests (run by CTest with the package on PYTHONPATH,
ILOSA_CLI pointing at the `ilosa` program and ILOSA_SOURCE_DIR at the checkout)."""
import os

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
