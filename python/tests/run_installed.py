#!/usr/bin/env python3
"""Installs adhroll into a fresh virtual environment as a user would, and runs the Python suite against it.

  run_installed.py --source DIR --work DIR [--prebuilt DIR]

In --work: `python3 -m venv --system-site-packages V`, then `V/bin/pip install --no-build-isolation .` of the
source tree (offline: --no-index), and `pip wheel` into wheels/; then V's python runs pytest on python/tests
from a directory outside both trees, so that `import adhroll` can only be the installed package
(test_packaging.py checks that it is). --prebuilt (build/<preset>/python/adhroll) installs that module
instead of building it again (setup.py's ADHROLL_PREBUILT). The suite's own environment (ADHROLL_CLI, ...)
is passed through; PYTHONPATH is not.
"""
import argparse
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path


def run(cmd, **kw):
    print("run_installed:", " ".join(str(c) for c in cmd), flush=True)
    r = subprocess.run([str(c) for c in cmd], **kw)
    if r.returncode != 0:
        sys.exit(f"run_installed: {cmd[0]} exited {r.returncode}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", required=True, type=Path)
    ap.add_argument("--work", required=True, type=Path)
    ap.add_argument("--prebuilt", type=Path)
    ns = ap.parse_args()
    work = ns.work.resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["ADHROLL_BUILD_DIR"] = str(work / "stage")  # nothing written into the source tree
    env["PIP_NO_CACHE_DIR"] = "1"
    if ns.prebuilt:
        env["ADHROLL_PREBUILT"] = str(ns.prebuilt.resolve())
    venv = work / "V"
    run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv], env=env)
    pip = [venv / "bin" / "pip", "--disable-pip-version-check", "-q"]
    run(pip + ["install", "--no-build-isolation", "--no-index", ns.source.resolve()], env=env)
    run(pip + ["wheel", "--no-build-isolation", "--no-index", "--no-deps", "-w", work / "wheels",
               ns.source.resolve()], env=env)
    wheel = next((work / "wheels").glob("adhroll-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    for want in ("adhroll/__init__.py", "adhroll/si.py", "adhroll/__init__.pyi", "adhroll/si.pyi", "adhroll/py.typed"):
        if want not in names:
            sys.exit(f"run_installed: {wheel.name} lacks {want}")
    if not any(n.startswith("adhroll/_core") and n.endswith(".so") for n in names):
        sys.exit(f"run_installed: {wheel.name} lacks the module adhroll/_core*.so")
    site = subprocess.run([venv / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    env["ADHROLL_EXPECT_INSTALLED_IN"] = site
    outside = work / "elsewhere"
    outside.mkdir()
    run([venv / "bin" / "python", "-m", "pytest", "-q", "-p", "no:cacheprovider", ns.source.resolve() / "python" / "tests"],
        env=env, cwd=outside)


if __name__ == "__main__":
    main()
