// SPDX-License-Identifier: Apache-2.0
#include "sim_vectors.hpp"

#include <cstdio>
#include <sstream>

#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "io/atomic_file.hpp"

namespace atmd_tb {

namespace {

void config_lines(std::ostringstream& o, const atmd_hls::CoreConfig& c) {
  const auto w = atmd_hls::rtl_config_words(c);
  char b[64];
  for (size_t k = 0; k < w.size(); ++k) {
    std::snprintf(b, sizeof b, "W %03x %08x\n",
                  atmd_hls::kRegConfigBase + 4u * static_cast<unsigned>(k), w[k]);
    o << b;
  }
}

}  // namespace

void write_sim_vectors(const std::filesystem::path& path, const atmd_hls::VectorSet& set) {
  std::vector<atmd_hls::CoreConfig> packed;
  for (const auto& c : set.configs)
    packed.push_back(atmd_hls::pack_config<atmd_hls::DefaultFormats>(c));
  std::ostringstream o;
  o << "# atmd-simvec 2\n# scenario: " << set.scenario << "\n";
  config_lines(o, packed.at(0));
  char b[64];
  std::snprintf(b, sizeof b, "W %03x %08x\n", atmd_hls::kRegCtrl,
                atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad);
  o << b;
  for (const auto& r : set.rows) {
    if (r.v[atmd_hls::kReset]) {
      std::snprintf(b, sizeof b, "W %03x %08x\n", atmd_hls::kRegCtrl, atmd_hls::kCtrlRestart);
      o << b;
    }
    if (r.v[atmd_hls::kConfigWrite]) {
      config_lines(o, packed.at(static_cast<size_t>(r.v[atmd_hls::kConfigId])));
      std::snprintf(b, sizeof b, "W %03x %08x\n", atmd_hls::kRegCtrl, atmd_hls::kCtrlCommit);
      o << b;
    }
    // The tuner's command as RtlCore issues it (TUNER_BIN and the data
    // registers first for a load); it acts before this period's step.
    if (const auto cmd = static_cast<std::uint32_t>(r.v[atmd_hls::kTunerCmd]); cmd != 0) {
      if (cmd == atmd_hls::kTunerCmdLoadBin) {
        const auto s = static_cast<std::uint64_t>(r.v[atmd_hls::kTunerStiffness]);
        const auto bt = static_cast<std::uint64_t>(r.v[atmd_hls::kTunerBeta]);
        const std::pair<std::uint32_t, std::uint32_t> w[] = {
            {atmd_hls::kRegTunerBin, static_cast<std::uint32_t>(r.v[atmd_hls::kTunerBin])},
            {atmd_hls::kRegTunerStiffness, static_cast<std::uint32_t>(s)},
            {atmd_hls::kRegTunerStiffness + 4u, static_cast<std::uint32_t>(s >> 32)},
            {atmd_hls::kRegTunerBeta, static_cast<std::uint32_t>(bt)},
            {atmd_hls::kRegTunerBeta + 4u, static_cast<std::uint32_t>(bt >> 32)}};
        for (const auto& [a, d] : w) {
          std::snprintf(b, sizeof b, "W %03x %08x\n", a, d);
          o << b;
        }
      }
      std::snprintf(b, sizeof b, "W %03x %08x\n", atmd_hls::kRegTunerCtrl, cmd);
      o << b;
    }
    o << "S";
    for (int c : {atmd_hls::kAccelTable, atmd_hls::kAccelAbsorber, atmd_hls::kReference}) {
      std::snprintf(b, sizeof b, " %06x", static_cast<unsigned>(r.v[c]) & 0xFFFFFFu);
      o << b;
    }
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c) {
      std::snprintf(b, sizeof b, " %llx", static_cast<unsigned long long>(r.v[c]));
      o << b;
    }
    o << "\n";
  }
  o << "E\n";
  atmd::write_file_atomically(path, o.str());
}

}  // namespace atmd_tb
