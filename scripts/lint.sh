#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Lint the RTL as CI's reviewers do: verilator -Wall over every rtl/*.sv with
# the generated package and includes (rtl/generated/) and the waivers (rtl/lint_waivers.vlt,
# a reason each), top atmd_core plus the optional atmd_strobe and the self-tuner. Without
# ATMD_ASSERT_ON: the assertions (rtl/atmd_assert.svh) are the benches' part.
set -euo pipefail
cd "$(dirname "$0")/.."
# Both values of each build parameter (TracePorts, StrobeSync).
for params in "" "-GTracePorts=1'b0 -GStrobeSync=1'b1"; do
  # shellcheck disable=SC2086
  verilator --lint-only -Wall -Irtl -Irtl/generated rtl/lint_waivers.vlt rtl/generated/atmd_pkg.sv \
    $(ls rtl/*.sv | grep -v atmd_strobe.sv) --top-module atmd_core $params
done
verilator --lint-only -Wall rtl/atmd_strobe.sv
# The self-tuner (not in the core yet): its own top.
verilator --lint-only -Wall -Irtl -Irtl/generated rtl/lint_waivers.vlt rtl/atmd_wide_mul.sv \
  rtl/atmd_reciprocal.sv rtl/atmd_wide_unit.sv rtl/atmd_ram_1r1w.sv rtl/atmd_tuner_sine.sv \
  rtl/atmd_tuner_sqrt.sv rtl/atmd_tuner.sv --top-module atmd_tuner
echo "lint: rtl/ clean"
