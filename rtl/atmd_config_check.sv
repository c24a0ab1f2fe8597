// Whether a configuration may be applied: every rule of hls/config_rules.hpp
// holds (the rules generated into atmd_config_rules.svh, the same table
// config_valid() evaluates in the HLS core). A rejected configuration is never
// applied, not even in part: the core keeps the one in force.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_config_check (
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,
  output logic                      valid_o
);

  `include "atmd_config_rules.svh"

  assign valid_o = &rule_ok;

endmodule

`default_nettype wire
