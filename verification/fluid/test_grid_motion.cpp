// Grid motion: swept volumes and the discrete geometric conservation law (Thomas &
// Lombard 1979) checked against the cell volumes computed independently by
// StructuredBlock::compute_metrics; rigid motions against their analytic kinematics;
// inverting motions and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/grid_motion.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

MultiblockGrid jittered_box(int n) {
  BoxSpec b;
  b.ni = b.nj = b.nk = n;
  b.distortion = 0.08;
  b.jitter = 0.1;
  return cartesian_box(b);
}

// Max over real cells of |Σ_faces ±flux_f − target_c| / scale, flux per face slot.
double face_sum_mismatch(const StructuredBlock& blk, const std::array<std::vector<double>, 3>& flux,
                         const std::function<double(std::size_t)>& target, double scale) {
  const auto& lay = blk.layout();
  double worst = 0.0;
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i) {
        const auto c = static_cast<std::size_t>(lay.index(i, j, k));
        double sum = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto s = static_cast<std::size_t>(lay.stride(d));
          sum += flux[static_cast<std::size_t>(d)][c + s] - flux[static_cast<std::size_t>(d)][c];
        }
        worst = std::max(worst, std::abs(sum - target(c)) / scale);
      }
  return worst;
}

std::vector<std::vector<Vec3>> randomly_moved(const std::vector<std::vector<Vec3>>& x, double amplitude,
                                              unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> r(-amplitude, amplitude);
  auto out = x;
  for (auto& blk : out)
    for (auto& p : blk) p += Vec3(r(g), r(g), r(g));
  return out;
}

}  // namespace

TEST(GridMotion, SweptVolumesSumToTheVolumeChangeOnARandomDeformation) {
  MultiblockGrid g = jittered_box(6);
  GridMotion m(g);
  const double h = 1.0 / 6.0;
  const std::vector<double> v0 = g.block(0).volumes();
  // every node (boundary ones too) moved by up to 0.15 h in each component
  m.set_trial_nodes(randomly_moved(m.nodes_n(), 0.15 * h, 7), 0.1, BdfOrder::bdf1);
  const auto& blk = g.block(0);
  const double worst = face_sum_mismatch(
      blk, m.faces(0).swept_new, [&](std::size_t c) { return blk.volumes()[c] - v0[c]; }, h * h * h);
  // Round-off: the swept and cell volumes are sums of ~30 terms of size h³, each with
  // relative error ~1e-16, so ~3e-15 h³ is expected and 1e-14 h³ leaves a margin of 3.
  EXPECT_TRUE(fsi::testing::report_at_most("grid motion: V^{n+1} - V^n vs sum of swept volumes",
                                           "max error / h^3", worst, 1e-14));
  // and the change is not trivially small: the test would see a wrong sign or a missing face
  double change = 0.0;
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        change = std::max(change, std::abs(blk.volume(i, j, k) - v0[blk.layout().index(i, j, k)]));
  EXPECT_GT(change, 0.05 * h * h * h);
}

TEST(GridMotion, Bdf2FaceVolumeFluxesSatisfyTheDiscreteGcl) {
  MultiblockGrid g = jittered_box(5);
  GridMotion m(g);
  const double dt = 0.05, h = 0.2;
  const auto& blk = g.block(0);
  std::vector<double> vnm1 = blk.volumes(), vn = vnm1;
  for (int step = 0; step < 4; ++step) {
    const BdfOrder order = step == 0 ? BdfOrder::bdf1 : BdfOrder::bdf2;
    m.set_trial_nodes(randomly_moved(m.nodes_n(), 0.1 * h, 11 + static_cast<unsigned>(step)), dt, order);
    // A redo of the same step with other positions must not use the discarded ones.
    if (step == 2) m.set_trial_nodes(randomly_moved(m.nodes_n(), 0.1 * h, 99), dt, order);
    const auto& v = blk.volumes();
    const auto target = [&](std::size_t c) {
      return order == BdfOrder::bdf2 ? (3.0 * v[c] - 4.0 * vn[c] + vnm1[c]) / (2.0 * dt)
                                     : (v[c] - vn[c]) / dt;
    };
    const double worst = face_sum_mismatch(blk, m.faces(0).volume_flux, target, h * h * h / dt);
    // round-off as above (the BDF combination adds three such sums)
    EXPECT_TRUE(
        fsi::testing::report_at_most("grid motion: BDF volume derivative vs sum of face volume fluxes",
                                     "max error / (h^3/dt)", worst, 3e-14))
        << "step " << step;
    // the committed volumes are the grid's volumes of the levels
    for (std::size_t c = 0; c < v.size(); ++c) ASSERT_EQ(m.volumes_n(0)[c], vn[c]);
    vnm1 = vn;
    vn = v;
    m.commit();
  }
}

TEST(GridMotion, RigidTranslationGivesTheExactFaceVelocity) {
  MultiblockGrid g = jittered_box(4);
  GridMotion m(g);
  const Vec3 vel(0.3, -0.2, 0.7);
  const NodeMap map = translation_motion(vel);
  const double dt = 0.1;
  for (int step = 0; step < 3; ++step) {
    m.set_trial_nodes(m.nodes_from_map(map, (step + 1) * dt), dt,
                      step == 0 ? BdfOrder::bdf1 : BdfOrder::bdf2);
    double worst = 0.0;
    for (const auto& p : g.patches())
      for (const Vec3& v : m.patch_face_velocities(p)) worst = std::max(worst, (v - vel).norm());
    // both BDF formulas are exact for a linear motion: round-off of x ~ 1 over dt
    EXPECT_LE(worst, 1e-13 / dt) << "step " << step;
    m.commit();
  }
}

TEST(GridMotion, PlungeFaceVelocityIsSecondOrderAndWallAccelerationEstimate) {
  // Plunge z0 sin(2π f t): the BDF2 face velocity approximates 2π f z0 cos(2π f t) with
  // an O(Δt²) error.
  const double z0 = 0.175, f = 1.0;
  const NodeMap map = plunge_motion(Vec3::UnitZ(), z0, f);
  std::vector<double> errors;
  for (int n_per_period : {50, 100}) {
    MultiblockGrid g = jittered_box(2);
    GridMotion m(g);
    const double dt = 1.0 / (f * n_per_period);
    double worst = 0.0, accel = 0.0;
    for (int step = 0; step < n_per_period; ++step) {
      const double t = (step + 1) * dt;
      m.set_trial_nodes(m.nodes_from_map(map, t), dt, step == 0 ? BdfOrder::bdf1 : BdfOrder::bdf2);
      const double exact = 2.0 * std::numbers::pi * f * z0 * std::cos(2.0 * std::numbers::pi * f * t);
      if (step >= 2)
        for (const Vec3& v : m.patch_face_velocities(g.patches()[0]))
          worst = std::max(worst, std::abs(v.z() - exact));
      if (step >= 1)  // second difference of the node positions: the wall acceleration
        accel = std::max(accel, std::abs(m.nodes_trial()[0][0].z() - 2.0 * m.nodes_n()[0][0].z() +
                                         m.nodes_nm1()[0][0].z()) /
                                    (dt * dt));
      m.commit();
    }
    errors.push_back(worst);
    const double omega = 2.0 * std::numbers::pi * f;
    // O((ωΔt)²/12) of the second difference plus 1 − cos(πΔt f) for sampling the peak: < 1%
    EXPECT_NEAR(accel, z0 * omega * omega, 1e-2 * z0 * omega * omega);
  }
  const double order = std::log2(errors[0] / errors[1]);
  EXPECT_TRUE(fsi::testing::report_at_least("grid motion: plunge face velocity", "order in dt", order, 1.9));
  // The wall-pressure estimate of boundary_conditions.cpp: the neglected ∂p/∂n = −ρ a·n
  // term changes the ghost pressure by ρ a h, i.e. Δp/(½ρU²) = 2 (z0/c)(ωc/U)² (h/c) with
  // a = z0 ω² (checked above). Heathcote conditions: z0/c = 0.175, k = ωc/(2U) = 1.82,
  // wall cell h/c = 2e-3.
  const double wc_over_u = 2.0 * 1.82;
  const double dp = 2.0 * 0.175 * wc_over_u * wc_over_u * 2e-3;
  EXPECT_TRUE(fsi::testing::report_at_most("moving wall: neglected wall-acceleration pressure",
                                           "dp/(rho U^2/2)", dp, 1e-2));
}

TEST(GridMotion, PitchIsARigidRotation) {
  const NodeMap map = pitch_motion(Vec3(0.25, 0, 0), Vec3::UnitY(), 0.3, 2.0, 0.4);
  const Vec3 a(1.0, 0.2, -0.3), b(-0.5, 0.9, 0.1);
  for (double t : {0.0, 0.1, 0.37}) {
    EXPECT_NEAR((map(a, t) - map(b, t)).norm(), (a - b).norm(), 1e-14);
    EXPECT_NEAR(map(a, t).y(), a.y(), 1e-15);  // rotation about y keeps y
  }
  EXPECT_LE((map(a, 0.0) - a).norm(), 1e-15);  // starts at the reference position
  const double alpha = 0.3 * (std::sin(2.0 * std::numbers::pi * 2.0 * 0.1 + 0.4) - std::sin(0.4));
  const Vec3 r = map(Vec3(1.25, 0, 0), 0.1) - Vec3(0.25, 0, 0);
  EXPECT_NEAR(std::atan2(-r.z(), r.x()), alpha, 1e-14);  // right-handed about +y: x towards −z
}

TEST(GridMotion, InvertingMotionNamesBlockCellAndStepAndKeepsTheGrid) {
  MultiblockGrid g = jittered_box(4);
  GridMotion m(g);
  const std::vector<double> v0 = g.block(0).volumes();
  m.set_trial_at_rest(0.1, BdfOrder::bdf1);
  m.commit();
  auto x = m.nodes_n();
  // node (2,2,2), the low corner of cell (2,2,2), pushed two cells along (1,1,1): through the
  // cell's opposite corner (a trilinear hexahedron survives a push through one face)
  x[0][2 + 5 * (2 + 5 * 2)] += Vec3(0.5, 0.5, 0.5);
  try {
    m.set_trial_nodes(x, 0.1, BdfOrder::bdf2);
    FAIL() << "no error";
  } catch (const fsi::NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("block 'box'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell (2, 2, 2)"), std::string::npos) << msg;
  }
  for (std::size_t c = 0; c < v0.size(); ++c) ASSERT_EQ(g.block(0).volumes()[c], v0[c]);
}

TEST(GridMotion, BadInput) {
  MultiblockGrid g = jittered_box(2);
  GridMotion m(g);
  EXPECT_THROW(m.set_trial_at_rest(0.0, BdfOrder::bdf1), fsi::InputError);
  EXPECT_THROW(m.set_trial_at_rest(-1.0, BdfOrder::bdf1), fsi::InputError);
  auto x = m.nodes_n();
  x[0].pop_back();
  EXPECT_THROW(m.set_trial_nodes(x, 0.1, BdfOrder::bdf1), fsi::InputError);
  x = m.nodes_n();
  x[0][3].x() = std::nan("");
  EXPECT_THROW(m.set_trial_nodes(x, 0.1, BdfOrder::bdf1), fsi::InputError);
  EXPECT_THROW(plunge_motion(Vec3::Zero(), 1.0, 1.0), fsi::InputError);
}
