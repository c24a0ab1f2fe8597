#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every test, on a fresh Debian machine: install the packages, build, run ctest;
# then the unit tests again under ASan + UBSan, and each libFuzzer target briefly.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

stage_start=$SECONDS
stage() {  # prints how long the previous stage took
  echo "test_all: $1 done in $(((SECONDS - stage_start) / 60)) min $(((SECONDS - stage_start) % 60)) s"
  stage_start=$SECONDS
}

cmake --preset release
cmake --build --preset release -j"$(nproc)"
ctest --preset release -j"$(nproc)"
stage "release build and tests"

# Sanitizers (UBSan fatal): the golden model, HLS model and tools built once more,
# without the Verilator benches, atmd's Verilated core (ATMD_WITH_RTL=OFF) and
# fixed_point_test (over 10 min to compile instrumented; the HLS tests and the fuzzers
# exercise the fixed-point type), and run without the long acceptance runs (the
# "asan-unit" presets in CMakePresets.json say why).
cmake --preset asan-unit
cmake --build --preset asan-unit -j"$(nproc)"
ctest --preset asan-unit -j"$(nproc)"
stage "sanitizer build and tests"

bash scripts/fuzz.sh 20
stage "fuzzing"
