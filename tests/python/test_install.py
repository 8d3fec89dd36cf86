"""`cmake --install` puts the package into PREFIX/lib/python3.X/site-packages, importable there."""
import os
import subprocess
import sys

import pytest


def test_cmake_install_gives_an_importable_package(tmp_path):
    build = os.environ.get("ILOSA_BUILD_DIR")
    if not build:
        pytest.fail("ILOSA_BUILD_DIR is not set (CTest sets it)")
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path)], check=True,
                   capture_output=True)
    site = tmp_path / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", "import ilosa; print(ilosa.__file__); "
                          "print(ilosa.kernels.parse('ilosa').n_dims)"],
                         check=True, capture_output=True, text=True, env=env, cwd=str(tmp_path)).stdout
    path, n_dims = out.split()
    assert path.startswith(str(site)) and n_dims == "3"
