// SPDX-License-Identifier: Apache-2.0
// One AXI channel's input stage: a two-entry skid buffer with a registered
// READY, so a channel is taken at one transfer per clock while the consumer
// takes one, and READY never depends combinationally on the consumer.
//
//   valid_i/ready_o/data_i (from the master) -> out_valid_o/out_data_o,
//   held until pop_i (the consumer takes it in that clock).
// ready_o is low in reset and the clock after it, high while the skid entry
// is free; a transfer offered then is taken only once READY is high.
`default_nettype none

module atmd_axil_skid #(
  parameter int W = 32
) (
  input  logic         clk_i,
  input  logic         rst_ni,
  input  logic         valid_i,
  output logic         ready_o,
  input  logic [W-1:0] data_i,
  output logic         out_valid_o,
  output logic [W-1:0] out_data_o,
  input  logic         pop_i
);

  logic         ready_q, out_valid_q, skid_valid_q;
  logic [W-1:0] out_data_q, skid_data_q;
  logic         take, out_free, skid_valid_d;

  assign take = valid_i && ready_q;
  assign out_free = !out_valid_q || pop_i;
  // The skid entry fills when a transfer arrives and the output stays
  // occupied; it empties into the output when that is popped.
  always_comb begin
    skid_valid_d = skid_valid_q;
    if (out_free) skid_valid_d = 1'b0;
    else if (take) skid_valid_d = 1'b1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ready_q <= 1'b0;
      out_valid_q <= 1'b0;
      skid_valid_q <= 1'b0;
    end else begin
      ready_q <= !skid_valid_d;
      skid_valid_q <= skid_valid_d;
      if (out_free) out_valid_q <= skid_valid_q || take;
    end
  end

  always_ff @(posedge clk_i) begin
    if (take && !out_free) skid_data_q <= data_i;
    if (out_free) out_data_q <= skid_valid_q ? skid_data_q : data_i;
  end

  assign ready_o = ready_q;
  assign out_valid_o = out_valid_q;
  assign out_data_o = out_data_q;

`ifdef FORMAL
  // Properties, proved by induction (scripts/formal.sh: Yosys read_verilog
  // -formal, sat -tempinduct): for a master that keeps VALID and the payload
  // until READY (assumed),
  //   - READY is low in reset and the clock after it;
  //   - an output, once offered, stays with its payload until popped;
  //   - nothing is lost or duplicated: what is held is what was taken and
  //     not yet popped (at most two), oldest first; READY is high exactly
  //     while fewer than two are held.
  logic [1:0]   f_depth_q;
  logic [W-1:0] f_q0_q, f_q1_q, f_prev_data_q, f_prev_out_data_q;
  logic         f_past_q, f_was_reset_q, f_prev_valid_q, f_prev_ready_q;
  logic         f_prev_out_valid_q, f_prev_pop_q;
  logic         f_pop;
  assign f_pop = out_valid_q && pop_i;
  initial f_past_q = 1'b0;
  always_ff @(posedge clk_i) begin
    f_past_q <= 1'b1;
    f_was_reset_q <= !rst_ni;
    f_prev_valid_q <= valid_i;
    f_prev_ready_q <= ready_q;
    f_prev_data_q <= data_i;
    f_prev_out_valid_q <= out_valid_q;
    f_prev_pop_q <= pop_i;
    f_prev_out_data_q <= out_data_q;
    if (!rst_ni) begin
      f_depth_q <= 2'd0;
    end else begin
      case ({take, f_pop})
        2'b10: begin
          if (f_depth_q == 2'd0) f_q0_q <= data_i;
          else f_q1_q <= data_i;
          f_depth_q <= f_depth_q + 2'd1;
        end
        2'b01: begin
          f_q0_q <= f_q1_q;
          f_depth_q <= f_depth_q - 2'd1;
        end
        2'b11: begin
          if (f_depth_q == 2'd1) begin
            f_q0_q <= data_i;
          end else begin
            f_q0_q <= f_q1_q;
            f_q1_q <= data_i;
          end
        end
        default: ;
      endcase
    end
  end
  always_comb begin
    if (f_past_q && !f_was_reset_q && rst_ni && f_prev_valid_q && !f_prev_ready_q) begin
      assume (valid_i);
      assume (data_i == f_prev_data_q);
    end
    if (f_past_q && rst_ni && !f_was_reset_q) begin
      assert (f_depth_q <= 2'd2);
      assert (out_valid_q == (f_depth_q != 2'd0));
      assert (ready_q == (f_depth_q != 2'd2));
      assert (skid_valid_q == (f_depth_q == 2'd2));
      if (f_depth_q != 2'd0) assert (out_data_q == f_q0_q);
      if (f_depth_q == 2'd2) assert (skid_data_q == f_q1_q);
      if (f_prev_out_valid_q && !f_prev_pop_q) begin
        assert (out_valid_q);
        assert (out_data_q == f_prev_out_data_q);
      end
    end
    if (f_past_q && (!rst_ni || f_was_reset_q)) assert (!ready_q);
  end
`endif

endmodule

`default_nettype wire
