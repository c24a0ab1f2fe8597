// SPDX-License-Identifier: Apache-2.0
#pragma once
// The coefficient engine: a small sequential machine that runs the slow path
// (coefficient_program.hpp) once per new frequency estimate or configuration
// write, one instruction per clock. This interpreter is the HLS model of
// rtl/atmd_coefficient_engine.sv; it also counts the clocks, which must stay
// within the kCoefficientLatency periods the result has to land in.
#include "coefficient_program.hpp"
#include "core_config.hpp"
#include "lowpass.hpp"
#include "scheduler.hpp"
#include "slow_math.hpp"

namespace atmd_hls {

// Clocks the engine may take: kCoefficientLatency periods of at least 750
// clocks (800 at 40 MHz and 50 kHz), less a margin for the request and the
// swap. A run is cut where the next instruction would pass it, so the
// budget holds for any program path.
const int kEngineMaxCycles = 9000;
// Clocks of one instruction in the RTL (rtl/atmd_coefficient_engine.sv):
// a product runs on a 64 x 16 multiplier, one limb of B per clock
// (atmd_wide_mul: start, four limbs, the last sum, the rounding and write);
// a reciprocal runs its Newton steps on its own multiplier while the engine
// waits. A product by the constant one is exact (S(x 1) = x) and skips the
// multiplier, as do the branches.
const int kEngineMulClocks = 7;
const int kEngineRecipClocks = 48;

// The clocks instruction `in` takes (the RTL's cost, decoded from the word).
inline int engine_clocks(const engine::Instr& in) {
  if (in.op == engine::kOpRecip || in.op == engine::kOpRecipSigned) return kEngineRecipClocks;
  if (in.op == engine::kOpQuantCoef) return kEngineMulClocks;
  if (in.op == engine::kOpMul && in.a != engine::kOne && in.b != engine::kOne)
    return kEngineMulClocks;
  return 1;
}

template <class F>
struct CoefficientSet {
  typename F::freq_t fe;
  typename F::slow_t K;
  LowpassCoefs<F> lpf;
  typename F::pole_t pole, gain;
  Gains<F> gains;
  bool math_error;  // a reciprocal saw a non-positive input or saturated
};

// The safe set in force after a reset, until the first computed set lands:
// zero filter and gains, infeasible, so the window stays off (DAC 0).
template <class F>
CoefficientSet<F> safe_coefficients(const typename F::freq_t& fa_hz) {
  CoefficientSet<F> s;
  s.fe = fa_hz;  // a configuration write before the first estimate designs for fa
  s.K = 0;
  s.lpf.b0 = 0;
  s.lpf.b1 = 0;
  s.lpf.b2 = 0;
  s.lpf.a1 = 0;
  s.lpf.a2 = 0;
  s.pole = 0;
  s.gain = 0;
  s.gains.gamma_n = 0;
  s.gains.alpha_n = 0;
  s.gains.beta_req_n = 0;
  s.gains.beta_n = 0;
  s.gains.beta_min_n = 0;
  s.gains.clamped = false;
  s.gains.feasible = false;
  s.gains.g_p = 0;
  s.gains.g_v = 0;
  s.math_error = false;
  return s;
}

template <class S>
S engine_constant(int k) {
#pragma HLS INLINE
  const engine::ConstDef c = engine::kConstants[k];
  return c.d == 0 ? from_q62<S>(kSqrt2Q62) : ratio<S>(c.n, c.d);
}

template <class F>
typename F::slow_t engine_input(int k, const typename F::freq_t& fe,
                                const GainCorrectionT<F>& corr, const CoreConfigT<F>& c) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  switch (k) {
    case engine::kFe:
      return S(fe);
    case engine::kCorrStiff:
      return corr.stiffness;
    case engine::kCorrBeta:
      return corr.beta;
    case engine::kTheta0:
      return c.theta0;
    case engine::kThetaLat:
      return c.theta_lat;
    case engine::kWac:
      return c.wac_n;
    case engine::kK2:
      return c.k2_n;
    case engine::kM2:
      return c.m2_n;
    case engine::kFaInv2:
      return c.fa_inv2;
    case engine::kBeta0:
      return c.beta_poly[0];
    case engine::kBeta1:
      return c.beta_poly[1];
    case engine::kBeta2:
      return c.beta_poly[2];
    case engine::kBeta3:
      return c.beta_poly[3];
    case engine::kBetaCenter:
      return c.beta_center;
    case engine::kAmpDc:
      return c.amp_dc;
    case engine::kTau:
      return c.tau_n;
    case engine::kBemf:
      return c.bemf_n;
    case engine::kHpfX:
      return c.hpf_x;
    case engine::kLead:
      return c.lpf_lead_n;
    case engine::kLag:
      return c.lpf_lag_n;
    case engine::kKMin:
      return c.lpf_k_min;
    case engine::kKMax:
      return c.lpf_k_max;
    case engine::kM1:
      return c.m1_n;
    case engine::kC1:
      return c.c1_n;
    case engine::kK1:
      return c.k1_n;
    case engine::kC2:
      return c.c2_n;
    case engine::kSigma:
      return c.sigma_n;
    default:
      return 0;
  }
}

template <class F>
bool engine_cfg_bit(int k, const CoreConfigT<F>& c) {
#pragma HLS INLINE
  switch (k) {
    case engine::kCfgPosition:
      return c.position_feedback;
    case engine::kCfgRelative:
      return c.relative;
    case engine::kCfgVcm:
      return c.vcm;
    default:
      return c.chain_compensation;
  }
}

// What a run reports besides the set (tests and benchmarks).
struct EngineRun {
  int cycles;  // clocks, the reciprocals' included
  bool halted;
  bool read_unwritten;  // a scratch register was read before written (host only)
  // Host only (0 in synthesis): the saturations the run met, in exact
  // integers as the RTL's checks form them: a product (not by one) whose
  // rounding to the format is beyond it, a store's exact sum beyond it, a
  // negated product at the format's minimum.
  long product_hi, product_lo, store_hi, store_lo, negated_min;
};

// One run for frequency fe with the tuner's correction corr (zero: the
// design set).
template <class F>
CoefficientSet<F> run_coefficient_engine(const typename F::freq_t& fe,
                                         const GainCorrectionT<F>& corr, const CoreConfigT<F>& cfg,
                                         EngineRun* run = 0) {
  typedef typename F::slow_t S;
  // The accumulator: S's fraction bits, 8 more integer bits than S, so any
  // sum of the program's (at most five) S terms is exact.
  typedef ap_fixed<S::width + 8, S::iwidth + 8> acc_t;
  S r[engine::kRegisters];
#ifndef __SYNTHESIS__
  bool written[engine::kRegisters];
  bool unwritten_read = false;
  __extension__ typedef __int128 exact_t;
  const exact_t s_max = (exact_t(1) << (S::width - 1)) - 1, s_min = -s_max - 1;
  long sat[5] = {0, 0, 0, 0, 0};  // product hi, lo, store hi, lo, negated min
#endif
INIT:
  for (int k = 0; k < engine::kRegisters; ++k) {
    r[k] = k < engine::kConstCount ? engine_constant<S>(k) : engine_input<F>(k, fe, corr, cfg);
#ifndef __SYNTHESIS__
    written[k] = k < engine::kInputEnd;
#endif
  }
  acc_t acc = 0;
  bool bad = false, halted = false;
  int pc = 0, cycles = 0;
EXECUTE:
  for (int cycle = 0; cycle < kEngineMaxCycles; ++cycle) {  // >= 1 clock each
    const engine::Instr& in = engine::kProgram.code[pc];
    const int cost = engine_clocks(in);
    if (cycles + cost > kEngineMaxCycles) break;  // out of clocks: flagged below
    cycles += cost;
    if (in.op == engine::kOpHalt) {
      halted = true;
      break;
    }
    const S a = r[in.a], b = r[in.b];
#ifndef __SYNTHESIS__
    if (!written[in.a] || (in.op != engine::kOpBranchCfg && !written[in.b])) unwritten_read = true;
#endif
    int next = pc + 1;
    S w = 0;
    bool write = false;
    switch (in.op) {
      case engine::kOpMul: {
        const S p1 = a * b;
        const S p = in.neg ? S(-p1) : p1;
#ifndef __SYNTHESIS__
        const int fb = S::width - S::iwidth;
        if (in.a != engine::kOne && in.b != engine::kOne) {
          const exact_t q = (exact_t(atmd_raw(a)) * exact_t(atmd_raw(b)) + (exact_t(1) << (fb - 1))) >> fb;
          sat[0] += q > s_max;
          sat[1] += q < s_min;
        }
        sat[4] += in.neg && exact_t(atmd_raw(p1)) == s_min;
        if (in.mode == engine::kStoreAdd || in.mode == engine::kStoreSub) {  // exact sums
          const S hi = atmd_from_raw<S>(s_max), lo = atmd_from_raw<S>(s_min);
          const bool add = in.mode == engine::kStoreAdd;
          sat[2] += add ? acc + p > hi : acc - p > hi;
          sat[3] += add ? acc + p < lo : acc - p < lo;
        }
#endif
        switch (in.mode) {
          case engine::kWrite:
            w = p;
            write = true;
            break;
          case engine::kLoad:
            acc = p;
            break;
          case engine::kLoadNeg:
            acc = -p;
            break;
          case engine::kAdd:
            acc = acc + p;
            break;
          case engine::kSub:
            acc = acc - p;
            break;
          case engine::kStoreAdd:
            w = acc + p;
            acc = w;
            write = true;
            break;
          default:
            w = acc - p;
            acc = w;
            write = true;
            break;
        }
        break;
      }
      case engine::kOpRecip:
        w = reciprocal(a, &bad);
        write = true;
        break;
      case engine::kOpRecipSigned:
        w = reciprocal_signed(a, &bad);
        write = true;
        break;
      case engine::kOpQuantCoef:
        if (in.mode == 0)
          w = typename F::lpf_coef_t(a * b);
        else
          w = typename F::pole_t(a * b);
        write = true;
        break;
      case engine::kOpBranchGt:
        if (a > b) next = in.target;
        break;
      case engine::kOpBranchLe:
        if (a <= b) next = in.target;
        break;
      case engine::kOpBranchCfg:
        if (engine_cfg_bit(in.a, cfg) != (in.neg != 0)) next = in.target;
        break;
      default:
        next = in.target;
        break;  // jump
    }
    if (write) {
      r[in.dst] = w;
#ifndef __SYNTHESIS__
      written[in.dst] = true;
#endif
    }
    pc = next;
  }
  CoefficientSet<F> s;
  s.fe = fe;
  s.K = r[engine::kOutK];
  s.lpf.b0 = r[engine::kOutB0];
  s.lpf.b1 = r[engine::kOutB1];
  s.lpf.b2 = r[engine::kOutB2];
  s.lpf.a1 = r[engine::kOutA1];
  s.lpf.a2 = r[engine::kOutA2];
  s.pole = r[engine::kOutPole];
  s.gain = cfg.theta0;
  s.gains.gamma_n = r[engine::kOutGamma];
  s.gains.alpha_n = r[engine::kOutAlpha];
  s.gains.beta_req_n = r[engine::kOutBetaReq];
  s.gains.beta_n = r[engine::kOutBeta];
  s.gains.beta_min_n = r[engine::kOutBetaMin];
  s.gains.clamped = r[engine::kOutClamped] > 0;
  s.gains.feasible = r[engine::kOutFeasible] > 0;
  s.gains.g_p = r[engine::kOutGp];
  s.gains.g_v = r[engine::kOutGv];
  s.math_error = bad || !halted;
  if (run) {
    run->cycles = cycles;
    run->halted = halted;
#ifndef __SYNTHESIS__
    run->read_unwritten = unwritten_read;
    run->product_hi = sat[0];
    run->product_lo = sat[1];
    run->store_hi = sat[2];
    run->store_lo = sat[3];
    run->negated_min = sat[4];
#else
    run->read_unwritten = false;
    run->product_hi = run->product_lo = run->store_hi = run->store_lo = run->negated_min = 0;
#endif
  }
  return s;
}

template <class F>
CoefficientSet<F> run_coefficient_engine(const typename F::freq_t& fe, const CoreConfigT<F>& cfg,
                                         EngineRun* run = 0) {
  return run_coefficient_engine<F>(fe, no_correction<F>(), cfg, run);
}

}  // namespace atmd_hls
