#pragma once
// Wall-clock timing of the solvers' parts (the `<name>_timing.csv` outputs): seconds
// since a point of the steady (monotonic) clock, and a scope that adds its duration
// to a total, also when it is left by an exception (the time was spent).

#include <chrono>

namespace fsi {

using SteadyClock = std::chrono::steady_clock;

/// Seconds of wall time since `start`.
inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

/// Adds the wall seconds of its scope to `total`.
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& total) : total_(total), start_(SteadyClock::now()) {}
  ~ScopedSeconds() { total_ += seconds_since(start_); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double& total_;
  SteadyClock::time_point start_;
};

}  // namespace fsi
