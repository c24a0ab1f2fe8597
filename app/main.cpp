// SPDX-License-Identifier: Apache-2.0
// atmd: the command-line front end of the golden model. One subcommand per
// job; every job reads the same config file, writes CSV/PNG into --out and
// prints a summary (or, with --json, one JSON document on stdout).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "io/errors.hpp"

int main(int argc, char** argv) {
  using namespace atmd;
  CLI::App app{"atmd - golden model, scenarios and tools of the ATMD FPGA controller core"};
  app.require_subcommand(1);
  CommonOptions common;
  auto add_common = [&](CLI::App* sub) {
    sub->add_option("--config", common.config, "configuration file (JSON with comments)")
        ->check(CLI::ExistingFile);
    sub->add_option("--out", common.out, "output folder for CSV, PNG and reports")
        ->capture_default_str();
    sub->add_flag("--json", common.json, "print one machine-readable JSON summary on stdout");
    sub->add_option("--threads", common.threads, "worker threads")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    sub->add_flag("--no-progress", common.no_progress, "never draw progress bars");
    sub->add_flag("--configured-absorber", common.configured_absorber,
                  "rig controller with the configuration's k2 and fa_hz (for the default rig "
                  "the plant's own: the perfect model) instead of the added-mass "
                  "identification's (noisy synthetic bench sweeps, the default)");
    sub->add_flag("--hls-core", common.hls_core,
                  "robustness scenario: the HLS core (fixed point, its tuner) as the controller "
                  "under test instead of the float one");
  };

  std::vector<std::string> names;
  auto* sc = app.add_subcommand("scenario",
                                "run named experiments of the paper (or 'all'; 'list' lists them)");
  sc->add_option("names", names, "scenario names")->required();
  add_common(sc);

  FrfOptions frf;
  auto* fr =
      app.add_subcommand("frf", "exact frequency response of a plant, passive or with control");
  fr->add_option("--plant", frf.plant, "rig or engine")
      ->check(CLI::IsMember({"rig", "engine"}))
      ->capture_default_str();
  fr->add_option("--controlled", frf.controlled_hz,
                 "controller frozen at this design frequency [Hz]");
  fr->add_option("--from", frf.from_hz, "first frequency [Hz]")->capture_default_str();
  fr->add_option("--to", frf.to_hz, "last frequency [Hz]")->capture_default_str();
  fr->add_option("--points", frf.points, "number of frequencies (linear)")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000000));
  fr->add_flag("--coil-open", frf.coil_open, "rig: VCM coil open");
  add_common(fr);

  IdentifyOptions id;
  auto* idn = app.add_subcommand("identify",
                                 "identification procedures on measured data (CSV in, result out)");
  idn->require_subcommand(1);
  auto* sp = idn->add_subcommand(
      "spring", "stiffness and dynamic mass from added-mass peak frequencies (eq. 8)");
  sp->add_option("csv", id.csv, "CSV with columns added_mass_kg, frequency_hz")
      ->required()
      ->check(CLI::ExistingFile);
  sp->add_option("--target-hz", id.target_hz, "tuning target for the mass to add")
      ->capture_default_str();
  add_common(sp);
  auto* dm = idn->add_subcommand("damping", "damping by reverse fit of the transmissibility");
  dm->add_option("csv", id.csv, "CSV with columns frequency_hz, transmissibility [, phase_rad]")
      ->required()
      ->check(CLI::ExistingFile);
  dm->add_option("--mass", id.mass, "absorber dynamic mass [kg]")->required();
  dm->add_option("--stiffness", id.stiffness, "absorber stiffness [N/m]; omit to fit it too");
  add_common(dm);
  auto* bf = idn->add_subcommand("beta-fit", "eq. 9 polynomial fit of characterized beta(f)");
  bf->add_option("csv", id.csv, "CSV with columns fe_hz, beta")
      ->required()
      ->check(CLI::ExistingFile);
  bf->add_option("--degree", id.degree, "polynomial degree")
      ->capture_default_str()
      ->check(CLI::Range(0, 3));
  add_common(bf);

  bool print_default = false;
  std::string check_file;
  auto* cf =
      app.add_subcommand("config", "print the commented default configuration, or check a file");
  cf->add_flag("--default", print_default, "print the commented default configuration");
  cf->add_option("--check", check_file, "validate a configuration file");

  auto* demo =
      app.add_subcommand("demo", "the main job: every scenario, the tables, plots and a report");
  add_common(demo);
  std::string demo_doc;
  demo->add_option("--update-doc", demo_doc,
                   "rewrite the demo block of this markdown file (doc/results.md) from this run");

  int bench_repeats = 3;
  auto* study =
      app.add_subcommand("hls-study", "word-length study of the HLS core's fixed-point formats");
  add_common(study);
  auto* hlsc =
      app.add_subcommand("hls", "HLS core vs float: bit accuracy on Fig. 20, closed-loop table");
  add_common(hlsc);

  std::string vec_action;
  std::vector<std::string> vec_args;
  std::uint64_t vec_seed = 1;
  long vec_periods = 0;
  auto* vec =
      app.add_subcommand("vectors", "test vectors: list | generate SCENARIO... | check FILE...");
  vec->add_option("action", vec_action, "list, generate or check")
      ->required()
      ->check(CLI::IsMember({"list", "generate", "check"}));
  vec->add_option("args", vec_args, "scenario names (or 'all') / vector files");
  vec->add_option("--seed", vec_seed, "noise seed")->capture_default_str();
  vec->add_option("--periods", vec_periods, "periods (0: the scenario's length)")
      ->capture_default_str();
  add_common(vec);

  std::string rtl_action, rtl_which = "ci", rtl_fst;
  long rtl_periods = 0;
  std::uint64_t rtl_seed = 1;
  bool rtl_real = false;
  double rtl_sweep = 60.0, rtl_table_step = 0.5;
  auto* rtl = app.add_subcommand(
      "rtl",
      "the RTL core: regress (Verilator bit accuracy) | loop (RTL in the loop) | bench | icarus");
  rtl->add_option("action", rtl_action, "regress, loop, bench or icarus")
      ->required()
      ->check(CLI::IsMember({"regress", "loop", "bench", "icarus"}));
  rtl->add_option("--scenarios", rtl_which,
                  "ci, long (all, >= 10 M periods) or names, comma-separated")
      ->capture_default_str();
  rtl->add_option("--periods", rtl_periods, "periods per scenario (0: its length)")
      ->capture_default_str();
  rtl->add_option("--seed", rtl_seed, "noise seed")->capture_default_str();
  rtl->add_flag("--real-rate", rtl_real,
                "clock every period's 800 clocks (default: skip idle ones)");
  rtl->add_option("--fst", rtl_fst,
                  "on a mismatch, write an FST waveform of the periods before it");
  rtl->add_option("--sweep-s", rtl_sweep, "loop: Fig. 20 sweep duration [s]")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 600.0));
  rtl->add_option("--table-step-hz", rtl_table_step,
                  "loop: attenuation table spacing over 45-55 Hz [Hz]")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  add_common(rtl);

  std::string gen_root = ".";
  auto* gen = app.add_subcommand("rtl-generate",
                                 "write rtl/generated/ (ROM, register map), driver/generated/ (C "
                                 "headers) and the table of doc/register-map.md");
  gen->add_option("--root", gen_root, "project root")->capture_default_str();

  auto* bench =
      app.add_subcommand("bench", "benchmark: the 60 s Fig. 20 closed loop and the HLS core alone");
  bench->add_option("--repeats", bench_repeats, "runs (median reported)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  add_common(bench);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 has its own code per error kind (105: a missing file, ...); a
    // usage error is bad input like any other: 2, as documented.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (sc->parsed()) return run_scenarios(common, names);
    if (fr->parsed()) return run_frf(common, frf);
    if (sp->parsed()) return run_identify_spring(common, id);
    if (dm->parsed()) return run_identify_damping(common, id);
    if (bf->parsed()) return run_identify_beta(common, id);
    if (cf->parsed()) return run_config(print_default, check_file);
    if (demo->parsed()) return run_demo(common, demo_doc);
    if (bench->parsed()) return run_bench(common, bench_repeats);
    if (study->parsed()) return run_hls_study(common);
    if (hlsc->parsed()) return run_hls_attenuation(common);
    if (gen->parsed()) return run_rtl_generate(gen_root);
    if (rtl->parsed()) {
#ifdef ATMD_WITH_RTL
      return run_rtl(common, rtl_action, rtl_which, rtl_periods, rtl_seed, rtl_real, rtl_fst,
                     rtl_sweep, rtl_table_step);
#else
      throw InputError("rtl: this atmd was built without the Verilated core (ATMD_WITH_RTL=OFF)");
#endif
    }
    if (vec->parsed()) return run_vectors(common, vec_action, vec_args, vec_seed, vec_periods);
  } catch (const InputError& e) {
    std::fprintf(stderr, "atmd: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atmd: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
