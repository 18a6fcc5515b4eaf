// structure/boundary_conditions: each kind fixes the DOFs its definition names
// (checked against the table of the header, DOF by DOF), bad input is an
// InputError, and - the physical check - the symmetry conditions reproduce the
// full model: a clamped square plate under self-weight and a central point load
// F, solved whole and as a quarter with symmetry_x / symmetry_y on the two cut
// planes (F/4 at the corner), gives the same deflection at every node of the
// quarter. The mesh is mirror-symmetric ("cross" diagonals, even cell counts), so
// the two discrete problems are equivalent and agree to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "io/surface_mesher.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/loads.hpp"
#include "structure/shell_model.hpp"
#include "structure/static_solver.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;

std::set<int> fixed_dofs(BcType t) {
  BoundaryCondition bc;
  bc.type = t;
  std::set<int> s;
  for (const auto& [d, v] : constrained_dofs(bc)) {
    s.insert(d);
    EXPECT_EQ(v, 0.0);
  }
  return s;
}

ShellModel plate(double side, int n) {
  io::PlateParams p;
  p.lx = p.ly = side;
  p.nx = p.ny = n;
  p.diagonal = io::Diagonal::cross;
  return ShellModel(io::make_plate(p), std::make_shared<IsotropicSection>(7.0e10, 0.3, 0.01, 2700.0));
}

int node_at(const ShellModel& m, double x, double y) {
  for (int i = 0; i < m.num_nodes(); ++i)
    if ((m.mesh().nodes[static_cast<std::size_t>(i)] - Vec3(x, y, 0)).norm() < 1e-12) return i;
  ADD_FAILURE() << "no node at " << x << ", " << y;
  return 0;
}

void solve(ShellModel& m, double point_force, int load_node) {
  m.finalize();
  LoadSet loads(m);
  loads.add_self_weight(Vec3(0, 0, -9.81));
  loads.add_nodal(load_node, Vec3(0, 0, -point_force), Vec3::Zero());
  ShellStaticSystem sys(m, loads);
  solve_linear(sys);
}

}  // namespace

TEST(StructureBoundaryConditions, EachKindFixesTheDofsOfItsDefinition) {
  EXPECT_EQ(fixed_dofs(BcType::clamped), (std::set<int>{ux, uy, uz, rx, ry, rz}));
  EXPECT_EQ(fixed_dofs(BcType::pinned), (std::set<int>{ux, uy, uz}));
  EXPECT_EQ(fixed_dofs(BcType::symmetry_x), (std::set<int>{ux, ry, rz}));
  EXPECT_EQ(fixed_dofs(BcType::symmetry_y), (std::set<int>{uy, rx, rz}));
  EXPECT_EQ(fixed_dofs(BcType::symmetry_z), (std::set<int>{uz, rx, ry}));
  BoundaryCondition p;
  p.type = BcType::prescribed;
  p.values[uz] = 0.25;
  p.values[rx] = -0.1;
  const auto c = constrained_dofs(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], (std::pair<int, double>{uz, 0.25}));
  EXPECT_EQ(c[1], (std::pair<int, double>{rx, -0.1}));
  for (const auto& name : bc_type_names()) EXPECT_EQ(to_string(parse_bc_type(name)), name);
  EXPECT_THROW(parse_bc_type("glued"), InputError);
}

TEST(StructureBoundaryConditions, BadInputIsAnInputError) {
  ShellModel m = plate(1.0, 2);
  BoundaryCondition unknown;
  unknown.group = "no_such_group";
  EXPECT_THROW(apply(unknown, m), InputError);
  BoundaryCondition empty;
  empty.group = "xmin";
  empty.type = BcType::prescribed;  // no value given
  EXPECT_THROW(apply(empty, m), InputError);
}

TEST(StructureBoundaryConditions, SymmetryPlanesReproduceTheFullPlate) {
  constexpr double kSide = 2.0, kForce = 500.0;
  ShellModel full = plate(kSide, 8);
  for (const char* g : {"xmin", "xmax", "ymin", "ymax"})
    apply(BoundaryCondition{g, BcType::clamped, {}, ""}, full);
  solve(full, kForce, node_at(full, 1.0, 1.0));

  ShellModel quarter = plate(kSide / 2, 4);  // [0, 1]²: the cut planes are x = 1 and y = 1
  apply(BoundaryCondition{"xmin", BcType::clamped, {}, ""}, quarter);
  apply(BoundaryCondition{"ymin", BcType::clamped, {}, ""}, quarter);
  apply(BoundaryCondition{"xmax", BcType::symmetry_x, {}, ""}, quarter);
  apply(BoundaryCondition{"ymax", BcType::symmetry_y, {}, ""}, quarter);
  solve(quarter, kForce / 4, quarter.node_group("corner_11").front());

  double worst = 0, scale = 0;
  for (int i = 0; i < quarter.num_nodes(); ++i) {
    const Vec3 X = quarter.mesh().nodes[static_cast<std::size_t>(i)];
    const Vec3 d = quarter.displacement(i) - full.displacement(node_at(full, X.x(), X.y()));
    worst = std::max(worst, d.norm());
    scale = std::max(scale, full.displacement(node_at(full, X.x(), X.y())).norm());
  }
  ASSERT_GT(scale, 0.0);
  // Equivalent discrete problems: only the round-off of two sparse solves differs
  // (measured 2.3e-14). 1e-11 is 500x that, and far below the O(1) change of a wrong
  // symmetry condition (a free in-plane rotation or normal translation on a cut plane).
  EXPECT_TRUE(fsi::testing::report_at_most("structure bcs: quarter plate with symmetry vs full plate",
                                           "max |u_quarter − u_full| / max |u|", worst / scale, 1e-11));
}
