"""The pip package: the installed package is the one imported (when the suite runs installed), its metadata,
and setup.py's refusals of a bad build environment, each naming the variable or file and what it needs.
run_installed.py (ctest python_pip_install) installs the package into a fresh virtual environment and runs
this whole suite there."""
import importlib.metadata
import importlib.util
import os
import pathlib
import subprocess
import sys
import sysconfig

import pytest
from setuptools.errors import SetupError

import adhroll

SOURCE = pathlib.Path(__file__).resolve().parents[2]
INSTALLED_IN = os.environ.get("ADHROLL_EXPECT_INSTALLED_IN")


def load_setup():
    spec = importlib.util.spec_from_file_location("adhroll_setup", SOURCE / "setup.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # setup() itself runs only as __main__
    return module


setup_py = load_setup()


# --- the installed package -------------------------------------------------------------------------------

@pytest.mark.skipif(not INSTALLED_IN, reason="the suite runs on the build tree (run_installed.py sets this)")
def test_the_suite_runs_on_the_pip_installed_package():
    assert pathlib.Path(adhroll.__file__).resolve().is_relative_to(pathlib.Path(INSTALLED_IN).resolve())
    assert pathlib.Path(adhroll._core.__file__).name == "_core" + sysconfig.get_config_var("EXT_SUFFIX")


@pytest.mark.skipif(not INSTALLED_IN, reason="the suite runs on the build tree (run_installed.py sets this)")
def test_the_installed_metadata_names_the_package_its_version_and_numpy():
    meta = importlib.metadata.metadata("adhroll")
    assert meta["Name"] == "adhroll" and meta["Version"] == adhroll.__version__
    assert importlib.metadata.requires("adhroll") == ["numpy"]
    files = {str(f) for f in importlib.metadata.files("adhroll")}
    assert {"adhroll/__init__.pyi", "adhroll/si.pyi", "adhroll/py.typed", "adhroll/si.py"} <= files


@pytest.mark.skipif(not INSTALLED_IN, reason="needs the virtual environment's pip (run_installed.py)")
def test_pip_stops_on_a_bad_build_variable_with_its_name(tmp_path):
    env = dict(os.environ, ADHROLL_PREBUILT=str(tmp_path / "nowhere"), ADHROLL_BUILD_DIR=str(tmp_path / "stage"))
    r = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-index", str(SOURCE)],
                       capture_output=True, text=True, env=env)
    assert r.returncode != 0
    assert f"ADHROLL_PREBUILT = '{tmp_path / 'nowhere'}' has no _core" in r.stdout + r.stderr


# --- setup.py's checks -----------------------------------------------------------------------------------

def test_the_package_version_is_the_cmake_projects():
    assert setup_py.project_version() == adhroll.__version__


def test_a_cmakelists_without_a_version_is_refused_by_name(tmp_path):
    f = tmp_path / "CMakeLists.txt"
    f.write_text("project(adhroll LANGUAGES CXX)\n")
    with pytest.raises(SetupError, match=rf"{f} has no 'project\(adhroll VERSION x.y.z ...\)'"):
        setup_py.project_version(f)


def test_cmake_arguments_split_as_a_shell_would_and_non_options_are_refused():
    assert setup_py.cmake_args({"ADHROLL_CMAKE_ARGS": "-DA=1 '-DB=x y'"}) == ["-DA=1", "-DB=x y"]
    assert setup_py.cmake_args({}) == []
    with pytest.raises(SetupError, match=r"ADHROLL_CMAKE_ARGS = \"-DA='1\" cannot be split into arguments"):
        setup_py.cmake_args({"ADHROLL_CMAKE_ARGS": "-DA='1"})
    with pytest.raises(SetupError, match=r"ADHROLL_CMAKE_ARGS: 'Release' is not a CMake option"):
        setup_py.cmake_args({"ADHROLL_CMAKE_ARGS": "-DCMAKE_BUILD_TYPE= Release"})


@pytest.mark.parametrize("bad", ["0", "-2", "two", "1.5"])
def test_a_bad_parallel_level_is_refused_by_name(bad):
    with pytest.raises(SetupError, match=rf"CMAKE_BUILD_PARALLEL_LEVEL = '{bad}' is invalid: it must be a whole"):
        setup_py.parallel_level({"CMAKE_BUILD_PARALLEL_LEVEL": bad})
    assert setup_py.parallel_level({"CMAKE_BUILD_PARALLEL_LEVEL": "3"}) == 3


def test_an_empty_build_dir_is_refused_and_the_default_is_inside_build(tmp_path):
    with pytest.raises(SetupError, match="ADHROLL_BUILD_DIR is set but empty"):
        setup_py.build_dir({"ADHROLL_BUILD_DIR": " "})
    assert setup_py.build_dir({}) == SOURCE / "build" / "python-package"
    assert setup_py.build_dir({"ADHROLL_BUILD_DIR": str(tmp_path)}) == tmp_path.resolve()


def test_a_prebuilt_directory_must_hold_this_interpreters_module(tmp_path):
    want = "_core" + sysconfig.get_config_var("EXT_SUFFIX")
    with pytest.raises(SetupError, match=rf"ADHROLL_PREBUILT = '{tmp_path / 'none'}' has no {want}"):
        setup_py.prebuilt_module({"ADHROLL_PREBUILT": str(tmp_path / "none")})
    (tmp_path / "_core.cpython-39-x86_64-linux-gnu.so").write_bytes(b"")
    with pytest.raises(SetupError, match=r"it has _core.cpython-39-x86_64-linux-gnu.so, built for another interpreter"):
        setup_py.prebuilt_module({"ADHROLL_PREBUILT": str(tmp_path)})
    (tmp_path / want).write_bytes(b"")
    assert setup_py.prebuilt_module({"ADHROLL_PREBUILT": str(tmp_path)}) == tmp_path / want
    assert setup_py.prebuilt_module({}) is None


def test_a_missing_cmake_is_named_with_the_script_that_installs_it(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(SetupError, match=r"cmake is not on PATH: install the build dependencies first "
                                         r"\(scripts/install-deps.sh"):
        setup_py.cmake_build(tmp_path)
