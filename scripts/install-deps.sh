#!/usr/bin/env bash
# Installs the Debian packages terramech needs to build, test and benchmark, when missing.
# Run as root on Debian 12 or later.
set -euo pipefail
packages=(cmake ninja-build g++ clang clang-format python3 chromium libeigen3-dev libboost-math-dev libnlopt-dev libnlopt-cxx-dev
  libcli11-dev libyaml-cpp-dev catch2 libbenchmark-dev libgdal-dev libfftw3-dev libfmt-dev nlohmann-json3-dev help2man
  pybind11-dev python3-dev python3-numpy python3-pytest libjs-three
  python3-pandas python3-matplotlib python3-distributed jupyter-nbconvert python3-ipykernel python3-nbformat)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
