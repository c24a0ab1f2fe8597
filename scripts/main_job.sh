#!/usr/bin/env bash
# The main job, end to end on a fresh Debian machine: install the packages,
# build, and run every scenario of the golden model (CSV, PNG and report.txt
# in out/, summary on stdout). Extra arguments go to `atmd demo` (e.g. --json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)"
exec ./build/release/app/atmd demo --out out "$@"
