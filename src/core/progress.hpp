#pragma once
// Progress reporting for long runs: step, residual, elapsed time and ETA, printed
// through the logger at most every `min_interval` seconds.

#include <chrono>
#include <string>

namespace fsi {

class Progress {
 public:
  /// `total_steps` may be 0 when unknown (then no ETA is shown).
  Progress(std::string label, long total_steps, double min_interval_seconds = 1.0);

  /// Reports step `step` (1-based) with a residual-like figure; `extra` is appended.
  void update(long step, double residual, const std::string& extra = "");
  /// Reports the `step`-th completed step (1-based, a plain counter: with step cuts
  /// the number of steps exceeds the nominal total) when `fraction` (0..1] of the
  /// work is done (e.g. of the load); the ETA is extrapolated from the fraction, and
  /// the line prints when the fraction reaches 1 whatever the interval.
  void update_fraction(long step, double fraction, double residual, const std::string& extra = "");
  /// Final line with the total time.
  void finish(const std::string& extra = "");

  double elapsed_seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  long total_;
  double min_interval_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  bool printed_ = false;
};

/// "1h02m", "3m05s", "12.3s"
std::string format_duration(double seconds);

}  // namespace fsi
