// SPDX-License-Identifier: Apache-2.0
#include "controller/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "atmd_units.h"
#include "io/errors.hpp"

namespace atmd {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The bin below fe and the weight of the one above it (fe clamped to the table).
struct BinPosition {
  int i;
  double w;
};
BinPosition locate(const ControllerConfig& c, int n, double fe) {
  const double u = std::clamp((fe - c.window_lo_hz) / c.tuner_bin_hz, 0.0, double(n - 1));
  const int i = std::min(static_cast<int>(u), n - 2);
  return {i, u - i};
}
// The bound on a learned stiffness, tuner_max_rel k2, and on a learned
// beta: that much stiffness at the window's top.
double stiffness_bound(const ControllerConfig& c) { return c.tuner_max_rel * c.k2; }
double beta_bound(const ControllerConfig& c) {
  return stiffness_bound(c) / (kTwoPi * c.window_hi_hz);
}
}  // namespace

constexpr double kNoFloor = -std::numeric_limits<double>::infinity();

double correction_distance(const TunerCorrection& a, const TunerCorrection& b, double fe) {
  return std::hypot(b.stiffness - a.stiffness, kTwoPi * fe * (b.beta - a.beta));
}

Tuner::Tuner(const ControllerConfig& cfg)
    : cfg_(&cfg),
      bins_(bins_for(cfg)),
      learned_(bins_.size(), 0),
      beta_floor_(bins_.size(), kNoFloor) {
  restart_measurement(0);
}

TunerCorrection& Tuner::write_bin(int i) {
  if (!learned_[i]) bins_[i] = fill_;
  learned_[i] = 1;
  return bins_[i];
}

// After a pair's writes, so that both read the fill as it was.
void Tuner::set_fill(int i0, double w) { fill_ = bins_[w < 0.5 ? i0 : i0 + 1]; }

std::vector<TunerCorrection> Tuner::table() const {
  std::vector<TunerCorrection> t(bins_.size());
  for (size_t i = 0; i < t.size(); ++i) t[i] = bin(static_cast<int>(i));
  return t;
}

int Tuner::bins_for(const ControllerConfig& c) const {
  return std::max(
      2,
      static_cast<int>(std::ceil((c.window_hi_hz - c.window_lo_hz) / c.tuner_bin_hz - 1e-9)) + 1);
}

void Tuner::retune(const ControllerConfig& cfg) {
  cfg_ = &cfg;
  if (static_cast<int>(bins_.size()) != bins_for(cfg)) {
    bins_.assign(bins_for(cfg), {});
    learned_.assign(bins_.size(), 0);
    fill_ = {};
    beta_floor_.assign(bins_.size(), kNoFloor);
  }
  restart_measurement(0);
}

void Tuner::reset_to_design() {
  std::fill(bins_.begin(), bins_.end(), TunerCorrection{});
  std::fill(learned_.begin(), learned_.end(), 0);
  fill_ = {};
  std::fill(beta_floor_.begin(), beta_floor_.end(), kNoFloor);
  prev_error_ = 1e300;
  restart_measurement(0);
}

void Tuner::set_frozen(bool frozen) {
  frozen_ = frozen;
  prev_error_ = 1e300;
  restart_measurement(0);
}

void Tuner::load_table(const std::vector<TunerCorrection>& bins) {
  if (bins.size() != bins_.size())
    throw InputError("tuner table has " + std::to_string(bins.size()) + " bins, the window needs " +
                     std::to_string(bins_.size()));
  for (const TunerCorrection& b : bins)
    if (!std::isfinite(b.stiffness) || !std::isfinite(b.beta))
      throw InputError("tuner table entry is not finite");
  bins_ = bins;
  std::fill(learned_.begin(), learned_.end(), 1);
  std::fill(beta_floor_.begin(), beta_floor_.end(), kNoFloor);
  restart_measurement(0);
}

void Tuner::load_bin(int i, const TunerCorrection& b) {
  if (i < 0 || i >= static_cast<int>(bins_.size()))
    throw InputError("tuner bin " + std::to_string(i) + " is outside the table's " +
                     std::to_string(bins_.size()) + " bins");
  if (!std::isfinite(b.stiffness) || !std::isfinite(b.beta))
    throw InputError("tuner table entry is not finite");
  const ControllerConfig& c = *cfg_;
  const double max_s = stiffness_bound(c), max_b = beta_bound(c);
  const auto k = static_cast<size_t>(i);
  bins_[k] = {std::clamp(b.stiffness, -max_s, max_s), std::clamp(b.beta, -max_b, max_b)};
  learned_[k] = 1;
  beta_floor_[k] = kNoFloor;
  restart_measurement(0);
}

TunerCorrection Tuner::correction_at(double fe) const {
  if (!cfg_->tuner_enable) return {};
  const BinPosition p = locate(*cfg_, static_cast<int>(bins_.size()), fe);
  const TunerCorrection& a = bin(p.i);
  const TunerCorrection& b = bin(p.i + 1);
  return {a.stiffness + p.w * (b.stiffness - a.stiffness), a.beta + p.w * (b.beta - a.beta)};
}

void Tuner::restart_measurement(long settle) {
  since_event_ = 0;
  acc_[0] = acc_[1] = sum_[0] = sum_[1] = {};
  table_sq_ = 0.0;
  block_power_ = prev_block_power_ = 0.0;
  limited_ = 0;
  samples_ = 0;
  n_ = 0;
  periods_ = 0;
  settle_ = settle;
}

void Tuner::look_again() { restart_after_step(0); }

void Tuner::restart_after_step(long settle) {
  const long since = since_event_;
  restart_measurement(settle);
  since_event_ = since;
}

bool Tuner::add_damping(double fe, long period) {
  const ControllerConfig& c = *cfg_;
  restart_after_step(static_cast<long>(c.tuner_settle_periods) * period);
  // Not right after engaging: the absorber's motion grows then by design
  // while the ATMD takes the vibration over, and the window's ramp-in may
  // touch the limit.
  if (static_cast<double>(engaged_samples_) * c.Ts < c.tuner_reflex_holdoff_s) return false;
  const BinPosition p = locate(c, static_cast<int>(bins_.size()), fe);
  const double max_b = beta_bound(c);
  bool moved = false;
  for (int i : {p.i, p.i + 1}) {
    TunerCorrection& x = write_bin(i);
    const double b = std::min(x.beta + c.tuner_reflex_beta_rel * c.guard_c2, max_b);
    moved = moved || b != x.beta;
    x.beta = b;
    beta_floor_[i] = std::max(beta_floor_[i], b);
  }
  set_fill(p.i, p.w);
  if (moved) ++reflexes_;
  return moved;
}

bool Tuner::step(const TunerInputs& in) {
  const ControllerConfig& c = *cfg_;
  if (!c.tuner_enable) return false;
  const double fe = in.fe_hz;
  // Inside the window as the window itself counts it (its edges admit
  // estimates within edge_tol); the table clamps to its end bins.
  const bool inside =
      fe >= c.window_lo_hz - c.window_edge_tol_hz && fe <= c.window_hi_hz + c.window_edge_tol_hz;
  const long period = inside ? std::lround(1.0 / (fe * c.Ts)) : 0;
  if (frozen_ || !in.engaged || !inside) {
    // Whatever the loop did meanwhile is not the steady response of the set
    // in force: measure afresh once it has settled.
    restart_measurement(static_cast<long>(c.tuner_settle_periods) * period);
    engaged_samples_ = 0;
    return false;
  }
  ++engaged_samples_;
  ++since_event_;
  phase_ += kTwoPi * fe * c.Ts;
  if (phase_ >= kTwoPi) phase_ -= kTwoPi;
  if (settle_ > 0) {
    --settle_;
    return false;
  }
  if (n_ == 0 && periods_ == 0) {
    fe_start_ = fe;
    period_n_ = period;
  } else if (std::abs(fe - fe_start_) > 0.25 * c.tuner_bin_hz) {
    restart_measurement(static_cast<long>(c.tuner_settle_periods) * period);
    return false;
  }
  if (in.limited) ++limited_;
  ++samples_;
  const std::complex<double> ref = std::polar(1.0, -phase_);
  acc_[0] += in.table_a * ref;
  acc_[1] += in.absorber_a * ref;
  block_power_ += in.absorber_a * in.absorber_a;
  if (++n_ < period_n_) return false;
  // One period done: into the lock-in sums.
  sum_[0] += acc_[0];
  sum_[1] += acc_[1];
  table_sq_ += std::norm(acc_[0]);
  acc_[0] = acc_[1] = {};
  n_ = 0;
  ++periods_;
  if (periods_ % c.tuner_periods == 0) {
    // Growth reflex: the absorber's motion growing from the first block of
    // tuner_periods periods of this lock-in to a later one is a loop that has
    // lost its damping (a plant damped less than the model), which no
    // lock-in at fe can measure cleanly: add damping and look again.
    if (prev_block_power_ == 0.0) prev_block_power_ = block_power_;
    const bool growing = block_power_ > c.tuner_growth * prev_block_power_;
    block_power_ = 0.0;
    if (growing) return add_damping(fe_start_, period);
  }
  // Test at doubling lengths from tuner_periods up to tuner_max_periods (few
  // looks: the chance that noise alone passes one stays near exp(-c^2) each).
  if (periods_ < c.tuner_periods || periods_ % c.tuner_periods != 0) return false;
  const long looks = periods_ / c.tuner_periods;
  if ((looks & (looks - 1)) != 0) return false;
  const bool last_look = 2 * periods_ > c.tuner_max_periods;

  const double m = static_cast<double>(periods_);
  const std::complex<double> a1 = sum_[0] / m, a2 = sum_[1] / m;
  // Variance of the mean table phasor, from its period-to-period spread.
  const double var_a1 =
      periods_ > 1 ? std::max(0.0, table_sq_ - m * std::norm(a1)) / (m - 1.0) / m : 0.0;
  const double we = kTwoPi * fe_start_;
  std::complex<double> scale;  // E = scale * a1
  if (c.measurement == Measurement::Relative) {
    if (!(std::abs(a2 - a1) > 0.0)) return false;  // absorber still: nothing to learn from
    scale = c.m2() * we * we / (a2 - a1);
  } else {
    if (!(std::abs(a2) > 0.0)) return false;
    scale = std::complex<double>(c.k2, we * c.guard_c2) / a2;
  }
  const std::complex<double> e = scale * a1;
  const double noise2 = std::norm(scale) * var_a1;
  if (!std::isfinite(e.real()) || !std::isfinite(e.imag()) || !std::isfinite(noise2)) {
    restart_measurement(static_cast<long>(c.tuner_settle_periods) * period);
    return false;
  }
  last_error_ = e;
  last_noise_ = std::sqrt(noise2);
  const double e2 = std::norm(e);
  // The gate's c^2 for the variance estimated from the shortest lock-in's
  // periods (atmd_units.h): the C conversion's, so the core gets the same.
  // A look that passes moves by the step shrunk with tuner_shrink_sigmas^2.
  const double gate_c2 = atmd_tuner_gate_c2(c.tuner_noise_sigmas, c.tuner_periods);
  const double ratio =
      atmd_tuner_shrink_ratio(c.tuner_shrink_sigmas, c.tuner_noise_sigmas, c.tuner_periods);
  const double x = e2 > 0.0 ? gate_c2 * noise2 / e2 : 1.0;
  const double shrink = x < 1.0 ? 1.0 - ratio * x : 0.0;
  // Noise peaks clipped now and then do not move the fundamental; a limit
  // that binds on more than 1 % of the samples does.
  const bool was_limited = limited_ > samples_ / 100;
  if (shrink == 0.0) {
    // Under the limit with nothing measurable: a mode that the limit holds
    // from growing (the reflex's power test cannot see it): add damping.
    if (was_limited) return add_damping(fe_start_, period);
    // Within its noise: average longer (the noise falls as 1/sqrt(periods)),
    // or start over when the longest lock-in still finds nothing, or when
    // this one began within the holdoff after an event: then its start in
    // the event's transient is what it measured (tuner.hpp, "Transients").
    const bool young =
        static_cast<double>(since_event_ - samples_) * c.Ts < c.tuner_reflex_holdoff_s;
    if (last_look || young) look_again();
    return false;
  }
  restart_after_step(static_cast<long>(c.tuner_settle_periods) * period);
  const double prev = prev_error_;
  prev_error_ = std::sqrt(e2);
  // Under the limit: go on only while a fifth of the last step shows up in
  // the measured error (the describing gain of the clipping, see tuner.hpp).
  // A refusal keeps last_step_: the state has not changed, so neither will
  // the verdict (no retry that would wind up by a step each time).
  if (was_limited && !(prev - prev_error_ >= 0.2 * last_step_)) {
    prev_error_ = prev;
    // Stuck at the limit is either a plant that needs more than the limit
    // or a mode the limit holds from growing: in both, damping is the safe
    // way out (it lowers what an unstable mode draws; a point beyond the
    // limit loses a little of what the limit allowed).
    return add_damping(fe_start_, period);
  }
  std::complex<double> d = -c.tuner_step * shrink * e;
  const double max_step = c.tuner_max_step_rel * c.k2;
  if (std::abs(d) > max_step) d *= max_step / std::abs(d);
  last_step_ = std::abs(d);
  double d_beta = d.imag() / we;
  if (in.beta_clamped && d_beta < 0.0) d_beta = 0.0;  // the guard holds beta: no wind-up
  // Under the limit the measured error overstates what the unclipped loop
  // lacks; removing damping on that evidence could leave a set that is
  // unstable once the limit lets go, so only stiffness and added damping.
  if (was_limited && d_beta < 0.0) d_beta = 0.0;

  // Least-squares split: the interpolated value at fe moves by exactly d;
  // with a bin not learned, a shift of both by d (tuner.hpp, "Memory").
  const BinPosition p = locate(c, static_cast<int>(bins_.size()), fe_start_);
  double w0 = 1.0 - p.w, w1 = p.w, norm = w0 * w0 + w1 * w1;
  if (!learned_[p.i] || !learned_[p.i + 1]) w0 = w1 = norm = 1.0;
  const double max_s = stiffness_bound(c), max_b = beta_bound(c);
  auto move = [&](int i, double w) {
    TunerCorrection& b = write_bin(i);
    b.stiffness = std::clamp(b.stiffness + w / norm * d.real(), -max_s, max_s);
    b.beta = std::max(std::clamp(b.beta + w / norm * d_beta, -max_b, max_b), beta_floor_[i]);
  };
  move(p.i, w0);
  move(p.i + 1, w1);
  set_fill(p.i, p.w);
  ++updates_;
  return true;
}

}  // namespace atmd
