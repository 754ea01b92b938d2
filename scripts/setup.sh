#!/usr/bin/env bash
# Installs every build and test dependency of olsa from Debian 12 packages.
# Idempotent and non-interactive; when everything is present it only runs dpkg-query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libpcl-dev libflann-dev libeigen3-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libxml2-utils
  pybind11-dev python3-dev python3-numpy python3-pytest
  libopenmpi-dev openmpi-bin
)
# `setup.sh --bench`: also what the benchmark scripts need (GNU time for peak memory, jq, CGAL for
# the grid + edge-collapse peer of scripts/benchmark_peer.sh) and VTK with Xvfb for
# scripts/render_meshes.py.
# `setup.sh --fuzz`: clang and its libFuzzer / sanitizer runtimes for scripts/run_fuzzers.sh.
for flag in "$@"; do
  case "$flag" in
    --bench) packages+=(time jq libcgal-dev python3-vtk9 xvfb) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "olsa setup: unknown flag $flag (expected --bench or --fuzz)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "olsa setup: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
