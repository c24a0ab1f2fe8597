// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Verilated atmd_core driven as a host drives the real core: 40 MHz
// clock, a strobe per control period, configuration over AXI4-Lite (shadow
// words from host/register_map.hpp, then COMMIT, or RESTART with LOAD),
// and every output and trace port read into a vector row after valid_o.
//
// Two pacings: `real` runs every period for its 800 clocks (a strobe every
// 20 us at 40 MHz); `fast` runs a period's clocks only while the core is busy
// (sample in flight or coefficient engine running) and the AXI writes: the
// idle clocks change no state (busy_o low), so the bits are the same.
#include <cstdint>
#include <memory>
#include <string>

#include "Vatmd_core.h"
#include "axil_agent.hpp"
#include "axil_checker.hpp"
#include "core_config.hpp"
#include "host/vector_format.hpp"

class VerilatedFstC;
class VerilatedContext;

namespace atmd_tb {

class RtlCore {
 public:
  enum class Pacing { Real, Fast };
  static constexpr int kClocksPerPeriod = 800;  // 40 MHz / 50 kHz

  explicit RtlCore(Pacing pacing = Pacing::Fast);
  ~RtlCore();
  RtlCore(const RtlCore&) = delete;
  RtlCore& operator=(const RtlCore&) = delete;

  // Power-on: rst_ni pulse, then the configuration loaded by RESTART | LOAD.
  void power_on(const atmd_hls::CoreConfig& cfg);
  // Mid-run events, before the next period (as a vector row's reset / config_write).
  void restart();
  void commit(const atmd_hls::CoreConfig& cfg);
  // One control period: strobe with the ADC codes, wait for valid_o, read
  // the outputs into the output and trace columns of `row`.
  void step(std::int32_t accel_table, std::int32_t accel_absorber, std::int32_t reference,
            atmd_hls::VectorRow& row);

  // AXI4-Lite single transfers; the response code is returned.
  int axi_write(std::uint32_t addr, std::uint32_t data, std::uint32_t strb = 0xF);
  std::uint32_t axi_read(std::uint32_t addr, int* resp = nullptr);

  // 64-bit registers: the low word first (it latches the high word).
  std::uint64_t axi_read64(std::uint32_t addr);
  void axi_write64(std::uint32_t addr, std::uint64_t v);
  // The self-tuner over TUNER_CTRL (the HLS core's core_tuner_*): a
  // command (atmd_regs.h ATMD_TUNER_*), its clocks run until it is done;
  // a bin read and load (TUNER_BIN, TUNER_STIFFNESS, TUNER_BETA, raw Q20.44).
  void tuner_command(std::uint32_t cmd);
  void tuner_read_bin(int bin, std::int64_t* stiffness, std::int64_t* beta);
  void tuner_load_bin(int bin, std::int64_t stiffness, std::int64_t beta);
  // A vector row's tuner command (tuner_cmd ..: none, or one of the above).
  void tuner_row_command(const atmd_hls::VectorRow& row);

  // Clocks from the strobe's sampling edge to valid_o, last period.
  [[nodiscard]] int latency_clocks() const { return latency_; }
  [[nodiscard]] std::uint64_t clocks() const { return clocks_; }
  // Bus responses the protocol checker has seen (it runs on every clock).
  [[nodiscard]] long axi_transfers() const { return checker_.transfers(); }
  Vatmd_core& model() { return *m_; }
  // Background bus traffic (rtl_sim/axil_agent.hpp) on every clock, set
  // aside (drained, then paused) while the harness makes its own transfers;
  // nullptr detaches. The harness's shadow writes make the agent forget the
  // shadow.
  void attach_agent(AxilAgent<Vatmd_core>* agent) {
    agent_ = agent;
    agent_paused_ = false;
  }
  // One clock (the agent, if attached and not paused, drives the bus).
  void tick();

  // FST waveform of the clocks from now until stop_trace() (or destruction).
  void start_trace(const std::string& path);
  void stop_trace();

 private:
  void drain_agent();
  void write_config(const atmd_hls::CoreConfig& cfg);

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vatmd_core> m_;
  std::unique_ptr<VerilatedFstC> fst_;
  Pacing pacing_;
  std::uint64_t clocks_ = 0;
  int period_clocks_ = 0;  // clocks spent in the current period so far
  int latency_ = 0;
  AxilAgent<Vatmd_core>* agent_ = nullptr;
  AxilChecker<Vatmd_core> checker_;  // every clock; throws on a violation
  bool agent_paused_ = false;
};

// The RTL core behind the closed loop's ControllerPort (RTL in the loop):
// what HlsControllerPort does with the HLS model, through the same boundary.
}  // namespace atmd_tb
