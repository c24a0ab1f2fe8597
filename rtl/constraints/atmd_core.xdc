# SPDX-License-Identifier: Apache-2.0
# Timing constraints of atmd_core for Vivado (out of context or in a design).
# The core has one clock, clk_i; 40 MHz is the reference (a 50 kHz strobe is
# every 800 clocks). Instantiated under another name, replace the port with
# the pin or net that drives clk_i.
create_clock -name atmd_clk -period 25.000 [get_ports clk_i]

# The core's inputs: strobe_i and the ADC codes are sampled in the clock
# domain of clk_i (the codes stable from the strobe until sampled, see the
# doc/integration.md); the AXI4-Lite port is synchronous to clk_i.
# As an out-of-context block, its inputs and outputs get half a period.
set_input_delay -clock atmd_clk 12.500 [get_ports -filter {DIRECTION == IN && NAME != clk_i}]
set_output_delay -clock atmd_clk 12.500 [get_ports -filter {DIRECTION == OUT}]

# No timing exceptions: every register-to-register path of the core is one
# clock (the period meter's and the coefficient engine's divisions run over
# clocks on sequential multipliers, the fast path on atmd_mac).
