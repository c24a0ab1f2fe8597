// A wide unsigned product, one 16-bit limb of B per clock: the slow path's
// multiplier (period meter, reciprocal). A W x 16 partial product per clock
// and a (W + 16)-bit add that retires 16 low bits, so no carry chain is
// longer than W + 16 bits and the multiplier is W x 16, not W x W.
//
//   start_i: a_i, b_i taken                          (clock 0)
//   pp_q = a_q * b_q[15:0], b_q >>= 16               (clocks 1 .. L)
//   {hi_q, lo} = hi_q + pp_q, 16 bits of lo retired  (clocks 2 .. L + 1)
//   done_o, p_o = a_i * b_i (exact, 2W bits)         (clock L + 2; held)
// L = W / 16. A start while busy restarts; clear_i stops a product.
`default_nettype none

module atmd_wide_mul #(
  parameter int W = 64  // a multiple of 16
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             clear_i,
  input  logic             start_i,
  input  logic [W-1:0]     a_i,
  input  logic [W-1:0]     b_i,
  output logic             busy_o,
  output logic             done_o,
  output logic [2*W-1:0]   p_o
);

  localparam int Limbs = W / 16;
  localparam int CountW = $clog2(Limbs + 2);
  localparam int LastIssueI = Limbs - 1;
  localparam logic [CountW-1:0] LastIssue = LastIssueI[CountW-1:0];

  logic [W-1:0]      a_q, b_q;
  logic [W+15:0]     pp_q;
  logic [W-1:0]      hi_q, lo_q;
  logic [CountW-1:0] issue_q;
  logic              issuing_q, pp_valid_q, last_pp_q, done_q;
  logic [W+15:0]     sum;

  assign sum = {16'd0, hi_q} + pp_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      issuing_q <= 1'b0;
      pp_valid_q <= 1'b0;
      last_pp_q <= 1'b0;
      done_q <= 1'b0;
      issue_q <= '0;
    end else if (clear_i) begin
      issuing_q <= 1'b0;
      pp_valid_q <= 1'b0;
      last_pp_q <= 1'b0;
      done_q <= 1'b0;
    end else if (start_i) begin
      issuing_q <= 1'b1;
      pp_valid_q <= 1'b0;
      last_pp_q <= 1'b0;
      done_q <= 1'b0;
      issue_q <= '0;
    end else begin
      pp_valid_q <= issuing_q;
      last_pp_q <= issuing_q && issue_q == LastIssue;
      done_q <= pp_valid_q && last_pp_q;
      if (issuing_q) begin
        issue_q <= issue_q + 1'b1;
        if (issue_q == LastIssue) issuing_q <= 1'b0;
      end
    end
  end

  // Datapath registers: no reset (the control above says when they count).
  always_ff @(posedge clk_i) begin
    if (start_i) begin
      a_q <= a_i;
      b_q <= b_i;
      hi_q <= '0;
    end else begin
      if (issuing_q) begin
        pp_q <= a_q * b_q[15:0];  // W x 16, zero-extended by the context
        b_q <= b_q >> 16;
      end
      if (pp_valid_q) begin
        hi_q <= sum[W+15:16];
        lo_q <= {sum[15:0], lo_q[W-1:16]};
      end
    end
  end

  assign busy_o = issuing_q || pp_valid_q;
  assign done_o = done_q;
  assign p_o = {hi_q, lo_q};

endmodule

`default_nettype wire
