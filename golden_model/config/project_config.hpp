// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one configuration file of the tools: plant truth (rig, engine), the FPGA
// boundary (sensors, converters) and the controllers' settings. JSON with
// comments; every key optional (absent keys keep their default), unknown keys
// and wrong types rejected with the file, line and key path. The field list in
// project_config.cpp is the single source for loading, saving, and the
// commented default file (`atmd config --default`).
#include <filesystem>
#include <string>

#include "controller/controller_config.hpp"
#include "plant/engine_plant.hpp"
#include "plant/rig_plant.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

struct ProjectConfig {
  RigParams rig;
  EngineParams engine;
  BoundarySetup boundary;
  ControllerConfig rig_controller = rig_controller_defaults();
  ControllerConfig engine_controller = engine_controller_defaults();

  void validate() const;  // every part's own validation
};

// Throws InputError "file:line: key 'a.b': reason" on any problem.
ProjectConfig load_config(const std::filesystem::path& path);
ProjectConfig parse_config(const std::string& text, const std::string& source_name);
// The full configuration, every field with its unit and meaning as a comment.
std::string commented_config(const ProjectConfig& cfg);

// One controller configuration as compact one-line JSON, and back (for the
// headers of vector files). The parse validates like load_config.
std::string controller_config_json(const ControllerConfig& c);
ControllerConfig parse_controller_config_json(const std::string& text,
                                              const std::string& source_name);

}  // namespace atmd
