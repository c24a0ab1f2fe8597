/* SPDX-License-Identifier: Apache-2.0 */
/* Host driver for the ATMD controller core's AXI4-Lite register map (C99,
 * no heap, no OS: the bus is two function pointers; driver/backends/ has a
 * bare-metal one and a Linux one).
 *
 *   atmd_bus bus = atmd_mmio_bus((uintptr_t)0x43C00000);   // or atmd_linux_open
 *   atmd_dev dev;
 *   atmd_physical_config cfg = atmd_rig_default_config;    // then edit, in SI units
 *   if (atmd_init(&dev, &bus) == ATMD_OK &&
 *       atmd_configure(&dev, &cfg, ATMD_APPLY_RESTART, &err) == ATMD_OK) ...
 *
 * A configuration reaches the core in three steps, as the register map
 * defines them: the shadow words are written (refused while a COMMIT is
 * pending), a COMMIT (or a RESTART with LOAD) asks the core to check and
 * apply them at its next period, and STATUS.config_rejected with
 * CONFIG_REJECT_REASON gives the verdict. */
#ifndef ATMD_DRIVER_H
#define ATMD_DRIVER_H

#include <stdint.h>

#include "atmd_regs.h"
#include "atmd_units.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes. */
enum {
  ATMD_OK = 0,
  ATMD_E_ARG = -1,       /* NULL pointer or a value out of the API's range */
  ATMD_E_UNITS = -2,     /* the physical configuration cannot be converted (err names the key) */
  ATMD_E_RANGE = -3,     /* a value does not fit its register field's format (err names it) */
  ATMD_E_ID = -4,        /* ID or VERSION is not this driver's core */
  ATMD_E_BUS = -5,       /* the bus answered an error (SLVERR) */
  ATMD_E_BUSY = -6,      /* a COMMIT is pending: the shadow cannot be written yet */
  ATMD_E_TIMEOUT = -7,   /* the core did not take the command within the polls allowed */
  ATMD_E_REJECTED = -8,  /* the core rejected the configuration (reason in the result) */
  ATMD_E_CANCELLED = -9, /* a RESTART dropped the pending COMMIT */
  ATMD_E_PENDING = 1     /* not an error: the COMMIT is still waiting for its period */
};

/* The bus: 32-bit accesses at byte offsets from the core's base. write32
 * returns 0, or nonzero if the bus reported an error (a back end that
 * cannot tell returns 0). */
typedef struct {
  uint32_t (*read32)(void* ctx, uint32_t offset);
  int (*write32)(void* ctx, uint32_t offset, uint32_t value);
  void* ctx;
} atmd_bus;

/* The command whose verdict atmd_commit_result waits for. */
enum { ATMD_CMD_NONE = 0, ATMD_CMD_COMMIT = 1, ATMD_CMD_LOAD = 2 };

typedef struct {
  atmd_bus bus;
  uint32_t version;     /* VERSION read by atmd_init */
  int pending;          /* ATMD_CMD_* */
  uint32_t cmd_periods; /* PERIODS when a RESTART | LOAD was written */
} atmd_dev;

/* The register image of a configuration: word k at ATMD_CONFIG_BASE + 4 k. */
typedef struct {
  uint32_t w[ATMD_CONFIG_WORDS];
} atmd_config_image;

/* What went wrong, for the ATMD_E_UNITS / ATMD_E_RANGE / ATMD_E_REJECTED
 * codes: the key or field, and a sentence; for a rejection also the core's
 * reason code (CONFIG_REJECT_REASON) and its rule. */
typedef struct {
  const char* field;
  const char* message;
  uint32_t reject_reason;
} atmd_error;

/* A double's stored bits in a register field (width 1..64, frac fraction
 * bits, quant ATMD_QUANT_* of atmd_config_fields.h), exactly as the core's
 * fixed-point type converts it; ATMD_E_RANGE if it does not fit (NaN,
 * infinity, beyond the format, a fraction for a whole-number field). */
int atmd_field_bits(double v, int width, int frac, int is_signed, int quant, uint64_t* bits);

/* Checks ID and VERSION. */
int atmd_init(atmd_dev* dev, const atmd_bus* bus);

/* Pure: the register image of a configuration (no bus access). */
int atmd_pack(const atmd_physical_config* cfg, atmd_config_image* img, atmd_error* err);

/* Writes the shadow words. ATMD_E_BUSY (nothing written) while a COMMIT is
 * pending; ATMD_E_BUS if a write was refused. */
int atmd_write_shadow(atmd_dev* dev, const atmd_config_image* img);

/* CTRL commands. A COMMIT is applied (or rejected) at the core's next
 * period; a RESTART restarts the datapath with the configuration in force
 * or, with load = 1, with the shadow's if it is valid. */
int atmd_commit(atmd_dev* dev);
int atmd_restart(atmd_dev* dev, int load);

/* The verdict on the last COMMIT or LOAD: ATMD_E_PENDING while the COMMIT
 * waits, ATMD_OK if it was applied, ATMD_E_REJECTED with err->reject_reason
 * and err->message (the failing rule) if not. */
int atmd_commit_result(atmd_dev* dev, atmd_error* err);
/* atmd_commit_result polled until it is not pending, at most max_polls
 * times (a period is 20 us: a few thousand bus reads on most systems). */
int atmd_commit_wait(atmd_dev* dev, unsigned max_polls, atmd_error* err);

/* pack + write_shadow + COMMIT (ATMD_APPLY_COMMIT: applied at the next
 * period, the datapath running on) or RESTART | LOAD (ATMD_APPLY_RESTART:
 * the datapath restarts with it), then the verdict, polled max_polls times
 * (0: ATMD_DEFAULT_POLLS). */
enum { ATMD_APPLY_COMMIT = 0, ATMD_APPLY_RESTART = 1 };
#define ATMD_DEFAULT_POLLS 100000u
int atmd_configure(atmd_dev* dev, const atmd_physical_config* cfg, int apply, unsigned max_polls,
                   atmd_error* err);

uint32_t atmd_status(atmd_dev* dev);

/* The trace registers, each read whole (a 64-bit value's high word is the
 * one latched by its low-word read), as values of their formats. */
typedef struct {
  uint32_t status;
  double fe;             /* measured excitation frequency [Hz] */
  double period;         /* averaged period [samples] */
  double g_p, g_v, beta; /* realized gains and beta after the guard, in the core's units */
  uint32_t engine_cycles, periods, strobe_overruns, config_reject_reason;
} atmd_trace;
int atmd_read_trace(atmd_dev* dev, atmd_trace* t);

/* WATCHDOG: clocks without a sample before the DAC is stepped to 0 (0: off). */
int atmd_set_watchdog(atmd_dev* dev, uint32_t clocks);

/* CONFIG_REJECT_REASON as text: the range rule, or the half-written field. */
const char* atmd_reject_reason_text(uint32_t reason);
const char* atmd_strerror(int code);

#ifdef __cplusplus
}
#endif

#endif /* ATMD_DRIVER_H */
