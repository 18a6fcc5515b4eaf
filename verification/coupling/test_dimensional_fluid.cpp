// The unit map between the non-dimensional fluid and the SI structure
// (dimensional_fluid.hpp): the factors against hand-computed values for water, the
// conversions on a recording participant, and invalid units refused.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "coupling/dimensional_fluid.hpp"

using namespace fsi;
using namespace fsi::coupling;

namespace {

// Returns fixed non-dimensional loads and records the interface input it got.
class Recorder final : public CouplingParticipant {
 public:
  VecX solve(const VecX& x) override {
    got = x;
    VecX f(x.size());
    for (Eigen::Index i = 0; i < f.size(); ++i) f[i] = 1.0 + static_cast<double>(i);
    return f;
  }
  void commit() override { ++commits; }
  VecX got;
  int commits = 0;
};

}  // namespace

TEST(DimensionalFluid, WaterUnitsByHand) {
  FluidUnits u;
  u.density = 1000.0;  // kg/m^3
  u.speed = 0.3;       // m/s
  u.length = 0.1;      // a grid in decimetres
  // Hand values: t = L/U = 1/3 s, p = ρU² = 90 Pa, F = 90 × 0.01 = 0.9 N,
  // M = 0.09 N m, P = F U = 0.27 W. Products of three doubles: a few ε.
  EXPECT_NEAR(u.time(), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(u.pressure(), 90.0, 1e-12);
  EXPECT_NEAR(u.force(), 0.9, 1e-14);
  EXPECT_NEAR(u.moment(), 0.09, 1e-15);
  EXPECT_NEAR(u.power(), 0.27, 1e-15);

  Recorder nd;
  DimensionalFluid si(nd, u);
  VecX x(12);
  x << 0.01, -0.02, 0.03, 0.1, 0.2, 0.3, 0.0, 0.0, 0.05, -0.1, 0.0, 0.0;
  const VecX loads = si.solve(x);
  // Displacements in grid units (÷ L = 0.1), rotations unchanged.
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(nd.got[6 * a + k], 10.0 * x[6 * a + k], 1e-15);
      EXPECT_EQ(nd.got[6 * a + 3 + k], x[6 * a + 3 + k]);
      EXPECT_NEAR(loads[6 * a + k], 0.9 * (1.0 + 6 * a + k), 1e-13);
      EXPECT_NEAR(loads[6 * a + 3 + k], 0.09 * (4.0 + 6 * a + k), 1e-14);
    }
  si.commit();
  EXPECT_EQ(nd.commits, 1);
  EXPECT_THROW(si.solve(VecX::Zero(5)), InputError);
}

TEST(DimensionalFluid, InvalidUnitsAreRefused) {
  Recorder nd;
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    FluidUnits u;
    u.speed = bad;
    EXPECT_THROW(DimensionalFluid(nd, u), InputError);
    u = FluidUnits{};
    u.length = bad;
    EXPECT_THROW(DimensionalFluid(nd, u), InputError);
  }
}
