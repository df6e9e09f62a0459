"""The Python package adhroll through CMake, for setuptools (pyproject.toml names the backend).

pip runs this file; `pip install .` builds the library and the module `adhroll._core` with CMake (only those
two targets, in Release) and installs them with the package's Python files, stubs and py.typed. Everything
setuptools and CMake write goes under build/python-package/ in the source tree, or under $ADHROLL_BUILD_DIR.

Environment variables:
  ADHROLL_BUILD_DIR            where CMake builds and setuptools stages (default: build/python-package)
  ADHROLL_CMAKE_ARGS           extra CMake arguments, split as a shell would (e.g. "-DCMAKE_CXX_COMPILER=g++")
  ADHROLL_PREBUILT             a built package directory (build/<preset>/python/adhroll): its _core is
                               installed as it is, with no CMake run (the test suite's install check uses it)
  CMAKE_BUILD_PARALLEL_LEVEL   build jobs (default: the number of CPUs)
Each is checked; a bad value stops the build with a message naming it.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.errors import SetupError

ROOT = Path(__file__).resolve().parent


def fail(what):
    raise SetupError(f"adhroll: {what}")


def project_version(cmakelists=ROOT / "CMakeLists.txt"):
    """The x.y.z of `project(adhroll VERSION x.y.z ...)`: the package's version is the library's."""
    text = Path(cmakelists).read_text() if Path(cmakelists).is_file() else ""
    m = re.search(r"project\(\s*adhroll\s+VERSION\s+(\d+\.\d+\.\d+)", text)
    if not m:
        fail(f"{cmakelists} has no 'project(adhroll VERSION x.y.z ...)': the package takes its version from it")
    return m.group(1)


def build_dir(env=os.environ):
    d = env.get("ADHROLL_BUILD_DIR", "")
    if env.get("ADHROLL_BUILD_DIR") is not None and not d.strip():
        fail("ADHROLL_BUILD_DIR is set but empty: unset it (default build/python-package) or name a directory")
    return Path(d).resolve() if d else ROOT / "build" / "python-package"


def cmake_args(env=os.environ):
    text = env.get("ADHROLL_CMAKE_ARGS", "")
    try:
        args = shlex.split(text)
    except ValueError as e:
        fail(f"ADHROLL_CMAKE_ARGS = {text!r} cannot be split into arguments ({e})")
    for a in args:
        if not a.startswith("-"):
            fail(f"ADHROLL_CMAKE_ARGS: {a!r} is not a CMake option (each starts with '-', e.g. -DNAME=VALUE)")
    return args


def parallel_level(env=os.environ):
    text = env.get("CMAKE_BUILD_PARALLEL_LEVEL", "")
    if not text:
        return os.cpu_count() or 1
    if not (text.isdigit() and int(text) >= 1):
        fail(f"CMAKE_BUILD_PARALLEL_LEVEL = {text!r} is invalid: it must be a whole number >= 1")
    return int(text)


def module_file_name():
    """_core + this interpreter's extension suffix, e.g. _core.cpython-311-x86_64-linux-gnu.so."""
    return "_core" + sysconfig.get_config_var("EXT_SUFFIX")


def prebuilt_module(env=os.environ):
    """The module in $ADHROLL_PREBUILT, or None when it is not set."""
    d = env.get("ADHROLL_PREBUILT")
    if d is None:
        return None
    path = Path(d) / module_file_name()
    if not path.is_file():
        others = sorted(p.name for p in Path(d).glob("_core*")) if Path(d).is_dir() else []
        fail(f"ADHROLL_PREBUILT = {d!r} has no {module_file_name()} (the module built for {sys.executable})"
             + (f"; it has {', '.join(others)}, built for another interpreter" if others else ""))
    return path


def run(cmd, cwd=None):
    print("adhroll:", " ".join(shlex.quote(str(c)) for c in cmd), flush=True)
    if subprocess.run([str(c) for c in cmd], cwd=cwd).returncode != 0:
        fail(f"{cmd[0]} {cmd[1]} failed (its output is above)")


def cmake_build(build, env=os.environ):
    """Configures and builds the target adhroll_python; returns the built module's path."""
    cmake = shutil.which("cmake")
    if cmake is None:
        fail("cmake is not on PATH: install the build dependencies first (scripts/install-deps.sh, as root)")
    run([cmake, "-S", ROOT, "-B", build / "cmake", "-DCMAKE_BUILD_TYPE=Release", "-DADHROLL_BUILD_TESTS=OFF",
         "-DADHROLL_BUILD_BENCH=OFF", "-DADHROLL_BUILD_GENERATOR=OFF", f"-DPython3_EXECUTABLE={sys.executable}",
         *cmake_args(env), "-DBUILD_SHARED_LIBS=OFF"])  # the module carries the library (and its table) itself
    run([cmake, "--build", build / "cmake", "--target", "adhroll_python", "--parallel", parallel_level(env)])
    return build / "cmake" / "python" / "adhroll" / module_file_name()


class CMakeBuildExt(build_ext):
    """Builds adhroll._core with CMake (or takes ADHROLL_PREBUILT's) instead of compiling sources itself."""

    def run(self):
        for ext in self.extensions:
            built = prebuilt_module() or cmake_build(build_dir())
            target = Path(self.get_ext_fullpath(ext.name))
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(built, target)
            print(f"adhroll: {built} -> {target}", flush=True)


if __name__ == "__main__":
    stage = build_dir()
    setup(
        version=project_version(),
        ext_modules=[Extension("adhroll._core", sources=[])],
        cmdclass={"build_ext": CMakeBuildExt},
        options={"build": {"build_base": str(stage / "setuptools")}, "egg_info": {"egg_base": str(stage)}},
    )
