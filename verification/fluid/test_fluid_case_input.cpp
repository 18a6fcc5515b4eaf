// Shared case-file input of the fluid cases: the [grid] cylinder generator from keys,
// the spatial options, the [[bc]] tables, and the named errors of bad values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "fluid/fluid_case_input.hpp"

using namespace fsi::fluid;

namespace {

fsi::CaseSchema schema() {
  fsi::CaseSchema s;
  s.add(fsi::string_key("case.type", "", std::nullopt, {"any"})).required();
  s.add(fsi::string_key("case.name", "", "case"));
  declare_fluid_input_keys(s);
  return s;
}

fsi::CaseFile parse(const std::string& text) {
  static const fsi::CaseSchema s = schema();
  return fsi::CaseFile::parse("[case]\ntype = \"any\"\n" + text, "input.toml", s);
}

std::string input_error(const std::string& text) {
  try {
    const auto c = parse(text);
    (void)read_grid(c, fluid_case_bytes_per_cell(true, false));
    (void)read_flow_conditions(c);
  } catch (const fsi::InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kCylinder = R"(
[flow]
mach = 0.1
reynolds = 100
[grid]
generator = "cylinder"
ni = 16
nj = 8
diameter = 2.0
farfield_diameters = 30
first_height = 0.05
depth = 0.5
[[bc]]
name = "cylinder"
isothermal = true
temperature = 1.5
)";

}  // namespace

TEST(FluidCaseInput, CylinderGridFromKeys) {
  const auto c = parse(kCylinder);
  const MultiblockGrid g = read_grid(c, fluid_case_bytes_per_cell(true, false));
  const auto& b = g.block(0);
  EXPECT_EQ(b.ni(), 16);
  EXPECT_EQ(b.nj(), 8);
  EXPECT_EQ(b.nk(), 1);
  // Radius D/2 = 1 at the wall, 30 D = 60 at the far field, depth 0.5 D = 1.
  EXPECT_NEAR(b.node(0, 0, 0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(b.node(0, 8, 0).x(), 60.0, 1e-12);
  EXPECT_NEAR(b.node(0, 0, 1).z(), 1.0, 1e-15);
  EXPECT_NEAR(b.node(0, 1, 0).x() - 1.0, 0.05, 1e-14);
  const FreeStream fs = make_free_stream(read_flow_conditions(c));
  BoundaryConditions bcs(g, fs);
  apply_bc_tables(c, g, fs, bcs);
  int wall = -1;
  for (int p = 0; p < static_cast<int>(g.patches().size()); ++p)
    if (g.patches()[static_cast<std::size_t>(p)].name == "cylinder") wall = p;
  ASSERT_GE(wall, 0);
  EXPECT_TRUE(bcs.patch(wall).isothermal);
  EXPECT_DOUBLE_EQ(bcs.patch(wall).wall_temperature, 1.5 * fs.temperature);
}

TEST(FluidCaseInput, SpatialOptions) {
  const auto c =
      parse("[flow]\nmach = 0.2\n[numerics]\npreconditioning = false\nkappa = -1\nlimiter = \"none\"\n");
  const SpatialOptions o = read_spatial_options(c);
  EXPECT_FALSE(o.preconditioner.enabled);
  EXPECT_FALSE(o.roe.precondition);
  EXPECT_EQ(o.muscl.kappa, -1.0);
  EXPECT_EQ(o.muscl.limiter, Limiter::none);
}

TEST(FluidCaseInput, BadValuesAreNamed) {
  std::string base = kCylinder;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return input_error(t);
  };
  EXPECT_NE(with("farfield_diameters = 30", "farfield_diameters = 10").find("grid.farfield_diameters"),
            std::string::npos);
  EXPECT_NE(with("ni = 16", "ni = 3").find("grid.ni"), std::string::npos);
  EXPECT_NE(with("ni = 16", "ni = 1000000").find("grid.ni"), std::string::npos);
  EXPECT_NE(with("first_height = 0.05", "first_height = 0").find("grid.first_height"), std::string::npos);
  EXPECT_NE(with("mach = 0.1", "mach = -0.1").find("flow.mach"), std::string::npos);
  const auto c = parse(std::string(kCylinder) + "[[bc]]\nname = \"nowhere\"\n");
  const MultiblockGrid g = read_grid(c, fluid_case_bytes_per_cell(true, false));
  const FreeStream fs = make_free_stream(read_flow_conditions(c));
  BoundaryConditions bcs(g, fs);
  EXPECT_THROW(apply_bc_tables(c, g, fs, bcs), fsi::InputError);
}

// [inner] keys reach DualTimeOptions (each set to a non-default value).
TEST(FluidCaseInput, InnerKeysReachTheDualTimeOptions) {
  fsi::CaseSchema s = schema();
  declare_inner_keys(s);
  const auto c = fsi::CaseFile::parse(std::string("[case]\ntype = \"any\"\n") + kCylinder + R"(
[inner]
solver = "newton_krylov"
krylov_vectors = 12
coarse_correction = true
line_search = 3
rounding_floor = 3.5
pseudo_time_length = 0.25
krylov_right_preconditioned = false
krylov_frozen_ur = false
preconditioner_single_precision = false
min_iterations = 2
relative_to_step_start = true
extrapolated_start = true
)",
                                      "input.toml", s);
  const DualTimeOptions o = read_dual_time_options(c, 0.1, "t");
  EXPECT_EQ(o.inner_solver, InnerSolver::newton_krylov);
  EXPECT_EQ(o.krylov.restart, 12);
  EXPECT_TRUE(o.krylov.coarse_correction);
  EXPECT_EQ(o.line_search, 3);
  EXPECT_EQ(o.rounding_floor, 3.5);
  EXPECT_EQ(o.pseudo_time_length, 0.25);
  EXPECT_FALSE(o.krylov.right_preconditioned);
  EXPECT_FALSE(o.frozen_jacobian_ur);
  EXPECT_FALSE(o.krylov.single_precision_factors);
  EXPECT_EQ(o.min_inner, 2);
  EXPECT_TRUE(o.relative_to_step_start);
  EXPECT_TRUE(o.extrapolated_start);
  EXPECT_FALSE(DualTimeOptions{}.krylov.coarse_correction);  // off unless asked for
  // right preconditioning and the frozen U_r are the defaults, in the options and the case files
  EXPECT_TRUE(DualTimeOptions{}.krylov.right_preconditioned);
  EXPECT_TRUE(DualTimeOptions{}.frozen_jacobian_ur);
  const auto d = fsi::CaseFile::parse(std::string("[case]\ntype = \"any\"\n") + kCylinder, "input.toml", s);
  const DualTimeOptions od = read_dual_time_options(d, 0.1, "t");
  EXPECT_TRUE(od.krylov.right_preconditioned);
  EXPECT_TRUE(od.frozen_jacobian_ur);
  EXPECT_EQ(od.min_inner, 0);
  EXPECT_FALSE(od.extrapolated_start);
  EXPECT_TRUE(od.krylov.single_precision_factors);  // float factors unless asked for double
  EXPECT_TRUE(DualTimeOptions{}.krylov.single_precision_factors);
  // The case's memory estimate counts the Newton-Krylov storage of its own keys: 12
  // vectors, double factors (c) against the ADI default (d): 3 work fields, 3 x 75 doubles
  // and the stored D (25 doubles), (12 + 1 + 12) x 5 doubles per cell more.
  EXPECT_EQ(fluid_case_bytes_per_cell(c, true) - fluid_case_bytes_per_cell(d, true),
            3u * 40u + 3u * 75u * 8u + 25u * 8u + 25u * 40u);
  EXPECT_EQ(fluid_case_bytes_per_cell(d, true), fluid_case_bytes_per_cell(true, true));  // viscous, adi
  // min_iterations above max_iterations is named on input
  const auto bad = fsi::CaseFile::parse(std::string("[case]\ntype = \"any\"\n") + kCylinder +
                                            "[inner]\nmax_iterations = 3\nmin_iterations = 4\n",
                                        "input.toml", s);
  try {
    read_dual_time_options(bad, 0.1, "t");
    FAIL() << "no error";
  } catch (const fsi::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inner.min_iterations"), std::string::npos) << e.what();
  }
}
