#include "core/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/log.hpp"

namespace fsi {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) return fmt::format("{:.1f}s", s);
  const long total = static_cast<long>(std::lround(s));
  if (total < 3600) return fmt::format("{}m{:02d}s", total / 60, total % 60);
  return fmt::format("{}h{:02d}m", total / 3600, (total % 3600) / 60);
}

Progress::Progress(std::string label, long total_steps, double min_interval_seconds)
    : label_(std::move(label)),
      total_(total_steps),
      min_interval_(min_interval_seconds),
      start_(Clock::now()),
      last_print_(start_) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void Progress::update(long step, double residual, const std::string& extra) {
  const auto now = Clock::now();
  const bool last = total_ > 0 && step >= total_;
  if (printed_ && !last && std::chrono::duration<double>(now - last_print_).count() < min_interval_) return;
  printed_ = true;
  last_print_ = now;
  const double elapsed = elapsed_seconds();
  std::string line;
  if (total_ > 0) {
    const double eta =
        step > 0 ? elapsed * static_cast<double>(total_ - step) / static_cast<double>(step) : NAN;
    line = fmt::format("{} step {}/{}  residual {:.3e}  elapsed {}  ETA {}", label_, step, total_, residual,
                       format_duration(elapsed), format_duration(eta));
  } else {
    line = fmt::format("{} step {}  residual {:.3e}  elapsed {}", label_, step, residual,
                       format_duration(elapsed));
  }
  if (!extra.empty()) line += "  " + extra;
  log::status(line);
}

void Progress::update_fraction(long step, double fraction, double residual, const std::string& extra) {
  const auto now = Clock::now();
  const bool last = fraction >= 1.0;
  if (printed_ && !last && std::chrono::duration<double>(now - last_print_).count() < min_interval_) return;
  printed_ = true;
  last_print_ = now;
  const double elapsed = elapsed_seconds();
  const double eta = fraction > 0.0 ? elapsed * (1.0 - std::min(fraction, 1.0)) / fraction : NAN;
  std::string line = fmt::format("{} step {} ({:.1f}%)  residual {:.3e}  elapsed {}  ETA {}", label_, step,
                                 100.0 * fraction, residual, format_duration(elapsed), format_duration(eta));
  if (!extra.empty()) line += "  " + extra;
  log::status(line);
}

void Progress::finish(const std::string& extra) {
  log::info("{} done in {}{}{}", label_, format_duration(elapsed_seconds()), extra.empty() ? "" : "  ",
            extra);
}

}  // namespace fsi
