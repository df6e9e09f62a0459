#!/usr/bin/env bash
# Installs every Debian 12 package adhroll needs (build, tests, benchmarks, plots, fuzzing, and the pip install:
# python3-venv, python3-pip, python3-setuptools, python3-wheel).
# Run as root. Does nothing when everything is already installed.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libboost-dev libhdf5-dev hdf5-tools libgsl-dev libxxhash-dev
  libcli11-dev nlohmann-json3-dev
  libbenchmark-dev catch2
  gnuplot-nox
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
  python3-venv python3-pip python3-setuptools python3-wheel
  lammps liblammps-dev libfmt-dev openmpi-bin libcli11-dev python3-lammps
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run as root" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
