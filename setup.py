"""Builds the `ilosa` extension with the project's CMake (python/CMakeLists.txt), for the
interpreter that runs pip: `pip install . --no-build-isolation` (pyproject.toml). The libraries,
tests and benchmarks are the CMake project's; only the module target is built here, in
build/pip (or in the configured build directory ILOSA_PIP_BUILD_DIR, e.g. build/release, which is
then reused as it is), with ccache as scripts/build.sh uses it."""
import os
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.path.abspath(os.environ.get("ILOSA_PIP_BUILD_DIR", os.path.join(ROOT, "build", "pip")))
        env = dict(os.environ, CCACHE_BASEDIR=ROOT, CCACHE_NOHASHDIR="true")
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            subprocess.run(["cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", "-DILOSA_BUILD_TESTS=OFF",
                            "-DILOSA_BUILD_BENCHMARKS=OFF", f"-DPython3_EXECUTABLE={sys.executable}"],
                           check=True, env=env)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", build_dir, "--target", "ilosa_python", "-j", jobs],
                       check=True, env=env)
        built = os.path.join(build_dir, "python", "ilosa", os.path.basename(self.get_ext_filename(ext.name)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        self.copy_file(built, target)


setup(packages=["ilosa"], package_dir={"ilosa": "python/ilosa"},
      ext_modules=[CMakeExtension("ilosa._ilosa")], cmdclass={"build_ext": CMakeBuild})
