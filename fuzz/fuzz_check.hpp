// SPDX-License-Identifier: Apache-2.0
#pragma once
// The fuzz targets' assertion: abort (which libFuzzer reports as a crash, with
// the input saved) when an invariant fails. assert() would vanish under NDEBUG.
#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond)                                                                \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (0)
