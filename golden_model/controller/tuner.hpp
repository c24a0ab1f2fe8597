// SPDX-License-Identifier: Apache-2.0
#pragma once
// Self-tuner: learns the correction to the absorber's effective complex
// stiffness that drives the table's vibration at fe to zero (float reference).
//
// Why a ratio of the two channels is the measurement. Write the force the
// controller puts on m2 as -(s + j we beta) times the displacement it
// measures (z = x2 - x1 relative, x2 absolute; scheduler.hpp), and
//   E = k2 + s - m2 we^2 + j we (c2 + beta)
// for the absorber's remaining dynamic stiffness at fe (what the tuner must
// null: E = 0 is the anti-resonance that keeps the table still). The
// absorber's equation of motion at fe gives, exactly, with A1, A2 the
// table's and the absorber's acceleration phasors,
//   relative:  E = m2 we^2 A1 / (A2 - A1)
//   absolute:  E = (k2 + j we c2) A1 / A2
// so the ratio of the two channels measures E without knowing the excitation
// force, the table, or the gain and phase of the sensors and the filters
// (both channels pass the same ones; they cancel). The factor in front comes
// from the controller's model (k2, m2, guard_c2): an error there scales the
// step, it does not move the zero.
//
// Update (a Newton step on E, damped): the correction Dc = Ds + j we Dbeta
// adds to the design force, so E moves by Dc times the gain g of the real
// actuator against the modelled one (Kf error, chain error: |g - 1| a few
// percent to 10 %). Dc -= mu E makes E shrink by |1 - mu g| per update: for
// mu <= 0.8 and |g - 1| <= 0.2 at most 0.36, and never a growth as long as
// the phase of g stays within acos(mu |g| / 2) of zero (> 60 degrees).
// A drifting plant lags by about 1 / mu updates; the full Newton step
// (mu = 1) was tried: under k2 -1 %/min at 50 Hz the worst 2 s block rose
// from 49.3-50.1 to 50.1-51.2 dB (5 seeds), and on the 810-run grid 40 dB
// within 2 s from 248 to 277 of the 726 feasible points, but learning on a
// k2 +10 % plant stepped the DAC by 104 codes against the steady state's
// 103, and the identified absorber at 50 Hz (seed 3) stopped at 57.7 dB
// after one update. The full step only near the optimum (|E| <= max_step /
// 128, ~16 N/m on the rig, above the ~6 N/m that 50 dB leaves at 50 Hz) was
// tried too: the drift's worst block 50.1-51.8 dB over 12 seeds (49.3-50.5
// without), but the steps that noise alone passes near the optimum then
// land in full: k2 +1 %'s last 4 s fell to 62.6 dB on one seed (65.6-73.6
// on the others), k2 +10 % stepped the DAC by 103 codes against 102, and the
// identified absorber's median 60 dB time rose to 4.8 s; mu < 1 is what
// averages those. Each step is clamped (tuner_max_step_rel k2) so that
// one noisy measurement cannot throw the gains far, and every resulting set
// passes the stability guard like any scheduled set (coefficients.hpp); a
// beta the guard clamps is not pushed further (no wind-up).
//
// Measurement: lock-in over tuner_periods periods of the measured fe, with a
// phase accumulator at fe (the same fe for both channels, so its phase
// offset against the reference cancels in the ratio). An update waits
// tuner_settle_periods periods after the last one (or after any freeze) for
// the new set to land and the transient to fade.
//
// Noise. Near the optimum the table channel is mostly sensor noise: at the
// rig's 78 dB the error E is ~0.3 N/m while one 10-period lock-in measures it
// to ~2 N/m RMS, so an unconditioned step would stir the gains to ~60 dB.
// The lock-in therefore also keeps the table phasor of every single period,
// whose spread gives the variance sigma^2 of the mean. A look moves the
// gains only when |E|^2 > c_m^2 sigma^2 (the gate, below), and then by the
// step shrunk by (1 - s^2 sigma^2 / |E|^2) (s = tuner_shrink_sigmas): a
// full step when E stands far above its noise, a smaller one near the
// gate. sigma^2 is itself
// estimated from the m periods, so for noise alone |E|^2 / sigma^2 is
// F(2, 2(m - 1)), whose tail is heavier than the exponential: c_m^2 =
// (m - 1)(exp(c^2 / (m - 1)) - 1) (c = tuner_noise_sigmas, m =
// tuner_periods; atmd_tuner_gate_c2) keeps P(noise alone moves anything) =
// exp(-c^2) per look (0.19 % at c = 2.5: c_m^2 = 9.02 at 10 periods), and
// less at the longer looks, where the one threshold is conservative. With
// c^2 itself (6.25) 0.87 % of the 10-period looks passed on noise alone:
// measured on the nominal rig at 47.5 Hz relative, one such update of
// 0.3 N/m took the 13-23 s attenuation from 90.5 to 77.0 dB.
// The shrink is the gate's business only in that it stays positive (s <=
// c; atmd_tuner_shrink_ratio): just past the gate a look moves by 1 -
// s^2 / c_m^2 of a step, 0.75 at s = 1.5 (0.31 at s = c = 2.5, 0 with c_m^2
// itself). Measured, k2 +1 %, median of 5 seeds: 60 dB after 8.4 s with
// c_m^2 in the shrink, 5.8 s at s = 2.5, 2.6 s at s = 1.5. Below 1.5 (1.2,
// 1.0) a k2 +10 % plant's learning stepped the DAC by 103 codes, beyond the
// tuned steady state's 102.
// When E does not stand out, the lock-in goes on, looked at again at twice
// the length (noise / sqrt 2 each time) up to tuner_max_periods: the tuner
// keeps refining far below one short lock-in's noise. A transient
// that changes the phasor from period to period counts as noise too: the
// tuner does not learn from a loop that has not settled.
//
// Transients. A restart for a cause from outside the tuner is an event
// after which the loop answers something new: engaging (the absorber taking
// the vibration over, ~1 s on the rig), an fe that moved a quarter bin, a
// freeze or a table load. The settle of tuner_settle_periods covers a set
// landing, not that answer. A lock-in
// that begins in it takes the decaying response for noise, and extending it
// does not help as it helps against noise: the transient's start stays in
// the sums and its share of q = var / |mean|^2 falls only as the periods
// dilute it, long after the loop has settled. Measured (eq. 8-identified
// absorber, 50 Hz, relative; |E| ~ 22 N/m, the loop steady from ~1.2 s):
// c^2 q = 36, 23, 19, 14, 4.5, 1.04 at 10, 20, ... 320 periods, the first
// update due after 640 periods (12.8 s). So a look that the gate refuses
// does not extend a lock-in that began within tuner_reflex_holdoff_s of the
// last event (the time the reflex already allows the ATMD's take-over):
// the lock-in starts afresh at the shortest length, its start later in the
// decay, and the first one that the transient no longer dominates passes
// (there: the first update at 1.24 s, 60 dB at 2.4 s). Restarting at twice
// the refused length instead (the long averaging kept for noise) took the
// first update to 1.64 s and 60 dB to 4.4 s: short looks find the end of
// the decay sooner. A lock-in that begins after the holdoff extends as
// before, so steady noise still gets the long averaging up to
// tuner_max_periods; an event costs at most holdoff / (tuner_periods
// periods) short looks, each passed by noise alone with exp(-c^2). A
// restart of the gate's own (this one, or after the longest look) is no
// event: the loop has not changed. Nor is the tuner's own update or reflex
// (restart_after_step): its set is small and slewed in, and counting it
// kept every lock-in within the holdoff of the last update at 10 periods,
// so near the optimum, where updates come within 2 s of each other, the
// tuner could not average below one short look's noise (HLS core, k2 +3 %
// relative, 12-16 s: 59.8 dB counted, 63.3 dB not).
//
// Current limit. A clipped sine's fundamental is the unclipped one times a
// gain in (0, 1] at the same phase (its describing function), so under the
// limit E is still measured right and a step only does less than it should.
// What must not happen is wind-up where the limit makes the zero
// unreachable (the perfectly tuned state needs more current than the limit):
// a lock-in that saw the limit bind updates only if |E| fell since the
// previous measurement by at least a fifth of the step taken in between
// (the describing gain still >= 0.2), so the tuner learns through an
// overload on the way (a detuned start that draws more current than the
// tuned state) and stops where more correction no longer buys less
// vibration, instead of winding up to its bound. Under the limit it never
// removes damping (the clipped error overstates what the unclipped loop
// lacks; a set learned so could be unstable once the limit lets go).
//
// Growth reflex. A plant damped less than the model (c2 x0.7) can make the
// design set itself unstable at the upper frequencies; the growing mode is
// not at fe, so the lock-in only sees noise and would never act. When the
// absorber's motion (sum of a2^2 over a block of tuner_periods periods)
// grows by more than tuner_growth from the first block of a lock-in to a
// later one (slow growth adds up over the blocks), the tuner adds
// tuner_reflex_beta_rel * guard_c2 of damping at fe and looks again; the
// Newton steps then take back what the reflex gave too much. The reflex is
// armed tuner_reflex_holdoff_s after engaging: until then the absorber's
// motion grows by design, as the ATMD takes the vibration over.
//
// Memory: corrections are kept per bin of tuner_bin_hz over the control
// window and interpolated linearly; an update moves the two bins around fe
// by the least-squares split that changes the interpolated value at fe by
// exactly the step. A pair with a bin not yet learned shifts both bins by
// the step instead (the value at fe moves by the same): nothing learned
// there is worth keeping, and the split would leave the far bin with
// w / (w0^2 + w1^2) of the step, the fill's guess at it overwritten by a
// fraction. Measured on the Fig. 20 sweep with a k2 +3 % rig: the split
// left the 45.5 Hz bin at -134 of -1 210 N/m after the first sweep's first
// update (11.9 dB there on the second sweep), the shift leaves every bin
// within 2.5 % of it (50.0 dB minimum on the second sweep). Per bin rather
// than as physical corrections (Dk2, Dm2, Dc2) because the errors that
// matter do not share one shape over
// frequency: a k2 error is constant in s, an m2 error grows as we^2, a force
// constant error follows the design force itself, which crosses zero at fa.
#include <complex>
#include <vector>

#include "controller/controller_config.hpp"

namespace atmd {

struct TunerCorrection {
  double stiffness = 0.0;  // added to the design stiffness s [N/m]
  double beta = 0.0;       // added to the eq. 9 beta [Ns/m]
};

// |Ds + j we Dbeta| between two corrections at fe: the complex stiffness
// metric every tuner step and slew is measured in [N/m].
double correction_distance(const TunerCorrection& a, const TunerCorrection& b, double fe_hz);

struct TunerInputs {
  double table_a = 0.0, absorber_a = 0.0;  // the filtered accelerations [m/s^2]
  double fe_hz = 0.0;
  // Adaptation allowed: window on and the ramp at 1, reference present, no
  // sensor fault, the set in force carrying the learned correction.
  bool engaged = false;
  bool limited = false;       // the current limit clipped the command this period
  bool beta_clamped = false;  // the set in force has beta on the guard's bound
};

class Tuner {
 public:
  explicit Tuner(const ControllerConfig& cfg);
  // One control period; true when the table changed (a new set is due).
  bool step(const TunerInputs& in);
  [[nodiscard]] TunerCorrection correction_at(double fe_hz) const;

  void retune(const ControllerConfig& cfg);  // keeps the table if its bins still fit
  void reset_to_design();                    // every bin back to zero
  void set_frozen(bool frozen);
  [[nodiscard]] bool frozen() const { return frozen_; }
  // Every bin as correction_at() sees it (a bin not learned: the fill).
  [[nodiscard]] std::vector<TunerCorrection> table() const;
  void load_table(const std::vector<TunerCorrection>& bins);  // InputError on a size mismatch
  // One bin, as the core's TUNER_CTRL load: clamped to the table's bounds,
  // learned, its reflex floor cleared, the lock-in restarted; the other bins
  // read as before (a bin not loaded yet: the fill), so a table restored bin
  // by bin ends equal to load_table()'s. InputError for a bin outside the
  // table or a value not finite.
  void load_bin(int i, const TunerCorrection& b);
  [[nodiscard]] long updates() const { return updates_; }
  [[nodiscard]] long reflexes() const { return reflexes_; }  // growth reflexes taken
  // The last measured remaining stiffness E and its noise (RMS) [N/m].
  [[nodiscard]] std::complex<double> last_error() const { return last_error_; }
  [[nodiscard]] double last_noise() const { return last_noise_; }

 private:
  void restart_measurement(long settle);
  void look_again();  // a fresh lock-in that is no event: since_event_ goes on
  // After the tuner's own step (an update or a reflex): settle, a fresh
  // lock-in, no event ("Transients").
  void restart_after_step(long settle);
  bool add_damping(double fe_hz, long period);  // the reflex; false at the bound
  [[nodiscard]] int bins_for(const ControllerConfig& cfg) const;
  [[nodiscard]] const TunerCorrection& bin(int i) const { return learned_[i] ? bins_[i] : fill_; }
  TunerCorrection& write_bin(int i);  // the bin, learned from here on (from the fill)
  void set_fill(int i0, double w);    // the bin nearer fe of the pair i0, i0 + 1 just written

  const ControllerConfig* cfg_;
  std::vector<TunerCorrection> bins_;
  // A bin the tuner has not written since the last clear reads as the fill,
  // the bin nearer fe of the last pair it wrote: what was learned at one frequency is the best
  // guess at a frequency not yet visited (a Fig. 20 sweep enters a new
  // 0.5 Hz bin every 1.5 s, faster than a bin learns from zero). A loaded
  // table is learned throughout.
  std::vector<char> learned_;
  TunerCorrection fill_{};
  // Per bin, the damping a growth reflex found missing: a later Newton step
  // does not take it back (measured near marginal stability, E is biased by
  // the response still growing or decaying, and a step that removed the
  // reflex's damping could leave the loop unstable again).
  std::vector<double> beta_floor_;
  bool frozen_ = false;
  double phase_ = 0.0;              // lock-in reference phase [rad]
  std::complex<double> acc_[2];     // this period's phasors: table, absorber
  std::complex<double> sum_[2];     // over the lock-in
  double table_sq_ = 0.0;           // sum of |table phasor|^2 over its periods
  long limited_ = 0, samples_ = 0;  // samples the limit bound on, of this lock-in's
  double block_power_ = 0.0, prev_block_power_ = 0.0;  // absorber sum a^2: this, first block
  long reflexes_ = 0;
  long engaged_samples_ = 0;   // since the tuner was last disengaged
  long since_event_ = 0;       // engaged samples since the last event (restart for a cause)
  double prev_error_ = 1e300;  // |E| of the last completed measurement (none: huge)
  double last_step_ = 0.0;     // |step| of the update since it (0: none)
  long n_ = 0, period_n_ = 0, periods_ = 0, settle_ = 0;
  double fe_start_ = 0.0;
  long updates_ = 0;
  std::complex<double> last_error_;
  double last_noise_ = 0.0;
};

}  // namespace atmd
