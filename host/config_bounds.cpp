// SPDX-License-Identifier: Apache-2.0
#include "host/config_bounds.hpp"

#include <stdexcept>

#include "host/register_map.hpp"

namespace atmd_hls {

void set_field_raw(CoreConfig& c, int f, std::int64_t r) {
  using namespace cfgcheck;
  typedef DefaultFormats F;
  switch (f) {
    case kK2N:
      c.k2_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kM2N:
      c.m2_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kFaHz:
      c.fa_hz = atmd_from_raw<F::freq_t>(r);
      break;
    case kFaInv2:
      c.fa_inv2 = atmd_from_raw<F::slow_t>(r);
      break;
    case kTheta0:
      c.theta0 = atmd_from_raw<F::slow_t>(r);
      break;
    case kFsHz:
      c.fs_hz = atmd_from_raw<F::slow_t>(r);
      break;
    case kPeriodAverage:
      c.period_average = static_cast<std::uint8_t>(r);
      break;
    case kPeriodMin:
      c.period_min = atmd_from_raw<F::period_t>(r);
      break;
    case kPeriodMax:
      c.period_max = atmd_from_raw<F::period_t>(r);
      break;
    case kTimeoutSamples:
      c.timeout_samples = static_cast<std::uint32_t>(r);
      break;
    case kWindowLo:
      c.window_lo = atmd_from_raw<F::freq_t>(r);
      break;
    case kWindowHi:
      c.window_hi = atmd_from_raw<F::freq_t>(r);
      break;
    case kWindowEdgeTol:
      c.window_edge_tol = atmd_from_raw<F::freq_t>(r);
      break;
    case kWindowHysteresis:
      c.window_hysteresis = atmd_from_raw<F::freq_t>(r);
      break;
    case kRampStep:
      c.ramp_step = atmd_from_raw<F::ramp_t>(r);
      break;
    case kLimit:
      c.limit = atmd_from_raw<F::force_t>(r);
      break;
    case kLpfKMin:
      c.lpf_k_min = atmd_from_raw<F::slow_t>(r);
      break;
    case kLpfKMax:
      c.lpf_k_max = atmd_from_raw<F::slow_t>(r);
      break;
    case kHpfX:
      c.hpf_x = atmd_from_raw<F::slow_t>(r);
      break;
    case kM1N:
      c.m1_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kK1N:
      c.k1_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kC1N:
      c.c1_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kC2N:
      c.c2_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kSigmaN:
      c.sigma_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kAmpDc:
      c.amp_dc = atmd_from_raw<F::slow_t>(r);
      break;
    case kTauN:
      c.tau_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kWacN:
      c.wac_n = atmd_from_raw<F::slow_t>(r);
      break;
    case kRefHysteresis:
      c.ref_hysteresis = atmd_from_raw<F::adc_t>(r);
      break;
    case kRefPrefilterShift:
      c.ref_prefilter_shift = static_cast<std::uint8_t>(r);
      break;
    case kSensorStuckPeriods:
      c.sensor_stuck_periods = static_cast<std::uint16_t>(r);
      break;
    case kSensorHoldPeriods:
      c.sensor_hold_periods = static_cast<std::uint16_t>(r);
      break;
    case kTunerEnable:
      c.tuner.enable = r != 0;
      break;
    case kTunerBins:
      c.tuner.bins = static_cast<std::uint16_t>(r);
      break;
    case kTunerPeriods:
      c.tuner.periods = static_cast<std::uint16_t>(r);
      break;
    case kTunerMaxPeriodsField:
      c.tuner.max_periods = static_cast<std::uint16_t>(r);
      break;
    case kTunerSettlePeriods:
      c.tuner.settle_periods = static_cast<std::uint16_t>(r);
      break;
    case kTunerStep:
      c.tuner.step = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerMaxStep:
      c.tuner.max_step = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerMaxS:
      c.tuner.max_s = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerMaxB:
      c.tuner.max_b = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerSlewStep:
      c.tuner.slew_step = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerNoiseC2:
      c.tuner.noise_c2 = atmd_from_raw<F::slow_t>(r);
      break;
    case kTunerShrinkRatio:
      c.tuner.shrink_ratio = atmd_from_raw<F::slow_t>(r);
      break;
    default:
      throw std::logic_error("set_field_raw: field");
  }
}

namespace {

// The stored range of a field, from the register map.
void field_range(int f, std::int64_t* lo, std::int64_t* hi) {
  const std::string name = cfgcheck::kFieldNames[f];
  for (const ConfigField& x : config_fields())
    if (name == x.name) {
      const int w = x.width;
      if (x.is_signed) {
        *lo = w == 64 ? INT64_MIN : -(std::int64_t(1) << (w - 1));
        *hi = w == 64 ? INT64_MAX : (std::int64_t(1) << (w - 1)) - 1;
      } else {
        *lo = 0;
        *hi = (std::int64_t(1) << w) - 1;
      }
      return;
    }
  throw std::logic_error("config rule on an unknown field " + name);
}

bool op_holds(cfgcheck::Op op, std::int64_t v, std::int64_t b) {
  switch (op) {
    case cfgcheck::kGt:
      return v > b;
    case cfgcheck::kGe:
      return v >= b;
    case cfgcheck::kLt:
      return v < b;
    default:
      return v <= b;
  }
}

}  // namespace

std::vector<ConfigBoundCase> config_bound_cases(const CoreConfig& base, int* skipped) {
  static const char* const ops[] = {" > ", " >= ", " < ", " <= "};
  if (!config_valid(base)) throw std::logic_error("config_bound_cases: the base is invalid");
  std::vector<ConfigBoundCase> out;
  *skipped = 0;
  for (int k = 0; k < cfgcheck::kRuleCount; ++k) {
    const cfgcheck::Rule& r = cfgcheck::kRules[k];
    const std::int64_t b = r.other < 0 ? r.bound : cfgcheck::field_raw(base, r.other);
    std::int64_t lo = 0, hi = 0;
    field_range(r.field, &lo, &hi);
    // A conditional rule is at stake only where its flag is set in the base.
    const bool off = r.when >= 0 && cfgcheck::field_raw(base, r.when) == 0;
    for (int d = -1; d <= 1; ++d) {
      if (off || (d < 0 && b == lo) || (d > 0 && b == hi) || b < lo || b > hi) {
        ++*skipped;
        continue;
      }
      const std::int64_t v = b + d;
      ConfigBoundCase c{
          std::string(cfgcheck::kFieldNames[r.field]) + ops[r.op] +
              (r.other < 0 ? std::to_string(r.bound) : cfgcheck::kFieldNames[r.other]) +
              " at bound" +
              (d < 0   ? " - 1"
               : d > 0 ? " + 1"
                       : ""),
          base, op_holds(r.op, v, b)};
      set_field_raw(c.cfg, r.field, v);
      // Only this rule at stake: every other rule still holds.
      bool others = true;
      for (int j = 0; j < cfgcheck::kRuleCount; ++j)
        if (j != k && !cfgcheck::rule_holds(cfgcheck::kRules[j], c.cfg)) others = false;
      if (!others) {
        ++*skipped;
        continue;
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace atmd_hls
