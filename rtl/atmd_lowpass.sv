// Second-order Butterworth low-pass, Direct Form 1, bit-exact to
// hls/lowpass.hpp (one channel; state advances on strobe_i).
//
//   x_i  Q1.23 --+
//   x1_q        -+-- sum = x + 2 x1 + x2   Q4.23 (27 b, exact)
//   x2_q        -+        * b0 (Q2.38)  -> Q6.61 (67 b)  << 21 -> .82
//   y1_q Q4.44 ------------ * a1 (Q2.38) -> Q6.82 (88 b)
//   y2_q Q4.44 ------------ * a2 (Q2.38) -> Q6.82 (88 b)
//   acc = b0 sum - a1 y1 - a2 y2          Q10.82 (92 b, exact)
//   y_o = sat48(floor((acc + 2^37) / 2^38))  Q4.44, round half up (AP_RND, AP_SAT)
`default_nettype none

module atmd_lowpass (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               strobe_i,  // one control period
  input  logic signed [23:0] x_i,       // Q1.23
  input  logic signed [39:0] b0_i,      // Q2.38
  input  logic signed [39:0] a1_i,      // Q2.38
  input  logic signed [39:0] a2_i,      // Q2.38
  output logic signed [47:0] y_o        // Q4.44: this period's output
);

  localparam logic signed [91:0] Max = (92'sd1 <<< 47) - 92'sd1;
  localparam logic signed [91:0] Min = -(92'sd1 <<< 47);

  logic signed [23:0] x1_q, x2_q;
  logic signed [47:0] y1_q, y2_q;

  logic signed [26:0] sum;
  logic signed [91:0] ff, fb1, fb2, acc;
  logic signed [91:0] rounded;

  // Operands sign-extended explicitly to the product width before each
  // multiply, so every product is the exact signed one.
  always_comb begin
    sum = {{3{x_i[23]}}, x_i} + {{2{x1_q[23]}}, x1_q, 1'b0} + {{3{x2_q[23]}}, x2_q};
    ff  = {{52{b0_i[39]}}, b0_i} * {{65{sum[26]}}, sum};
    fb1 = {{52{a1_i[39]}}, a1_i} * {{44{y1_q[47]}}, y1_q};
    fb2 = {{52{a2_i[39]}}, a2_i} * {{44{y2_q[47]}}, y2_q};
    acc = (ff <<< 21) - fb1 - fb2;
    rounded = (acc + (92'sd1 <<< 37)) >>> 38;
    if (rounded > Max) begin
      y_o = Max[47:0];
    end else if (rounded < Min) begin
      y_o = Min[47:0];
    end else begin
      y_o = rounded[47:0];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x1_q <= '0;
      x2_q <= '0;
      y1_q <= '0;
      y2_q <= '0;
    end else if (strobe_i) begin
      x2_q <= x1_q;
      x1_q <= x_i;
      y2_q <= y1_q;
      y1_q <= y_o;
    end
  end

endmodule

`default_nettype wire
