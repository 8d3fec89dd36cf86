"""`pip install . --no-build-isolation` works offline (no package index: --no-index) into a
virtual environment that sees Debian's numpy, and the package it installs imports and runs.
setup.py reuses the configured build directory of this test run (ILOSA_PIP_BUILD_DIR), so the
module is not compiled a second time; a fresh `pip install .` configures build/pip instead."""
import os
import subprocess
import sys

import pytest

SANITIZER_VARIABLES = ("LD_PRELOAD", "ASAN_OPTIONS", "LSAN_OPTIONS", "UBSAN_OPTIONS")


def test_pip_install_offline_into_a_virtual_environment(root, tmp_path):
    build = os.environ.get("ILOSA_BUILD_DIR")
    if not build:
        pytest.fail("ILOSA_BUILD_DIR is not set (CTest sets it)")
    venv = tmp_path / "venv"
    # Without its own pip: with the system site-packages it runs Debian's (python3-pip).
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", str(venv)],
                   check=True)
    # pip, CMake and the compiler are not instrumented: they run without the sanitizer runtime.
    tools = {k: v for k, v in os.environ.items() if k not in SANITIZER_VARIABLES}
    # setuptools' own build and egg-info directories in tmp_path, not in the checkout, where the
    # release and asan runs of this test would overwrite each other's copy of the module.
    config = tmp_path / "setuptools.cfg"
    config.write_text(f"[build]\nbuild_base = {tmp_path / 'build'}\n"
                      f"[egg_info]\negg_base = {tmp_path}\n")
    tools.update(ILOSA_PIP_BUILD_DIR=build, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
                 CMAKE_BUILD_PARALLEL_LEVEL="1", DIST_EXTRA_CONFIG=str(config))
    tools.pop("PYTHONPATH", None)
    done = subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                           "-q", root], capture_output=True, text=True, env=tools, cwd=str(tmp_path))
    assert done.returncode == 0, done.stdout + done.stderr
    site = venv / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert (site / "ilosa" / "__init__.py").exists()
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    out = subprocess.run([str(venv / "bin" / "python"), "-c",
                          "import ilosa, numpy as np; print(ilosa.__file__); "
                          "gp = ilosa.GaussianProcess('const*rbf+white').fit(np.eye(3), np.ones(3), "
                          "optimizer=None); print(gp.predict(np.eye(3)).shape)"],
                         check=True, capture_output=True, text=True, env=env, cwd=str(tmp_path)).stdout
    path, shape = out.split("\n")[:2]
    assert path.startswith(str(site)) and shape == "(3,)"
