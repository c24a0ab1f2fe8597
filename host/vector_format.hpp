// SPDX-License-Identifier: Apache-2.0
#pragma once
// Test-vector files: per control period the core's inputs (ADC codes, reset,
// configuration write), the HLS model's expected outputs and trace signals
// as raw two's-complement integers, and the float controller's DAC code (for
// the error budget). Format "atmd-vectors 1", documented in vectors/README.md:
//
//   # atmd-vectors 1
//   # scenario: <name>
//   # seed: <uint64>
//   # generator: atmd <version>
//   # formats: <column>=<Q format>, ...
//   # config <id>: <one-line JSON of the controller configuration>
//   n,reset,config_write,config_id,tuner_cmd,...     (header)
//   0,0,0,0,-1234,...                                 (one row per period)
//
// CSV of integers so standard tools read it; a strict reader here, because
// 64-bit raw values do not survive a trip through double.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "controller/controller_config.hpp"

namespace atmd_hls {

// 2: sensor_stuck, sensor_fault; 3: the tuner's host commands (tuner_cmd ..)
inline constexpr int kVectorFormatVersion = 3;

// Column names, in file order; fixed for the format version.
const std::vector<std::string>& vector_columns();

// Indices of the columns, for readable code.
enum VectorColumn : int {
  kN,
  kReset,
  kConfigWrite,
  kConfigId,
  // One TUNER_CTRL command a period, before its samples (0: none): freeze,
  // unfreeze, reset to design, or load tuner_stiffness and tuner_beta
  // (raw Q20.44, the register's values) into bin tuner_bin (0 unless a load).
  kTunerCmd,
  kTunerBin,
  kTunerStiffness,
  kTunerBeta,
  kAccelTable,
  kAccelAbsorber,
  kReference,  // inputs
  kDac,
  kActive,
  kLimited,
  kDacSaturated,
  kAdcClip,
  kRefLost,
  kFeValid,
  kConfigRejected,
  kMathError,
  kSensorStuck,
  kSensorFault,  // outputs
  kFe,
  kPeriod,
  kA1,
  kV1,
  kX1,
  kA2,
  kV2,
  kX2,
  kGamma,
  kBeta,
  kGp,
  kGv,
  kForce,
  kCommand,
  kRamp,
  kFloatDac,  // trace
  kColumnCount
};

struct VectorRow {
  std::int64_t v[kColumnCount];  // by vector_columns() index
};

struct VectorSet {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string generator;
  std::vector<atmd::ControllerConfig> configs;  // index = config_id
  std::vector<VectorRow> rows;
};

// Writes atomically (temporary file, then rename).
void write_vectors(const std::filesystem::path& path, const VectorSet& set);
// Throws atmd::InputError naming the file, line and column on any defect:
// wrong magic or version, missing header lines, malformed config, wrong
// column set, non-integer or out-of-range fields, truncated rows.
VectorSet read_vectors(const std::filesystem::path& path);
VectorSet parse_vectors(const std::string& text, const std::string& source);
std::string format_vectors(const VectorSet& set);

}  // namespace atmd_hls
