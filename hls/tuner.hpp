// SPDX-License-Identifier: Apache-2.0
#pragma once
// The self-tuner in fixed point (C++14, synthesizable style): the algorithm
// of golden_model/controller/tuner.hpp (read its header for the why), step
// for step, in the core's units and formats. The HLS core runs it every
// sample (atmd_core.hpp: engagement, freeze, table load and save, and the
// slewed correction into each new set); the RTL core runs it too (rtl/atmd_tuner.sv).
//
// Hardware mapping. Three rates, three places:
//  * Per sample, on the fast path's multiply-accumulate unit
//    (rtl/atmd_fast_path.sv's 16 x 31 limb machine), after the DAC code is
//    out (the tuner is off the 200-clock latency path; ~600 of the period's
//    800 clocks are free): the sine/cosine source (quarter-wave table of 513
//    entries, linear interpolation: 2 small 15 x 21-bit products), the four
//    lock-in products a_f cos, a_f sin of the table and absorber
//    accelerations (a_f in lpf_state_t, Q4.44, as the low-pass delivers
//    it; 48 x 25 bits, 4 limb products each) and the absorber power a2^2
//    (48 x 48, 8 limb products): ~26 micro-ops, each product rounded once
//    into its accumulator. The phase accumulator at fe is 48-bit unsigned
//    turns (an adder); its increment round(fe Ts 2^48) and the period
//    round(fs / fe) depend on fe only and are recomputed when fe changes
//    (on the period meter's update: one product, one reciprocal).
//  * Per excitation period (~1 in 1000 samples; 2 wide products, 64 x 64):
//    the period phasors added into the lock-in sums (exact) and the table
//    phasor's |.|^2 into its sum; the growth reflex's block power test (one
//    92 x 32 product and a compare) at the end of each block.
//  * Per look (at doubling lock-in lengths, a few per second at most; the
//    coefficient engine's 64 x 16 multiplier and its reciprocal, ~40
//    products, 5 reciprocals and 2 square roots: ~650 engine clocks, less
//    than one control period): the lock-in sums, wide accumulators, are
//    first normalized by a power of two each (leading-one detect and barrel
//    shift: block floating point, exact up to one rounding into slow_t) so
//    that every engine operand is ~1 whatever the signal level; then
//    E = K S0 conj(D) / |D|^2 (cmul, cscale and one reciprocal, as
//    slow_math.hpp's cdiv), the noise ratio q = var(a1) / |a1|^2 =
//    (m Q - |S0|^2) / ((m - 1) |S0|^2) (the scale K cancels from
//    noise^2 / |E|^2: no tiny squared magnitudes are ever formed; noise is
//    reported as |E| sqrt(q)), the shrink 1 - c^2 q, the clamps and the
//    least-squares table update, all in slow_t (Q20.44) with slow_math.hpp's
//    operations. The square roots (|E| for the step clamp and the limit
//    logic, sqrt(q) for the reported noise) are bit-serial digit-by-digit
//    roots (no multiplier, 64 clocks). The RTL engine needs a normalize and
//    a square-root instruction for this (integration, not done here).
//
// Accuracy against the float tuner on the same inputs (tests/
// hls_tuner_test.cpp): the same looks and updates at the same samples;
// E within 1.7e-7 relative, the noise within 2.3e-8 of itself where it
// matters, the table within 6e-10 of the largest correction. The sine
// source's 1.3e-6 dominates (an exact sine makes it E 5e-10): its
// fundamental is a gain common to both channels and cancels in every ratio;
// what remains mixes each channel's content away from fe into its phasor.
//
// Arithmetic identical to the float tuner except where the float divides:
//  * "limited > samples / 100" is the exact integer test 100 limited > samples;
//  * the refused young lock-in's test (tuner.hpp, "Transients"), (since -
//    samples) Ts < holdoff_s, is the integer since < holdoff_samples +
//    samples (holdoff_samples = ceil(holdoff_s / Ts): the same verdict);
//  * u = (fe - lo) / bin is (fe - lo) inv_bin (inv_bin = 1 / bin_hz rounded,
//    exact for the default 0.5 Hz);
//  * E, q, the step's clamp factor, Dbeta = Im(d) / w_n and the split's
//    1 / (w0^2 + w1^2) use the engine's reciprocal (relative error < 2^-39).
// Where a decision could differ, and by how much the float value must sit
// at its threshold for it to: the shrink's c^2 q vs 1 (the noise budget
// above; the replays never came closer than 1.5 %); the reflex's growth
// (tuner_growth rounded to 2^-28); the window's edges, the quarter-bin
// restart and the bin position (fe within 2^-32 Hz); the period round(fs /
// fe) (fs / fe within 2^-39 of a half). Beyond the float: a look whose E
// exceeds slow_t (|E| > 5e5 core units) restarts as the float's non-finite
// E does; load_table() saturates entries to the table's bounds; "no
// previous measurement" is a flag, not the float's 1e300.
//
// Static bounds (the converter, host/tuner_config.hpp, refuses more):
// kTunerMaxBins bins, kTunerMaxPeriods periods per lock-in, kTunerMaxPeriodSamples
// samples per excitation period. Saturation everywhere, never wrap (the
// phase accumulator's modulo 2^48 is the turn itself; counters stop at
// their largest value). Debug
// state (saturation counts, the last look's intermediate values) only
// outside synthesis.
#include <stdint.h>

#include "atmd_formats.hpp"
#include "reciprocal.hpp"
#include "slow_math.hpp"

namespace atmd_hls {

const int kTunerMaxBins = 257;      // the float's validate(): <= 256 bin widths over the window
const int kTunerMaxPeriods = 4096;  // longest lock-in [periods]
const int kTunerMaxPeriodSamples = 4096;  // longest excitation period [samples] (12.2 Hz at 50 kHz)
const int kPhaseBits = 48;                // phase accumulator [turns 2^-48]
const int kSineIndexBits = 9;             // 512 intervals per quarter wave
const int kSineEntries = (1 << kSineIndexBits) + 1;
const int kSineFracBits = 32 - 2 - kSineIndexBits;  // interpolation fraction (21 bits)
const int kSineBits = 23;                           // table entries: Q1.23 raw (2^23 = 1.0)

// The tuner's own formats, next to the core's (atmd_formats.hpp).
struct TunerFormats {
  // Sine/cosine source output, Q2.23 (25 bits, a DSP input port): +-1 needs
  // the second integer bit; 23 fraction bits (1.2e-7) sit below the
  // interpolation error (1.18e-6, see kSineErrorBound).
  typedef ap_fixed<25, 2, AP_RND, AP_SAT> ref_t;
  // Phase increment per sample per Hz, Ts 2^48, UQ34.30: 5.6e9 at 20 us, up to
  // Ts = 61 us; 30 fraction bits make the increment's error 0.5 LSB of 2^-48
  // turns (the phase drifts < 2e-9 turns in 10^6 samples).
  typedef ap_ufixed<64, 34, AP_RND, AP_SAT> phase_rate_t;
  // One period's phasor sum a_f e^{-j phi}, Q17.47: at most
  // kTunerMaxPeriodSamples (2^12) samples of |a_f| < 8 FS is < 2^15; each
  // product rounded to 2^-47 (the inputs' 2^-44 LSB is 8 times coarser).
  typedef ap_fixed<64, 17, AP_RND, AP_SAT> acc_t;
  // Lock-in sums of the period phasors, Q29.47: kTunerMaxPeriods (2^12) of
  // them, < 2^27; same fraction bits as acc_t, so the sum is exact.
  typedef ap_fixed<76, 29, AP_RND, AP_SAT> sum_t;
  // Sum of |table phasor|^2, UQ46.78: < 2^33 per period times 2^12 periods;
  // each square rounded to 2^-78, so even a period phasor of 1e-6 (a table
  // signal of 2e-9 FS) keeps its square to 3e-12: the variance's
  // cancellation m Q - |S0|^2 keeps its digits.
  typedef ap_ufixed<124, 46, AP_RND, AP_SAT> sq_t;
  // Absorber power sum a_f^2 over a block (tuner_periods periods), UQ28.64:
  // < 64 per sample times 1000 x 4096 samples < 2^28; a power below 2^-65
  // FS^2 a sample rounds to zero (a block of it counts as "no motion"); 92
  // bits so that the product with growth_t stays within 124 bits.
  typedef ap_ufixed<92, 28, AP_RND, AP_SAT> power_t;
  // Growth factor tuner_growth, UQ4.28 (1 < g <= 10): its rounding (4e-9)
  // moves the reflex threshold by that much.
  typedef ap_ufixed<32, 4, AP_RND, AP_SAT> growth_t;
};

// The configuration, in core units (host/tuner_config.hpp computes it from
// the float ControllerConfig). With Cx = A_fs / (w0^2 F_fs) as in
// core_config.hpp: stiffness-like values are [N/m] Cx (the engine's gamma_n),
// beta-like values [Ns/m] w0 Cx (its beta_n), frequencies in Hz (freq_t).
template <class F>
struct TunerConfigT {
  typedef typename F::slow_t slow_t;
  typedef typename F::freq_t freq_t;
  bool enable;
  bool relative;                          // x2 - x1 (true) or x2
  TunerFormats::phase_rate_t phase_rate;  // Ts 2^48 [2^-48 turns / Hz]
  slow_t fs_hz;                           // 1 / Ts (the period: round(fs / fe))
  freq_t window_lo, window_hi, window_edge_tol;
  freq_t quarter_bin;             // tuner_bin_hz / 4: a lock-in restarts past it
  slow_t inv_bin;                 // 1 / tuner_bin_hz [1/Hz]
  uint16_t bins;                  // 2..kTunerMaxBins
  uint16_t periods;               // shortest lock-in, 2..1000
  uint16_t max_periods;           // longest, periods..kTunerMaxPeriods
  uint16_t settle_periods;        // 0..1000
  uint32_t holdoff_samples;       // reflex armed after this many engaged samples
  slow_t step;                    // tuner_step, (0, 1]
  slow_t noise_c2;                // atmd_tuner_gate_c2(tuner_noise_sigmas, tuner_periods)
  slow_t shrink_ratio;            // atmd_tuner_shrink_ratio: s^2 / c_m^2, [0, 1]
  slow_t max_step;                // tuner_max_step_rel k2 Cx
  slow_t max_s;                   // tuner_max_rel k2 Cx
  slow_t max_b;                   // tuner_max_rel k2 / (2 pi f_hi) w0 Cx
  slow_t reflex_beta;             // tuner_reflex_beta_rel guard_c2 w0 Cx
  TunerFormats::growth_t growth;  // tuner_growth
  slow_t k2_n, m2_n, c2_n;        // as core_config.hpp (c2_n: the guard's c2)
  // The core's slew of the correction in force (atmd_core.hpp, as the float
  // controller's slew_budget): tuner_slew_rel_per_s k2 Ts Cx, the distance
  // |Ds + j w_n Dbeta_n| the correction may move per control period
  // [gamma_n units], Q20.44 (7.2e-5 on the rig: 1.3e9 LSB).
  slow_t slew_step;
};
typedef TunerConfigT<DefaultFormats> TunerConfig;

// One control period's inputs.
template <class F>
struct TunerSampleT {
  typename F::lpf_state_t table_a, absorber_a;  // low-pass outputs [FS], Q4.44
  typename F::freq_t fe;                        // the estimate in force [Hz]
  bool engaged;       // window on, ramp at 1, reference present, no fault, settled
  bool limited;       // the current limit clipped the command this period
  bool beta_clamped;  // the set in force has beta on the guard's bound
};

// One table entry: the correction added to the design stiffness (gamma_n
// units) and to beta (beta_n units), both slow_t (Q20.44, +-524288: the
// engine adds them in its own format; the rig's bound 0.4 k2 is 14.4 core
// units, resolved to 6e-14, i.e. 6e-11 N/m).
template <class F>
struct TunerBinT {
  typename F::slow_t stiffness, beta;
};

namespace tuner_detail {

__extension__ typedef __int128 wide_t;
__extension__ typedef unsigned __int128 uwide_t;

// Round-to-nearest of n / d for d > 0 (compile-time table generation only).
constexpr int64_t rdiv(int64_t n, int64_t d) {
  return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

// sin((pi/2) i / 512) in Q1.23, generated at compile time from integers:
// Taylor series to x^19 in Q30 (x <= pi/2: each term's rounding 1e-9, the
// truncation 1e-18), then rounded to 23 fraction bits. Entry 513 repeats 512
// so the interpolation at exactly a quarter turn reads a valid neighbour.
struct SineTable {
  uint32_t v[kSineEntries + 1];
  constexpr SineTable() : v() {
    const int64_t kHalfPiQ30 = 1686629713LL;  // round(pi / 2 2^30)
    for (int i = 0; i < kSineEntries; ++i) {
      const int64_t x = rdiv(kHalfPiQ30 * i, kSineEntries - 1);
      const int64_t x2 = rdiv(x * x, int64_t(1) << 30);
      int64_t t = x, s = x;
      for (int k = 1; k <= 9; ++k) {
        t = rdiv(-rdiv(t * x2, int64_t(1) << 30), int64_t(2 * k) * (2 * k + 1));
        s += t;
      }
      const int64_t e = rdiv(s, int64_t(1) << (30 - kSineBits));
      v[i] = static_cast<uint32_t>(e < 0 ? 0 : e);
    }
    v[kSineEntries] = v[kSineEntries - 1];
  }
};
constexpr SineTable kSine{};

// sin(u (pi/2) / 2^30) for u in [0, 2^30], Q1.23 raw: table and linear
// interpolation (one 15 x 21-bit product, rounded half up).
inline int64_t quarter_sine(uint32_t u) {
#pragma HLS INLINE
  const uint32_t idx = u >> kSineFracBits;
  const int64_t frac = static_cast<int64_t>(u & ((uint32_t(1) << kSineFracBits) - 1));
  const int64_t y0 = kSine.v[idx], y1 = kSine.v[idx + 1];
  return y0 + (((y1 - y0) * frac + (int64_t(1) << (kSineFracBits - 1))) >> kSineFracBits);
}

// Position of the leading one of x (> 0), 0..127; -1 for 0. A priority encoder.
inline int leading_one(uwide_t x) {
#pragma HLS INLINE
  int p = -1;
LEADING_ONE:
  for (int b = 0; b < 128; ++b)
    if (((x >> b) & 1) != 0) p = b;
  return p;
}

// raw 2^sh into a T raw value: left shifts saturate, right shifts round half up.
template <class T>
inline int64_t shift_raw(wide_t raw, int sh, bool* sat) {
#pragma HLS INLINE
  const int W = T::width;
  const wide_t max = (wide_t(1) << (W - 1)) - 1, min = -max - 1;
  wide_t r;
  if (sh >= 0) {
    // |raw| 2^sh must stay below 2^(W-1).
    const bool over =
        sh >= W - 1 ? raw != 0
                    : (raw >= (wide_t(1) << (W - 1 - sh)) || raw < -(wide_t(1) << (W - 1 - sh)));
    r = over ? (raw > 0 ? max : min)
             : raw * (wide_t(1) << sh);  // not raw << sh: UB for raw < 0 in C++14
    if (over) *sat = true;
  } else {
    const int s = -sh;
    r = s >= 126 ? wide_t(0) : ((raw + (wide_t(1) << (s - 1))) >> s);
    if (r > max || r < min) {
      *sat = true;
      r = r > max ? max : min;
    }
  }
  return static_cast<int64_t>(r);
}

// x 2^k in S (rounded once, saturated), for any ap_[u]fixed X up to 124 bits.
template <class S, class X>
inline S scale_pow2(const X& x, int k, bool* sat) {
#pragma HLS INLINE
  const int fs = S::width - S::iwidth, fx = X::width - X::iwidth;
  return atmd_from_raw<S>(shift_raw<S>(static_cast<wide_t>(atmd_raw(x)), k + fs - fx, sat));
}

// Block floating point: (re, im) = (out.re, out.im) 2^e with the larger
// magnitude of out in [1, 2] (rounding may reach 2). False (out 0, e 0) if
// both are zero.
template <class S, class X>
inline bool normalize(const X& re, const X& im, cplx<S>* out, int* e) {
#pragma HLS INLINE
  const int fs = S::width - S::iwidth, fx = X::width - X::iwidth;
  const wide_t r = static_cast<wide_t>(atmd_raw(re)), i = static_cast<wide_t>(atmd_raw(im));
  const uwide_t ar = static_cast<uwide_t>(r < 0 ? -r : r),
                ai = static_cast<uwide_t>(i < 0 ? -i : i);
  const int p = leading_one(ar > ai ? ar : ai);
  if (p < 0) {
    out->re = 0;
    out->im = 0;
    *e = 0;
    return false;
  }
  bool sat = false;  // cannot: the larger lands in [1, 2]
  out->re = atmd_from_raw<S>(shift_raw<S>(r, fs - p, &sat));
  out->im = atmd_from_raw<S>(shift_raw<S>(i, fs - p, &sat));
  *e = p - fx;
  return true;
}

// sqrt(x) for x >= 0 in S, rounded to nearest: digit-by-digit on the raw
// value times 2^F (64 steps of shift, compare, subtract; no multiplier).
template <class S>
inline S sqrt_fixed(const S& x) {
#pragma HLS INLINE
  const int fs = S::width - S::iwidth;
  const int64_t raw = static_cast<int64_t>(atmd_raw(x));
  if (raw <= 0) return S(0);
  const uwide_t rad = static_cast<uwide_t>(raw) << fs;
  uwide_t rem = 0, root = 0;
SQRT_DIGITS:
  for (int i = 63; i >= 0; --i) {
    rem = (rem << 2) | ((rad >> (2 * i)) & 3);
    const uwide_t trial = (root << 2) | 1;
    if (rem >= trial) {
      rem -= trial;
      root = (root << 1) | 1;
    } else {
      root <<= 1;
    }
  }
  if (rem > root) ++root;  // (root + 1/2)^2 = root^2 + root + 1/4
  return atmd_from_raw<S>(static_cast<int64_t>(root));
}

// |x| for x in S without forming a squared magnitude beyond S's range.
template <class S>
inline S cmag(const cplx<S>& x, bool* sat) {
#pragma HLS INLINE
  cplx<S> n;
  int e = 0;
  if (!normalize(x.re, x.im, &n, &e)) return S(0);
  const S m2 = S(n.re * n.re) + S(n.im * n.im);  // [1, 8]
  return scale_pow2<S>(sqrt_fixed(m2), e, sat);
}

}  // namespace tuner_detail

// The sine/cosine source: phase in 2^-32 turns (the accumulator's top 32
// bits). Worst-case error against the exact sine, kSineErrorBound 2^-23
// units: linear interpolation (pi/2 / 512)^2 / 8 = 1.18e-6 (the chord lies
// below the arc), table rounding 0.5 LSB, interpolation rounding 0.5 LSB:
// 1.18e-6 + 1.2e-7 = 1.30e-6, stated as 11 LSB of 2^-23 (1.31e-6).
const int kSineErrorBoundLsb = 11;
struct SinCos {
  TunerFormats::ref_t s, c;
};
inline SinCos sincos_turns(uint32_t p) {
#pragma HLS INLINE
  typedef TunerFormats::ref_t R;
  const uint32_t kQuarter = uint32_t(1) << 30;
  const uint32_t q = p >> 30, r = p & (kQuarter - 1);
  // sin: rising in quadrants 0 and 2, falling in 1 and 3; negative in 2, 3.
  const int64_t s = tuner_detail::quarter_sine((q & 1) ? kQuarter - r : r);
  // cos(p) = sin(p + quarter): quadrant q + 1.
  const int64_t c = tuner_detail::quarter_sine((q & 1) ? r : kQuarter - r);
  SinCos o;
  o.s = atmd_from_raw<R>(q >= 2 ? -s : s);
  o.c = atmd_from_raw<R>((q == 1 || q == 2) ? -c : c);
  return o;
}

template <class F>
class TunerT {
 public:
  typedef typename F::slow_t S;
  typedef typename F::freq_t freq_t;
  typedef cplx<S> C;
  typedef TunerFormats::acc_t acc_t;
  typedef TunerFormats::sum_t sum_t;
  typedef TunerFormats::sq_t sq_t;
  typedef TunerFormats::power_t power_t;

  // Disabled, two empty bins: a core state before its first configure().
  TunerT() : TunerT(disabled_config()) {}
  explicit TunerT(const TunerConfigT<F>& cfg) : cfg_(cfg), bins_(bins_of(cfg)) {
    clear_bins();
    frozen_ = false;
    phase_ = 0;
    reflexes_ = updates_ = looks_ = 0;
    engaged_samples_ = 0;
    since_event_ = 0;
    prev_none_ = true;
    prev_error_ = 0;
    last_step_ = 0;
    last_error_.re = last_error_.im = 0;
    last_noise_ = 0;
    fe_start_ = 0;
    period_n_ = 0;
    cached_ = false;
    cached_fe_ = 0;
    inc_ = 0;
    period_ = 0;
#ifndef __SYNTHESIS__
    debug_ = Debug();
#endif
    restart(0);
  }

  // A new configuration: the table is kept if its bin count still fits.
  void configure(const TunerConfigT<F>& cfg) {
    cfg_ = cfg;
    cached_ = false;
    if (bins_ != bins_of(cfg)) {
      bins_ = bins_of(cfg);
      clear_bins();
    }
    restart(0);
  }
  void reset_to_design() {
    clear_bins();
    prev_none_ = true;
    restart(0);
  }
  void set_frozen(bool frozen) {
    frozen_ = frozen;
    prev_none_ = true;
    restart(0);
  }
  bool frozen() const { return frozen_; }
  int bins() const { return bins_; }
  TunerBinT<F> bin(int i) const {
    TunerBinT<F> b;
    b.stiffness = stiff_at(i);
    b.beta = beta_at(i);
    return b;
  }
  // Save: n entries into out; false (nothing written) unless n == bins().
  bool save_table(TunerBinT<F>* out, int n) const {
    if (n != bins_) return false;
  SAVE:
    for (int i = 0; i < kTunerMaxBins; ++i)
      if (i < bins_) out[i] = bin(i);
    return true;
  }
  // Load: false (table unchanged) unless n == bins(); entries saturate to the
  // table's bounds (a host value beyond them is what a clamp would make it).
  bool load_table(const TunerBinT<F>* in, int n) {
    if (n != bins_) return false;
  LOAD:
    for (int i = 0; i < kTunerMaxBins; ++i) {
      if (i >= bins_) continue;
      stiff_[i] = clamp(in[i].stiffness, cfg_.max_s);
      beta_[i] = clamp(in[i].beta, cfg_.max_b);
      floor_[i] = no_floor();
      learned_[i] = true;
    }
    restart(0);
    return true;
  }
  // Load one bin (TUNER_CTRL's load command in the RTL): false, nothing done
  // (no restart), for a bin at or past bins(); else as load_table() does for
  // each. A bin not loaded yet keeps reading as before (the fill while not
  // learned), so a table restored bin by bin between steps ends equal to
  // load_table()'s.
  bool load_bin(int i, const TunerBinT<F>& b) {
    if (i < 0 || i >= bins_) return false;
    stiff_[i] = clamp(b.stiffness, cfg_.max_s);
    beta_[i] = clamp(b.beta, cfg_.max_b);
    floor_[i] = no_floor();
    learned_[i] = true;
    restart(0);
    return true;
  }
  // The correction at fe (what the engine adds to its design set): linear
  // between the two bins around fe, clamped to the end bins.
  TunerBinT<F> correction_at(const freq_t& fe) const {
    TunerBinT<F> r;
    if (!cfg_.enable) {
      r.stiffness = 0;
      r.beta = 0;
      return r;
    }
    int i = 0;
    S w = 0;
    locate(fe, &i, &w);
    r.stiffness = stiff_at(i) + S(w * S(stiff_at(i + 1) - stiff_at(i)));
    r.beta = beta_at(i) + S(w * S(beta_at(i + 1) - beta_at(i)));
    return r;
  }

  uint32_t updates() const { return updates_; }
  uint32_t reflexes() const { return reflexes_; }
  uint32_t looks() const { return looks_; }  // measurements of E completed
  C last_error() const { return last_error_; }
  S last_noise() const { return last_noise_; }

#ifndef __SYNTHESIS__
  // Host-side view of the last look and the saturations met (tests).
  struct Debug {
    S q, shrink, magnitude;  // noise ratio var/|a1|^2, the step's shrink, |E|
    bool was_limited;
    uint32_t periods;              // the lock-in's length at the last look
    long look_saturations;         // looks whose E saturated (treated as the float's non-finite)
    long accumulator_saturations;  // periods that ended with an accumulator or sum at its bound
    TunerSampleT<F> last_input;    // the last step's sample (replays: testbench/rtl_tuner_test.cpp)
    long steps;                    // step() calls
  };
  const Debug& debug() const { return debug_; }
  uint64_t phase() const { return phase_; }  // the phase accumulator (tests craft rounding ties)
#endif

  // One control period; true when the table changed (a new set is due).
  bool step(const TunerSampleT<F>& in) {
#ifndef __SYNTHESIS__
    debug_.last_input = in;
    ++debug_.steps;
#endif
    if (!cfg_.enable) return false;
    const freq_t fe = in.fe;
    const bool inside = fe >= freq_t(cfg_.window_lo - cfg_.window_edge_tol) &&
                        fe <= freq_t(cfg_.window_hi + cfg_.window_edge_tol);
    if (inside) refresh_rate(fe);
    const uint32_t period = inside ? period_ : 0;
    if (frozen_ || !in.engaged || !inside) {
      restart(cfg_.settle_periods * period);
      engaged_samples_ = 0;
      return false;
    }
    if (engaged_samples_ < 0xffffffffu) ++engaged_samples_;
    if (since_event_ < 0xffffffffu) ++since_event_;
    phase_ = (phase_ + inc_) & ((uint64_t(1) << kPhaseBits) - 1);
    if (settle_ > 0) {
      --settle_;
      return false;
    }
    if (n_ == 0 && periods_ == 0) {
      fe_start_ = fe;
      period_n_ = period;
    } else {
      const freq_t df = fe - fe_start_;
      if (df > cfg_.quarter_bin || freq_t(-df) > cfg_.quarter_bin) {
        restart(cfg_.settle_periods * period);
        return false;
      }
    }
    if (in.limited) ++limited_;
    ++samples_;
    // --- per sample: the fast path's multiplier ---
    const SinCos r = sincos_turns(static_cast<uint32_t>(phase_ >> (kPhaseBits - 32)));
    acc_[0].re = acc_[0].re + acc_t(in.table_a * r.c);
    acc_[0].im = acc_[0].im - acc_t(in.table_a * r.s);
    acc_[1].re = acc_[1].re + acc_t(in.absorber_a * r.c);
    acc_[1].im = acc_[1].im - acc_t(in.absorber_a * r.s);
    block_power_ = block_power_ + power_t(in.absorber_a * in.absorber_a);
    if (++n_ < period_n_) return false;
    // --- per period ---
  SUMS:
    for (int k = 0; k < 2; ++k) {
      sum_[k].re = sum_[k].re + acc_[k].re;
      sum_[k].im = sum_[k].im + acc_[k].im;
    }
    table_sq_ = table_sq_ + sq_t(sq_t(acc_[0].re * acc_[0].re) + sq_t(acc_[0].im * acc_[0].im));
#ifndef __SYNTHESIS__
    if (at_bound(acc_[0].re) || at_bound(acc_[0].im) || at_bound(acc_[1].re) ||
        at_bound(acc_[1].im) || at_bound(sum_[0].re) || at_bound(sum_[0].im) ||
        at_bound(sum_[1].re) || at_bound(sum_[1].im) || at_bound(table_sq_) ||
        at_bound(block_power_))
      ++debug_.accumulator_saturations;
#endif
    acc_[0].re = acc_[0].im = acc_[1].re = acc_[1].im = 0;
    n_ = 0;
    ++periods_;
    if (++block_n_ == cfg_.periods) {  // a block of tuner_periods periods
      block_n_ = 0;
      ++blocks_;
      if (prev_block_power_ == 0) prev_block_power_ = block_power_;
      const bool growing = block_power_ > prev_block_power_ * cfg_.growth;
      block_power_ = 0;
      if (growing) return add_damping(fe_start_, period);
      // Looks at 1, 2, 4, ... blocks (doubling lengths).
      if ((blocks_ & (blocks_ - 1)) == 0) return look(period, in.beta_clamped);
    }
    return false;
  }

 private:
#ifndef __SYNTHESIS__
  // A value on its format's largest or smallest code (saturated, host check).
  template <class X>
  static bool at_bound(const X& x) {
    typedef decltype(atmd_raw(x)) raw_t;
    const bool sgn = static_cast<raw_t>(-1) < static_cast<raw_t>(0);
    const tuner_detail::wide_t r = static_cast<tuner_detail::wide_t>(atmd_raw(x));
    const tuner_detail::wide_t max = (tuner_detail::wide_t(1) << (X::width - (sgn ? 1 : 0))) - 1;
    return r == max || (sgn && r == -max - 1);
  }
#endif
  static void count(uint32_t* c) {  // event counters saturate (status registers)
    if (*c != 0xffffffffu) ++*c;
  }
  static TunerConfigT<F> disabled_config() {
    TunerConfigT<F> c = TunerConfigT<F>();
    c.enable = false;
    c.bins = 2;
    return c;
  }
  static int bins_of(const TunerConfigT<F>& c) {
    return c.bins < 2 ? 2 : (c.bins > kTunerMaxBins ? kTunerMaxBins : c.bins);
  }
  static S no_floor() { return atmd_from_raw<S>(-(tuner_detail::wide_t(1) << (S::width - 1))); }
  static S clamp(const S& x, const S& bound) {
    if (x > bound) return bound;
    if (x < S(-bound)) return S(-bound);
    return x;
  }
  void clear_bins() {
  CLEAR:
    for (int i = 0; i < kTunerMaxBins; ++i) {
      stiff_[i] = 0;
      beta_[i] = 0;
      floor_[i] = no_floor();
      learned_[i] = false;
    }
    fill_stiff_ = 0;
    fill_beta_ = 0;
  }
  // A bin not written since the last clear reads as the fill (the bin nearer
  // fe of the last pair written: golden_model/controller/tuner.hpp).
  S stiff_at(int i) const { return learned_[i] ? stiff_[i] : fill_stiff_; }
  S beta_at(int i) const { return learned_[i] ? beta_[i] : fill_beta_; }
  // Before a write: the bin takes its value as read and is learned from here.
  void learn(int i) {
    stiff_[i] = stiff_at(i);
    beta_[i] = beta_at(i);
    learned_[i] = true;
  }
  // After a pair's writes (both read the fill as it was): the bin nearer fe.
  void set_fill(int i0, const S& w) {
    const int i = w < ratio<S>(1, 2) ? i0 : i0 + 1;
    fill_stiff_ = stiff_[i];
    fill_beta_ = beta_[i];
  }
  void restart(uint32_t settle) {
    since_event_ = 0;
    acc_[0].re = acc_[0].im = acc_[1].re = acc_[1].im = 0;
    sum_[0].re = sum_[0].im = sum_[1].re = sum_[1].im = 0;
    table_sq_ = 0;
    block_power_ = prev_block_power_ = 0;
    limited_ = samples_ = 0;
    n_ = periods_ = 0;
    block_n_ = blocks_ = 0;
    settle_ = settle;
  }
  // A fresh lock-in that is not an event (the noise gate's own restarts):
  // the time since the last event goes on.
  void look_again() { restart_after_step(0); }
  // After the tuner's own step (an update or a reflex): settle and a fresh
  // lock-in, no event either.
  void restart_after_step(uint32_t settle) {
    const uint32_t since = since_event_;
    restart(settle);
    since_event_ = since;
  }
  // On an fe update (not per sample in hardware): the phase increment
  // round(fe Ts 2^48) and the period round(fs / fe).
  void refresh_rate(const freq_t& fe) {
    if (cached_ && fe == cached_fe_) return;
    cached_ = true;
    cached_fe_ = fe;
    const ap_ufixed<kPhaseBits, kPhaseBits, AP_RND, AP_SAT> inc = fe * cfg_.phase_rate;
    inc_ = static_cast<uint64_t>(atmd_raw(inc));
    bool bad = false;
    const S p = cfg_.fs_hz * reciprocal(S(fe), &bad);
    const ap_ufixed<16, 16, AP_RND, AP_SAT> n = p;
    period_ = static_cast<uint32_t>(atmd_raw(n));
  }
  // The bin below fe and the weight of the one above (fe clamped to the table).
  void locate(const freq_t& fe, int* i, S* w) const {
    const S top = S(bins_ - 1);
    S u = S(S(fe) - S(cfg_.window_lo)) * cfg_.inv_bin;
    if (u < 0) u = 0;
    if (u > top) u = top;
    int k = u.to_int();
    if (k > bins_ - 2) k = bins_ - 2;
    *i = k;
    *w = u - S(k);
  }
  bool add_damping(const freq_t& fe, uint32_t period) {
    restart_after_step(cfg_.settle_periods * period);
    if (engaged_samples_ < cfg_.holdoff_samples) return false;
    int i0 = 0;
    S w = 0;
    locate(fe, &i0, &w);
    bool moved = false;
  REFLEX:
    for (int k = 0; k < 2; ++k) {
      const int i = i0 + k;
      learn(i);
      S b = beta_[i] + cfg_.reflex_beta;
      if (b > cfg_.max_b) b = cfg_.max_b;
      moved = moved || b != beta_[i];
      beta_[i] = b;
      if (b > floor_[i]) floor_[i] = b;
    }
    set_fill(i0, w);
    if (moved) count(&reflexes_);
    return moved;
  }

  // --- per look: the coefficient engine's multiplier and reciprocal ---
  bool look(uint32_t period, bool beta_clamped) {
    using tuner_detail::cmag;
    using tuner_detail::normalize;
    using tuner_detail::scale_pow2;
    using tuner_detail::sqrt_fixed;
    const bool last_look = 2u * periods_ > cfg_.max_periods;
    // The denominator's phasor: A2 - A1 (relative) or A2, as lock-in sums
    // (the 1/m of the means cancels in every ratio below).
    sum_t dre = sum_[1].re, dim = sum_[1].im;
    if (cfg_.relative) {
      dre = sum_[1].re - sum_[0].re;
      dim = sum_[1].im - sum_[0].im;
    }
    C dn, s0n;
    int ed = 0, e0 = 0;
    if (!normalize(dre, dim, &dn, &ed)) return false;  // absorber still: nothing to learn
    const bool table_moves = normalize(sum_[0].re, sum_[0].im, &s0n, &e0);
    // K: E = K A1 / (A2 - A1) or K A1 / A2.
    const S wn = S(fe_start_) * ratio<S>(1, 50);
    C K;
    if (cfg_.relative) {
      K.re = cfg_.m2_n * S(wn * wn);
      K.im = 0;
    } else {
      K.re = cfg_.k2_n;
      K.im = wn * cfg_.c2_n;
    }
    bool bad = false, sat = false;
    C dc;
    dc.re = dn.re;
    dc.im = -dn.im;
    const S inv_d2 = reciprocal(S(S(dn.re * dn.re) + S(dn.im * dn.im)), &bad);  // [1, 8]
    const C en = cmul(K, cscale(cmul(s0n, dc), inv_d2));                        // E 2^(ed - e0)
    C e;
    e.re = scale_pow2<S>(en.re, e0 - ed, &sat);
    e.im = scale_pow2<S>(en.im, e0 - ed, &sat);
    const S mag = scale_pow2<S>(cmag(en, &sat), e0 - ed, &sat);
    // Noise ratio q = var(a1) / |a1|^2 from S0 and Q normalized together
    // (Q by 2^-2 e0); a saturated Q means q far above any 1 / c^2.
    S q = 0;
    if (table_moves && periods_ > 1) {
      bool qsat = false;
      const S qn = scale_pow2<S>(table_sq_, -2 * e0, &qsat);
      const S s02 = S(s0n.re * s0n.re) + S(s0n.im * s0n.im);
      S num = S(qn * periods_) - s02;
      if (num < 0) num = 0;
      q = num * reciprocal(S(s02 * (periods_ - 1)), &bad);
    }
    if (sat || bad) {
#ifndef __SYNTHESIS__
      ++debug_.look_saturations;
#endif
      restart(cfg_.settle_periods * period);
      return false;
    }
    last_error_ = e;
    last_noise_ = mag * sqrt_fixed(q);
    count(&looks_);
    // The gate decides with c_m^2 (x = c_m^2 q < 1); a look that passes
    // moves by the step shrunk by 1 - s^2 q (s = tuner_shrink_sigmas,
    // atmd_units.h).
    S shrink = 0;
    if (table_moves) {
      const S x = cfg_.noise_c2 * q;
      shrink = x >= S(1) ? S(0) : S(S(1) - S(cfg_.shrink_ratio * x));
    }
    const bool was_limited = uint64_t(limited_) * 100u > uint64_t(samples_);
#ifndef __SYNTHESIS__
    debug_.q = q;
    debug_.shrink = shrink;
    debug_.magnitude = mag;
    debug_.was_limited = was_limited;
    debug_.periods = periods_;
#endif
    if (shrink == 0) {
      if (was_limited) return add_damping(fe_start_, period);
      // Longest lock-in, or one that began within the holdoff after an
      // event (its start in the transient, tuner.hpp): a fresh lock-in.
      // 64 bits: holdoff + samples may pass 2^32 (no wrap).
      const bool young = uint64_t(since_event_) < uint64_t(cfg_.holdoff_samples) + samples_;
      if (last_look || young) look_again();
      return false;
    }
    restart_after_step(cfg_.settle_periods * period);
    const bool prev_none = prev_none_;
    const S prev = prev_error_;
    prev_none_ = false;
    prev_error_ = mag;
    if (was_limited && !(prev_none || S(prev - mag) >= S(last_step_ * ratio<S>(1, 5)))) {
      prev_none_ = prev_none;
      prev_error_ = prev;
      return add_damping(fe_start_, period);
    }
    // d = -step shrink E, clamped to max_step.
    const S k = cfg_.step * shrink;
    C d = cscale(e, S(-k));
    S dmag = k * mag;
    if (dmag > cfg_.max_step) {
      d = cscale(d, S(cfg_.max_step * reciprocal(dmag, &bad)));
      dmag = cfg_.max_step;
    }
    last_step_ = dmag;
    S d_beta = d.im * reciprocal(wn, &bad);  // Dbeta_n = Im(d) / w_n
    if (beta_clamped && d_beta < 0) d_beta = 0;
    if (was_limited && d_beta < 0) d_beta = 0;
    // Least-squares split: the interpolated value at fe moves by exactly d;
    // a pair with a bin not learned shifts both by d (float tuner.cpp).
    int i0 = 0;
    S w = 0;
    locate(fe_start_, &i0, &w);
    const S w0 = S(1) - w;
    const S inv_norm = reciprocal(S(S(w0 * w0) + S(w * w)), &bad);  // norm in [1/2, 1]
    S f[2];
    f[0] = w0 * inv_norm;
    f[1] = w * inv_norm;
    if (!learned_[i0] || !learned_[i0 + 1]) f[0] = f[1] = S(1);
  SPLIT:
    for (int j = 0; j < 2; ++j) {
      const int i = i0 + j;
      learn(i);
      stiff_[i] = clamp(S(stiff_[i] + S(f[j] * d.re)), cfg_.max_s);
      S b = clamp(S(beta_[i] + S(f[j] * d_beta)), cfg_.max_b);
      if (b < floor_[i]) b = floor_[i];
      beta_[i] = b;
    }
    set_fill(i0, w);
    count(&updates_);
    return true;
  }

  TunerConfigT<F> cfg_;
  int bins_;
  S stiff_[kTunerMaxBins], beta_[kTunerMaxBins];
  bool learned_[kTunerMaxBins];  // written since the last clear (the RTL's valid bits)
  S fill_stiff_, fill_beta_;     // what a bin not learned reads as
  // Per bin, the damping a growth reflex found missing (tuner.hpp): a Newton
  // step does not take it back. no_floor(): none.
  S floor_[kTunerMaxBins];
  bool frozen_;
  uint64_t phase_;  // [2^-48 turns]
  cplx<acc_t> acc_[2];
  cplx<sum_t> sum_[2];
  sq_t table_sq_;
  power_t block_power_, prev_block_power_;
  uint32_t limited_, samples_;
  uint32_t engaged_samples_;
  uint32_t since_event_;  // engaged samples since the last restart for a cause (an event)
  uint32_t reflexes_, updates_, looks_;
  bool prev_none_;  // no completed measurement since the last freeze/reset
  S prev_error_, last_step_;
  uint32_t n_, period_n_, periods_, settle_, block_n_, blocks_;
  freq_t fe_start_;
  C last_error_;
  S last_noise_;
  bool cached_;
  freq_t cached_fe_;
  uint64_t inc_;
  uint32_t period_;
#ifndef __SYNTHESIS__
  Debug debug_;
#endif
};

typedef TunerT<DefaultFormats> Tuner;

}  // namespace atmd_hls
