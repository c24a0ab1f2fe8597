// SPDX-License-Identifier: Apache-2.0
#pragma once
// A vector set as a plain stimulus file for HDL testbenches (Icarus reads it
// with $fscanf): what the host does over AXI4-Lite, and per period the ADC
// codes with the expected outputs. Format "atmd-simvec 1", one record a line,
// every number hexadecimal:
//   W <addr> <data>                      an AXI4-Lite write (32 bit)
//   S <accel_table> <accel_absorber> <reference> <24 expected>
//                                        a strobe; the expected outputs in the
//                                        vector columns' order dac .. ramp,
//                                        two's complement, sign-extended to 64 bits
//   E                                    end
#include <filesystem>

#include "host/vector_format.hpp"

namespace atmd_tb {

void write_sim_vectors(const std::filesystem::path& path, const atmd_hls::VectorSet& set);

}  // namespace atmd_tb
