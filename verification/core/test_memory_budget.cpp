// Memory budget: overflow-safe size products, MemAvailable parsing, and the
// refusal message (needed vs available) that replaces a late std::bad_alloc.
#include "core/memory_budget.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "core/error.hpp"

namespace {
using namespace fsi;

TEST(MemoryBudget, ProductsAreExactOrRefused) {
  EXPECT_EQ(checked_product({1000, 1000, 1000}, "grid"), 1000000000ull);
  EXPECT_EQ(checked_product({}, "nothing"), 1ull);
  // 2^32 * 2^32 = 2^64 does not fit; the message names what was being sized
  try {
    (void)checked_product({1ull << 32, 1ull << 32}, "the cells of block 'b'");
    FAIL() << "overflow not detected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the cells of block 'b'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)checked_product({std::numeric_limits<std::uint64_t>::max(), 2}, "x"), InputError);
}

TEST(MemoryBudget, ReadsMemAvailable) {
  const std::string meminfo =
      "MemTotal:       131072000 kB\nMemFree:         1000 kB\nMemAvailable:   65536000 kB\nBuffers: 1 kB\n";
  EXPECT_EQ(mem_available_from_meminfo(meminfo), 65536000ull * 1024);
  EXPECT_FALSE(mem_available_from_meminfo("MemTotal: 1 kB\n").has_value());
  EXPECT_FALSE(mem_available_from_meminfo("MemAvailable: lots\n").has_value());
  const auto here = available_memory();
  ASSERT_TRUE(here.has_value());  // Linux: /proc/meminfo, else sysconf
  EXPECT_GT(here->bytes, 0ull);
}

TEST(MemoryBudget, RefusesWhatDoesNotFitWithNeededAndAvailable) {
  EXPECT_NO_THROW(require_memory(1024, "a small case"));
  try {
    require_memory(1ull << 62, "grid 1000 x 1000 x 1000 (1e9 cells x 1288 bytes)");
    FAIL() << "4 EiB accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("grid 1000 x 1000 x 1000"), std::string::npos) << m;
    EXPECT_NE(m.find("needs about 4 EiB"), std::string::npos) << m;
    EXPECT_NE(m.find("available"), std::string::npos) << m;
  }
  EXPECT_EQ(format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(format_bytes(3ull << 30), "3 GiB");
}

}  // namespace
