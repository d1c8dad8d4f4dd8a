"""The animat package for pip: setup.py drives the CMake build and takes its package folder.

`pip install --no-build-isolation .` configures a build folder for this interpreter (the one pip
runs under) unless ANIMAT_BUILD_DIR names one already configured for it (then only what changed
is rebuilt), builds the target animat_python (-j ANIMAT_BUILD_JOBS, default 2) and copies
BUILD/python/animat/ (the extension and its stubs) into the wheel."""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
BUILD = pathlib.Path(os.environ.get("ANIMAT_BUILD_DIR", ROOT / "build" / "pip")).resolve()


def version():
    return re.search(r"project\(animat VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())[1]


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not (BUILD / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(BUILD), *generator,
                            "-DCMAKE_BUILD_TYPE=Release", "-DANIMAT_BUILD_TESTS=OFF",
                            "-DANIMAT_BUILD_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"],
                           check=True)
        subprocess.run(["cmake", "--build", str(BUILD), "--target", "animat_python", "-j",
                        os.environ.get("ANIMAT_BUILD_JOBS", "2")], check=True)
        package = BUILD / "python" / "animat"
        extension = package / ("_animat" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not extension.exists():
            sys.exit(f"{BUILD} holds no animat extension for {sys.executable} ({extension.name}): "
                     f"name another ANIMAT_BUILD_DIR, or none")
        target = pathlib.Path(self.get_ext_fullpath(ext.name)).parent
        shutil.copytree(package, target, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("__pycache__"))


setup(
    version=version(),
    packages=[],
    py_modules=[],
    ext_modules=[Extension("animat._animat", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own work folders beside CMake's, not in the source tree's top.
    options={"build": {"build_base": str(BUILD / "setuptools")},
             "egg_info": {"egg_base": str(BUILD)}},
    zip_safe=False,
)
