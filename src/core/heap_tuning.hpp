#pragma once
// Heap tuning for solvers that allocate and free the same large blocks every
// iteration (the sparse LU factorisation of UMFPACK allocates its numeric object,
// several MiB, per factorisation). glibc serves blocks above its mmap threshold
// (128 KiB, adapting upwards) with fresh mmap'd pages and returns them on free, and
// trims the heap top above its trim threshold: each iteration then pays page faults
// for memory it just gave back (measured ~380,000 per 80-step Heathcote run).
//
// keep_freed_memory() sets the mmap threshold to glibc's maximum (32 MiB on 64-bit)
// and the trim threshold above it, so freed blocks are reused by the next
// allocation of the same size instead of being unmapped and faulted in again. It
// changes process-wide allocator settings: the program's main() calls it (fsi, the
// benchmarks), library code does not. Memory use: up to the trim threshold of freed
// memory stays with the process.

#include <cstddef>

namespace fsi {

/// Returns false if the C library refused a setting (nothing else changes then).
bool keep_freed_memory();

}  // namespace fsi
