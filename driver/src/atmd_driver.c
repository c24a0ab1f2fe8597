/* SPDX-License-Identifier: Apache-2.0 */
#include "atmd_driver.h"

#include <math.h>
#include <stddef.h>

#include "atmd_config_fields.h"

/* Written by hand: a double -> fixed-point conversion that equals the
 * core's type (hls/fixed: exact, then one rounding) bit for bit, in C99
 * without a 128-bit type. frexp splits v exactly into M 2^E with |M| < 2^53,
 * so v 2^frac = M 2^s, s = E + frac: a shift of an integer. Out of the
 * format's range is an error: the core's types would saturate, a driver must
 * not write a quietly different value. */
int atmd_field_bits(double v, int width, int frac, int is_signed, int quant, uint64_t* bits) {
  int e, s;
  int64_t m, q;
  uint64_t mag, max_pos, max_neg;
  if (!bits || width < 1 || width > 64 || frac < 0 || !isfinite(v)) return ATMD_E_RANGE;
  max_pos = is_signed ? (UINT64_C(1) << (width - 1)) - 1
                      : (width == 64 ? UINT64_MAX : (UINT64_C(1) << width) - 1);
  max_neg = is_signed ? UINT64_C(1) << (width - 1) : 0; /* magnitude of the most negative */
  if (quant == ATMD_QUANT_WHOLE) {
    if (v != floor(v) || frac != 0) return ATMD_E_RANGE;
    frac = 0;
  }
  if (v == 0) {
    *bits = 0;
    return ATMD_OK;
  }
  m = (int64_t)ldexp(frexp(v, &e), 53); /* exact: 53 significant bits */
  s = e - 53 + frac;
  if (s >= 0) {
    mag = (uint64_t)(m < 0 ? -m : m);
    if (s >= 64 || mag > (UINT64_MAX >> s)) return ATMD_E_RANGE;
    mag <<= s;
    if (m < 0 ? mag > max_neg : mag > max_pos) return ATMD_E_RANGE;
    *bits = m < 0 ? (uint64_t)0 - mag : mag;
  } else {
    const int d = -s;
    if (d >= 63) {
      /* |v 2^frac| < 2^-10: rounds to 0; floors to 0 or -1. */
      q = (quant == ATMD_QUANT_FLOOR && m < 0) ? -1 : 0;
    } else {
      /* floor((m + half) / 2^d) for rounding half up, floor(m / 2^d) for
       * floor; |m| < 2^53 and half <= 2^61 keep the sum in range. */
      const int64_t n = quant == ATMD_QUANT_ROUND ? m + (INT64_C(1) << (d - 1)) : m;
      q = n >= 0 ? (int64_t)((uint64_t)n >> d)
                 : -(int64_t)(((uint64_t)(-n) + (UINT64_C(1) << d) - 1) >> d);
    }
    if (q < 0 ? (uint64_t)(-q) > max_neg : (uint64_t)q > max_pos) return ATMD_E_RANGE;
    *bits = (uint64_t)q;
  }
  if (width < 64) *bits &= (UINT64_C(1) << width) - 1;
  return ATMD_OK;
}

static int set_error(atmd_error* err, const char* field, const char* message, int code) {
  if (err) {
    err->field = field;
    err->message = message;
    err->reject_reason = 0;
  }
  return code;
}

int atmd_pack(const atmd_physical_config* cfg, atmd_config_image* img, atmd_error* err) {
  atmd_core_values v;
  atmd_units_error ue;
  uint64_t bits;
  unsigned k;
  if (!cfg || !img) return set_error(err, "config", "a NULL pointer", ATMD_E_ARG);
  if (atmd_core_values_from_physical(cfg, &v, &ue) != 0)
    return set_error(err, ue.field, ue.message, ATMD_E_UNITS);
  for (k = 0; k < ATMD_CONFIG_WORDS; ++k) img->w[k] = 0;
#define ATMD_PACK_FIELD(name, address, width, frac, is_signed, quant)                  \
  if (atmd_field_bits(v.name, width, frac, is_signed, quant, &bits) != ATMD_OK)        \
    return set_error(err, #name, "outside its register field's format", ATMD_E_RANGE); \
  img->w[((address)-ATMD_CONFIG_BASE) / 4u] = (uint32_t)bits;                          \
  if ((width) > 32) img->w[((address)-ATMD_CONFIG_BASE) / 4u + 1u] = (uint32_t)(bits >> 32);
  ATMD_CONFIG_FIELDS(ATMD_PACK_FIELD)
#undef ATMD_PACK_FIELD
  return set_error(err, NULL, NULL, ATMD_OK);
}

static uint32_t rd(atmd_dev* dev, uint32_t offset) { return dev->bus.read32(dev->bus.ctx, offset); }
static int wr(atmd_dev* dev, uint32_t offset, uint32_t value) {
  return dev->bus.write32(dev->bus.ctx, offset, value) == 0 ? ATMD_OK : ATMD_E_BUS;
}

int atmd_init(atmd_dev* dev, const atmd_bus* bus) {
  if (!dev || !bus || !bus->read32 || !bus->write32) return ATMD_E_ARG;
  dev->bus = *bus;
  dev->pending = ATMD_CMD_NONE;
  dev->cmd_periods = 0;
  if (rd(dev, ATMD_REG_ID) != ATMD_ID_VALUE) return ATMD_E_ID;
  dev->version = rd(dev, ATMD_REG_VERSION);
  return dev->version == ATMD_REGMAP_VERSION ? ATMD_OK : ATMD_E_ID;
}

int atmd_write_shadow(atmd_dev* dev, const atmd_config_image* img) {
  unsigned k;
  if (!dev || !img) return ATMD_E_ARG;
  /* The core refuses shadow writes while a COMMIT waits (SLVERR): checked
   * first so that nothing is half written. */
  if (rd(dev, ATMD_REG_STATUS) & ATMD_STATUS_COMMIT_PENDING) return ATMD_E_BUSY;
  /* In address order: a two-word field's low word, then its high word. */
  for (k = 0; k < ATMD_CONFIG_WORDS; ++k)
    if (wr(dev, ATMD_CONFIG_BASE + 4u * k, img->w[k]) != ATMD_OK) return ATMD_E_BUS;
  return ATMD_OK;
}

int atmd_commit(atmd_dev* dev) {
  int r;
  if (!dev) return ATMD_E_ARG;
  r = wr(dev, ATMD_REG_CTRL, ATMD_CTRL_COMMIT);
  if (r == ATMD_OK) dev->pending = ATMD_CMD_COMMIT;
  return r;
}

int atmd_restart(atmd_dev* dev, int load) {
  int r;
  if (!dev) return ATMD_E_ARG;
  /* The LOAD verdict shows in STATUS at the next period: remember when. */
  dev->cmd_periods = rd(dev, ATMD_REG_PERIODS);
  r = wr(dev, ATMD_REG_CTRL, ATMD_CTRL_RESTART | (load ? ATMD_CTRL_LOAD : 0u));
  if (r == ATMD_OK) dev->pending = load ? ATMD_CMD_LOAD : ATMD_CMD_NONE;
  return r;
}

const char* atmd_reject_reason_text(uint32_t reason) {
  switch (reason) {
    case 0:
      return "not rejected";
#define ATMD_REASON_CASE(code, text) \
  case code:                         \
    return text;
      ATMD_REJECT_RULES(ATMD_REASON_CASE)
#undef ATMD_REASON_CASE
    case ATMD_REJECT_HALF_WRITTEN:
      return "a two-word field with only one word written since the last COMMIT";
    default:
      return "unknown reason";
  }
}

int atmd_commit_result(atmd_dev* dev, atmd_error* err) {
  uint32_t st;
  if (!dev) return ATMD_E_ARG;
  st = rd(dev, ATMD_REG_STATUS);
  if (dev->pending == ATMD_CMD_COMMIT) {
    if (st & ATMD_STATUS_COMMIT_PENDING) return ATMD_E_PENDING;
    if (st & ATMD_STATUS_COMMIT_CANCELLED) {
      dev->pending = ATMD_CMD_NONE;
      return set_error(err, NULL, "a RESTART dropped the COMMIT", ATMD_E_CANCELLED);
    }
  } else if (dev->pending == ATMD_CMD_LOAD) {
    if (rd(dev, ATMD_REG_PERIODS) == dev->cmd_periods) return ATMD_E_PENDING;
    st = rd(dev, ATMD_REG_STATUS); /* the period's STATUS, after the PERIODS read */
  }
  dev->pending = ATMD_CMD_NONE;
  if (st & ATMD_STATUS_CONFIG_REJECTED) {
    const uint32_t reason = rd(dev, ATMD_REG_CONFIG_REJECT_REASON);
    set_error(err, NULL, atmd_reject_reason_text(reason), ATMD_E_REJECTED);
    if (err) err->reject_reason = reason;
    return ATMD_E_REJECTED;
  }
  return set_error(err, NULL, NULL, ATMD_OK);
}

int atmd_commit_wait(atmd_dev* dev, unsigned max_polls, atmd_error* err) {
  unsigned k;
  for (k = 0; k < max_polls; ++k) {
    const int r = atmd_commit_result(dev, err);
    if (r != ATMD_E_PENDING) return r;
  }
  return set_error(err, NULL, "no verdict within the polls allowed (is the strobe running?)",
                   ATMD_E_TIMEOUT);
}

int atmd_configure(atmd_dev* dev, const atmd_physical_config* cfg, int apply, unsigned max_polls,
                   atmd_error* err) {
  atmd_config_image img;
  int r;
  if (!dev || (apply != ATMD_APPLY_COMMIT && apply != ATMD_APPLY_RESTART))
    return set_error(err, "apply", "ATMD_APPLY_COMMIT or ATMD_APPLY_RESTART", ATMD_E_ARG);
  r = atmd_pack(cfg, &img, err);
  if (r != ATMD_OK) return r;
  r = atmd_write_shadow(dev, &img);
  if (r != ATMD_OK) return set_error(err, NULL, atmd_strerror(r), r);
  r = apply == ATMD_APPLY_COMMIT ? atmd_commit(dev) : atmd_restart(dev, 1);
  if (r != ATMD_OK) return set_error(err, NULL, atmd_strerror(r), r);
  return atmd_commit_wait(dev, max_polls ? max_polls : ATMD_DEFAULT_POLLS, err);
}

uint32_t atmd_status(atmd_dev* dev) { return dev ? rd(dev, ATMD_REG_STATUS) : 0u; }

/* A trace register's value: the low word first (it latches the high word),
 * sign-extended from its width, scaled by its fraction bits. */
static double read_fixed(atmd_dev* dev, uint32_t address, int width, int frac, int is_signed) {
  uint64_t u = rd(dev, address);
  if (width > 32) u |= (uint64_t)rd(dev, address + 4u) << 32;
  if (is_signed && width < 64 && (u >> (width - 1)) & 1u) u |= ~((UINT64_C(1) << width) - 1);
  return is_signed ? ldexp((double)(int64_t)u, -frac) : ldexp((double)u, -frac);
}

int atmd_read_trace(atmd_dev* dev, atmd_trace* t) {
  if (!dev || !t) return ATMD_E_ARG;
  t->status = rd(dev, ATMD_REG_STATUS);
#define ATMD_TRACE_READ(name, address, width, frac, is_signed) \
  t->name = read_fixed(dev, address, width, frac, is_signed);
  ATMD_TRACE_REGISTERS(ATMD_TRACE_READ)
#undef ATMD_TRACE_READ
  t->engine_cycles = rd(dev, ATMD_REG_ENGINE_CYCLES);
  t->periods = rd(dev, ATMD_REG_PERIODS);
  t->strobe_overruns = rd(dev, ATMD_REG_STROBE_OVERRUNS);
  t->config_reject_reason = rd(dev, ATMD_REG_CONFIG_REJECT_REASON);
  return ATMD_OK;
}

int atmd_set_watchdog(atmd_dev* dev, uint32_t clocks) {
  if (!dev || clocks > 0xFFFFFFu) return ATMD_E_ARG;
  return wr(dev, ATMD_REG_WATCHDOG, clocks);
}

const char* atmd_strerror(int code) {
  switch (code) {
    case ATMD_OK:
      return "ok";
    case ATMD_E_PENDING:
      return "the COMMIT waits for the core's next period";
    case ATMD_E_ARG:
      return "invalid argument";
    case ATMD_E_UNITS:
      return "the physical configuration cannot be converted";
    case ATMD_E_RANGE:
      return "a value outside its register field's format";
    case ATMD_E_ID:
      return "not an ATMD core of this register map version";
    case ATMD_E_BUS:
      return "the bus refused a write";
    case ATMD_E_BUSY:
      return "a COMMIT is pending: the shadow is locked";
    case ATMD_E_TIMEOUT:
      return "the core gave no verdict in time";
    case ATMD_E_REJECTED:
      return "the core rejected the configuration";
    case ATMD_E_CANCELLED:
      return "a RESTART dropped the COMMIT";
    default:
      return "unknown error";
  }
}
