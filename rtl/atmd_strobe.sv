// SPDX-License-Identifier: Apache-2.0
// The control-period strobe from the system clock: one clock-wide pulse
// every ClockHz / SampleHz clocks (800 at the cRIO's 40 MHz and 50 kHz), for
// a system without an ADC data-ready to strobe atmd_core with. The ratio
// must be an integer of at least 750 (the coefficient engine's own budget;
// with the period meter's loans of the shared multiplier, 809 in the worst
// case: atmd_core).
`default_nettype none

module atmd_strobe #(
  parameter int ClockHz  = 40_000_000,
  parameter int SampleHz = 50_000
) (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic enable_i,
  output logic strobe_o
);

  localparam int Period = ClockHz / SampleHz;
  localparam int LastI = Period - 1;
  localparam logic [15:0] Last = LastI[15:0];

  logic [15:0] count_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      count_q <= '0;
      strobe_o <= 1'b0;
    end else begin
      strobe_o <= enable_i && count_q == Last;
      if (!enable_i || count_q == Last) count_q <= '0;
      else count_q <= count_q + 16'd1;
    end
  end

endmodule

`default_nettype wire
