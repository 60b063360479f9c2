#!/usr/bin/env bash
# Installs the Debian 12 packages magrains needs to build, run and test, when missing.
# (Installing slurm-wlm and munge starts no daemon in a container whose policy-rc.d forbids
# it; elsewhere it may start the system's own slurmd and munged, which the tests never use.)
# Idempotent. As root it runs apt-get; otherwise it prints the apt line and exits 1.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbox2d-dev libeigen3-dev libosmesa6-dev libgl-dev libpng-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libgtest-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libfreetype-dev fonts-dejavu-core gnuplot-nox
  libcairo2-dev
)
# Only for the tests: a private single-node Slurm (tests/slurm/), the independent readers of
# the output files (tests/formats/), the rasterisers of the PDF and SVG test (poppler-utils,
# librsvg2-bin), clang for the fuzzers and the sanitizer runtime, and the Python module with
# what its tests and example use (pybind11 and Python's headers to build it; numpy, pytest,
# networkx, pandas, matplotlib: tests/python/, docs/examples/). MAGRAINS_NO_TEST_DEPS=1 (what
# `scripts/bootstrap demo` sets, which builds only the executable) leaves them out.
test_packages=(slurm-wlm munge python3-ase python3-jsonschema poppler-utils librsvg2-bin clang libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-networkx python3-pandas python3-matplotlib)
if [ "${MAGRAINS_NO_TEST_DEPS:-0}" != 1 ]; then packages+=("${test_packages[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

line="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages; run as root:" >&2
  echo "  apt-get update && $line" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
