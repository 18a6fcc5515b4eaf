#include "structure/shell_case_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/shell_section.hpp"
#include "structure/static_case.hpp"

namespace fsi::structure {

void declare_shell_model_keys(CaseSchema& s) {
  declare_mesh_keys(s);
  s.add(real_key("material.E", "Young's modulus", "Pa", std::nullopt)).positive().required();
  s.add(real_key("material.nu", "Poisson ratio", "", 0.3)).open_range(-1.0, 0.5);
  s.add(real_key("material.thickness", "shell thickness", "m", std::nullopt)).positive().required();
  s.add(real_key("material.density", "mass density (equivalent density of a smeared section)", "kg/m^3",
                 std::nullopt))
      .positive()
      .required();
  s.add(table_array_key("bc", "supports on node/edge/element groups (zero values only in dynamics)"));
  s.add(string_key("bc[].group", "mesh group the condition applies to (its nodes)", std::nullopt)).required();
  s.add(string_key("bc[].type",
                   "clamped: all 6 DOFs 0; pinned: translations 0; symmetry_x|y|z: normal translation and "
                   "the two in-plane rotations 0",
                   "clamped", {"clamped", "pinned", "symmetry_x", "symmetry_y", "symmetry_z"}));
  s.add(string_key("inertia.mass", "distribution of the mass over the triangle", "consistent",
                   {"consistent", "lumped"}));
  s.add(string_key("inertia.model",
                   "corotational: consistent CR inertia with gyroscopic term (seed eqs. 19-21); linear: "
                   "constant mass at the initial frame",
                   "corotational", {"corotational", "linear"}));
}

ShellModel build_shell_model(const CaseFile& c, bool need_support) {
  const std::string where = c.file().string();
  auto section = std::make_shared<IsotropicSection>(c.real("material.E"), c.real("material.nu"),
                                                    c.real("material.thickness"), c.real("material.density"),
                                                    where + " [material]");
  ShellModel model(build_case_mesh(c), section);
  const auto bcs = c.tables("bc");
  if (need_support && bcs.empty())
    throw InputError(fmt::format(
        "{}: no [[bc]] given; a supported wing needs one (e.g. [[bc]] group = \"xmin\", type = \"clamped\")",
        where));
  for (const auto& node : bcs) {
    BoundaryCondition bc;
    bc.group = node.string("group");
    bc.type = parse_bc_type(node.string("type"));
    bc.where = fmt::format("{} {}", where, node.display_path("group"));
    try {
      apply(bc, model);
    } catch (const InputError& e) {
      const std::string m = e.what();
      if (m.find(where) == 0) throw;
      throw InputError(fmt::format("{} {}: {}", where, node.display_path("group"), m));
    }
  }
  model.finalize();
  return model;
}

InertiaOptions read_inertia_options(const CaseFile& c) {
  InertiaOptions o;
  o.distribution =
      c.string("inertia.mass") == "lumped" ? MassDistribution::lumped : MassDistribution::consistent;
  o.model = c.string("inertia.model") == "linear" ? InertiaModel::linear : InertiaModel::corotational;
  return o;
}

void declare_hht_keys(CaseSchema& s, const std::string& table) {
  const std::string& t = table;
  s.add(real_key(t + ".alpha", "HHT parameter α (γ = ½ − α, β = (1 − α)²/4)", "", -0.05))
      .range(-1.0 / 3.0, 0.0);
  s.add(real_key(t + ".rayleigh_mass", "Rayleigh damping a0 in C = a0 M + a1 K", "1/s", 0.0)).non_negative();
  s.add(real_key(t + ".rayleigh_stiffness", "Rayleigh damping a1 in C = a0 M + a1 K", "s", 0.0))
      .non_negative();
  s.add(real_key(t + ".tolerance", "Newton: relative residual tolerance", "", 1e-10)).positive();
  s.add(real_key(t + ".absolute_tolerance",
                 "Newton: absolute residual tolerance (default 10 ε E t h √N, ~25 times the round-off floor "
                 "of the residual norm; h the longest element edge, N the free DOFs)",
                 "N", std::nullopt))
      .positive();
  s.add(integer_key(t + ".max_iterations", "Newton iterations per step", 30)).range(1, 10000);
  s.add(string_key(t + ".linear_solver",
                   "dynamic tangent solves: reuse = factorise at each step's first Newton iteration and "
                   "solve the later ones by GMRES with those factors (factorising again when GMRES needs "
                   "more than 12 products); direct = factorise at every Newton iteration. Both give the "
                   "same Newton iterations up to GMRES's 1e-12",
                   "reuse", {"reuse", "direct"}));
}

bool read_factor_reuse(const CaseFile& c, const std::string& table) {
  return c.string(table + ".linear_solver") == "reuse";
}

HhtOptions read_hht_options(const CaseFile& c, const std::string& table, const ShellModel& model) {
  const std::string& t = table;
  HhtOptions ho;
  ho.alpha = c.real(t + ".alpha");
  ho.rayleigh_mass = c.real(t + ".rayleigh_mass");
  ho.rayleigh_stiffness = c.real(t + ".rayleigh_stiffness");
  ho.relative_tolerance = c.real(t + ".tolerance");
  ho.max_iterations = static_cast<int>(c.integer(t + ".max_iterations"));
  {
    // Round-off floor of the residual norm: with displacements in the configuration
    // and element-relative positions (shell_dynamics.hpp) each DOF carries ~ε E t h
    // (h the element size), adding in quadrature over the N free DOFs: measured
    // |r| ≈ 0.4 ε E t h √N on the Sze strip (3.8e-9 |f_ext|, test_shell_dynamics) and
    // on the 936-triangle Heathcote plate (3.4e-9 N), wherever the mesh lies. The
    // default sits a factor ~25 above it. (It was 100 ε E t L, L the mesh diagonal,
    // when absolute positions put the floor at ~ε |x| E t per DOF.)
    double h = 0.0;
    for (const auto& tri : model.mesh().triangles)
      for (int j = 0; j < 3; ++j)
        h = std::max(h, (model.mesh().nodes[tri[(j + 1) % 3]] - model.mesh().nodes[tri[j]]).norm());
    ho.absolute_tolerance = c.has(t + ".absolute_tolerance")
                                ? c.real(t + ".absolute_tolerance")
                                : 10.0 * std::numeric_limits<double>::epsilon() * c.real("material.E") *
                                      c.real("material.thickness") * h *
                                      std::sqrt(static_cast<double>(model.num_equations()));
  }
  return ho;
}

}  // namespace fsi::structure
