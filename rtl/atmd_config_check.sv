// Whether a configuration may be applied: bit-exact to config_valid() in
// hls/atmd_core.hpp (every field in range, window not inverted, stiffness,
// masses, limit and steps positive). A rejected configuration is never
// applied, not even in part: the core keeps the one in force.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_config_check (
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,
  output logic                      valid_o
);

  `include "atmd_regmap.svh"

  localparam logic signed [63:0] OneQ44 = 64'sd1 <<< 44;

  logic signed [63:0] k2, m2, fa_inv2, theta0, fs, kmin, kmax, hpf, m1, k1, c1, c2, sigma, amp, tau,
                      wac;
  logic signed [47:0] pmin, pmax, limit;
  logic signed [39:0] fa, wlo, whi, wtol, whys;
  logic signed [23:0] hyst;
  logic        [7:0]  avg;
  logic        [31:0] timeout, ramp;
  logic        [3:0]  prefilter_shift;
  logic        [15:0] stuck, hold;

  always_comb begin
    k2 = cfg_i[CfgK2NLsb +: 64];
    m2 = cfg_i[CfgM2NLsb +: 64];
    fa_inv2 = cfg_i[CfgFaInv2Lsb +: 64];
    theta0 = cfg_i[CfgTheta0Lsb +: 64];
    fs = cfg_i[CfgFsHzLsb +: 64];
    kmin = cfg_i[CfgLpfKMinLsb +: 64];
    kmax = cfg_i[CfgLpfKMaxLsb +: 64];
    hpf = cfg_i[CfgHpfXLsb +: 64];
    m1 = cfg_i[CfgM1NLsb +: 64];
    k1 = cfg_i[CfgK1NLsb +: 64];
    c1 = cfg_i[CfgC1NLsb +: 64];
    c2 = cfg_i[CfgC2NLsb +: 64];
    sigma = cfg_i[CfgSigmaNLsb +: 64];
    amp = cfg_i[CfgAmpDcLsb +: 64];
    tau = cfg_i[CfgTauNLsb +: 64];
    wac = cfg_i[CfgWacNLsb +: 64];
    pmin = cfg_i[CfgPeriodMinLsb +: 48];
    pmax = cfg_i[CfgPeriodMaxLsb +: 48];
    limit = cfg_i[CfgLimitLsb +: 48];
    fa = cfg_i[CfgFaHzLsb +: 40];
    wlo = cfg_i[CfgWindowLoLsb +: 40];
    whi = cfg_i[CfgWindowHiLsb +: 40];
    wtol = cfg_i[CfgWindowEdgeTolLsb +: 40];
    whys = cfg_i[CfgWindowHysteresisLsb +: 40];
    hyst = cfg_i[CfgRefHysteresisLsb +: 24];
    avg = cfg_i[CfgPeriodAverageLsb +: 8];
    timeout = cfg_i[CfgTimeoutSamplesLsb +: 32];
    ramp = cfg_i[CfgRampStepLsb +: 32];
    prefilter_shift = cfg_i[CfgRefPrefilterShiftLsb +: 4];
    stuck = cfg_i[CfgSensorStuckPeriodsLsb +: 16];
    hold = cfg_i[CfgSensorHoldPeriodsLsb +: 16];
    valid_o = k2 > 0 && m2 > 0 && fa > 0 && fa_inv2 > 0 && theta0 > 0 && fs > 0 &&
              avg >= 8'd1 && avg <= 8'd8 && pmin > 0 && pmax > pmin &&
              timeout > 32'd0 && timeout < 32'd32768 &&
              whi > wlo && wlo > 0 && wtol >= 0 && whys >= wtol && ramp > 32'd0 && limit > 0 &&
              kmin > 0 && kmax > kmin && hpf > 0 && hpf < OneQ44 &&
              m1 > 0 && k1 > 0 && c1 >= 0 && c2 >= 0 && sigma >= 0 && amp > 0 &&
              tau >= 0 && wac >= 0 && hyst >= 0 && prefilter_shift <= 4'd12 &&
              stuck >= 16'd16 && hold >= 16'd1;
  end

endmodule

`default_nettype wire
