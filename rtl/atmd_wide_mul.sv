// SPDX-License-Identifier: Apache-2.0
// A wide product, one 16-bit limb of B per clock: the slow path's
// multiplier (period meter, reciprocal, coefficient engine). A W x 16
// partial product per clock and a (W + 16)-bit add that retires 16 low
// bits, so no carry chain is longer than W + 16 bits and the multiplier is
// W x 16, not W x W.
//
//   start_i: a_i, b_i, bias_i taken; hi_q = bias     (clock 0)
//   pp_q = a_q * b_q[15:0], b_q >>= 16               (clocks 1 .. L)
//   {hi_q, lo} = hi_q + pp_q, 16 bits of lo retired  (clocks 2 .. L + 1)
//   done_o, p_o = a_i * b_i + bias_i                 (clock L + 2; held)
//     (exact, 2W bits)
// L = W / 16. Signed = 0: unsigned operands. Signed = 1: two's complement
// operands and result; B's low limbs are unsigned and its top limb signed,
// so every partial product is a W x 17 signed one and the sum needs no sign
// correction. The bias is how a caller rounds for free: 2^(d-1) makes
// p_o >>> d the product rounded half up at bit d (0 <= bias < 2^(W-2)).
// A start while busy restarts; clear_i stops a product.
`default_nettype none
`include "atmd_assert.svh"

module atmd_wide_mul #(
  parameter int W = 64,       // a multiple of 16
  parameter bit Signed = 1'b0
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             clear_i,
  input  logic             start_i,
  input  logic [W-1:0]     a_i,
  input  logic [W-1:0]     b_i,
  input  logic [W-1:0]     bias_i,   // added to the product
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

  // Signed: hi_q is the running sum's signed high part (|a b + bias| / 2^16k
  // < 2^(W-1) after every limb), sign-extended into the add.
  logic [15:0] hi_ext;
  assign hi_ext = (Signed && hi_q[W-1]) ? 16'hffff : 16'h0000;
  assign sum = {hi_ext, hi_q} + pp_q;

  // The partial product of this clock's limb: W x 16 unsigned, or (signed)
  // the W-bit A times the 17-bit limb, whose sign bit is B's own only in the
  // top limb. Either way W + 16 bits hold it exactly.
  logic [W+15:0] partial;
  if (Signed) begin : g_signed
    logic signed [16:0]   limb;
    logic signed [W+16:0] pp_s;
    assign limb = $signed({issue_q == LastIssue ? b_q[15] : 1'b0, b_q[15:0]});
    assign pp_s = $signed(a_q) * limb;
    assign partial = pp_s[W+15:0];
    /* verilator lint_off UNUSEDSIGNAL */
    logic unused_pp_top;
    assign unused_pp_top = pp_s[W+16];  // a copy of bit W + 15: |pp| < 2^(W+15)
    /* verilator lint_on UNUSEDSIGNAL */
  end else begin : g_unsigned
    assign partial = a_q * b_q[15:0];  // W x 16, zero-extended by the context
  end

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
      hi_q <= bias_i;
    end else begin
      if (issuing_q) begin
        pp_q <= partial;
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

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // (A start while busy is allowed here: it restarts. Its users' assertions
  // check they never do it.)
  // done_o is one clock: a product completes once.
  `ATMD_ASSERT(MulDoneOneClock, done_o |=> !done_o, clk_i, rst_ni)
  // Exactly Limbs partial products per product: the issue count stays within them.
  `ATMD_ASSERT(MulIssueInRange, issuing_q |-> issue_q <= LastIssue, clk_i, rst_ni)
  // done_o comes only from the last limb's accumulate.
  `ATMD_ASSERT(MulDoneAfterLastLimb, done_o |-> $past(pp_valid_q && last_pp_q), clk_i, rst_ni)

endmodule

`default_nettype wire
