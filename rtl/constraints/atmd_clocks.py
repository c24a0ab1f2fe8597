# SPDX-License-Identifier: Apache-2.0
# nextpnr-ice40 --pre-pack: the core clock, 40 MHz (25 ns).
ctx.addClock("clk_i", 40)
