// SPDX-License-Identifier: Apache-2.0
// Accelerometer channel supervision, bit-exact to hls/sensor_monitor.hpp.
// State advances on strobe_i; the flags are this period's (combinational).
//   clip_o:  a code on a rail
//   stuck_o: a code unchanged for stuck_periods_i periods (16-bit saturating
//            counter per channel)
//   fault_o: clip or stuck, held hold_periods_i periods after the last faulty
//            one (16-bit down counter)
`default_nettype none

module atmd_sensor_monitor (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,  // synchronous: as after reset
  input  logic               strobe_i,
  input  logic signed [23:0] table_i,
  input  logic signed [23:0] absorber_i,
  input  logic        [15:0] stuck_periods_i,  // >= 16
  input  logic        [15:0] hold_periods_i,   // >= 1
  output logic               clip_o,
  output logic               stuck_o,
  output logic               fault_o
);

  localparam logic signed [23:0] RailHi = 24'sh7fffff;
  localparam logic signed [23:0] RailLo = -24'sh800000;

  // Per channel (0: table, 1: absorber), written out: no unpacked arrays in
  // combinational logic, which Icarus 11's @* handles poorly.
  logic signed [23:0] last_tab_q, last_abs_q;
  logic        [15:0] same_tab_q, same_abs_q, same_tab_d, same_abs_d;
  logic        [15:0] hold_q, hold_d;

  function automatic logic [15:0] next_same(input logic signed [23:0] code,
                                            input logic signed [23:0] last,
                                            input logic [15:0] same);
    // No `return`: Yosys 0.23 does not take it.
    if (code != last) next_same = '0;
    else if (same == 16'hffff) next_same = same;
    else next_same = same + 16'd1;
  endfunction

  always_comb begin
    clip_o = table_i == RailHi || table_i == RailLo || absorber_i == RailHi ||
             absorber_i == RailLo;
    same_tab_d = next_same(table_i, last_tab_q, same_tab_q);
    same_abs_d = next_same(absorber_i, last_abs_q, same_abs_q);
    stuck_o = same_tab_d >= stuck_periods_i || same_abs_d >= stuck_periods_i;
    if (clip_o || stuck_o) hold_d = hold_periods_i;
    else if (hold_q != '0) hold_d = hold_q - 16'd1;
    else hold_d = hold_q;
    fault_o = clip_o || stuck_o || hold_d != '0;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      last_tab_q <= '0;
      last_abs_q <= '0;
      same_tab_q <= '0;
      same_abs_q <= '0;
      hold_q <= '0;
    end else if (clear_i) begin
      last_tab_q <= '0;
      last_abs_q <= '0;
      same_tab_q <= '0;
      same_abs_q <= '0;
      hold_q <= '0;
    end else if (strobe_i) begin
      last_tab_q <= table_i;
      last_abs_q <= absorber_i;
      same_tab_q <= same_tab_d;
      same_abs_q <= same_abs_d;
      hold_q <= hold_d;
    end
  end

endmodule

`default_nettype wire
