# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (ATMD_FUZZ=ON, clang only; run them with scripts/fuzz.sh).
# The whole build is compiled with -fsanitize=fuzzer-no-link (coverage feedback
# inside the parsers and the core, not just the harness) plus ASan and UBSan;
# only the targets link libFuzzer's main.
foreach(name csv config vectors hls_core)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE atmd_hls_host atmd_golden atmd_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
