// SPDX-License-Identifier: Apache-2.0
#pragma once
// The core's AXI4-Lite register map, in one place: the control and status
// registers and every configuration field of hls/core_config.hpp with its
// word address, width and format. From this table `atmd rtl-generate`
// writes the RTL's package (rtl/generated/atmd_pkg.sv), the C header for
// drivers (driver/generated/atmd_regs.h) and doc/register-map.md's table; the
// testbenches pack a configuration into register words with it.
#include <cstdint>
#include <string>
#include <vector>

#include "config_rules.hpp"
#include "core_config.hpp"

namespace atmd_hls {

inline constexpr std::uint32_t kRegId = 0x000;              // RO 'ATMD'
inline constexpr std::uint32_t kRegVersion = 0x004;         // RO map version
inline constexpr std::uint32_t kRegCtrl = 0x008;            // WO, self-clearing bits
inline constexpr std::uint32_t kRegStatus = 0x00C;          // RO flags
inline constexpr std::uint32_t kRegTunerCtrl = 0x04C;       // WO commands, reads pending
inline constexpr std::uint32_t kRegTunerBin = 0x050;        // RW bin of a read / load
inline constexpr std::uint32_t kRegTunerStiffness = 0x058;  // RW 64 b Q20.44
inline constexpr std::uint32_t kRegTunerBeta = 0x060;       // RW 64 b Q20.44
inline constexpr std::uint32_t kRegTunerUpdates = 0x068;    // RO
inline constexpr std::uint32_t kRegConfigBase = 0x100;
inline constexpr std::uint32_t kIdValue = 0x41544D44;  // "ATMD"
// 2: reference prefilter, sensor monitor; 3: shadow locked while a COMMIT
// is pending, sub-word stores at any offset, 64-bit high-word snapshot,
// CTRL combinations, strobe overruns, commit_cancelled, ENABLE reset to 0;
// 4: the self-tuner's configuration fields and their rules; 5: its
// tuner_shrink_ratio, rules on tuner_noise_c2 and tuner_shrink_ratio
inline constexpr std::uint32_t kRegmapVersion = 5;
// WATCHDOG's reset value: clocks without a sample before the DAC is stepped
// to 0 (five periods at 40 MHz and 50 kHz).
inline constexpr std::uint32_t kWatchdogDefaultClocks = 4000;

// CTRL bits. COMMIT: the shadow configuration is checked and, if valid,
// applied after the next period's outputs (as the HLS core's config_write);
// if invalid it is rejected whole (STATUS.config_rejected). Until then
// (STATUS.commit_pending) shadow writes are refused with SLVERR, so the set
// applied is the one written before the COMMIT. RESTART: the
// datapath restarts (filters, integrators, meter, window, ramp cleared, the
// safe coefficient set in force) with the configuration in force, or with
// LOAD set, with the shadow configuration if it is valid.
inline constexpr std::uint32_t kCtrlCommit = 1u << 0;
inline constexpr std::uint32_t kCtrlRestart = 1u << 1;
inline constexpr std::uint32_t kCtrlLoad = 1u << 2;

// TUNER_CTRL's commands, the value written (it reads 1 until the command is
// done). 0 and values above kTunerCmdLast are refused with SLVERR.
inline constexpr std::uint32_t kTunerCmdFreeze = 1;
inline constexpr std::uint32_t kTunerCmdUnfreeze = 2;
inline constexpr std::uint32_t kTunerCmdResetToDesign = 3;
inline constexpr std::uint32_t kTunerCmdReadBin = 4;  // TUNER_BIN's bin to TUNER_STIFFNESS/BETA
inline constexpr std::uint32_t kTunerCmdLoadBin = 5;  // TUNER_STIFFNESS/BETA to TUNER_BIN's bin
inline constexpr std::uint32_t kTunerCmdLast = kTunerCmdLoadBin;

struct StatusRegister {
  const char* name;
  std::uint32_t address;
  int width;
  const char* format;
  const char* doc;
};
const std::vector<StatusRegister>& status_registers();

// STATUS bits, in order from bit 0.
const std::vector<std::pair<const char*, const char*> >& status_bits();

// How a double becomes a field's stored bits (the type's quantization mode):
// flags and counts take whole numbers; fixed-point fields round half up
// (AP_RND) or floor (AP_TRN, the ADC-code formats).
enum FieldQuant { kQuantWhole = 0, kQuantRound = 1, kQuantFloor = 2 };

struct ConfigField {
  const char* name;  // as in CoreConfig
  int width;         // stored bits (1..64)
  bool is_signed;
  const char* format;  // Q notation or "bit" / "uint"
  const char* doc;
  std::uint64_t (*get)(const CoreConfig&);  // the stored bits, zero-extended to 64
  int frac;                                 // fraction bits (0 for flags and counts)
  int quant;                                // FieldQuant
  std::uint32_t address = 0;                // filled in by the layout
  int lsb = 0;                              // in the RTL's flat configuration vector
};

// In address order; each field starts a new 32-bit word.
const std::vector<ConfigField>& config_fields();
int config_word_count();

// The register words of a configuration (word k at kRegConfigBase + 4 k).
// The tuner's copies of core fields are not in the map (the core's own
// fields are; atmd_core.hpp: with_shared_tuner_fields).
std::vector<std::uint32_t> config_words(const CoreConfig& c);
// The same for the RTL core: since the RTL has the tuner
// (rtl/atmd_tuner.sv in rtl/atmd_core.sv, bit-exact to the HLS core's), the
// same words.
std::vector<std::uint32_t> rtl_config_words(const CoreConfig& c);

// The packed default rig configuration with the output off (ENABLE = 0):
// the RTL's reset values. Software enables the output.
const CoreConfig& reset_config();

// Generated sources (see rtl/generated/). rtl_package_sv: atmd_pkg.sv, every
// constant the RTL shares with the HLS model (register map, STATUS bits,
// engine opcodes and limits, coefficient latency).
std::string rtl_package_sv();
std::string regmap_defines_svh();
std::string regmap_c_header();
std::string regmap_markdown();
// driver/generated/atmd_config_fields.h: the field, reject-rule and trace
// tables the C driver packs and decodes with.
std::string driver_fields_header();
std::string coefficient_rom_sv();
// rtl/generated/atmd_config_rules.svh: the range rules of hls/config_rules.hpp.
std::string config_rules_svh();

}  // namespace atmd_hls
