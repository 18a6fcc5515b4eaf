// keep_freed_memory(): a block of a few MiB freed and allocated again, every
// iteration (what a sparse LU factorisation does), stops costing page faults. The
// count of minor page faults (getrusage) is the measure, not time: without the
// tuning each cycle faults in every page of the block (glibc unmaps it on free).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <cstring>

#include "core/heap_tuning.hpp"
#include "support/report.hpp"

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Page faults of `cycles` malloc / touch / free cycles of a block of `bytes`.
long faults_of_cycles(std::size_t bytes, int cycles) {
  const long before = minor_faults();
  for (int k = 0; k < cycles; ++k) {
    auto* p = static_cast<volatile char*>(std::malloc(bytes));
    if (p == nullptr) std::abort();
    for (std::size_t i = 0; i < bytes; i += 4096) p[i] = static_cast<char>(k);  // touch every page
    std::free(const_cast<char*>(p));
  }
  return minor_faults() - before;
}

}  // namespace

TEST(HeapTuning, FreedBlocksAreReusedWithoutPageFaults) {
  // 48 MiB: above glibc's largest adaptive mmap threshold (32 MiB), so this first
  // measurement is the default behaviour whatever ran before: every cycle maps,
  // faults in (12,288 pages) and unmaps the block.
  constexpr std::size_t kBig = 48u << 20, kPages = kBig / 4096;
  const long untuned = faults_of_cycles(kBig, 5);
  EXPECT_TRUE(fsi::testing::report_at_least("heap tuning: 48 MiB cycles, default", "page faults per cycle",
                                            untuned / 5.0, 0.8 * kPages));
  ASSERT_TRUE(fsi::keep_freed_memory());
  // 8 MiB blocks (the order of a Heathcote-plate LU): after the first cycle the block
  // comes from the retained heap: at most a few pages per cycle (malloc metadata,
  // other allocations of the test framework) instead of 2048.
  constexpr std::size_t kBlock = 8u << 20;
  faults_of_cycles(kBlock, 1);  // the first allocation faults its pages in once
  const long tuned = faults_of_cycles(kBlock, 20);
  EXPECT_TRUE(fsi::testing::report_at_most("heap tuning: 8 MiB cycles, tuned", "page faults per cycle",
                                           tuned / 20.0, 16.0));
}
