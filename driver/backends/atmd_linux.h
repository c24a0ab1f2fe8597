/* SPDX-License-Identifier: Apache-2.0 */
/* Linux back end: the core's 4 KiB register window mapped into the process
 * from a UIO device (/dev/uioN, map 0: offset 0) or from /dev/mem at the
 * core's physical address (root; the page must not be claimed by a
 * kernel driver). Any file that maps (a test's regular file) works alike. */
#ifndef ATMD_LINUX_H
#define ATMD_LINUX_H

#include <stddef.h>
#include <stdint.h>

#include "atmd_driver.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ATMD_WINDOW_BYTES 4096u /* the register map's 12-bit address space */

typedef struct {
  int fd;
  volatile uint8_t* base; /* the mapped window */
} atmd_linux_map;

/* 0, or -1 with errno set (open or mmap failed; EINVAL: offset not a page
 * multiple). */
int atmd_linux_open(atmd_linux_map* map, const char* path, uint64_t offset);
void atmd_linux_close(atmd_linux_map* map);
atmd_bus atmd_linux_bus(atmd_linux_map* map);

#ifdef __cplusplus
}
#endif

#endif /* ATMD_LINUX_H */
