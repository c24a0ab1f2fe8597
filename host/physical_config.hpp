// SPDX-License-Identifier: Apache-2.0
#pragma once
// The float controller's configuration as the driver's C struct
// (driver/include/atmd_units.h): the one conversion to the core's units
// (atmd_core_values_from_physical) is C, shared by the host's packing code
// and the driver.
#include <string>

#include "atmd_units.h"
#include "controller/controller_config.hpp"

namespace atmd_hls {

atmd_physical_config physical_config(const atmd::ControllerConfig& c, bool enable = true);

// driver/generated/atmd_rig_defaults.h: the rig's default configuration
// (atmd::rig_controller_defaults()) as a C initializer, every double
// printed so that it reads back to the same bits.
std::string driver_rig_defaults_header();

}  // namespace atmd_hls
