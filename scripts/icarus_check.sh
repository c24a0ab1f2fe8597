#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Compiles every rtl/*.sv with Icarus Verilog (Debian's iverilog 11, -g2012)
# in one elaboration: every module is instantiated or a root, so each is
# elaborated at least once. Exit 1 on any error. Not a simulation.
#
# What Icarus 11 rejects, found on this RTL and on probes (write around it):
#   - `parameter int unsigned` / `localparam int unsigned`: syntax error.
#     Use `int` (the values here are small and non-negative: check that no
#     expression mixes the parameter with unsigned data) or `bit [31:0]`
#     (the exact equivalent of int unsigned). Function arguments and
#     variables of type int unsigned are accepted.
#   - unpacked-array parameters (`localparam int P [2] = '{1, 2}`) and
#     assignment patterns such as '{default: '0}: syntax error.
#   - `inside`, `case ... inside`, streaming concatenation {<<{x}},
#     `signed'(x)` casts (use $signed), `priority if`, `always_ff @(... iff e)`,
#     concurrent assertions (assert property), interfaces as ports,
#     enum .name(): rejected.
# Accepted with a "sorry" note, behaviour unchanged: constant bit/part selects
# inside always_comb (the process is sensitive to the whole vector; these
# notes are counted, not shown), and unique/unique0 case (qualifier ignored).
# Accepted: packages, typedef enum/struct packed, N'(x) and P'(x) size casts,
# $clog2/$bits, for (int i ...) in always_comb, .name and .* ports, functions
# read by always_comb (their reads are in its sensitivity).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v iverilog >/dev/null || { echo "icarus_check: iverilog missing (bash scripts/setup.sh)" >&2; exit 2; }
mkdir -p build/icarus
incs=()
for d in rtl rtl/generated; do [ -d "$d" ] && incs+=(-I "$d"); done
log=build/icarus/compile.log
rc=0
iverilog -g2012 -Wall "${incs[@]}"  -o build/icarus/rtl.vvp rtl/generated/atmd_pkg.sv rtl/*.sv > "$log" 2>&1 || rc=$?
notes=$(grep -c "sorry: constant selects in always_\* processes" "$log" || true)
grep -v "sorry: constant selects in always_\* processes" "$log" || true
if [ "$rc" -ne 0 ]; then
  echo "icarus_check: iverilog -g2012 FAILED on rtl/*.sv (exit $rc; full log $log)"
  exit 1
fi
echo "icarus_check: $(ls rtl/*.sv | wc -l) files compile under $(iverilog -V 2>&1 | head -1 | cut -d' ' -f1-4)" \
  "($notes constant-select sensitivity notes)"
