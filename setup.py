"""Builds the Python package `mlei` with the project's CMake build (see pyproject.toml).

The extension is the CMake target `mlei_python`; the package CMake assembles in
<build>/python/mlei (the extension and python/mlei's files) is what gets installed.
MLEI_CMAKE_BUILD_DIR names a build tree to configure or reuse (e.g. build/release, so that
`pip install` after scripts/setup.sh only links what is missing); by default a fresh Release
build in setuptools' temporary folder, without the tests and benchmarks.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def version() -> str:
    text = (ROOT / "python" / "mlei" / "__init__.py").read_text()
    return re.search(r'^__version__ = "([^"]+)"$', text, re.M).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        given = os.environ.get("MLEI_CMAKE_BUILD_DIR")
        build = Path(given).resolve() if given else Path(self.build_temp).resolve() / "cmake"
        if not (build / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), *generator,
                                   "-DCMAKE_BUILD_TYPE=Release", "-DMLEI_BUILD_TESTS=OFF",
                                   "-DMLEI_BUILD_BENCHMARKS=OFF", f"-DPython_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("MLEI_JOBS", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "--build", str(build), "--target", "mlei_python", "-j", jobs])
        package = build / "python" / "mlei"
        destination = Path(self.get_ext_fullpath(ext.name)).parent
        destination.mkdir(parents=True, exist_ok=True)
        for f in package.iterdir():
            if f.is_file():
                shutil.copy2(f, destination / f.name)


setup(
    version=version(),
    packages=["mlei"],
    package_dir={"mlei": "python/mlei"},
    package_data={"mlei": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("mlei._mlei", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
