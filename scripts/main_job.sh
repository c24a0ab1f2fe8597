#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The main job, end to end on a fresh Debian machine: install the packages,
# build atmd, generate vector sets from the golden model, then `atmd demo`: every
# scenario of the golden model, the HLS core against the float one, the
# Verilator regression of the RTL against the HLS model, the RTL in the loop
# (attenuation table 45-55 Hz and the Fig. 20 sweep) and the synthesis
# figures; CSV, PNG, report.txt and report.md in out/, the summary on stdout (--json for
# a machine-readable one). Extra arguments go to `atmd demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
# Only atmd (with the Verilated core): the demo runs nothing else it builds;
# the tests are scripts/test_all.sh's.
cmake --build --preset release -j"$(nproc)" --target atmd
./build/release/app/atmd vectors generate smoke smoke-events fig20-relative frequency-steps \
  --periods 100000 --out out/vectors --no-progress >&2
exec ./build/release/app/atmd demo --out out "$@"
