// ShellModel: DOF map, constraint elimination, assembly of the internal force and
// tangent, reactions at constrained DOFs and the strain energy, on a small plate
// whose answer is known in closed form: a rectangle lx × ly (E, ν, t) stretched
// by a prescribed end displacement ε lx (u_x = 0 on x = 0, u_y = 0 at one corner,
// u_z = 0 everywhere, the rest free) is in uniaxial stress,
//   u_x = ε x, u_y = −ν ε y, σ_xx = E ε,
// which the CR OPT-DKT triangle represents exactly (membrane patch test; the drilling
// rotations of the loaded edges held at their exact value 0, see below). So the
// Newton solution must give that field at every node, the reactions on x = lx sum
// to E ε t ly (and all reactions to zero), and the strain energy ½ Σ f·u of the
// prescribed DOFs equals ½ E ε² t lx ly.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "io/surface_mesher.hpp"
#include "structure/shell_model.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;

constexpr double kE = 2.0e5, kNu = 0.3, kT = 0.01, kLx = 2.0, kLy = 0.8;

ShellModel plate() {
  io::PlateParams p;
  p.lx = kLx;
  p.ly = kLy;
  p.nx = 5;
  p.ny = 3;
  p.diagonal = io::Diagonal::right;
  return ShellModel(io::make_plate(p), std::make_shared<IsotropicSection>(kE, kNu, kT, 1000.0));
}

}  // namespace

TEST(ShellModel, DofMapNumbersEveryFreeDofOnce) {
  ShellModel m = plate();
  for (int n : m.node_group("xmin")) m.fix(n, ux);
  m.fix(m.node_group("corner_00").front(), uy);
  for (int n = 0; n < m.num_nodes(); ++n) m.fix(n, uz);
  m.finalize();
  const int fixed = static_cast<int>(m.node_group("xmin").size()) + 1 + m.num_nodes();
  EXPECT_EQ(m.num_equations(), kDofsPerNode * m.num_nodes() - fixed);
  std::set<int> seen;
  for (int n = 0; n < m.num_nodes(); ++n)
    for (int d = 0; d < kDofsPerNode; ++d) {
      const int e = m.equation(n, d);
      EXPECT_EQ(e < 0, m.is_fixed(n, d)) << "node " << n << " dof " << dof_name(d);
      if (e >= 0) {
        EXPECT_LT(e, m.num_equations());
        EXPECT_TRUE(seen.insert(e).second) << "equation " << e << " given twice";
      }
    }
  EXPECT_EQ(static_cast<int>(seen.size()), m.num_equations());
  EXPECT_EQ(m.assembler().matrix().rows(), m.num_equations());
}

TEST(ShellModel, ConstraintErrors) {
  ShellModel m = plate();
  m.fix(0, ux, 0.1);
  EXPECT_NO_THROW(m.fix(0, ux, 0.1));
  EXPECT_THROW(m.fix(0, ux, 0.2), InputError);  // the same DOF with another value
  EXPECT_THROW(m.node_group("no_such_group"), InputError);
  ShellModel all = plate();
  for (int n = 0; n < all.num_nodes(); ++n)
    for (int d = 0; d < kDofsPerNode; ++d) all.fix(n, d);
  EXPECT_THROW(all.finalize(), InputError);  // nothing free
}

TEST(ShellModel, UniaxialStretchGivesExactFieldReactionsAndEnergy) {
  const double eps = 1e-6;  // small: the co-rotational terms (O(ε²)) stay below round-off
  ShellModel m = plate();
  for (int n : m.node_group("xmin")) m.fix(n, ux);
  for (int n : m.node_group("xmax")) m.fix(n, ux, eps * kLx);
  // The drilling rotations of the two loaded edges are held at their exact value 0: the
  // consistent nodal loads of a constant stress state in a drilling-DOF membrane include
  // drilling moments at the ends of an edge that carries normal stress (Felippa's force
  // lumping with α_b), which free rz there would set to zero instead (measured: 12 % error
  // in the field, 2.2 % in the reaction with rz free on x = 0 and x = lx).
  for (const char* g : {"xmin", "xmax"})
    for (int n : m.node_group(g)) m.fix(n, rz);
  m.fix(m.node_group("corner_00").front(), uy);
  for (int n = 0; n < m.num_nodes(); ++n) m.fix(n, uz);
  m.finalize();
  m.set_load_factor(1.0);
  // Newton on the free DOFs (no external load): K δ = −f_int.
  VecX f;
  double first = 0, last = 0;
  for (int it = 0; it < 4; ++it) {
    m.assemble_internal(f, true);
    if (it == 0) first = f.norm();
    last = f.norm();
    Eigen::SparseLU<SparseMatrix> lu(m.assembler().matrix());
    ASSERT_EQ(lu.info(), Eigen::Success);
    const VecX du = lu.solve(-f);
    m.apply_increment(du);
  }
  m.assemble_internal(f, false);
  last = f.norm();
  // Equilibrium of the free DOFs: from the start's out-of-balance (the end nodes pulled, the
  // rest at rest) down to the round-off floor of the element forces, ε_mach times the
  // condition of K (~1e6 for this thin plate's membrane/bending mix; measured 1.9e-10).
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "|f_free| / |f_free,0|",
                                           last / first, 1e-9));
  // The exact field at every node, relative to the end displacement ε lx.
  double err_u = 0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const Vec3 X = m.mesh().nodes[static_cast<std::size_t>(n)];
    const Vec3 exact(eps * X.x(), -kNu * eps * X.y(), 0.0);
    err_u = std::max(err_u, (m.displacement(n) - exact).norm() / (eps * kLx));
  }
  // 2 ε relative: the co-rotational (geometrically nonlinear) terms move the answer by O(ε)
  // relative to the linear field (measured 0.16 ε); round-off is far below (1e-10 above).
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "max |u − u_exact| / (ε lx)",
                                           err_u, 2 * eps));

  // Reactions: the internal force at the constrained DOFs.
  const VecX full = m.internal_force_full();
  double rx_end = 0, rx_total = 0, ry_total = 0;
  double work = 0;  // Σ f·u over the translations = 2 × strain energy (linear elasticity; f ≈ 0 where free)
  for (int n = 0; n < m.num_nodes(); ++n) {
    rx_total += full[kDofsPerNode * n + ux];
    ry_total += full[kDofsPerNode * n + uy];
    for (int d = ux; d <= uz; ++d) work += full[kDofsPerNode * n + d] * m.displacement(n)[d];
  }
  for (int n : m.node_group("xmax")) rx_end += full[kDofsPerNode * n + ux];
  const double force = kE * eps * kT * kLy;  // σ_xx t ly; error bound 2 ε as for the field (measured 0.14 ε)
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "rel. error of the end reaction",
                                           std::abs(rx_end - force) / force, 2 * eps));
  // Translation invariance of every element: the reactions balance to the round-off of the
  // sums (some 100 contributions of size ~E ε t ly: 100 ε_mach; measured 1e-16).
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "|Σ R_x| / (E ε t ly)",
                                           std::abs(rx_total) / force, 1e-13));
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "|Σ R_y| / (E ε t ly)",
                                           std::abs(ry_total) / force, 1e-13));
  const double energy = 0.5 * kE * eps * eps * kT * kLx * kLy;  // bound 2 ε as above
  EXPECT_TRUE(fsi::testing::report_at_most("shell model: uniaxial stretch", "rel. error of the strain energy",
                                           std::abs(0.5 * work - energy) / energy, 2 * eps));
}
