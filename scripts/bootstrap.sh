#!/usr/bin/env bash
# Installs cdpm's Debian 12 dependencies and configures and builds the project.
# Usage: scripts/bootstrap.sh [build-dir] [extra cmake args...]
# CDPM_BUILD_TARGETS (space-separated) builds only those targets; the default
# is everything: the program, the tests and the benchmarks.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$repo_root/build}"
shift || true

packages=(
  build-essential cmake ninja-build pkg-config
  llvm-14-dev clang-14 libclang-rt-14-dev zlib1g-dev libzstd-dev libtinfo-dev libxml2-dev libffi-dev libedit-dev
  libsundials-dev libsuitesparse-dev
  libboost-dev libeigen3-dev tao-pegtl-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  gnuplot-nox python3 python3-numpy python3-scipy
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "bootstrap: missing packages: ${missing[*]}; run as root or install them with apt-get" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
targets=()
for target in ${CDPM_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build_dir" -j "${CDPM_JOBS:-2}" "${targets[@]}"
