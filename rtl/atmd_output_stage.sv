// Output stage, bit-exact to hls/output_stage.hpp: limit, bumpless window
// ramp, 16-bit DAC code. The ramp advances on strobe_i; outputs show the
// period being computed (the ramp after this period's step, as in the model).
//
//   ramp (UQ1.31) += step toward 1 (on) / -= step toward 0 (off), clamped
//   c = clamp(force, -limit, +limit)                      Q8.40, limited_o
//   command_o = sat48(round_half_up(c * ramp, 40 bits))   Q8.40 x UQ1.31 -> Q8.40
//   dac_o = sat16(round_half_up(command, 15 bits))        Q1.15 = the code
//   dac_saturated_o: the command beyond +-1 FS (+1 FS itself is 32767: the
//   code range's one-LSB asymmetry is not a saturation, at the limit or not)
`default_nettype none

module atmd_output_stage (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               strobe_i,
  input  logic signed [47:0] force_i,      // Q8.40
  input  logic               on_i,         // control window
  input  logic signed [47:0] limit_i,      // Q8.40, > 0
  input  logic        [31:0] ramp_step_i,  // UQ1.31
  output logic signed [47:0] command_o,    // Q8.40
  output logic        [31:0] ramp_o,       // UQ1.31
  output logic signed [15:0] dac_o,
  output logic               limited_o,
  output logic               dac_saturated_o
);

  localparam logic [32:0] One = 33'd1 <<< 31;

  logic [31:0] ramp_q;
  logic [32:0] up;
  logic signed [47:0] c;
  logic signed [80:0] prod, cmd_r;
  logic signed [48:0] command_w, code_r;

  always_comb begin
    up = {1'b0, ramp_q} + {1'b0, ramp_step_i};
    if (on_i) begin
      ramp_o = (up >= One) ? One[31:0] : up[31:0];
    end else begin
      ramp_o = (ramp_q <= ramp_step_i) ? 32'd0 : ramp_q - ramp_step_i;
    end
    limited_o = 1'b0;
    c = force_i;
    if (force_i > limit_i) begin
      c = limit_i;
      limited_o = 1'b1;
    end else if (force_i < -limit_i) begin
      c = -limit_i;
      limited_o = 1'b1;
    end
    prod = {{33{c[47]}}, c} * {49'd0, ramp_o};  // exact: 71 fraction bits
    cmd_r = (prod + (81'sd1 <<< 30)) >>> 31;
    if (cmd_r > ((81'sd1 <<< 47) - 81'sd1)) begin
      command_o = 48'sh7fff_ffff_ffff;
    end else if (cmd_r < -(81'sd1 <<< 47)) begin
      command_o = -48'sh7fff_ffff_ffff - 48'sd1;
    end else begin
      command_o = cmd_r[47:0];
    end
    command_w = {command_o[47], command_o};  // a signed variable: >>> is arithmetic
    code_r = (command_w + (49'sd1 <<< 24)) >>> 25;  // Q8.40 -> Q.15
    if (code_r > 49'sd32767) begin
      dac_o = 16'sd32767;
    end else if (code_r < -49'sd32768) begin
      dac_o = -16'sd32768;
    end else begin
      dac_o = code_r[15:0];
    end
    dac_saturated_o = code_r > 49'sd32768 || code_r < -49'sd32768;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ramp_q <= '0;
    end else if (strobe_i) begin
      ramp_q <= ramp_o;
    end
  end

endmodule

`default_nettype wire
