#pragma once
// Chordwise surface pressure at span stations: the seed's C_p distributions on the wing
// (Cho, Lee, Shin & Lee 2019, Figs 6-7 and 12-13, at t/T = 0, ¼, ½, ¾) as CSV, at
// stations y/s such as 0.25, 0.5, 0.75, 0.9 (issue 11 item 5).
//
//   C_p = (p_w − p∞) / (½ ρ∞ U∞²),   p_w = t·n,
// the normal traction of the wall face (SurfaceLoads): at a no-slip wall the viscous
// normal stress vanishes (τ_nn = 2μ ∂u_n/∂n and ∂u_n/∂n = −∇_t·u_t = 0 there), so t·n
// is the wall pressure.
//
// Stations: a station is the row of wall faces whose face centre, on the grid the
// object is built on (the undeformed wing), has the y nearest to the station's y; the
// row holds every face within 1e-6 of the wall's y extent of that nearest y (the wing
// grid's sections are planes y = const). Rows are fixed at construction, so a deforming
// wing keeps its material stations; the CSV gives the current face centres.

#include <filesystem>
#include <span>
#include <vector>

#include "fluid/surface_loads.hpp"

namespace fsi::fluid {

struct SpanStation {
  double y = 0.0;                  ///< requested station
  double y_row = 0.0;              ///< y of the face row taken (reference grid)
  std::vector<std::size_t> faces;  ///< indices into SurfaceLoads::faces(), by patch then x
};

class ChordwisePressure {
 public:
  /// Rows of `loads`' faces nearest to each y. InputError for no faces, no stations, a
  /// non-finite station or one farther outside the face rows' y range than the largest
  /// row spacing (naming it and the range).
  ChordwisePressure(const SurfaceLoads& loads, std::span<const double> stations_y);

  const std::vector<SpanStation>& stations() const { return stations_; }
  /// C_p of one face from its traction and unit normal.
  static double pressure_coefficient(const Vec3& traction, const Vec3& normal, double p_inf, double q_inf);
  /// CSV with columns station, y_station, x, y, z, patch, C_p (one row per face of every
  /// station, patch = the face's patch index in the grid), from `loads`' current faces
  /// and tractions; C_p = (p − p∞)/q∞ with the loads' reference pressure added back to
  /// their (gauge) tractions.
  void write_csv(const std::filesystem::path& file, const SurfaceLoads& loads, double p_inf,
                 double q_inf) const;

 private:
  std::vector<SpanStation> stations_;
};

}  // namespace fsi::fluid
