#include "fluid/surface_pressure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace fsi::fluid {

ChordwisePressure::ChordwisePressure(const SurfaceLoads& loads, std::span<const double> stations_y) {
  const auto& faces = loads.faces();
  if (faces.empty()) throw InputError("surface pressure: the wall patches have no faces");
  if (stations_y.empty()) throw InputError("surface pressure: no span stations given");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const WallFace& f : faces) {
    lo = std::min(lo, f.centre.y());
    hi = std::max(hi, f.centre.y());
  }
  const double tol = 1e-6 * std::max(hi - lo, std::numeric_limits<double>::min());
  // The wall extends beyond its outermost face centres by up to a row spacing: accept
  // stations within the largest gap between neighbouring rows of the centres' range.
  std::vector<double> rows;
  for (const WallFace& f : faces) rows.push_back(f.centre.y());
  std::sort(rows.begin(), rows.end());
  double gap = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i] - rows[i - 1] > tol) gap = std::max(gap, rows[i] - rows[i - 1]);
  for (double y : stations_y) {
    if (!std::isfinite(y) || y < lo - gap - tol || y > hi + gap + tol)
      throw InputError(
          fmt::format("surface pressure: span station y = {} lies outside the wall, whose face rows "
                      "span y in [{}, {}] (row spacing up to {})",
                      y, lo, hi, gap));
    SpanStation s;
    s.y = y;
    double best = std::numeric_limits<double>::infinity();
    for (const WallFace& f : faces)
      if (std::abs(f.centre.y() - y) < best) {
        best = std::abs(f.centre.y() - y);
        s.y_row = f.centre.y();
      }
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (std::abs(faces[i].centre.y() - s.y_row) <= tol) s.faces.push_back(i);
    std::stable_sort(s.faces.begin(), s.faces.end(), [&](std::size_t a, std::size_t b) {
      if (faces[a].patch != faces[b].patch) return faces[a].patch < faces[b].patch;
      return faces[a].centre.x() < faces[b].centre.x();
    });
    stations_.push_back(std::move(s));
  }
}

double ChordwisePressure::pressure_coefficient(const Vec3& traction, const Vec3& normal, double p_inf,
                                               double q_inf) {
  return (traction.dot(normal) - p_inf) / q_inf;
}

void ChordwisePressure::write_csv(const std::filesystem::path& file, const SurfaceLoads& loads, double p_inf,
                                  double q_inf) const {
  io::CsvWriter csv(file, {"station", "y_station", "x", "y", "z", "patch", "C_p"});
  for (std::size_t s = 0; s < stations_.size(); ++s)
    for (std::size_t i : stations_[s].faces) {
      const WallFace& f = loads.faces().at(i);
      csv.row({static_cast<double>(s), stations_[s].y, f.centre.x(), f.centre.y(), f.centre.z(),
               static_cast<double>(f.patch),
               pressure_coefficient(loads.tractions().at(i), f.normal, p_inf - loads.reference_pressure(),
                                    q_inf)});
    }
}

}  // namespace fsi::fluid
