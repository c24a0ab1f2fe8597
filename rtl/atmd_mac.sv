// The fast path's arithmetic pipeline: one 16 x 31 multiplier and a column
// accumulator, bit-exact to the model in hls/host/fast_path_machine.cpp
// (stages 3 to 6 there). Products of 15-bit A limbs and 30-bit B limb
// pairs arrive in ascending column order (weight 2^(15 c)); every adder is
// the accumulator's width, so no carry chain is longer than 56 bits.
//
//   a_i (16 b) x b_i (31 b) -> p_q (47 b)                          stage 3
//   acc_d = (first ? 2^rpos or 0 : acc_q) +- p_q    (56 b, exact)   stage 4
//     emit: slot <= acc_d[14:0], acc_q <= acc_d >>> 15
//     fin:  fin_q <= acc_d
//   v = {fin_q, slot[k-1..0]} (101 b), r_q = v >>> fs                stage 5
//   out_o = sat(r_q, 48 or 56 b) (x 4 with lsh2), sign-extended to 64  stage 6
// The program (hls/host/fast_path_program.cpp) guarantees that the
// accumulator never overflows (the model asserts it) and k <= 3.
`default_nettype none

module atmd_mac (
  input  logic               clk_i,
  input  logic               rst_ni,
  // Stage 3: operands and the micro-op's accumulate fields
  input  logic signed [15:0] a_i,
  input  logic signed [30:0] b_i,
  input  logic               mac_i,
  input  logic               neg_i,
  input  logic               first_i,
  input  logic               rnd_i,
  input  logic        [5:0]  rpos_i,
  input  logic               emit_i,
  input  logic               keep_i,
  input  logic        [1:0]  slot_i,
  input  logic               fin_i,
  input  logic        [2:0]  k_i,
  input  logic        [3:0]  fs_i,
  input  logic               outw48_i,
  input  logic               lsh2_i,
  output logic signed [63:0] out_o    // the last result, 6 clocks after its fin
);

  localparam int AccW = 56;
  localparam int VW = AccW + 45;  // ACC and three kept columns

  // Stage 3 -> 4
  logic signed [46:0] p_q;
  logic               mac_q, neg_q, first_q, rnd_q, emit_q, keep_q, fin_q;
  logic        [5:0]  rpos_q;
  logic        [1:0]  slot_q;
  logic        [2:0]  k_q;
  logic        [3:0]  fs_q;
  logic               outw48_q, lsh2_q;

  always_ff @(posedge clk_i) begin
    p_q <= a_i * b_i;
    neg_q <= neg_i;
    first_q <= first_i;
    rnd_q <= rnd_i;
    rpos_q <= rpos_i;
    emit_q <= emit_i;
    keep_q <= keep_i;
    slot_q <= slot_i;
    k_q <= k_i;
    fs_q <= fs_i;
    outw48_q <= outw48_i;
    lsh2_q <= lsh2_i;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      mac_q <= 1'b0;
      fin_q <= 1'b0;
    end else begin
      mac_q <= mac_i;
      fin_q <= fin_i;
    end
  end

  // Stage 4: accumulate
  logic signed [AccW-1:0] acc_q, base, prod, acc_d, acc_fin_q;
  logic        [14:0]     slot_val_q [3];
  logic        [2:0]      fin_k_q;
  logic        [3:0]      fin_fs_q;
  logic                   fin_outw48_q, fin_lsh2_q, fin_v_q;

  always_comb begin
    if (first_q) begin
      base = rnd_q ? (AccW'(1) <<< rpos_q) : '0;
    end else begin
      base = acc_q;
    end
    prod = mac_q ? AccW'(p_q) : '0;
    acc_d = neg_q ? base - prod : base + prod;
  end

  always_ff @(posedge clk_i) begin
    acc_q <= emit_q ? (acc_d >>> 15) : acc_d;
    if (emit_q && keep_q) slot_val_q[slot_q] <= acc_d[14:0];
    if (fin_q) begin
      acc_fin_q <= acc_d;
      fin_k_q <= k_q;
      fin_fs_q <= fs_q;
      fin_outw48_q <= outw48_q;
      fin_lsh2_q <= lsh2_q;
    end
  end

  // Stage 5: assemble and align
  logic signed [VW-1:0] v, r_q;
  logic                 r_outw48_q, r_lsh2_q, r_v_q;

  always_comb begin
    unique case (fin_k_q)
      3'd0: v = VW'(acc_fin_q);
      3'd1: v = VW'($signed({acc_fin_q, slot_val_q[0]}));
      3'd2: v = VW'($signed({acc_fin_q, slot_val_q[1], slot_val_q[0]}));
      default: v = {acc_fin_q, slot_val_q[2], slot_val_q[1], slot_val_q[0]};
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (fin_v_q) begin
      r_q <= v >>> fin_fs_q;
      r_outw48_q <= fin_outw48_q;
      r_lsh2_q <= fin_lsh2_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fin_v_q <= 1'b0;
      r_v_q <= 1'b0;
    end else begin
      fin_v_q <= fin_q;
      r_v_q <= fin_v_q;
    end
  end

  // Stage 6: saturate
  logic signed [63:0] sat, out_q;
  logic               over48, over56;
  // The bits above the result's width all equal its sign: in range.
  assign over48 = !((&r_q[VW-1:47]) || !(|r_q[VW-1:47]));
  assign over56 = !((&r_q[VW-1:55]) || !(|r_q[VW-1:55]));

  always_comb begin
    if (r_outw48_q) begin
      if (over48) sat = r_q[VW-1] ? -(64'sd1 <<< 47) : (64'sd1 <<< 47) - 64'sd1;
      else sat = 64'($signed(r_q[47:0]));
    end else begin
      if (over56) sat = r_q[VW-1] ? -(64'sd1 <<< 55) : (64'sd1 <<< 55) - 64'sd1;
      else sat = 64'($signed(r_q[55:0]));
    end
  end

  always_ff @(posedge clk_i) begin
    if (r_v_q) out_q <= r_lsh2_q ? (sat <<< 2) : sat;
  end

  assign out_o = out_q;

endmodule

`default_nettype wire
