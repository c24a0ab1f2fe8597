// SPDX-License-Identifier: Apache-2.0
#pragma once
// A passive AXI4-Lite protocol checker on a Verilated model's s_axil_*
// ports, whoever drives them: RtlCore runs it on every clock of every RTL
// test and throws at the first violation. before_edge() sees the values the
// coming rising edge samples.
//   slave:  no READY and no response in reset or the clock after it; BVALID
//           with BRESP, RVALID with RDATA and RRESP held until their READY;
//           a B only after the AW and the W of its write, an R only after
//           its AR (counted, in order);
//   master: AWVALID/WVALID/ARVALID with their payloads held until READY
//           (outside reset).
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace atmd_tb {

template <class M>
class AxilChecker {
 public:
  void before_edge(const M& m) {
    const bool in_reset = !m.rst_ni;
    if ((in_reset || after_reset_) &&
        (m.s_axil_awready_o || m.s_axil_wready_o || m.s_axil_arready_o || m.s_axil_bvalid_o ||
         m.s_axil_rvalid_o))
      fail("READY or a response in reset or the clock after it");
    if (in_reset) {
      aw_ = w_ = ar_ = b_ = r_ = 0;
      b_held_ = r_held_ = aw_held_ = w_held_ = ar_held_ = false;
      after_reset_ = true;
      return;
    }
    after_reset_ = false;
    if (b_held_ && (!m.s_axil_bvalid_o || m.s_axil_bresp_o != bresp_))
      fail("BVALID or BRESP changed before BREADY");
    if (r_held_ && (!m.s_axil_rvalid_o || m.s_axil_rdata_o != rdata_ || m.s_axil_rresp_o != rresp_))
      fail("RVALID, RDATA or RRESP changed before RREADY");
    if (aw_held_ && (!m.s_axil_awvalid_i || m.s_axil_awaddr_i != awaddr_))
      fail("AWVALID or AWADDR changed before AWREADY (master)");
    if (w_held_ && (!m.s_axil_wvalid_i || m.s_axil_wdata_i != wdata_ || m.s_axil_wstrb_i != wstrb_))
      fail("WVALID, WDATA or WSTRB changed before WREADY (master)");
    if (ar_held_ && (!m.s_axil_arvalid_i || m.s_axil_araddr_i != araddr_))
      fail("ARVALID or ARADDR changed before ARREADY (master)");
    if (m.s_axil_bvalid_o && m.s_axil_bready_i) {
      if (b_ >= std::min(aw_, w_)) fail("B before the AW and W of its write");
      ++b_;
    }
    if (m.s_axil_rvalid_o && m.s_axil_rready_i) {
      if (r_ >= ar_) fail("R before its AR");
      ++r_;
    }
    aw_ += m.s_axil_awvalid_i && m.s_axil_awready_o;
    w_ += m.s_axil_wvalid_i && m.s_axil_wready_o;
    ar_ += m.s_axil_arvalid_i && m.s_axil_arready_o;
    b_held_ = m.s_axil_bvalid_o && !m.s_axil_bready_i;
    r_held_ = m.s_axil_rvalid_o && !m.s_axil_rready_i;
    aw_held_ = m.s_axil_awvalid_i && !m.s_axil_awready_o;
    w_held_ = m.s_axil_wvalid_i && !m.s_axil_wready_o;
    ar_held_ = m.s_axil_arvalid_i && !m.s_axil_arready_o;
    bresp_ = m.s_axil_bresp_o;
    rresp_ = m.s_axil_rresp_o;
    rdata_ = m.s_axil_rdata_o;
    awaddr_ = m.s_axil_awaddr_i;
    wdata_ = m.s_axil_wdata_i;
    wstrb_ = m.s_axil_wstrb_i;
    araddr_ = m.s_axil_araddr_i;
  }
  [[nodiscard]] long transfers() const { return b_ + r_; }

 private:
  [[noreturn]] static void fail(const std::string& what) {
    throw std::runtime_error("AXI4-Lite protocol violation: " + what);
  }
  long aw_ = 0, w_ = 0, ar_ = 0, b_ = 0, r_ = 0;
  bool after_reset_ = false;
  bool b_held_ = false, r_held_ = false, aw_held_ = false, w_held_ = false, ar_held_ = false;
  std::uint32_t bresp_ = 0, rresp_ = 0, rdata_ = 0, awaddr_ = 0, wdata_ = 0, wstrb_ = 0;
  std::uint32_t araddr_ = 0;
};

}  // namespace atmd_tb
