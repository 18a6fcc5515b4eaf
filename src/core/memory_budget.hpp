#pragma once
// Memory budget of a run: sizes that come from input (cells per direction,
// nodes per edge) are multiplied without overflow and the memory they need is
// compared with what the machine has, before anything is allocated, so that a
// too-large case is refused with a message instead of ending in std::bad_alloc
// after gigabytes were taken.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

namespace fsi {

/// Product of the factors; InputError naming `what` if it does not fit in 64 bits.
std::uint64_t checked_product(std::initializer_list<std::uint64_t> factors, const std::string& what);

/// "MemAvailable:" of a /proc/meminfo text, in bytes.
std::optional<std::uint64_t> mem_available_from_meminfo(const std::string& meminfo);

struct AvailableMemory {
  std::uint64_t bytes = 0;
  std::string source;  // "MemAvailable in /proc/meminfo" or "free physical pages (sysconf)"
};
/// Memory a new allocation can get without swapping: MemAvailable (Linux), else
/// the free physical pages; nullopt if neither can be read.
std::optional<AvailableMemory> available_memory();

/// Throws InputError "<what> needs about <bytes>, more than the <available>
/// available (<source>)" when `bytes` exceeds the available memory. Does nothing
/// when the available memory cannot be read.
void require_memory(std::uint64_t bytes, const std::string& what);

/// "1.5 KiB", "3 GiB" (binary prefixes, 3 significant digits).
std::string format_bytes(std::uint64_t bytes);

}  // namespace fsi
