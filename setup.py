# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""pip's entry: the extension module is built by the project's CMake, with the
interpreter that runs pip, and only that target (no tests, examples or
benchmarks). The package's .py files come from python/ (pyproject.toml)."""

import os
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        out = Path(self.get_ext_fullpath(ext.name)).resolve()
        tmp = Path(self.build_temp).resolve() / "cmake"
        tmp.mkdir(parents=True, exist_ok=True)
        subprocess.check_call([
            "cmake", "-S", str(ROOT), "-B", str(tmp),
            f"-DCMAKE_BUILD_TYPE={os.environ.get('CMAKE_BUILD_TYPE', 'Release')}",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DTOPOSIMP_BUILD_EXAMPLES=OFF", "-DTOPOSIMP_BUILD_TESTS=OFF", "-DTOPOSIMP_BUILD_BENCHMARKS=OFF",
            "-DTOPOSIMP_WITH_PYTHON=ON"])
        subprocess.check_call(["cmake", "--build", str(tmp), "--target", "toposimp_python_core",
                               "--parallel", os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")])
        built = tmp / "python" / "topological_simplification" / out.name
        if not built.exists():
            raise RuntimeError(f"CMake did not build {built} (is pybind11-dev installed?)")
        out.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(out))


setup(ext_modules=[CMakeExtension("topological_simplification._core")], cmdclass={"build_ext": CMakeBuild})
