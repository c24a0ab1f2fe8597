#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian package the project needs. Idempotent: packages already
# present are skipped by apt, and the package index is refreshed only when a
# package is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev            # linear algebra of the plants and identification
  libgtest-dev googletest  # unit tests (find_package(GTest))
  libbenchmark-dev         # throughput benchmarks (outside CI)
  nlohmann-json3-dev       # config files (JSON with comments) and --json output
  libcli11-dev             # command-line parsing of the atmd tool
  libsystemc-dev           # sc_fixed: oracle for the fixed-point type tests
  verilator iverilog       # RTL simulation (two independent simulators)
  yosys nextpnr-ice40 fpga-icestorm  # synthesis, iCE40 place and route
  python3                  # scripts/synth/ (wrapper generator, report)
  gnuplot-nox              # PNG plots of the scenarios
  clang libclang-rt-14-dev clang-format  # sanitizers, libFuzzer, formatting
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
