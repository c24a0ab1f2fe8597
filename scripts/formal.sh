#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Formal proofs of the AXI4-Lite port's properties with Yosys's SAT-based
# induction (read_verilog -formal defines FORMAL; the properties sit in the
# RTL under `ifdef FORMAL`). For the solver RAMs become flops (memory_map)
# and asynchronous resets synchronous (async2sync); the base case starts in
# reset.
#   bash scripts/formal.sh          both: the channel stage (seconds) and the
#                                   register block (about 30 s; CI runs this)
#   bash scripts/formal.sh skid     the channel stage only
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"

prove() {  # top, files...
  local top=$1
  shift
  local log
  log=$(mktemp)
  if yosys -p "read_verilog -sv -formal -Irtl/generated $*; prep -top $top; flatten; memory_map; \
      async2sync; opt_clean; sat -tempinduct -prove-asserts -set-assumes -set-init-zero \
      -seq 1 -set-at 1 rst_ni 0 -maxsteps 10 -verify $top" > "$log" 2>&1; then
    echo "formal: $top proven ($(grep -c 'Import proof for assert' "$log") assertion imports," \
         "$(grep -o 'induction length [0-9]*' "$log" | tail -1))"
    rm -f "$log"
  else
    echo "formal: $top NOT proven; log in $log" >&2
    tail -20 "$log" >&2
    return 1
  fi
}

prove atmd_axil_skid rtl/atmd_axil_skid.sv
if [ "$which" = all ]; then
  prove atmd_axil_regs rtl/generated/atmd_pkg.sv rtl/atmd_axil_skid.sv rtl/atmd_ram_1r1w.sv \
    rtl/atmd_axil_regs.sv
fi
