#include "core/memory_budget.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace fsi {

std::uint64_t checked_product(std::initializer_list<std::uint64_t> factors, const std::string& what) {
  std::uint64_t p = 1;
  for (const std::uint64_t f : factors)
    if (__builtin_mul_overflow(p, f, &p))
      throw InputError(
          fmt::format("{}: the size does not fit in 64 bits (far more than any machine holds)", what));
  return p;
}

std::optional<std::uint64_t> mem_available_from_meminfo(const std::string& meminfo) {
  std::istringstream in(meminfo);
  std::string key;
  while (in >> key) {
    if (key == "MemAvailable:") {
      std::uint64_t kib = 0;
      if (!(in >> kib)) return std::nullopt;
      return kib * 1024;  // the kernel reports kB meaning KiB
    }
    in.ignore(1 << 20, '\n');
  }
  return std::nullopt;
}

std::optional<AvailableMemory> available_memory() {
  std::ifstream f("/proc/meminfo");
  if (f) {
    std::stringstream s;
    s << f.rdbuf();
    if (const auto b = mem_available_from_meminfo(s.str()))
      return AvailableMemory{*b, "MemAvailable in /proc/meminfo"};
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0)
    return AvailableMemory{static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page),
                           "free physical pages (sysconf)"};
  return std::nullopt;
}

std::string format_bytes(std::uint64_t bytes) {
  static constexpr std::array<const char*, 7> kUnit{"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  std::size_t u = 0;
  while (v >= 1024.0 && u + 1 < kUnit.size()) {
    v /= 1024.0;
    ++u;
  }
  return u == 0 ? fmt::format("{} bytes", bytes) : fmt::format("{:.3g} {}", v, kUnit[u]);
}

void require_memory(std::uint64_t bytes, const std::string& what) {
  const auto avail = available_memory();
  if (!avail || bytes <= avail->bytes) return;
  throw InputError(
      fmt::format("{} needs about {} of memory, more than the {} available ({}); reduce the size", what,
                  format_bytes(bytes), format_bytes(avail->bytes), avail->source));
}

}  // namespace fsi
