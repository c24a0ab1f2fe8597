// SPDX-License-Identifier: Apache-2.0
// Control window with hysteresis, bit-exact to hls/control_window.hpp. The
// decision for this period is on_o; it is kept on strobe_i.
//   off -> on  when lo - edge_tol <= fe <= hi + edge_tol
//   on  -> off when fe < lo - hysteresis or fe > hi + hysteresis
//   off whenever the estimate is invalid or no stable gains exist
//   admit_o: admit_fe_i inside [lo - hysteresis, hi + hysteresis], whether a
//   new coefficient set may replace the one in force while the output is on
//   (hls: window_admits)
// Frequencies Q8.32 Hz (40 b); the bounds are formed exactly in 41 bits,
// a clock after lo_i .. hysteresis_i (hold them a clock before strobe_i).
`default_nettype none

module atmd_control_window (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               strobe_i,
  input  logic               clear_i,     // synchronous: off (a restart)
  input  logic signed [39:0] fe_i,
  input  logic               valid_i,
  input  logic               feasible_i,  // stable gains and master enable
  input  logic signed [39:0] lo_i,
  input  logic signed [39:0] hi_i,
  input  logic signed [39:0] edge_tol_i,
  input  logic signed [39:0] hysteresis_i,
  input  logic signed [39:0] admit_fe_i,
  output logic               on_o,
  output logic               on_q_o,
  output logic               admit_o
);

  logic on_q;
  logic signed [40:0] fe, admit_fe, lo_in, hi_in, lo_out, hi_out;

  // The bounds from the configuration, registered every clock (the
  // configuration is stable for many clocks before a decision: it changes
  // at a period's update or a restart), so a decision is one compare.
  // admit_o apart from on_o's block: the core's swap depends on admit_o and
  // on_o on the swapped set, so one block would be a false loop.
  assign fe = {fe_i[39], fe_i};
  assign admit_fe = {admit_fe_i[39], admit_fe_i};
  always_ff @(posedge clk_i) begin
    lo_in <= {lo_i[39], lo_i} - {edge_tol_i[39], edge_tol_i};
    hi_in <= {hi_i[39], hi_i} + {edge_tol_i[39], edge_tol_i};
    lo_out <= {lo_i[39], lo_i} - {hysteresis_i[39], hysteresis_i};
    hi_out <= {hi_i[39], hi_i} + {hysteresis_i[39], hysteresis_i};
  end
  assign admit_o = admit_fe >= lo_out && admit_fe <= hi_out;

  always_comb begin
    if (!valid_i || !feasible_i) begin
      on_o = 1'b0;
    end else if (on_q) begin
      on_o = fe >= lo_out && fe <= hi_out;
    end else begin
      on_o = fe >= lo_in && fe <= hi_in;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      on_q <= 1'b0;
    end else if (clear_i) begin
      on_q <= 1'b0;
    end else if (strobe_i) begin
      on_q <= on_o;
    end
  end

  assign on_q_o = on_q;

endmodule

`default_nettype wire
