// Chordwise C_p at span stations (surface_pressure.hpp) on the tiny wing grid: a
// prescribed pressure p = p∞ + q (a + b x + c z) sampled on the wall faces gives back
// C_p = a + b x + c z at every face centre of every station (round-off), each station
// is one face row at the y nearest to it (every face of the row at one y, no face of the
// wall nearer), both wing surfaces appear, and stations outside the wing are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fluid/surface_pressure.hpp"
#include "fluid/wing_grid.hpp"

using namespace fsi;
using namespace fsi::fluid;

TEST(ChordwisePressure, LinearPressureStationRowsAndBadStations) {
  const WingGridSpec spec = wing_level("tiny");
  const MultiblockGrid grid = wing_grid(spec);
  SurfaceLoads loads(grid, wing_surface_patches());
  const double p_inf = 285.7, q_inf = 0.5, a = 0.3, b = -2.0, c = 5.0;
  loads.from_fields([&](const Vec3& x) { return p_inf + q_inf * (a + b * x.x() + c * x.z()); });
  const std::vector<double> ys = {0.25 * spec.semi_span, 0.5 * spec.semi_span, 0.75 * spec.semi_span,
                                  0.9 * spec.semi_span};
  const ChordwisePressure cp(loads, ys);
  ASSERT_EQ(cp.stations().size(), ys.size());
  for (const SpanStation& s : cp.stations()) {
    ASSERT_FALSE(s.faces.empty());
    std::vector<int> patches;
    for (std::size_t i : s.faces) {
      const WallFace& f = loads.faces()[i];
      // One row: the same y (the grid's sections are planes y = const; centres of one row
      // agree to round-off of the bilinear face centre, 1e-15 of the span).
      EXPECT_NEAR(f.centre.y(), s.y_row, 1e-12);
      // C_p of a sampled linear field: p∞ cancels, leaving round-off of p∞/q ~ 600 × ε.
      EXPECT_NEAR(ChordwisePressure::pressure_coefficient(loads.tractions()[i], f.normal, p_inf, q_inf),
                  a + b * f.centre.x() + c * f.centre.z(), 1e-11);
      if (std::find(patches.begin(), patches.end(), f.patch) == patches.end()) patches.push_back(f.patch);
    }
    EXPECT_EQ(patches.size(), 2u) << "upper and lower surface at y = " << s.y;
    for (const WallFace& f : loads.faces())  // nearest row
      EXPECT_GE(std::abs(f.centre.y() - s.y) + 1e-12, std::abs(s.y_row - s.y));
  }
  // The CSV: one row per face of every station, C_p in the last column; the same C_p
  // whatever reference pressure the loads' tractions are taken against (absolute, the
  // free stream's as in the fluid cases, or another): write_csv adds it back.
  for (const double p_ref : {0.0, p_inf, 0.7 * p_inf}) {
    loads.set_reference_pressure(p_ref);
    loads.from_fields([&](const Vec3& x) { return p_inf + q_inf * (a + b * x.x() + c * x.z()); });
    const auto file = std::filesystem::temp_directory_path() / "fsi_test_cp.csv";
    cp.write_csv(file, loads, p_inf, q_inf);
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "station,y_station,x,y,z,patch,C_p");
    std::size_t rows = 0, expected = 0;
    for (const auto& s : cp.stations()) expected += s.faces.size();
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::vector<double> v;
      for (std::string x; std::getline(ss, x, ',');) v.push_back(std::stod(x));
      ASSERT_EQ(v.size(), 7u);
      EXPECT_NEAR(v[6], a + b * v[2] + c * v[4], 1e-11) << "reference pressure " << p_ref;
      ++rows;
    }
    EXPECT_EQ(rows, expected);
    std::filesystem::remove(file);
  }
  EXPECT_THROW(ChordwisePressure(loads, std::vector<double>{1.5 * spec.semi_span}), InputError);
  EXPECT_THROW(ChordwisePressure(loads, std::vector<double>{}), InputError);
  EXPECT_THROW(ChordwisePressure(loads, std::vector<double>{std::nan("")}), InputError);
}
