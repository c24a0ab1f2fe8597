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

endmodule

`default_nettype wire
