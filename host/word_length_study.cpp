// SPDX-License-Identifier: Apache-2.0
#include "host/word_length_study.hpp"

#include <cmath>
#include <string>

#include "analysis/steady_state.hpp"
#include "host/float_compare.hpp"
#include "host/hls_controller_port.hpp"

namespace atmd_hls {

namespace {

// Variants: each narrows one group of formats (or all), the rest default.
struct CoefNarrow : DefaultFormats {  // low-pass coefficients Q2.22, gains Q8.16
  typedef ap_fixed<24, 2, AP_RND, AP_SAT> lpf_coef_t;
  typedef ap_fixed<24, 8, AP_RND, AP_SAT> gain_t;
  static const char* widths() { return "coef 24 (Q2.22), gain 24 (Q8.16)"; }
};
struct CoefMid : DefaultFormats {  // Q2.30 / Q8.24
  typedef ap_fixed<32, 2, AP_RND, AP_SAT> lpf_coef_t;
  typedef ap_fixed<32, 8, AP_RND, AP_SAT> gain_t;
  static const char* widths() { return "coef 32 (Q2.30), gain 32 (Q8.24)"; }
};
struct StateNarrow : DefaultFormats {  // low-pass and integrator states 32 bits
  typedef ap_fixed<32, 4, AP_RND, AP_SAT> lpf_state_t;
  typedef ap_fixed<32, 10, AP_RND, AP_SAT> integ_t;
  typedef ap_fixed<32, 1, AP_RND, AP_SAT> pole_t;
  static const char* widths() { return "lpf state 32 (Q4.28), integ 32 (Q10.22), pole 32"; }
};
struct StateMid : DefaultFormats {  // 40 bits
  typedef ap_fixed<40, 4, AP_RND, AP_SAT> lpf_state_t;
  typedef ap_fixed<40, 10, AP_RND, AP_SAT> integ_t;
  typedef ap_fixed<40, 1, AP_RND, AP_SAT> pole_t;
  static const char* widths() { return "lpf state 40 (Q4.36), integ 40 (Q10.30), pole 40"; }
};
struct SlowNarrow : DefaultFormats {  // coefficient engine 48 bits
  typedef ap_fixed<48, 20, AP_RND, AP_SAT> slow_t;
  static const char* widths() { return "coefficient engine 48 (Q20.28)"; }
};
struct Chosen : DefaultFormats {
  static const char* widths() {
    return "coef 40, lpf state 48, integ 56, pole 48, gain 48, engine 64 (the core)";
  }
};

template <class F>
StudyRow run_variant(const char* name, const atmd::LoopSetup& rig, int threads) {
  StudyRow r;
  r.name = name;
  r.formats = F::widths();
  atmd::LoopSetup s = rig;
  s.fe_of_t = [](double t) { return 45.0 + std::min(std::floor(t / 2.0), 10.0); };
  const CompareStats st = compare_with_float_t<F>(s, 22.0, 0.5, {});
  r.dac_rms_lsb = st.dac_err_rms;
  r.dac_peak_lsb = st.dac_err_peak;
  r.math_errors = st.math_errors;
  atmd::SteadyStateOptions opt;
  opt.threads = threads;
  const auto tab = atmd::attenuation_table(
      rig, {45.0, 50.0, 55.0}, opt, {},
      [](const atmd::ControllerConfig& c) { return std::make_unique<HlsControllerPortT<F> >(c); });
  r.att_45_db = tab[0].att_db;
  r.att_50_db = tab[1].att_db;
  r.att_55_db = tab[2].att_db;
  return r;
}

}  // namespace

std::vector<StudyRow> word_length_study(const atmd::LoopSetup& rig, int threads) {
  return {run_variant<Chosen>("chosen", rig, threads),
          run_variant<StateMid>("states 40", rig, threads),
          run_variant<StateNarrow>("states 32", rig, threads),
          run_variant<CoefMid>("coefs 32", rig, threads),
          run_variant<CoefNarrow>("coefs 24", rig, threads),
          run_variant<SlowNarrow>("engine 48", rig, threads)};
}

}  // namespace atmd_hls
