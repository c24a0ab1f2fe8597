/* SPDX-License-Identifier: Apache-2.0 */
#define _POSIX_C_SOURCE 200809L
#include "atmd_linux.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/types.h>
#include <unistd.h>

int atmd_linux_open(atmd_linux_map* map, const char* path, uint64_t offset) {
  long page = sysconf(_SC_PAGESIZE);
  void* p;
  if (!map || !path || page <= 0 || offset % (uint64_t)page != 0) {
    errno = EINVAL;
    return -1;
  }
  map->base = NULL;
  /* O_SYNC: /dev/mem maps the window uncached. */
  map->fd = open(path, O_RDWR | O_SYNC | O_CLOEXEC);
  if (map->fd < 0) return -1;
  p = mmap(NULL, ATMD_WINDOW_BYTES, PROT_READ | PROT_WRITE, MAP_SHARED, map->fd, (off_t)offset);
  if (p == MAP_FAILED) {
    const int e = errno;
    close(map->fd);
    map->fd = -1;
    errno = e;
    return -1;
  }
  map->base = (volatile uint8_t*)p;
  return 0;
}

void atmd_linux_close(atmd_linux_map* map) {
  if (!map) return;
  if (map->base) munmap((void*)map->base, ATMD_WINDOW_BYTES);
  if (map->fd >= 0) close(map->fd);
  map->base = NULL;
  map->fd = -1;
}

static uint32_t linux_read32(void* ctx, uint32_t offset) {
  const atmd_linux_map* m = (const atmd_linux_map*)ctx;
  if (offset > ATMD_WINDOW_BYTES - 4u) return 0; /* outside the window: no access */
  return *(volatile const uint32_t*)(m->base + offset);
}

static int linux_write32(void* ctx, uint32_t offset, uint32_t value) {
  atmd_linux_map* m = (atmd_linux_map*)ctx;
  if (offset > ATMD_WINDOW_BYTES - 4u) return -1;
  *(volatile uint32_t*)(m->base + offset) = value;
  return 0;
}

atmd_bus atmd_linux_bus(atmd_linux_map* map) {
  atmd_bus b;
  b.read32 = linux_read32;
  b.write32 = linux_write32;
  b.ctx = map;
  return b;
}
