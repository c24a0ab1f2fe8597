// Integration followed by the high-pass, as one leaky integrator, bit-exact
// to hls/integrator.hpp (state advances on strobe_i):
//
//   y_q Q10.46 (56 b) * p (Q1.47, 48 b)  -> Q11.93 (104 b)
//   x   Q(IN_W-IN_F).IN_F * g (Q1.47)    -> aligned to 93 fraction bits
//   y_o = sat56(floor((p y + g x + 2^46) / 2^47))   Q10.46 (AP_RND, AP_SAT)
// IN_W/IN_F: 48/44 for the first stage (a_f in), 56/46 for the second (v' in).
`default_nettype none

module atmd_integrator #(
  parameter int IN_W = 48,
  parameter int IN_F = 44
) (
  input  logic                   clk_i,
  input  logic                   rst_ni,
  input  logic                   strobe_i,
  input  logic signed [IN_W-1:0] x_i,     // Q(IN_W-IN_F).IN_F
  input  logic signed [47:0]     pole_i,  // Q1.47
  input  logic signed [47:0]     gain_i,  // Q1.47
  output logic signed [55:0]     y_o      // Q10.46: this period's output
);

  localparam int AccW = 108;
  localparam int Align = 46 - IN_F;  // g x has 47 + IN_F fraction bits, p y has 93

  localparam logic signed [AccW-1:0] Max = (AccW'(1) <<< 55) - AccW'(1);
  localparam logic signed [AccW-1:0] Min = -(AccW'(1) <<< 55);

  logic signed [55:0]      y_q;
  logic signed [AccW-1:0]  fb, ff, acc, rounded;

  // Operands sign-extended explicitly to the product width (exact products).
  always_comb begin
    fb  = {{(AccW - 48){pole_i[47]}}, pole_i} * {{(AccW - 56){y_q[55]}}, y_q};
    ff  = {{(AccW - 48){gain_i[47]}}, gain_i} * {{(AccW - IN_W){x_i[IN_W-1]}}, x_i};
    acc = fb + (ff <<< Align);
    rounded = (acc + (AccW'(1) <<< 46)) >>> 47;
    if (rounded > Max) begin
      y_o = Max[55:0];
    end else if (rounded < Min) begin
      y_o = Min[55:0];
    end else begin
      y_o = rounded[55:0];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      y_q <= '0;
    end else if (strobe_i) begin
      y_q <= y_o;
    end
  end

endmodule

`default_nettype wire
