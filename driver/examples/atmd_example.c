/* SPDX-License-Identifier: Apache-2.0 */
/* The driver on Linux: map the core, write the rig's configuration with the
 * absorber's identified stiffness and tuning, restart the datapath with it,
 * and print the trace once a second.
 *
 *   atmd_example /dev/uio0                 # UIO, map 0
 *   atmd_example /dev/mem 0x43c00000       # physical address (root)
 *   atmd_example /dev/uio0 0 40714 50.0012 # k2 [N/m], fa [Hz] as identified */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "atmd_driver.h"
#include "atmd_linux.h"
#include "atmd_rig_defaults.h"

int main(int argc, char** argv) {
  atmd_linux_map map;
  atmd_bus bus;
  atmd_dev dev;
  atmd_error err;
  atmd_physical_config cfg = atmd_rig_default_config;
  int r, n;
  if (argc < 2) {
    fprintf(stderr, "usage: %s DEVICE [OFFSET [K2_N_PER_M FA_HZ]]\n", argv[0]);
    return 2;
  }
  if (atmd_linux_open(&map, argv[1], argc > 2 ? strtoull(argv[2], NULL, 0) : 0) != 0) {
    perror(argv[1]);
    return 1;
  }
  bus = atmd_linux_bus(&map);
  r = atmd_init(&dev, &bus);
  if (r != ATMD_OK) {
    fprintf(stderr, "%s: %s\n", argv[1], atmd_strerror(r));
    atmd_linux_close(&map);
    return 1;
  }
  if (argc > 4) { /* the identified absorber, not the design values */
    cfg.k2 = strtod(argv[3], NULL);
    cfg.fa_hz = strtod(argv[4], NULL);
  }
  r = atmd_configure(&dev, &cfg, ATMD_APPLY_RESTART, 0, &err);
  if (r != ATMD_OK) {
    fprintf(stderr, "configuration: %s", atmd_strerror(r));
    if (err.field) fprintf(stderr, " (%s)", err.field);
    if (err.message) fprintf(stderr, ": %s", err.message);
    fprintf(stderr, "\n");
    atmd_linux_close(&map);
    return 1;
  }
  for (n = 0; n < 10; ++n) {
    const struct timespec second = {1, 0};
    atmd_trace t;
    atmd_read_trace(&dev, &t);
    printf("fe %.4f Hz  window %s  active %s  limited %s  status 0x%05x\n", t.fe,
           t.status & ATMD_STATUS_WINDOW_ON ? "on " : "off",
           t.status & ATMD_STATUS_ACTIVE ? "yes" : "no ",
           t.status & ATMD_STATUS_LIMITED ? "yes" : "no ", (unsigned)t.status);
    nanosleep(&second, NULL);
  }
  atmd_linux_close(&map);
  return 0;
}
