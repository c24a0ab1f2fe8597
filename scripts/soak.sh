#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The soak: at least 100 million control periods of the RTL against the HLS
# model with the stimulus changing every 3 s (not part of CI; 9 to 30 min on
# two cores). Arguments: [periods] [threads].
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target atmd-soak
exec ./build/release/testbench/atmd-soak "${1:-100000000}" "${2:-2}"
