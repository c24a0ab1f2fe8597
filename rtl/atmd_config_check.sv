// SPDX-License-Identifier: Apache-2.0
// Whether a configuration may be applied: every rule of hls/config_rules.hpp
// holds (the rules generated into atmd_config_rules.svh, the same table
// config_valid() evaluates in the HLS core). A rejected configuration is never
// applied, not even in part: the core keeps the one in force.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_config_check (
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,
  output logic                      valid_o,
  output logic [5:0]                reason_o   // 0, or 1 + the first failing rule
);

  `include "atmd_config_rules.svh"

  assign valid_o = &rule_ok;

  // The first failing rule in the table's order (hls: config_first_failure).
  integer k;
  always_comb begin
    reason_o = 6'd0;
    for (k = ConfigRuleCount - 1; k >= 0; k = k - 1) begin
      if (!rule_ok[k]) reason_o = k[5:0] + 6'd1;
    end
  end

endmodule

`default_nettype wire
