/* SPDX-License-Identifier: Apache-2.0 */
/* Bare-metal back end: the core's registers memory-mapped at a physical
 * address (Zynq/MicroBlaze/RISC-V soft core without an MMU, or with the
 * region mapped uncached). volatile 32-bit accesses, one per register
 * access, in program order. An AXI SLVERR arrives as the CPU's bus fault,
 * not as a return value: the driver avoids the one it can cause (shadow
 * writes during a pending COMMIT) by checking STATUS first. */
#ifndef ATMD_MMIO_H
#define ATMD_MMIO_H

#include <stdint.h>

#include "atmd_driver.h"

static inline uint32_t atmd_mmio_read32(void* ctx, uint32_t offset) {
  return *(volatile const uint32_t*)((volatile const uint8_t*)ctx + offset);
}

static inline int atmd_mmio_write32(void* ctx, uint32_t offset, uint32_t value) {
  *(volatile uint32_t*)((volatile uint8_t*)ctx + offset) = value;
  return 0;
}

static inline atmd_bus atmd_mmio_bus(uintptr_t base) {
  atmd_bus b;
  b.read32 = atmd_mmio_read32;
  b.write32 = atmd_mmio_write32;
  b.ctx = (void*)base;
  return b;
}

#endif /* ATMD_MMIO_H */
