// SPDX-License-Identifier: Apache-2.0
// Compile-only check that tuner.hpp is warning-free C++14 as an HLS tool
// compiles it: the explicit instantiation checks every member of the block.
// Not part of the core (atmd_core.cpp) until the tuner is integrated.
#include "tuner.hpp"

template class atmd_hls::TunerT<atmd_hls::DefaultFormats>;
