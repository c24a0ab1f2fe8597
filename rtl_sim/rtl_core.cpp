// SPDX-License-Identifier: Apache-2.0
#include "rtl_core.hpp"

#include <verilated.h>
#include <verilated_fst_c.h>
#if VM_COVERAGE
#include <verilated_cov.h>
#endif

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "host/register_map.hpp"
#include "verilator_harness.hpp"

namespace atmd_tb {

using atmd_hls::VectorRow;

RtlCore::RtlCore(Pacing pacing)
    : ctx_(std::make_unique<VerilatedContext>()), m_(), pacing_(pacing) {
  ctx_->traceEverOn(true);
  m_ = std::make_unique<Vatmd_core>(ctx_.get());
  Vatmd_core& m = *m_;
  m.clk_i = 0;
  m.rst_ni = 1;
  m.strobe_i = 0;
  m.accel_table_i = 0;
  m.accel_absorber_i = 0;
  m.reference_i = 0;
  m.s_axil_awvalid_i = 0;
  m.s_axil_wvalid_i = 0;
  m.s_axil_bready_i = 1;
  m.s_axil_arvalid_i = 0;
  m.s_axil_rready_i = 1;
  m.s_axil_wstrb_i = 0xF;
  m.eval();
}

RtlCore::~RtlCore() {
  stop_trace();
  m_->final();
#if VM_COVERAGE
  // Line and toggle coverage (the ATMD_RTL_COVERAGE build): one file per
  // model instance, merged by verilator_coverage (scripts/rtl_coverage.sh).
  if (const char* dir = std::getenv("ATMD_COVERAGE_DIR")) {
    static std::atomic<int> serial{0};
    const std::string path = std::string(dir) + "/cov_" + std::to_string(::getpid()) + "_" +
                             std::to_string(serial++) + ".dat";
    ctx_->coveragep()->write(path.c_str());
  }
#endif
}

void RtlCore::tick() {
  const bool agent = agent_ != nullptr;
  m_->clk_i = 0;
  m_->eval();
  if (fst_) fst_->dump(ctx_->time());
  ctx_->timeInc(12);  // 12.5 ns half period at 40 MHz, in ns
  checker_.before_edge(*m_);
  if (agent) agent_->before_edge(*m_);
  m_->clk_i = 1;
  m_->eval();
  if (agent) {
    agent_->after_edge(*m_);
    m_->eval();
  }
  if (fst_) fst_->dump(ctx_->time());
  ctx_->timeInc(13);
  ++clocks_;
  ++period_clocks_;
}

void RtlCore::start_trace(const std::string& path) {
  if (fst_) return;
  fst_ = std::make_unique<VerilatedFstC>();
  m_->trace(fst_.get(), 99);
  fst_->open(path.c_str());
}

void RtlCore::stop_trace() {
  if (!fst_) return;
  fst_->close();
  fst_.reset();
}

void RtlCore::drain_agent() {
  if (!agent_ || agent_paused_) return;
  agent_->set_active(false);
  for (int guard = 0; !agent_->idle(); ++guard) {
    tick();
    if (guard > 100000) throw std::runtime_error("AXI agent: outstanding transfers never finish");
  }
  agent_paused_ = true;
  agent_->yield(true);
  Vatmd_core& m = *m_;
  m.s_axil_awvalid_i = 0;
  m.s_axil_wvalid_i = 0;
  m.s_axil_arvalid_i = 0;
  m.s_axil_bready_i = 1;
  m.s_axil_rready_i = 1;
  m.eval();
}

int RtlCore::axi_write(std::uint32_t addr, std::uint32_t data, std::uint32_t strb) {
  drain_agent();
  Vatmd_core& m = *m_;
  m.s_axil_awaddr_i = addr;
  m.s_axil_wdata_i = data;
  m.s_axil_wstrb_i = strb;
  m.s_axil_awvalid_i = 1;
  m.s_axil_wvalid_i = 1;
  m.s_axil_bready_i = 1;
  m.eval();
  // AW and W each until its own handshake (the slave may take them apart).
  int guard = 0;
  while (m.s_axil_awvalid_i || m.s_axil_wvalid_i) {
    const bool aw = m.s_axil_awvalid_i && m.s_axil_awready_o;
    const bool w = m.s_axil_wvalid_i && m.s_axil_wready_o;
    tick();
    if (aw) m.s_axil_awvalid_i = 0;
    if (w) m.s_axil_wvalid_i = 0;
    m.eval();
    if (++guard > 1000) throw std::runtime_error("AXI write: no AWREADY/WREADY");
  }
  while (!m.s_axil_bvalid_o) {
    tick();
    if (++guard > 1000) throw std::runtime_error("AXI write: no BVALID");
  }
  const int resp = m.s_axil_bresp_o;
  tick();  // BREADY was high: the response is taken
  if (agent_ && addr >= atmd_hls::kRegConfigBase) agent_->forget_shadow();
  return resp;
}

std::uint32_t RtlCore::axi_read(std::uint32_t addr, int* resp) {
  drain_agent();
  Vatmd_core& m = *m_;
  m.s_axil_araddr_i = addr;
  m.s_axil_arvalid_i = 1;
  m.s_axil_rready_i = 1;
  m.eval();
  int guard = 0;
  while (!m.s_axil_arready_o) {
    tick();
    if (++guard > 1000) throw std::runtime_error("AXI read: no ARREADY");
  }
  tick();
  m.s_axil_arvalid_i = 0;
  m.eval();
  while (!m.s_axil_rvalid_o) {
    tick();
    if (++guard > 1000) throw std::runtime_error("AXI read: no RVALID");
  }
  const std::uint32_t d = m.s_axil_rdata_o;
  if (resp) *resp = m.s_axil_rresp_o;
  tick();
  return d;
}

void RtlCore::write_config(const atmd_hls::CoreConfig& cfg) {
  const std::vector<std::uint32_t> w = atmd_hls::config_words(cfg);
  for (size_t k = 0; k < w.size(); ++k)
    axi_write(atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(k), w[k]);
}

void RtlCore::power_on(const atmd_hls::CoreConfig& cfg) {
  Vatmd_core& m = *m_;
  m.clk_i = 0;
  m.rst_ni = 1;
  m.eval();
  m.rst_ni = 0;  // a real falling edge
  m.eval();
  tick();
  m.rst_ni = 1;
  m.eval();
  write_config(cfg);
  axi_write(atmd_hls::kRegCtrl, atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad);
}

std::uint64_t RtlCore::axi_read64(std::uint32_t addr) {
  const std::uint64_t lo = axi_read(addr);
  return lo | (static_cast<std::uint64_t>(axi_read(addr + 4)) << 32);
}

void RtlCore::axi_write64(std::uint32_t addr, std::uint64_t v) {
  if (axi_write(addr, static_cast<std::uint32_t>(v)) != 0 ||
      axi_write(addr + 4, static_cast<std::uint32_t>(v >> 32)) != 0)
    throw std::runtime_error("AXI write: SLVERR for a 64-bit register");
}

void RtlCore::tuner_command(std::uint32_t cmd) {
  if (axi_write(atmd_hls::kRegTunerCtrl, cmd) != 0)
    throw std::runtime_error("TUNER_CTRL: command refused");
  int guard = 0;
  while (axi_read(atmd_hls::kRegTunerCtrl) != 0)
    if (++guard > 100000) throw std::runtime_error("TUNER_CTRL: command not done");
}

void RtlCore::tuner_read_bin(int bin, std::int64_t* stiffness, std::int64_t* beta) {
  if (axi_write(atmd_hls::kRegTunerBin, static_cast<std::uint32_t>(bin)) != 0)
    throw std::runtime_error("TUNER_BIN: SLVERR");
  tuner_command(atmd_hls::kTunerCmdReadBin);
  *stiffness = static_cast<std::int64_t>(axi_read64(atmd_hls::kRegTunerStiffness));
  *beta = static_cast<std::int64_t>(axi_read64(atmd_hls::kRegTunerBeta));
}

void RtlCore::tuner_load_bin(int bin, std::int64_t stiffness, std::int64_t beta) {
  if (axi_write(atmd_hls::kRegTunerBin, static_cast<std::uint32_t>(bin)) != 0)
    throw std::runtime_error("TUNER_BIN: SLVERR");
  axi_write64(atmd_hls::kRegTunerStiffness, static_cast<std::uint64_t>(stiffness));
  axi_write64(atmd_hls::kRegTunerBeta, static_cast<std::uint64_t>(beta));
  tuner_command(atmd_hls::kTunerCmdLoadBin);
}

void RtlCore::tuner_row_command(const atmd_hls::VectorRow& row) {
  const auto cmd = static_cast<std::uint32_t>(row.v[atmd_hls::kTunerCmd]);
  if (cmd == atmd_hls::kTunerCmdLoadBin)
    tuner_load_bin(static_cast<int>(row.v[atmd_hls::kTunerBin]), row.v[atmd_hls::kTunerStiffness],
                   row.v[atmd_hls::kTunerBeta]);
  else if (cmd != 0)
    tuner_command(cmd);
}

void RtlCore::restart() { axi_write(atmd_hls::kRegCtrl, atmd_hls::kCtrlRestart); }

void RtlCore::commit(const atmd_hls::CoreConfig& cfg) {
  write_config(cfg);
  axi_write(atmd_hls::kRegCtrl, atmd_hls::kCtrlCommit);
}

void RtlCore::step(std::int32_t accel_table, std::int32_t accel_absorber, std::int32_t reference,
                   VectorRow& row) {
  Vatmd_core& m = *m_;
  if (agent_ && agent_paused_) {  // the harness's transfers are done
    agent_paused_ = false;
    agent_->yield(false);
    agent_->set_active(true);
  }
  // The rest of the previous period (the AXI writes above count in it).
  if (pacing_ == Pacing::Real) {
    while (period_clocks_ < kClocksPerPeriod) tick();
  } else {
    // Idle clocks skipped, but no period longer than a real one: the
    // engine's run spans periods (its budget counts them at 750 clocks or
    // more), and the strobe watchdog must not see a gap.
    while (m.busy_o && period_clocks_ < kClocksPerPeriod) tick();
  }
  period_clocks_ = 0;
  m.accel_table_i = static_cast<std::uint32_t>(accel_table) & 0xFFFFFFu;
  m.accel_absorber_i = static_cast<std::uint32_t>(accel_absorber) & 0xFFFFFFu;
  m.reference_i = static_cast<std::uint32_t>(reference) & 0xFFFFFFu;
  m.strobe_i = 1;
  tick();
  m.strobe_i = 0;
  int lat = 0;
  while (!m.valid_o) {
    tick();
    if (++lat > 200) throw std::runtime_error("atmd_core: no valid_o within 200 clocks");
  }
  latency_ = lat + 1;
  using atmd_hls::VectorColumn;
  row.v[atmd_hls::kDac] = sext(m.dac_o, 16);
  row.v[atmd_hls::kActive] = m.active_o;
  row.v[atmd_hls::kLimited] = m.limited_o;
  row.v[atmd_hls::kDacSaturated] = m.dac_saturated_o;
  row.v[atmd_hls::kAdcClip] = m.adc_clip_o;
  row.v[atmd_hls::kRefLost] = m.ref_lost_o;
  row.v[atmd_hls::kFeValid] = m.fe_valid_o;
  row.v[atmd_hls::kConfigRejected] = m.config_rejected_o;
  row.v[atmd_hls::kMathError] = m.math_error_o;
  row.v[atmd_hls::kSensorStuck] = m.sensor_stuck_o;
  row.v[atmd_hls::kSensorFault] = m.sensor_fault_o;
  row.v[atmd_hls::kFe] = sext(m.fe_o, 40);
  row.v[atmd_hls::kPeriod] = sext(m.period_o, 48);
  row.v[atmd_hls::kA1] = sext(m.a1_o, 48);
  row.v[atmd_hls::kV1] = sext(m.v1_o, 56);
  row.v[atmd_hls::kX1] = sext(m.x1_o, 56);
  row.v[atmd_hls::kA2] = sext(m.a2_o, 48);
  row.v[atmd_hls::kV2] = sext(m.v2_o, 56);
  row.v[atmd_hls::kX2] = sext(m.x2_o, 56);
  row.v[atmd_hls::kGamma] = sext(m.gamma_o, 64);
  row.v[atmd_hls::kBeta] = sext(m.beta_o, 64);
  row.v[atmd_hls::kGp] = sext(m.gp_o, 48);
  row.v[atmd_hls::kGv] = sext(m.gv_o, 48);
  row.v[atmd_hls::kForce] = sext(m.force_o, 48);
  row.v[atmd_hls::kCommand] = sext(m.command_o, 48);
  row.v[atmd_hls::kRamp] = static_cast<std::int64_t>(m.ramp_o);
}

}  // namespace atmd_tb
