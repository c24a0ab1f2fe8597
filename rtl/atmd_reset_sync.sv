// SPDX-License-Identifier: Apache-2.0
// Reset synchronizer: asserted asynchronously with rst_ni, released two
// clocks after rst_ni rises, on a clock edge, so every flop of the core
// leaves reset in the same cycle whatever the timing of the board's reset.
`default_nettype none

module atmd_reset_sync (
  input  logic clk_i,
  input  logic rst_ni,   // asynchronous, active low
  output logic rst_no    // asserted with rst_ni, released synchronously
);

  logic [1:0] sync_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) sync_q <= 2'b00;
    else sync_q <= {sync_q[0], 1'b1};
  end

  assign rst_no = sync_q[1];

endmodule

`default_nettype wire
