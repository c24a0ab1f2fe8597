// SPDX-License-Identifier: Apache-2.0
#include "host/vector_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "host/hls_controller_port.hpp"
#include "host/register_map.hpp"
#include "identification/absorber_identification.hpp"
#include "io/errors.hpp"
#include "sim/closed_loop.hpp"

namespace atmd_hls {

namespace {

const char* kGenerator = "atmd 0.1.0";

struct Event {
  double t;
  // TunerRestore loads the table saved by the last TunerSave (the host's
  // save: every bin read), one bin a period from t.
  enum Kind { Reset, Config, TunerFreeze, TunerUnfreeze, TunerReset, TunerSave, TunerRestore } kind;
  int config_id = 0;
};

struct Plan {
  atmd::LoopSetup setup;
  std::vector<atmd::ControllerConfig> configs;  // [0] is the initial one
  std::vector<Event> events;
  bool random_inputs = false;  // open loop: uniformly random ADC codes
  // Open loop: the codes of period k from a function (the plant is not run).
  std::function<void(long k, std::mt19937_64& rng, atmd::ControllerInputs& in)> synthetic;
  double seconds = 1.0;
};

// An ADC code from a value in FS, off the rails (the monitor would see a clip).
std::int32_t adc_code(double fs) {
  const double rail = (1 << 23) - 2;
  return static_cast<std::int32_t>(std::lround(std::clamp(fs * (1 << 23), -rail, rail)));
}

// A reference sine of `amplitude` FS at f_hz, sampled at period k.
std::int32_t reference_code(long k, double f_hz, double Ts, double amplitude = 0.3) {
  return adc_code(amplitude *
                  std::sin(2.0 * std::numbers::pi * f_hz * static_cast<double>(k) * Ts));
}

atmd::LoopSetup rig() {
  atmd::LoopSetup s;
  // The absorber as commissioning identifies it (eq. 8 and the damping fit
  // on noisy bench sweeps), not the plant's own k2, m2 and c2.
  s.controller = atmd::identified_controller(s.controller, s.rig);
  return s;
}

Plan plan_for(const std::string& name) {
  Plan p;
  p.setup = rig();
  auto& s = p.setup;
  if (name == "fig20-relative" || name == "fig20-absolute") {
    if (name == "fig20-absolute") s.controller.measurement = atmd::Measurement::Absolute;
    s.fe_of_t = [](double t) { return 40.0 + 20.0 * std::min(t, 60.0) / 60.0; };
    p.seconds = 60.0;
  } else if (name == "fig14" || name == "fig15") {
    if (name == "fig15") s.controller.feedback = atmd::Feedback::Acceleration;
    s.fe_of_t = [](double t) { return 45.0 + std::min(std::floor(t / 5.0), 10.0); };
    p.seconds = 60.0;
  } else if (name == "engine") {
    s.kind = atmd::PlantKind::Engine;
    s.controller = atmd::engine_controller_defaults();
    s.fe_of_t = [](double t) { return 47.0 + 6.0 * std::min(t, 30.0) / 30.0; };
    p.seconds = 30.0;
  } else if (name == "frequency-steps") {
    s.fe_of_t = [](double t) { return t < 2.0 ? 50.0 : t < 4.0 ? 47.0 : 53.0; };
    p.seconds = 6.0;
  } else if (name == "reference-loss") {
    s.fe_of_t = [](double) { return 50.0; };
    s.input_fault = [](double t, std::int32_t&, std::int32_t&, std::int32_t& ref) {
      if (t >= 1.0 && t < 1.5) ref = 0;              // flat
      if (t >= 2.5 && t < 3.0) ref = (1 << 23) - 1;  // stuck at the rail
    };
    p.seconds = 4.0;
  } else if (name == "noisy-reference") {
    s.fe_of_t = [](double) { return 49.0; };
    s.boundary.ref_noise_v = 0.1 * 3.0 / std::sqrt(2.0);  // 20 dB below the 3 V sine
    // A grid voltage's distortion at the EN 50160 limits for 3rd, 5th, 7th.
    s.boundary.ref_harmonics = {{3, 0.05, 0.4}, {5, 0.06, 1.9}, {7, 0.05, 3.1}};
    p.seconds = 3.0;
  } else if (name == "grid-ramp") {
    // 2 Hz/s, the rate of change of frequency grid codes ask generators to
    // ride through: 50 -> 47 Hz, hold, 47 -> 53 Hz, hold.
    s.fe_of_t = [](double t) {
      if (t < 1.0) return 50.0;
      if (t < 2.5) return 50.0 - 2.0 * (t - 1.0);
      if (t < 4.5) return 47.0;
      if (t < 7.5) return 47.0 + 2.0 * (t - 4.5);
      return 53.0;
    };
    p.seconds = 9.5;
  } else if (name == "window-edges") {
    // Outside, then exactly on each edge, with the reference noise of
    // noisy-reference making the measured frequency jitter about the edge.
    s.fe_of_t = [](double t) { return t < 1.0 ? 44.0 : t < 3.5 ? 45.0 : t < 6.0 ? 55.0 : 56.0; };
    s.boundary.ref_noise_v = 0.1 * 3.0 / std::sqrt(2.0);
    p.seconds = 7.0;
  } else if (name == "stuck-sensor") {
    s.fe_of_t = [](double) { return 50.0; };
    s.input_fault = [](double t, std::int32_t& a1, std::int32_t& a2, std::int32_t&) {
      if (t >= 1.0 && t < 1.5) a1 = 123457;  // table channel frozen at one code
      if (t >= 3.5 && t < 4.0) a2 = 0;       // absorber channel dead at mid-scale
    };
    p.seconds = 5.5;
  } else if (name == "adc-clipping") {
    s.fe_of_t = [](double) { return 52.0; };
    s.input_fault = [](double t, std::int32_t& a1, std::int32_t& a2, std::int32_t&) {
      if (t >= 1.0 && t < 1.2) {
        const std::int32_t rail = (1 << 23) - 1, clip = 1 << 18;
        a1 = std::clamp(a1 * 64, -rail - 1,
                        rail);  // a gain fault drives table channel into the rails
        a2 = std::clamp(a2, -clip, clip);
      }
    };
    p.seconds = 3.0;
  } else if (name == "random-inputs") {
    p.random_inputs = true;
    p.seconds = 1.0;
  } else if (name == "reset-mid-run") {
    s.fe_of_t = [](double) { return 48.0; };
    p.events = {{1.0, Event::Reset, 0}};
    p.seconds = 2.0;
  } else if (name == "window-entry") {
    // The Fig. 20 sweep's window entry and ramp in 3 s (1 Hz/s from 44 Hz):
    // the window switches on at the lower edge and the output ramps up.
    s.fe_of_t = [](double t) { return 44.0 + t; };
    p.seconds = 3.0;
  } else if (name == "limits") {
    // The current limit and the DAC's range: at 59 Hz (window widened to
    // 40-60 Hz) the 1 A limit binds; from 1 s the limit is 1.6 A, beyond
    // the DAC's full scale (1 A), so the code saturates at the rails.
    s.controller.window_lo_hz = 40.0;
    s.controller.window_hi_hz = 60.0;
    s.fe_of_t = [](double) { return 59.0; };
    atmd::ControllerConfig b = s.controller;
    b.i_limit_a = 1.6;
    p.configs = {s.controller, b};
    p.events = {{1.0, Event::Config, 1}};
    p.seconds = 2.0;
  } else if (name == "fig20-entry") {
    // The Fig. 20 sweep (1/3 Hz/s, relative) from 44.8 Hz: the window opens
    // at its lower edge 0.5 s in and the output ramps up, as the full sweep
    // does 14.9 s in.
    s.fe_of_t = [](double t) { return 40.0 + 20.0 * (t + 14.4) / 60.0; };
    p.seconds = 1.2;
  } else if (name == "saturation") {
    // Every saturation of the fast path, open loop. A 250 Hz control rate
    // (valid: Ts 4 ms) makes w0 Ts = 1.26, beyond the integrator gain's
    // Q1.47 (saturated); with a 0.02 Hz high-pass the integrators' DC gain
    // is ~2000, so +-0.9 FS offsets of opposite sign on the two channels
    // drive v' and x' to +-512 FS, their differences and the feedback law
    // beyond range, the limit both ways; then the offsets swap. Then the
    // absorber code frozen for 65 600 periods: the monitor's 16-bit stuck
    // counter saturates; then live again.
    s.controller.Ts = 4e-3;
    s.controller.tuner_enable = false;  // its phase-rate format holds Ts < 2^-14 s; open loop
    s.controller.hpf_hz = 0.02;
    s.controller.lpf_fc_min_hz = 20.0;  // below fs / 4
    s.controller.lpf_fc_max_hz = 60.0;
    s.controller.sensor_stuck_s = 0.1;  // >= 16 periods
    const double Ts = s.controller.Ts;
    p.synthetic = [Ts](long k, std::mt19937_64& g, atmd::ControllerInputs& in) {
      std::uniform_real_distribution<double> noise(-0.01, 0.01);
      const double sign = k < 1500 ? 1.0 : k < 4500 ? -1.0 : 0.0;
      in.accel_table = adc_code(0.9 * sign + noise(g));
      in.accel_absorber =
          k >= 4500 && k < 4500 + 65600 ? -777777 : adc_code(-0.9 * sign + noise(g));
      in.reference = reference_code(k, 50.0, Ts);
    };
    p.seconds = 70300 * Ts;
  } else if (name == "high-reference") {
    // Open loop, a reference sweeping 250 -> 550 Hz with the valid range
    // opened to 1 kHz: the frequency saturates at its format's 128 Hz (the
    // coefficients are designed there); the mean period spans an octave, so
    // the meter's reciprocal meets every entry of its seed table; the
    // averaging length steps 1 -> 8, each length's entry of the meter's 1/N
    // table in turn.
    s.controller.f_valid_max_hz = 1000.0;
    s.controller.ref_prefilter_shift = 3;  // its corner ~1 kHz: the reference passes the hysteresis
    const double T = 0.5;
    for (int n = 1; n <= 8; ++n) {
      atmd::ControllerConfig c = s.controller;
      c.period_average = n;
      p.configs.push_back(c);
      if (n > 1) p.events.push_back({T / 8 * (n - 1) - T / 16, Event::Config, n - 1});
    }
    const double Ts = s.controller.Ts;
    p.synthetic = [Ts, T](long k, std::mt19937_64& g, atmd::ControllerInputs& in) {
      std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
      in.accel_table = adc_code(noise(g));
      in.accel_absorber = adc_code(noise(g));
      const double t = static_cast<double>(k) * Ts;
      in.reference = adc_code(
          0.3 * std::sin(2.0 * std::numbers::pi * (250.0 * t + 300.0 * t * t / (2.0 * T))));
    };
    p.seconds = T;
  } else if (name == "engine-extremes") {
    // Valid configurations at the slow format's edges and down the
    // program's rarer paths, written one after another at 50 Hz, then a
    // restart: the coefficient engine's products and sums saturate both
    // ways (the gamma design, the eq. 9 polynomial, the guard's powers of
    // sigma, the realized gains beyond +-128), the low-pass K clamped both
    // ways or skipped, the guard stable at its bracket's lower end, the
    // gains without chain compensation.
    const atmd::ControllerConfig a = s.controller;
    std::vector<atmd::ControllerConfig> c(12, a);
    c[1].k2 = 1e9;  // k2_n saturated, tuned to 30 Hz: gamma beyond range
    c[1].fa_hz = 30.0;
    c[2].beta_poly = {1e8};        // beta saturated: g_v beyond +128, g_p beyond -128
    c[3].beta_poly = {-7.0, 1e8};  // (fe - 60 Hz) 1e8: the product and its sum below range
    c[3].beta_poly_center_hz = 60.0;
    c[4].guard_sigma = 1e4;  // sigma^4 below range, its negation saturates
    c[5] = c[1];             // absolute, with this table: stable at beta = lo
    c[5].measurement = atmd::Measurement::Absolute;
    c[5].guard_m1 = 6.4;
    c[5].guard_k1 = 0.056;
    c[5].guard_c1 = 0.316;
    c[5].guard_c2 = 0.0018;
    c[5].guard_sigma = 0.0;
    c[6].lpf_fc_min_hz = 3000.0;  // the rule's K below k_min
    c[6].lpf_fc_max_hz = 4000.0;
    c[7].lpf_fc_min_hz = 10.0;  // above k_max
    c[7].lpf_fc_max_hz = 20.0;
    c[8].lpf_lead = 1e-4;  // u <= 0: K = k_max
    c[8].lpf_lag = 1.0;
    c[9].chain_compensation = false;
    c[10] = c[9];
    c[10].feedback = atmd::Feedback::Acceleration;
    c[11] = c[2];  // after the restart the set for fa = 2 Hz: g_v beyond -128
    c[11].fa_hz = 2.0;
    p.configs = c;
    // Writes from 0.05 s (the first estimate is valid by then), 20 ms apart.
    for (int k = 1; k < 12; ++k) p.events.push_back({0.03 + 0.02 * k, Event::Config, k});
    p.events.push_back({0.27, Event::Reset, 0});
    const double Ts = a.Ts;
    p.synthetic = [Ts](long k, std::mt19937_64& g, atmd::ControllerInputs& in) {
      std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
      const double x = 0.01 * std::sin(2.0 * std::numbers::pi * 50.0 * static_cast<double>(k) * Ts);
      in.accel_table = adc_code(x + noise(g));
      in.accel_absorber = adc_code(2.0 * x + noise(g));
      in.reference = reference_code(k, 50.0, Ts);
    };
    p.seconds = 0.33;
  } else if (name == "config-changes") {
    s.fe_of_t = [](double) { return 51.0; };
    atmd::ControllerConfig b = s.controller;
    b.measurement = atmd::Measurement::Absolute;
    atmd::ControllerConfig c = b;
    c.window_lo_hz = 52.0;  // 51 Hz leaves the window: ramps off
    c.window_hi_hz = 56.0;
    p.configs = {s.controller, b, c, s.controller};
    p.events = {{0.6, Event::Config, 1}, {1.0, Event::Config, 2}, {1.4, Event::Config, 3}};
    p.seconds = 2.0;
  } else if (name == "tuner") {
    // The self-tuner on a spring 3 % stiffer than commissioning measured
    // (14 dB without it): learning for 1.2 s, frozen for 0.2 s, the table
    // saved and reset to design, restored bin by bin (one TUNER_CTRL load a
    // period), learning on from it.
    s.rig.k2 *= 1.03;
    s.controller.tuner_enable = true;
    s.fe_of_t = [](double) { return 50.0; };
    p.events = {{1.2, Event::TunerFreeze},
                {1.4, Event::TunerUnfreeze},
                {1.5, Event::TunerSave},
                {1.5, Event::TunerReset},
                {1.6, Event::TunerRestore}};
    p.seconds = 2.0;
  } else if (name == "smoke") {  // short, committed: start-up, ramp, a step
    s.fe_of_t = [](double t) { return t < 0.12 ? 50.0 : 51.0; };
    p.seconds = 0.2;
  } else if (name == "smoke-events") {  // short, committed: config write and reset
    s.fe_of_t = [](double) { return 49.0; };
    atmd::ControllerConfig b = s.controller;
    b.measurement = atmd::Measurement::Absolute;
    b.ramp_time_s = 0.02;
    p.configs = {s.controller, b};
    p.events = {{0.08, Event::Config, 1}, {0.14, Event::Reset, 0}};
    p.seconds = 0.2;
  } else {
    std::string all;
    for (const auto& v : vector_scenarios()) all += " " + v.name;
    throw atmd::InputError("unknown vector scenario '" + name + "' (known:" + all + ")");
  }
  if (p.configs.empty()) p.configs = {s.controller};
  return p;
}

}  // namespace

ScenarioLoop scenario_loop(const std::string& name) {
  const Plan p = plan_for(name);
  return ScenarioLoop{p.setup, p.seconds};
}

namespace {

std::int64_t raw(const auto& x) { return static_cast<std::int64_t>(atmd_raw(x)); }

void fill_outputs(VectorRow& r, const HlsControllerPort& h) {
  fill_expected(r, h.outputs(), h.status(), h.trace());
}

}  // namespace

void apply_tuner_command(const VectorRow& r, CoreState& st) {
  switch (r.v[kTunerCmd]) {
    case kTunerCmdFreeze:
      core_tuner_freeze(st, true);
      break;
    case kTunerCmdUnfreeze:
      core_tuner_freeze(st, false);
      break;
    case kTunerCmdResetToDesign:
      core_tuner_reset_to_design(st);
      break;
    case kTunerCmdLoadBin: {
      TunerBinT<DefaultFormats> b;
      b.stiffness = atmd_from_raw<DefaultFormats::slow_t>(r.v[kTunerStiffness]);
      b.beta = atmd_from_raw<DefaultFormats::slow_t>(r.v[kTunerBeta]);
      core_tuner_load_bin(st, static_cast<int>(r.v[kTunerBin]), b);
      break;
    }
    default:
      break;
  }
}

void fill_expected(VectorRow& r, const CoreOutputs& o, const CoreStatus& st, const CoreTrace& t) {
  r.v[kDac] = o.dac;
  r.v[kActive] = o.active;
  r.v[kLimited] = st.limited;
  r.v[kDacSaturated] = st.dac_saturated;
  r.v[kAdcClip] = st.adc_clip;
  r.v[kRefLost] = st.ref_lost;
  r.v[kFeValid] = st.fe_valid;
  r.v[kConfigRejected] = st.config_rejected;
  r.v[kMathError] = st.math_error;
  r.v[kSensorStuck] = st.sensor_stuck;
  r.v[kSensorFault] = st.sensor_fault;
  r.v[kFe] = raw(t.fe);
  r.v[kPeriod] = raw(t.period);
  r.v[kA1] = raw(t.table.a);
  r.v[kV1] = raw(t.table.v);
  r.v[kX1] = raw(t.table.x);
  r.v[kA2] = raw(t.absorber.a);
  r.v[kV2] = raw(t.absorber.v);
  r.v[kX2] = raw(t.absorber.x);
  r.v[kGamma] = raw(t.gamma_n);
  r.v[kBeta] = raw(t.beta_n);
  r.v[kGp] = raw(t.g_p);
  r.v[kGv] = raw(t.g_v);
  r.v[kForce] = raw(t.force_cmd);
  r.v[kCommand] = raw(t.command);
  r.v[kRamp] = raw(t.ramp);
}

const std::vector<VectorScenario>& vector_scenarios() {
  static const std::vector<VectorScenario> v = {
      {"fig20-relative", "Fig. 20 sweep 40->60 Hz in 60 s, relative measurement", 3000000},
      {"fig20-absolute", "Fig. 20 sweep, absolute measurement", 3000000},
      {"fig14", "steps 45->55 Hz every 5 s, position + velocity feedback", 3000000},
      {"fig15", "steps 45->55 Hz every 5 s, acceleration + velocity feedback", 3000000},
      {"engine", "engine grid-code ramp 47->53 Hz in 30 s", 1500000},
      {"frequency-steps", "50 -> 47 -> 53 Hz steps", 300000},
      {"reference-loss", "reference flat, then stuck at the rail, and recovery", 200000},
      {"noisy-reference", "white noise 20 dB below the reference, 3rd/5th/7th harmonics", 150000},
      {"grid-ramp", "50 -> 47 -> 53 Hz at 2 Hz/s", 475000},
      {"window-edges", "44, 45.0, 55.0, 56 Hz with a jittering measured frequency", 350000},
      {"stuck-sensor", "table channel frozen, then absorber channel dead, and recovery", 275000},
      {"adc-clipping", "table channel driven into the rails, absorber clipped", 150000},
      {"random-inputs", "uniformly random full-scale ADC codes, open loop", 50000},
      {"reset-mid-run", "core reset at 1 s", 100000},
      {"config-changes", "measurement switched, window moved away and back", 100000},
      {"window-entry", "44 -> 47 Hz at 1 Hz/s: the window switches on, the ramp", 150000},
      {"limits", "59 Hz, window 40-60 Hz: the 1 A limit, then 1.6 A beyond the DAC range", 100000},
      {"fig20-entry", "the Fig. 20 sweep from 44.8 Hz: the window opens, the ramp", 60000},
      {"saturation", "open loop, Ts 4 ms: integrators, differences, feedback law, stuck counter",
       70300},
      {"high-reference", "250 -> 550 Hz reference, valid to 1 kHz: fe saturates; averaging 1-8",
       25000},
      {"engine-extremes", "configurations at the slow format's edges, then a restart", 16500},
      {"tuner", "k2 +3 %: the self-tuner learning, frozen, reset, restored bin by bin", 100000},
      {"smoke", "0.2 s: start-up, ramp and a 50 -> 51 Hz step (committed)", 10000},
      {"smoke-events", "0.2 s: a configuration write and a reset (committed)", 10000},
  };
  return v;
}

VectorSet generate_vectors(const std::string& name, std::uint64_t seed, long periods,
                           const std::function<void(long, long)>& progress) {
  Plan p = plan_for(name);
  p.setup.boundary.seed = seed;
  const double Ts = p.setup.controller.Ts;
  const long n = periods > 0 ? periods : std::lround(p.seconds / Ts);
  VectorSet set;
  set.scenario = name;
  set.seed = seed;
  set.generator = kGenerator;
  set.configs = p.configs;
  set.rows.resize(static_cast<size_t>(n));
  HlsControllerPort hls(p.configs[0]);
  atmd::ClosedLoop loop(p.setup, std::make_unique<atmd::FloatControllerPort>(p.configs[0]));
  auto& flt = static_cast<atmd::FloatControllerPort&>(loop.controller()).controller();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::int32_t> code(-(1 << 23), (1 << 23) - 1);
  atmd::Controller open_loop(p.configs[0]);  // float reference for random inputs
  int cfg_id = 0;
  size_t next_event = 0;
  // The host's saved table (HLS bins; the float's own for its reference DAC
  // column) and the next bin of a restore under way (-1: none).
  std::vector<TunerBinT<DefaultFormats> > saved;
  std::vector<atmd::TunerCorrection> saved_float;
  int restore_bin = -1;
  for (long k = 0; k < n; ++k) {
    VectorRow& r = set.rows[static_cast<size_t>(k)];
    r = VectorRow{};
    r.v[kN] = k;
    const double t = static_cast<double>(k) * Ts;
    auto tuner_cmd = [&](std::uint32_t cmd) {
      if (r.v[kTunerCmd] != 0)
        throw std::logic_error("vector scenario " + name + ": two tuner commands in one period");
      r.v[kTunerCmd] = cmd;
    };
    // Events take effect at the start of this period, in both models.
    while (next_event < p.events.size() && p.events[next_event].t <= t + 0.5 * Ts) {
      const Event& e = p.events[next_event++];
      switch (e.kind) {
        case Event::Reset:
          r.v[kReset] = 1;
          hls.reset();
          flt.reset();
          open_loop.reset();
          break;
        case Event::Config:
          cfg_id = e.config_id;
          r.v[kConfigWrite] = 1;
          // The core latches a write after this period's samples; the float
          // model is reconfigured after its step below, to match.
          break;
        case Event::TunerFreeze:
        case Event::TunerUnfreeze:
          tuner_cmd(e.kind == Event::TunerFreeze ? kTunerCmdFreeze : kTunerCmdUnfreeze);
          flt.tuner().set_frozen(e.kind == Event::TunerFreeze);
          break;
        case Event::TunerReset:
          tuner_cmd(kTunerCmdResetToDesign);
          flt.tuner().reset_to_design();
          break;
        case Event::TunerSave:  // reads only: no command in the vectors
          saved.resize(static_cast<size_t>(hls.state().tuner.bins()));
          core_tuner_save(hls.state(), saved.data(), static_cast<int>(saved.size()));
          saved_float = flt.tuner().table();
          break;
        case Event::TunerRestore:
          restore_bin = 0;
          break;
      }
    }
    if (restore_bin >= 0) {
      tuner_cmd(kTunerCmdLoadBin);
      const TunerBinT<DefaultFormats>& b = saved.at(static_cast<size_t>(restore_bin));
      r.v[kTunerBin] = restore_bin;
      r.v[kTunerStiffness] = raw(b.stiffness);
      r.v[kTunerBeta] = raw(b.beta);
      // The float reference restores its own saved bin in the same period.
      flt.tuner().load_bin(restore_bin, saved_float.at(static_cast<size_t>(restore_bin)));
      if (++restore_bin == static_cast<int>(saved.size())) restore_bin = -1;
    }
    r.v[kConfigId] = cfg_id;
    apply_tuner_command(r, hls.state());  // the row's command, as replay and the RTL apply it
    atmd::ControllerInputs in;
    int float_dac;
    if (p.random_inputs) {
      in.accel_table = code(rng);
      in.accel_absorber = code(rng);
      in.reference = code(rng);
      float_dac = open_loop.step(in).dac_code;
    } else if (p.synthetic) {
      p.synthetic(k, rng, in);
      float_dac = open_loop.step(in).dac_code;
    } else {
      const atmd::LoopSample& x = loop.step();  // runs the float controller
      in = x.in;
      float_dac = x.out.dac_code;
    }
    if (r.v[kConfigWrite]) {
      hls.reconfigure(p.configs[static_cast<size_t>(cfg_id)]);
      flt.reconfigure(p.configs[static_cast<size_t>(cfg_id)]);
      open_loop.reconfigure(p.configs[static_cast<size_t>(cfg_id)]);
    }
    hls.step(in);
    r.v[kAccelTable] = in.accel_table;
    r.v[kAccelAbsorber] = in.accel_absorber;
    r.v[kReference] = in.reference;
    r.v[kFloatDac] = float_dac;
    fill_outputs(r, hls);
    if (progress && (k & 0xFFFF) == 0) progress(k, n);
  }
  return set;
}

std::optional<VectorMismatch> replay_hls(const VectorSet& set) {
  HlsControllerPort hls(set.configs.at(0));
  const auto& cols = vector_columns();
  for (const VectorRow& r : set.rows) {
    if (r.v[kReset]) hls.reset();
    if (r.v[kConfigWrite]) hls.reconfigure(set.configs.at(static_cast<size_t>(r.v[kConfigId])));
    apply_tuner_command(r, hls.state());
    atmd::ControllerInputs in;
    in.accel_table = static_cast<std::int32_t>(r.v[kAccelTable]);
    in.accel_absorber = static_cast<std::int32_t>(r.v[kAccelAbsorber]);
    in.reference = static_cast<std::int32_t>(r.v[kReference]);
    hls.step(in);
    VectorRow got = r;
    fill_outputs(got, hls);
    for (int c = kDac; c < kFloatDac; ++c)
      if (got.v[c] != r.v[c])
        return VectorMismatch{static_cast<long>(r.v[kN]), cols[static_cast<size_t>(c)], r.v[c],
                              got.v[c]};
  }
  return std::nullopt;
}

}  // namespace atmd_hls
