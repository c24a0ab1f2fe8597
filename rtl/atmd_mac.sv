// SPDX-License-Identifier: Apache-2.0
// The fast path's arithmetic pipeline: one 16 x 31 multiplier and a column
// accumulator, bit-exact to the model in host/fast_path_machine.cpp
// (stages 3 to 6 there, stage 3 in two clocks). Products of 15-bit A limbs and 30-bit B limb
// pairs arrive in ascending column order (weight 2^(15 c)); every adder is
// the accumulator's width, so no carry chain is longer than 56 bits.
//
//   a_i (16 b) x b_i[14:0], a_i x b_i[30:15] (16 x 16 each)        stage 3
//   p_q = pl + ph 2^15 (47 b, exact)                                 stage 3b
//   acc_d = acc_q + p_q (56 b, exact; acc_q preloaded with 2^rpos or 0
//     in the clock before a job's first product)                    stage 4
//     emit: slot <= acc_d[14:0], acc_q <= acc_d >>> 15
//     fin:  fin_q <= acc_d
//   v = {fin_q, slot[k-1..0]} (101 b), r_q = v >>> fs                stage 5
//   out_o = sat(r_q, 48 or 56 b) (x 4 with lsh2), sign-extended to 64  stage 6
// The program (host/fast_path_program.cpp) guarantees that the
// accumulator never overflows (the model asserts it) and k <= 3.
`default_nettype none

module atmd_mac (
  input  logic               clk_i,
  input  logic               rst_ni,
  // Stage 3: operands (b_i already negated for a subtracted product, zero
  // without one: |b_i| < 2^30, host/fast_path_machine.cpp checks it)
  // and the micro-op's accumulate fields
  input  logic signed [15:0] a_i,
  input  logic signed [30:0] b_i,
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
  output logic signed [63:0] out_o    // the last result, 9 clocks after its fin
);

  localparam int AccW = 56;

  // Stage 3: two 16 x 16 signed products (one multiplier block each:
  // SB_MAC16, DSP48), B split into its low 15 bits and its signed high 16.
  logic signed [31:0] pl_q, ph_q;
  logic               first_b, rnd_b, emit_b, keep_b, fin_b, outw48_b, lsh2_b;
  logic        [5:0]  rpos_b;
  logic        [1:0]  slot_b;
  logic        [2:0]  k_b;
  logic        [3:0]  fs_b;

  always_ff @(posedge clk_i) begin
    pl_q <= a_i * $signed({1'b0, b_i[14:0]});
    ph_q <= a_i * $signed(b_i[30:15]);
    first_b <= first_i;
    rnd_b <= rnd_i;
    rpos_b <= rpos_i;
    emit_b <= emit_i;
    keep_b <= keep_i;
    slot_b <= slot_i;
    k_b <= k_i;
    fs_b <= fs_i;
    outw48_b <= outw48_i;
    lsh2_b <= lsh2_i;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fin_b <= 1'b0;
    end else begin
      fin_b <= fin_i;
    end
  end

  // Stage 3b: the product, a + b 2^15 (47 b exact, a 32-bit carry chain).
  logic signed [46:0] p_q;
  logic               emit_q, fin_q;
  logic        [2:0]  k_q;
  logic        [3:0]  fs_q;
  logic               outw48_q, lsh2_q;

  logic [2:0] slot_en_q;  // which kept column this emit writes (one-hot)

  always_ff @(posedge clk_i) begin
    p_q <= 47'(pl_q) + (47'(ph_q) <<< 15);
    emit_q <= emit_b;
    for (int j = 0; j < 3; j++) slot_en_q[j] <= emit_b && keep_b && slot_b == 2'(j);
    k_q <= k_b;
    fs_q <= fs_b;
    outw48_q <= outw48_b;
    lsh2_q <= lsh2_b;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fin_q <= 1'b0;
    end else begin
      fin_q <= fin_b;
    end
  end

  // Stage 4: accumulate, in four 15-bit digits that keep their carry
  // (redundant form: digit k's bit 15 belongs to digit k + 1 and is added
  // there in the next clock), so no carry chain is longer than 16 bits:
  //   ACC = sum d_k[14:0] 2^(15 k) + d_k[15] 2^(15 (k + 1)) + d3 2^45 + c_emit
  // The low digit is exact after its add: emit retires it (its carry waits
  // in c_emit) and the digits move down one place, the >>> 15 of ACC.
  // A job's first product meets the digits preloaded with its rounding
  // constant (2^rpos or 0) in the clock before.
  logic [15:0]        d0_q, d1_q, d2_q, e0, e1, e2, pre0, pre1, pre2;
  logic signed [15:0] d3_q, e3, pre3;
  logic               c_emit_q;
  logic [44:0]        slot_val_q;  // three kept columns of 15 bits

  assign e0 = {1'b0, d0_q[14:0]} + {1'b0, p_q[14:0]} + {15'd0, c_emit_q};
  assign e1 = {1'b0, d1_q[14:0]} + {1'b0, p_q[29:15]} + {15'd0, d0_q[15]};
  assign e2 = {1'b0, d2_q[14:0]} + {1'b0, p_q[44:30]} + {15'd0, d1_q[15]};
  assign e3 = d3_q + 16'($signed(p_q[46:45])) + $signed({15'd0, d2_q[15]});

  always_comb begin
    pre0 = '0;
    pre1 = '0;
    pre2 = '0;
    pre3 = '0;
    if (rnd_b) begin
      if (rpos_b < 6'd15) pre0[rpos_b[3:0]] = 1'b1;
      else if (rpos_b < 6'd30) pre1[4'(rpos_b - 6'd15)] = 1'b1;
      else if (rpos_b < 6'd45) pre2[4'(rpos_b - 6'd30)] = 1'b1;
      else pre3[4'(rpos_b - 6'd45)] = 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (first_b) begin
      {d0_q, d1_q, d2_q, d3_q} <= {pre0, pre1, pre2, pre3};
      c_emit_q <= 1'b0;
    end else if (emit_q) begin
      d0_q <= e1;
      d1_q <= e2;
      d2_q <= {1'b0, e3[14:0]};
      d3_q <= e3 >>> 15;
      c_emit_q <= e0[15];
    end else begin
      {d0_q, d1_q, d2_q, d3_q} <= {e0, e1, e2, e3};
      c_emit_q <= 1'b0;
    end
    if (slot_en_q[0]) slot_val_q[14:0] <= e0[14:0];
    if (slot_en_q[1]) slot_val_q[29:15] <= e0[14:0];
    if (slot_en_q[2]) slot_val_q[44:30] <= e0[14:0];
  end

  // Stage 5: the result's digits resolved into binary, X (the digits) +
  // Y (their pending carries), in two clocks of a 31-bit carry chain each;
  // 56 bits suffice (|ACC| < 2^51).
  logic [AccW-1:0]        x, y, x_q, y_q;
  logic [30:0]            r_lo_q;
  logic [AccW-31:0]       hx_q, hy_q;
  logic signed [AccW-1:0] acc_fin_q;
  logic        [44:0]     fin_slot_q;
  logic        [2:0]      fin_k_q, res_k_q, asm_k_q;
  logic        [3:0]      fin_fs_q, res_fs_q, asm_fs_q;
  logic                   fin_outw48_q, fin_lsh2_q, res_outw48_q, res_lsh2_q, asm_outw48_q,
                          asm_lsh2_q;
  logic                   fin_v_q, res_v_q, asm_v_q;

  assign x = {e3[10:0], e2[14:0], e1[14:0], e0[14:0]};
  assign y = AccW'({e2[15], 14'd0, e1[15], 14'd0, e0[15], 15'd0});

  always_ff @(posedge clk_i) begin
    if (fin_q) begin
      x_q <= x;
      y_q <= y;
      fin_slot_q <= slot_val_q;
      fin_k_q <= k_q;
      fin_fs_q <= fs_q;
      fin_outw48_q <= outw48_q;
      fin_lsh2_q <= lsh2_q;
    end
    if (fin_v_q) begin
      r_lo_q <= {1'b0, x_q[29:0]} + {1'b0, y_q[29:0]};
      hx_q <= x_q[AccW-1:30];
      hy_q <= y_q[AccW-1:30];
      res_k_q <= fin_k_q;
      res_fs_q <= fin_fs_q;
      res_outw48_q <= fin_outw48_q;
      res_lsh2_q <= fin_lsh2_q;
    end
    if (res_v_q) begin
      acc_fin_q <= {hx_q + hy_q + (AccW - 30)'(r_lo_q[30]), r_lo_q[29:0]};
      asm_k_q <= res_k_q;
      asm_fs_q <= res_fs_q;
      asm_outw48_q <= res_outw48_q;
      asm_lsh2_q <= res_lsh2_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fin_v_q <= 1'b0;
      res_v_q <= 1'b0;
      asm_v_q <= 1'b0;
    end else begin
      fin_v_q <= fin_q;
      res_v_q <= fin_v_q;
      asm_v_q <= res_v_q;
    end
  end

  // Stage 6: assemble and align
  localparam int VW = AccW + 45;  // ACC and three kept columns
  logic signed [VW-1:0] v, r_q;
  logic                 r_outw48_q, r_lsh2_q, r_v_q;

  always_comb begin
    unique case (asm_k_q)
      3'd0: v = VW'(acc_fin_q);
      3'd1: v = VW'($signed({acc_fin_q, fin_slot_q[14:0]}));
      3'd2: v = VW'($signed({acc_fin_q, fin_slot_q[29:0]}));
      default: v = {acc_fin_q, fin_slot_q};
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (asm_v_q) begin
      r_q <= v >>> asm_fs_q;
      r_outw48_q <= asm_outw48_q;
      r_lsh2_q <= asm_lsh2_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      r_v_q <= 1'b0;
    end else begin
      r_v_q <= asm_v_q;
    end
  end

  // Stage 7: saturate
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
