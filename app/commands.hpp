// SPDX-License-Identifier: Apache-2.0
#pragma once
// The atmd subcommands. Each returns the process exit code: 0 success, 1 a
// scenario's own acceptance figures were not met, 2 bad input (InputError).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace atmd {

struct CommonOptions {
  std::string config;  // empty: built-in defaults
  std::string out = "out";
  bool json = false;
  bool no_progress = false;
  int threads = 2;
  bool configured_absorber = false;  // ScenarioContext::configured_absorber
  bool hls_core = false;             // ScenarioContext::robustness_controller: the HLS core
};

struct FrfOptions {
  std::string plant = "rig";
  double controlled_hz = 0.0;  // 0: passive
  double from_hz = 5.0, to_hz = 100.0;
  int points = 1901;
  bool coil_open = false;
};

struct IdentifyOptions {
  std::string csv;
  double target_hz = 50.0;
  double mass = 0.0;
  double stiffness = 0.0;  // 0: fit it
  int degree = 2;
};

int run_scenarios(const CommonOptions& c, const std::vector<std::string>& names);
int run_frf(const CommonOptions& c, const FrfOptions& o);
int run_identify_spring(const CommonOptions& c, const IdentifyOptions& o);
int run_identify_damping(const CommonOptions& c, const IdentifyOptions& o);
int run_identify_beta(const CommonOptions& c, const IdentifyOptions& o);
int run_config(bool print_default, const std::string& check_file);
// update_doc: a markdown file whose demo block (<!-- demo:begin/end -->)
// is rewritten with this run's report (doc/results.md); empty: none.
int run_demo(const CommonOptions& c, const std::string& update_doc = "");
int run_bench(const CommonOptions& c, int repeats);
int run_hls_study(const CommonOptions& c);
int run_hls_attenuation(const CommonOptions& c);
int run_rtl_generate(const std::string& root);
int run_rtl(const CommonOptions& c, const std::string& action, const std::string& which,
            long periods, std::uint64_t seed, bool real_rate, const std::string& fst,
            double sweep_s, double table_step_hz);
// doc/register-map.md with its register table replaced by the generated one.
std::string doc_with_regmap(const std::string& doc, const std::string& path);
// `text` with the lines between <!-- name:begin --> and <!-- name:end --> replaced
// by `content`; InputError naming `path` if the markers are missing.
std::string with_marked_block(const std::string& text, const std::string& name,
                              const std::string& content, const std::string& path);
std::string read_text_file(const std::filesystem::path& p);
int run_vectors(const CommonOptions& c, const std::string& action,
                const std::vector<std::string>& args, std::uint64_t seed, long periods);

}  // namespace atmd
