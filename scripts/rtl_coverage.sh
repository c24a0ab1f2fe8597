#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Verilator line and toggle coverage of atmd_core over the CI regression
# (1 236 800 periods), the random differential test and the register tests: a separate build in
# build/coverage/, the merged data and an annotated copy of the RTL there.
set -euo pipefail
cd "$(dirname "$0")/.."
b=build/coverage
cmake -S . -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=Release -DATMD_RTL_COVERAGE=ON >/dev/null
cmake --build "$b" -j"$(nproc)" --target atmd rtl_differential_test rtl_core_vectors_test
rm -rf "$b/dat" "$b/annotated" && mkdir -p "$b/dat"
ATMD_COVERAGE_DIR="$PWD/$b/dat" "$b/app/atmd" rtl regress --scenarios ci --out "$b/out" --no-progress
ATMD_COVERAGE_DIR="$PWD/$b/dat" "$b/testbench/rtl_differential_test" >/dev/null
ATMD_COVERAGE_DIR="$PWD/$b/dat" "$b/testbench/rtl_core_vectors_test" \
  --gtest_filter='RtlCore.Registers*:RtlCore.Status*:RtlCore.CommittedSets*' >/dev/null
verilator_coverage --write "$b/merged.dat" "$b"/dat/*.dat
verilator_coverage --annotate "$b/annotated" --annotate-min 1 "$b/merged.dat" | tail -3
echo "annotated RTL (lines never hit marked %000000): $b/annotated/"
