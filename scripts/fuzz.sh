#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer targets (fuzz/: clang, ASan + UBSan, CMake preset "fuzz")
# and runs each for N seconds from its seeds in fuzz/corpus/<target>/:
#   bash scripts/fuzz.sh         # 20 s each, as CI runs it
#   bash scripts/fuzz.sh 600     # a long run
# The grown corpus stays in build/fuzz/corpus/ (the committed seeds are never
# written). A crash, sanitizer report or failed invariant stops the script
# non-zero with the input saved as build/fuzz/artifacts/<target>/crash-...;
# replay it with build/fuzz/fuzz/fuzz_<target> FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
targets=(csv config vectors hls_core)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

export UBSAN_OPTIONS=print_stacktrace=1
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t artifacts=build/fuzz/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $t for ${seconds} s"
  # -timeout: one input taking this long is a hang, reported like a crash.
  "build/fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" "fuzz/corpus/$t" 2>"build/fuzz/$t.log" || {
    tail -n 60 "build/fuzz/$t.log"
    echo "fuzz: $t FAILED (input saved in $artifacts/, log build/fuzz/$t.log)" >&2
    exit 1
  }
  grep -E "stat::number_of_executed_units|stat::new_units_added" "build/fuzz/$t.log" |
    sed "s/^/  /"
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no crash"
