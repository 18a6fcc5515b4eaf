#include "core/heap_tuning.hpp"

#include <malloc.h>

namespace fsi {

bool keep_freed_memory() {
  // glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64-bit: 4 MiB × sizeof(long) = 32 MiB.
  constexpr int kMmapThreshold = 32 * 1024 * 1024;
  constexpr int kTrimThreshold = 256 * 1024 * 1024;
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return mmap_ok && trim_ok;
}

}  // namespace fsi
