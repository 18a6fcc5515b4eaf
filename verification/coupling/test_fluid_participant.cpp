// The fluid façade of the coupled step (fluid_participant.hpp) on a box whose bottom
// face z = 0 is a wall with the plate lying in it: a quiescent fluid at uniform
// pressure gives plate loads whose total force and moment are the exact p₀A and
// p₀A (centroid × −e_z) (load transfer conservative to round-off); a plate translation
// moves exactly the wall nodes by it and leaves the nodes beyond the RBF support in
// place; a redo with other displacements equals a fresh solve with them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "coupling/fluid_participant.hpp"
#include "fluid/grid_generators.hpp"
#include "support/report.hpp"

using namespace fsi;
using namespace fsi::coupling;
using namespace fsi::fluid;

namespace {

struct PlateBox {
  MultiblockGrid grid;
  FreeStream fs;
  std::unique_ptr<BoundaryConditions> bcs;
  std::unique_ptr<Residual> residual;
  std::unique_ptr<DualTimeSolver> solver;
  std::vector<Vec3> plate;
  std::vector<std::array<int, 3>> triangles;
  std::unique_ptr<FluidParticipant> participant;

  PlateBox() {
    BoxSpec b;
    b.ni = b.nj = b.nk = 4;
    b.patch_types[static_cast<std::size_t>(Face::k_min)] = "wall";
    grid = cartesian_box(b);
    FlowConditions fc;
    fc.mach = 0.3;
    fc.reynolds = 100.0;
    fs = make_free_stream(fc);
    fs.velocity = Vec3::Zero();  // quiescent
    fs.primitive.segment<3>(kU).setZero();
    bcs = std::make_unique<BoundaryConditions>(grid, fs);
    SpatialOptions so;
    so.set_preconditioning(false);
    residual = std::make_unique<Residual>(grid, fs.gas, so);
    DualTimeOptions o;
    o.dt = 0.01;
    o.max_inner = 50;
    o.relative_tolerance = 1e-10;
    solver = std::make_unique<DualTimeSolver>(grid, *residual, *bcs, FlowField(grid, fs.primitive), o);
    // Plate: the unit square z = 0, 3 × 3 nodes, 8 triangles.
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) plate.emplace_back(0.5 * i, 0.5 * j, 0.0);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int a = i + 3 * j;
        triangles.push_back({a, a + 1, a + 4});
        triangles.push_back({a, a + 4, a + 3});
      }
    FluidParticipantOptions po;
    po.deformation.radius = 0.5;  // Wendland C2 support: nodes at z ≥ 0.5 stay
    po.deformation.relative_tolerance = 1e-12;
    participant = std::make_unique<FluidParticipant>(*solver, *residual, plate, triangles, po);
  }
};

}  // namespace

TEST(FluidParticipant, QuiescentUniformPressureGivesConservativePlateLoads) {
  PlateBox s;
  const VecX loads = s.participant->solve(VecX::Zero(6 * s.participant->plate_node_count()));
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int a = 0; a < s.participant->plate_node_count(); ++a) {
    force += loads.segment<3>(6 * a);
    moment += s.plate[static_cast<std::size_t>(a)].cross(Vec3(loads.segment<3>(6 * a))) +
              Vec3(loads.segment<3>(6 * a + 3));
  }
  const double p0 = s.fs.pressure;
  const Vec3 f_exact = -p0 * Vec3::UnitZ();                 // area 1, into the body (−z)
  const Vec3 m_exact = Vec3(0.5, 0.5, 0.0).cross(f_exact);  // about the origin
  // Sums of 16 face forces of size p0/16 and their moments: round-off ~1e-15 relative.
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: plate force vs p0 A", "relative error",
                                           (force - f_exact).norm() / f_exact.norm(), 1e-13));
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: plate moment vs p0 A c x F", "relative error",
                                           (moment - m_exact).norm() / m_exact.norm(), 1e-13));
  EXPECT_TRUE(fsi::testing::report_at_most(
      "fluid participant: plate force vs fluid wall force", "relative difference",
      (force - s.participant->last_total_force()).norm() / f_exact.norm(), 1e-13));
}

// The same quiescent fluid with the free stream's pressure as the pressure of no load:
// every gauge traction is p − p of one number, so the plate loads vanish exactly (the
// open single-face wall of this box would otherwise carry p0 A, as above).
TEST(FluidParticipant, ReferencePressureLeavesNoLoadAtRest) {
  PlateBox s;
  FluidParticipantOptions po;
  po.deformation.radius = 0.5;
  po.deformation.relative_tolerance = 1e-12;
  po.reference_pressure = s.fs.pressure;
  FluidParticipant gauge(*s.solver, *s.residual, s.plate, s.triangles, po);
  const VecX loads = gauge.solve(VecX::Zero(6 * gauge.plate_node_count()));
  // Zero to one rounding of p0 per face (1e-16 p0) through the RBF load transfer.
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: gauge plate loads at rest", "max |f| / p0",
                                           loads.cwiseAbs().maxCoeff() / s.fs.pressure, 1e-14));
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: gauge wall force at rest", "|F| / p0",
                                           gauge.last_total_force().norm() / s.fs.pressure, 1e-14));
}

TEST(FluidParticipant, PlateTranslationMovesTheWallAndRedoEqualsAFreshSolve) {
  PlateBox s, fresh;
  const int np = s.participant->plate_node_count();
  VecX x1 = VecX::Zero(6 * np), x2 = VecX::Zero(6 * np);
  for (int a = 0; a < np; ++a) {
    x1[6 * a + 2] = 0.01;
    x2[6 * a + 2] = 0.02;
  }
  s.participant->solve(x1);
  const VecX redo = s.participant->solve(x2);
  const VecX once = fresh.participant->solve(x2);
  // Wall nodes moved by 0.02 e_z (the RBF interpolates its centres exactly; 1e-12 of the
  // greedy tolerance), nodes beyond the support radius not at all.
  double wall_err = 0.0, far_move = 0.0;
  const auto& blk = s.solver->grid().block(0);
  const auto x = blk.real_nodes();
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) {
        const Vec3 ref(0.25 * i, 0.25 * j, 0.25 * k);
        const Vec3 d = x[static_cast<std::size_t>(i + 5 * (j + 5 * k))] - ref;
        if (k == 0) wall_err = std::max(wall_err, (d - Vec3(0, 0, 0.02)).norm());
        if (k >= 2) far_move = std::max(far_move, d.norm());
      }
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: wall node displacement", "max error", wall_err,
                                           1e-12));
  EXPECT_EQ(far_move, 0.0);  // compact support: exactly zero
  // The redo starts from the first sub-iteration's state; both converge the same step
  // to the inner tolerance 1e-10: loads agree to ~1e-9 of p0 A.
  EXPECT_TRUE(fsi::testing::report_at_most("fluid participant: redo vs fresh solve", "max |dF| / p0 A",
                                           (redo - once).lpNorm<Eigen::Infinity>() / s.fs.pressure, 1e-8));
  EXPECT_THROW(s.participant->solve(VecX::Zero(5)), InputError);
}
