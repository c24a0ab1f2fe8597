// SPDX-License-Identifier: Apache-2.0
#pragma once
// The configuration's range checks as one table (C++14): config_valid()
// (atmd_core.hpp) evaluates it, `atmd rtl-generate` writes the RTL checker
// from it (rtl/generated/atmd_config_rules.svh, in atmd_config_store.sv), and
// the tests put every field just outside, on and just inside each of its
// bounds against both (tests/config_rules_test.cpp,
// testbench/rtl_config_bounds_test.cpp). A rule compares a field's stored
// bits (signed formats sign-extended, unsigned zero-extended) with a
// constant in the same bits, or with another field. The self-tuner's rules
// hold only while tuner_enable is set (a disabled tuner's fields are free,
// as its HLS block ignores them).
#include <stdint.h>

#include "core_config.hpp"

namespace atmd_hls {
namespace cfgcheck {

enum Field {
  kK2N,
  kM2N,
  kFaHz,
  kFaInv2,
  kTheta0,
  kFsHz,
  kPeriodAverage,
  kPeriodMin,
  kPeriodMax,
  kTimeoutSamples,
  kWindowLo,
  kWindowHi,
  kWindowEdgeTol,
  kWindowHysteresis,
  kRampStep,
  kLimit,
  kLpfKMin,
  kLpfKMax,
  kHpfX,
  kM1N,
  kK1N,
  kC1N,
  kC2N,
  kSigmaN,
  kAmpDc,
  kTauN,
  kWacN,
  kRefHysteresis,
  kRefPrefilterShift,
  kSensorStuckPeriods,
  kSensorHoldPeriods,
  kTunerEnable,
  kTunerBins,
  kTunerPeriods,
  kTunerMaxPeriodsField,  // tuner_max_periods (the plain name is hls/tuner.hpp's bound)
  kTunerSettlePeriods,
  kTunerStep,
  kTunerMaxStep,
  kTunerMaxS,
  kTunerMaxB,
  kTunerSlewStep,
  kTunerNoiseC2,
  kTunerShrinkRatio,
  kFieldCount
};

// The names of CoreConfig and the register map (host/register_map.cpp).
const char* const kFieldNames[kFieldCount] = {"k2_n",
                                              "m2_n",
                                              "fa_hz",
                                              "fa_inv2",
                                              "theta0",
                                              "fs_hz",
                                              "period_average",
                                              "period_min",
                                              "period_max",
                                              "timeout_samples",
                                              "window_lo",
                                              "window_hi",
                                              "window_edge_tol",
                                              "window_hysteresis",
                                              "ramp_step",
                                              "limit",
                                              "lpf_k_min",
                                              "lpf_k_max",
                                              "hpf_x",
                                              "m1_n",
                                              "k1_n",
                                              "c1_n",
                                              "c2_n",
                                              "sigma_n",
                                              "amp_dc",
                                              "tau_n",
                                              "wac_n",
                                              "ref_hysteresis",
                                              "ref_prefilter_shift",
                                              "sensor_stuck_periods",
                                              "sensor_hold_periods",
                                              "tuner_enable",
                                              "tuner_bins",
                                              "tuner_periods",
                                              "tuner_max_periods",
                                              "tuner_settle_periods",
                                              "tuner_step",
                                              "tuner_max_step",
                                              "tuner_max_s",
                                              "tuner_max_b",
                                              "tuner_slew_step",
                                              "tuner_noise_c2",
                                              "tuner_shrink_ratio"};

enum Op { kGt, kGe, kLt, kLe };

struct Rule {
  Field field;
  Op op;
  int other;      // a Field, or -1: compare with `bound`
  int64_t bound;  // stored bits
  int when;       // a flag Field: the rule holds trivially while it is 0; -1: always
};

const int64_t kOneQ44 = int64_t(1) << 44;  // 1.0 in the slow format Q20.44

const Rule kRules[] = {
    {kK2N, kGt, -1, 0, -1},
    {kM2N, kGt, -1, 0, -1},
    {kFaHz, kGt, -1, 0, -1},
    {kFaInv2, kGt, -1, 0, -1},
    {kTheta0, kGt, -1, 0, -1},
    {kFsHz, kGt, -1, 0, -1},
    {kPeriodAverage, kGe, -1, 1, -1},
    {kPeriodAverage, kLe, -1, 8, -1},
    {kPeriodMin, kGt, -1, 0, -1},
    {kPeriodMax, kGt, kPeriodMin, 0, -1},
    {kTimeoutSamples, kGt, -1, 0, -1},
    {kTimeoutSamples, kLt, -1, 32768, -1},  // the period meter's 16-bit sample counter
    {kWindowHi, kGt, kWindowLo, 0, -1},
    {kWindowLo, kGt, -1, 0, -1},
    {kWindowEdgeTol, kGe, -1, 0, -1},
    {kWindowHysteresis, kGe, kWindowEdgeTol, 0, -1},
    {kRampStep, kGt, -1, 0, -1},
    {kLimit, kGt, -1, 0, -1},
    {kLpfKMin, kGt, -1, 0, -1},
    {kLpfKMax, kGt, kLpfKMin, 0, -1},
    {kHpfX, kGt, -1, 0, -1},
    {kHpfX, kLt, -1, kOneQ44, -1},  // the integrator pole exp(-hpf_x) stays in (0.37, 1)
    {kM1N, kGt, -1, 0, -1},
    {kK1N, kGt, -1, 0, -1},
    {kC1N, kGe, -1, 0, -1},
    {kC2N, kGe, -1, 0, -1},
    {kSigmaN, kGe, -1, 0, -1},
    {kAmpDc, kGt, -1, 0, -1},
    {kTauN, kGe, -1, 0, -1},
    {kWacN, kGe, -1, 0, -1},
    {kRefHysteresis, kGe, -1, 0, -1},
    {kRefPrefilterShift, kLe, -1, 12, -1},
    {kSensorStuckPeriods, kGe, -1, 16, -1},
    {kSensorHoldPeriods, kGe, -1, 1, -1},
    // The self-tuner (atmd_core.hpp: a tuner_enable write outside these is
    // rejected with the rest). Its bounds are the HLS block's static ones
    // (hls/tuner.hpp).
    {kTunerBins, kGe, -1, 2, kTunerEnable},
    {kTunerBins, kLe, -1, kTunerMaxBins, kTunerEnable},
    {kTunerPeriods, kGe, -1, 2, kTunerEnable},
    {kTunerMaxPeriodsField, kGe, kTunerPeriods, 0, kTunerEnable},
    {kTunerMaxPeriodsField, kLe, -1, kTunerMaxPeriods, kTunerEnable},
    {kTunerSettlePeriods, kLe, -1, 1000, kTunerEnable},
    {kTunerStep, kGt, -1, 0, kTunerEnable},
    {kTunerStep, kLe, -1, kOneQ44, kTunerEnable},
    {kTunerMaxStep, kGt, -1, 0, kTunerEnable},
    {kTunerMaxS, kGt, -1, 0, kTunerEnable},
    {kTunerMaxB, kGt, -1, 0, kTunerEnable},
    {kTunerSlewStep, kGt, -1, 0, kTunerEnable},
    // The gate decides with noise_c2 q < 1 and shrinks the step by
    // 1 - shrink_ratio noise_c2 q: in (0, 1] only with shrink_ratio in [0, 1].
    {kTunerNoiseC2, kGe, -1, 0, kTunerEnable},
    {kTunerShrinkRatio, kGe, -1, 0, kTunerEnable},
    {kTunerShrinkRatio, kLe, -1, kOneQ44, kTunerEnable},
};
const int kRuleCount = sizeof(kRules) / sizeof(kRules[0]);

template <class F>
int64_t field_raw(const CoreConfigT<F>& c, int f) {
#pragma HLS INLINE
  switch (f) {
    case kK2N:
      return static_cast<int64_t>(atmd_raw(c.k2_n));
    case kM2N:
      return static_cast<int64_t>(atmd_raw(c.m2_n));
    case kFaHz:
      return static_cast<int64_t>(atmd_raw(c.fa_hz));
    case kFaInv2:
      return static_cast<int64_t>(atmd_raw(c.fa_inv2));
    case kTheta0:
      return static_cast<int64_t>(atmd_raw(c.theta0));
    case kFsHz:
      return static_cast<int64_t>(atmd_raw(c.fs_hz));
    case kPeriodAverage:
      return static_cast<int64_t>(c.period_average);
    case kPeriodMin:
      return static_cast<int64_t>(atmd_raw(c.period_min));
    case kPeriodMax:
      return static_cast<int64_t>(atmd_raw(c.period_max));
    case kTimeoutSamples:
      return static_cast<int64_t>(c.timeout_samples);
    case kWindowLo:
      return static_cast<int64_t>(atmd_raw(c.window_lo));
    case kWindowHi:
      return static_cast<int64_t>(atmd_raw(c.window_hi));
    case kWindowEdgeTol:
      return static_cast<int64_t>(atmd_raw(c.window_edge_tol));
    case kWindowHysteresis:
      return static_cast<int64_t>(atmd_raw(c.window_hysteresis));
    case kRampStep:
      return static_cast<int64_t>(atmd_raw(c.ramp_step));
    case kLimit:
      return static_cast<int64_t>(atmd_raw(c.limit));
    case kLpfKMin:
      return static_cast<int64_t>(atmd_raw(c.lpf_k_min));
    case kLpfKMax:
      return static_cast<int64_t>(atmd_raw(c.lpf_k_max));
    case kHpfX:
      return static_cast<int64_t>(atmd_raw(c.hpf_x));
    case kM1N:
      return static_cast<int64_t>(atmd_raw(c.m1_n));
    case kK1N:
      return static_cast<int64_t>(atmd_raw(c.k1_n));
    case kC1N:
      return static_cast<int64_t>(atmd_raw(c.c1_n));
    case kC2N:
      return static_cast<int64_t>(atmd_raw(c.c2_n));
    case kSigmaN:
      return static_cast<int64_t>(atmd_raw(c.sigma_n));
    case kAmpDc:
      return static_cast<int64_t>(atmd_raw(c.amp_dc));
    case kTauN:
      return static_cast<int64_t>(atmd_raw(c.tau_n));
    case kWacN:
      return static_cast<int64_t>(atmd_raw(c.wac_n));
    case kRefHysteresis:
      return static_cast<int64_t>(atmd_raw(c.ref_hysteresis));
    case kRefPrefilterShift:
      return static_cast<int64_t>(c.ref_prefilter_shift);
    case kSensorStuckPeriods:
      return static_cast<int64_t>(c.sensor_stuck_periods);
    case kSensorHoldPeriods:
      return static_cast<int64_t>(c.sensor_hold_periods);
    case kTunerEnable:
      return c.tuner.enable ? 1 : 0;
    case kTunerBins:
      return static_cast<int64_t>(c.tuner.bins);
    case kTunerPeriods:
      return static_cast<int64_t>(c.tuner.periods);
    case kTunerMaxPeriodsField:
      return static_cast<int64_t>(c.tuner.max_periods);
    case kTunerSettlePeriods:
      return static_cast<int64_t>(c.tuner.settle_periods);
    case kTunerStep:
      return static_cast<int64_t>(atmd_raw(c.tuner.step));
    case kTunerMaxStep:
      return static_cast<int64_t>(atmd_raw(c.tuner.max_step));
    case kTunerMaxS:
      return static_cast<int64_t>(atmd_raw(c.tuner.max_s));
    case kTunerMaxB:
      return static_cast<int64_t>(atmd_raw(c.tuner.max_b));
    case kTunerSlewStep:
      return static_cast<int64_t>(atmd_raw(c.tuner.slew_step));
    case kTunerNoiseC2:
      return static_cast<int64_t>(atmd_raw(c.tuner.noise_c2));
    default:
      return static_cast<int64_t>(atmd_raw(c.tuner.shrink_ratio));
  }
}

template <class F>
bool rule_holds(const Rule& r, const CoreConfigT<F>& c) {
#pragma HLS INLINE
  if (r.when >= 0 && field_raw(c, r.when) == 0) return true;
  const int64_t v = field_raw(c, r.field);
  const int64_t b = r.other < 0 ? r.bound : field_raw(c, r.other);
  switch (r.op) {
    case kGt:
      return v > b;
    case kGe:
      return v >= b;
    case kLt:
      return v < b;
    default:
      return v <= b;
  }
}

}  // namespace cfgcheck

// Why a configuration is rejected: 0 if every rule holds, else 1 + the
// index of the first rule (in kRules' order) that fails; the RTL reports the
// same code in its CONFIG_REJECT_REASON register.
template <class F>
int config_first_failure(const CoreConfigT<F>& c) {
  int first = 0;
RULES:
  for (int k = cfgcheck::kRuleCount - 1; k >= 0; --k)
    if (!cfgcheck::rule_holds(cfgcheck::kRules[k], c)) first = k + 1;
  return first;
}

// Checks a configuration write; false: rejected, the running one stays.
template <class F>
bool config_valid(const CoreConfigT<F>& c) {
  return config_first_failure(c) == 0;
}

}  // namespace atmd_hls
