// Natural frequencies of shells from ShellDynamics::matrices + solve_modes,
// against beam theory (Sze end-shear strip) and Leissa's cantilever plate; and the
// shell_modal case about a prestressed state (axially loaded strip).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "io/output_dir.hpp"
#include "io/surface_mesher.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/dynamic_case.hpp"
#include "structure/loads.hpp"
#include "structure/modal.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"
#include "structure/static_solver.hpp"
#include "support/report.hpp"

using namespace fsi;
using namespace fsi::structure;

namespace {

// The lowest frequencies [Hz] of a plate lx × ly clamped along x = 0.
std::vector<double> cantilever_frequencies(double lx, double ly, int nx, int ny, double E, double nu,
                                           double t, double rho, int modes) {
  io::PlateParams p;
  p.lx = lx;
  p.ly = ly;
  p.nx = nx;
  p.ny = ny;
  ShellModel model(io::make_plate(p), std::make_shared<IsotropicSection>(E, nu, t, rho));
  BoundaryCondition bc;
  bc.group = "xmin";
  bc.type = BcType::clamped;
  apply(bc, model);
  model.finalize();
  ShellDynamicsOptions o;
  o.drilling_inertia = 1.0;  // SPD mass (shell_dynamics.hpp)
  ShellDynamics problem(model, nullptr, o);
  SparseMatrix k, m;
  problem.matrices(problem.reference_configuration(), k, m);
  ModalOptions mo;
  mo.num_modes = modes;
  const ModalResult r = solve_modes(k, m, mo);
  return std::vector<double>(r.frequency_hz.data(), r.frequency_hz.data() + modes);
}

}  // namespace

// Sze, Liu & Lo (2004) end-shear strip as a beam: E = 1.2e6, ν = 0, L = 10, b = 1,
// h = 0.1, with ρ = 3.1314e-4 chosen so that Euler-Bernoulli theory gives
// f1 = (1.8751/L)² √(EI/ρA) / 2π = 10.0 Hz.
TEST(ShellModal, SzeStripFirstBendingAgainstBeamTheory) {
  const double E = 1.2e6, L = 10.0, b = 1.0, h = 0.1, rho = 3.1314e-4;
  const double ei = E * b * h * h * h / 12.0, rho_a = rho * b * h;
  const double f_beam = std::pow(1.8751040687 / L, 2) * std::sqrt(ei / rho_a) / (2.0 * std::numbers::pi);
  ASSERT_NEAR(f_beam, 10.0, 0.01);  // ρ was chosen (5 digits) to give 10.0 Hz
  std::vector<double> err;
  for (int nx : {8, 16, 32}) {
    // ν = 0: no anticlastic coupling, plate bending = beam bending. The lowest mode
    // of the strip is flatwise bending (the in-plane one is 10× stiffer).
    const auto f = cantilever_frequencies(L, b, nx, 2, E, 0.0, h, rho, 1);
    err.push_back(std::abs(f[0] - f_beam) / f_beam);
  }
  // Converged mesh (32 × 2 cells): measured 1.6e-4, which is the size of the model difference
  // (rotary inertia, absent from Euler-Bernoulli, O((h/L)²) = 1e-4; see below) plus the
  // remaining discretisation error (falling 4.3e-4 -> 1.6e-4). 5e-3 is 30x that; the point of
  // the test is the agreement with the beam, the refinement is checked below.
  EXPECT_TRUE(
      fsi::testing::report_at_most("Sze strip first bending, 32x2", "rel. error vs beam", err[2], 5e-3));
  // The error falls with refinement (measured 4.3e-4, 2.7e-4, 1.6e-4, from below)
  // but not at a clean rate: the shell's rotary inertia ρh³/12, absent from
  // Euler-Bernoulli theory, lowers f1 by O((h/L)²) ~ 1e-4, the level reached here.
  // So only a factor ≥ 2 from 8 to 32 cells is asserted.
  EXPECT_TRUE(fsi::testing::report_at_least("Sze strip first bending", "error ratio 8 -> 32 cells",
                                            err[0] / err[2], 2.0));
}

// Square cantilever plate (a = 1, t = 0.01, ν = 0.3) against Leissa's frequency
// parameters λ = ω a² √(ρt/D) (data file with its sources).
TEST(ShellModal, SquareCantileverAgainstLeissa) {
  std::ifstream in(
      fsi::testing::source_path("verification/structure/data/cantilever_square_plate_frequencies.csv"));
  ASSERT_TRUE(in.good());
  std::vector<double> ref;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string mode, lam;
    std::getline(ss, mode, ',');
    std::getline(ss, lam, ',');
    ref.push_back(std::stod(lam));
  }
  ASSERT_EQ(ref.size(), 5u);
  const double E = 2.0e11, nu = 0.3, t = 0.01, rho = 7800.0, a = 1.0;
  const double D = E * t * t * t / (12.0 * (1.0 - nu * nu));
  auto lambdas = [&](int n) {
    const auto f = cantilever_frequencies(a, a, n, n, E, nu, t, rho, 5);
    std::vector<double> l;
    for (double fi : f) l.push_back(2.0 * std::numbers::pi * fi * a * a * std::sqrt(rho * t / D));
    return l;
  };
  const auto l8 = lambdas(8), l16 = lambdas(16);
  double worst = 0.0, worst8 = 0.0;
  for (int j = 0; j < 5; ++j) {
    worst = std::max(worst, std::abs(l16[j] - ref[j]) / ref[j]);
    worst8 = std::max(worst8, std::abs(l8[j] - ref[j]) / ref[j]);
  }
  // 16 × 16 cells (512 DKT triangles): 2% on all five. The reference is itself a Ritz
  // upper bound (~0.5% above the exact value for mode 5, judging from the spread of
  // published values), and DKT on this mesh is within ~1%.
  EXPECT_TRUE(fsi::testing::report_at_most("Leissa cantilever square, 16x16", "max rel. error, modes 1-5",
                                           worst, 2e-2));
  // Refinement must reduce the error (8x8 → 16x16).
  EXPECT_TRUE(fsi::testing::report_at_least("Leissa cantilever square", "error ratio 8x8 / 16x16",
                                            worst8 / worst, 2.0));
}

namespace {

// The Sze strip (E = 1.2e6, ν = 0, L = 10, b = 1, h = 0.1, ρ = 3.1314e-4) on nx × 2 cells,
// clamped at x = 0, with an axial line load n = P/b [N/m] on the edge x = L (tension > 0).
constexpr double kE = 1.2e6, kL = 10.0, kB = 1.0, kH = 0.1, kRho = 3.1314e-4;
constexpr int kNx = 16, kSteps = 4;
// Newton tolerances of the prestress: the defaults (1e-8, 1e-16). The residual's
// round-off floor on this slender strip is ~4e-9 relative at the first load step of
// 0.05 P_cr (ε h E t per DOF; it was ~1e-7 with absolute coordinates in the element,
// when this test needed 1e-5, see test_static_solver's floor test). The dense
// reference uses the very same state.
constexpr double kTolResidual = 1e-8, kTolEnergy = 1e-16;

std::string fmt_case(double p) {
  char load[160] = "";
  if (p != 0.0)
    std::snprintf(load, sizeof load,
                  "[[load]]\ntype = \"line\"\ngroup = \"xmax\"\nvalue = [%.17g, 0.0, 0.0]\n", p / kB);
  return "[case]\ntype = \"shell_modal\"\nname = \"strip\"\n[mesh]\nlx = 10.0\nly = 1.0\nnx = " +
         std::to_string(kNx) +
         "\nny = 2\n[material]\nE = 1.2e6\nnu = 0.0\nthickness = 0.1\ndensity = 3.1314e-4\n[[bc]]\ngroup = "
         "\"xmin\"\n[modal]\nnum_modes = 1\n[prestress]\nsteps = " +
         std::to_string(kSteps) + "\ntol_residual = 1e-8\ntol_energy = 1e-16\n" + load;
}

// ω1² [rad²/s²] from the shell_modal case runner (no [[load]] when p == 0).
double case_omega2(double p) {
  CaseSchema schema;
  schema.add(string_key("case.type", "kind", std::nullopt, {"shell_modal"})).required();
  schema.add(string_key("case.name", "name", "case"));
  declare_modal_case(schema);
  std::string toml = fmt_case(p);
  const CaseFile c = CaseFile::parse(toml, "prestress.toml", schema);
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("fsi_prestress_modal_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       std::to_string(static_cast<long long>(p * 1e6)));
  std::filesystem::remove_all(dir);
  io::OutputDir out(dir);
  const std::vector<double> f = run_modal_case(c, out);
  out.commit();
  std::filesystem::remove_all(dir);
  const double w = 2.0 * std::numbers::pi * f.at(0);
  return w * w;
}

// The strip of the case text, clamped at x = 0.
ShellModel strip_model() {
  io::PlateParams pp;
  pp.lx = kL;
  pp.ly = kB;
  pp.nx = kNx;
  pp.ny = 2;
  ShellModel model(io::make_plate(pp), std::make_shared<IsotropicSection>(kE, 0.0, kH, kRho));
  BoundaryCondition bc;
  bc.group = "xmin";
  bc.type = BcType::clamped;
  apply(bc, model);
  model.finalize();
  return model;
}

// Static equilibrium under `loads` with the case's prestress Newton settings.
void solve_prestress(ShellModel& model, const LoadSet& loads) {
  ShellStaticSystem system(model, loads);
  NewtonOptions no;
  no.steps = kSteps;
  no.tol_residual = kTolResidual;
  no.tol_energy = kTolEnergy;
  solve_newton(system, no);
}

// The same model built here, brought to equilibrium with solve_newton, and the
// lowest ω² of the DENSE generalised problem K_t φ = ω² M φ (Eigen, not Spectra)
// from ShellDynamics::matrices at that state (K_t symmetrised, as the case does).
double dense_omega2(double p) {
  ShellModel model = strip_model();
  ShellDynamicsOptions o;
  o.drilling_inertia = 1.0;
  ShellDynamics problem(model, nullptr, o);
  VecX q = problem.reference_configuration();
  if (p != 0.0) {
    LoadSet loads(model);
    loads.add_line_load("xmax", Vec3(p / kB, 0.0, 0.0));
    solve_prestress(model, loads);
    q = problem.configuration_of_model();
  }
  SparseMatrix k, m;
  problem.matrices(q, k, m);
  const MatX kd = 0.5 * (MatX(k) + MatX(k).transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(kd, MatX(m), Eigen::EigenvaluesOnly);
  return es.eigenvalues()(0);
}

}  // namespace

// Modes about a prestressed state: the strip under an axial end load P (tension
// positive), Euler buckling load P_cr = π² EI / (4 L²) = 2.467.
TEST(ShellModal, AxialPrestressShiftsFirstBending) {
  const double ei = kE * kB * kH * kH * kH / 12.0;
  const double p_cr = std::pow(std::numbers::pi, 2) * ei / (4.0 * kL * kL);
  const std::vector<double> ratios{-0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2};
  std::vector<double> w2;
  double worst = 0.0;
  for (double r : ratios) {
    const double a = case_omega2(r * p_cr), b = dense_omega2(r * p_cr);
    worst = std::max(worst, std::abs(a - b) / b);
    w2.push_back(a);
  }
  // Same equilibrium state (identical Newton runs, deterministic) and the same K_t, M:
  // only the eigensolvers differ. Lanczos converges the Ritz values to 1e-12 relative
  // (ModalOptions::tolerance); the dense solver's error in the lowest eigenvalue is
  // ~ ε·λ_max/λ_min of the pencil, with the drilling-inertia modes making λ_max
  // large (measured 2.5e-8). 1e-6 leaves a factor 40 for other BLAS/compilers and is
  // still 1e-5 of the ~10% shift the prestress causes here.
  EXPECT_TRUE(
      fsi::testing::report_at_most("prestressed strip", "max rel. diff case vs dense ω1²", worst, 1e-6));
  // Tension stiffens, compression softens: ω1² strictly increasing with P.
  for (std::size_t j = 1; j < w2.size(); ++j) EXPECT_GT(w2[j], w2[j - 1]) << "P/P_cr = " << ratios[j];
  // First order: ω²(P)/ω0² ≈ 1 + c P/P_cr with, for Euler-Bernoulli, c = P_cr ∫φ'² / ∫EIφ''²
  // over the first cantilever mode φ = 0.92765 (quadrature of the analytic mode).
  // Central difference at ±0.05 P_cr removes the O(P²) term; the O(P³) rest is
  // ~1e-5. What remains is the shell discretisation (16 × 2 cells: ω0² within ~1e-3
  // of beam theory, the membrane-force geometric stiffness ∫φ'² of the element's
  // interpolation within ~1%), so 3% is asserted (measured 5.1e-4).
  const double w0 = w2[3];
  const double c = (w2[4] - w2[2]) / (2.0 * 0.05 * w0);
  EXPECT_TRUE(fsi::testing::report_at_most("prestressed strip", "rel. error of dω²/dP vs beam c = 0.92765",
                                           std::abs(c - 0.92765) / 0.92765, 3e-2));
}

namespace {

// The numbers of a VTU data array: after `marker` (e.g. "<Points>" or Name="x"), up
// to the next </DataArray>.
std::vector<double> vtu_array(const std::string& xml, const std::string& marker) {
  const auto at = xml.find(marker);
  if (at == std::string::npos) return {};
  // An element marker (<Points>) precedes its DataArray; an attribute is inside it.
  const auto tag = marker[0] == '<' ? xml.find("<DataArray", at) : at;
  const auto begin = xml.find('>', tag) + 1;
  std::stringstream ss(xml.substr(begin, xml.find("</DataArray>", begin) - begin));
  std::vector<double> v;
  for (double x; ss >> x;) v.push_back(x);
  return v;
}

}  // namespace

// Prestressed modes are drawn on the equilibrium: the VTK points of the mode files
// are X + u_static, with u_static (from the test's own Newton solve of the same
// loads) also as the point field "prestress_displacement".
TEST(ShellModal, PrestressedModeShapesAreWrittenOnTheEquilibrium) {
  // A transverse tip load that bends the strip visibly (PL³/3EI = 0.17 m = 1.7% L)
  // plus the axial load of the case above.
  const double pz = 0.05, px = 0.1;
  std::string toml = fmt_case(px);
  toml += "[[load]]\ntype = \"line\"\ngroup = \"xmax\"\nvalue = [0.0, 0.0, " + std::to_string(pz) + "]\n";
  CaseSchema schema;
  schema.add(string_key("case.type", "kind", std::nullopt, {"shell_modal"})).required();
  schema.add(string_key("case.name", "name", "case"));
  declare_modal_case(schema);
  const CaseFile c = CaseFile::parse(toml, "prestress.toml", schema);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fsi_prestress_vtk_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  io::OutputDir out(dir);
  run_modal_case(c, out);
  out.commit();
  std::ifstream in(dir / "strip_mode_01.vtu");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  std::filesystem::remove_all(dir);

  // The same equilibrium, solved here.
  ShellModel model = strip_model();
  LoadSet loads(model);
  loads.add_line_load("xmax", Vec3(px / kB, 0.0, 0.0));
  loads.add_line_load("xmax", Vec3(0.0, 0.0, pz));
  solve_prestress(model, loads);

  const std::vector<double> pts = vtu_array(xml, "<Points>");
  const std::vector<double> pre = vtu_array(xml, "Name=\"prestress_displacement\"");
  const std::vector<double> mode = vtu_array(xml, "Name=\"displacement\"");
  const std::size_t n = static_cast<std::size_t>(model.num_nodes());
  ASSERT_EQ(pts.size(), 3 * n);
  ASSERT_EQ(pre.size(), 3 * n);
  ASSERT_EQ(mode.size(), 3 * n);
  double worst = 0.0, umax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = model.displacement(static_cast<int>(i));
    const Vec3 x = model.mesh().nodes[i] + u;
    umax = std::max(umax, u.norm());
    for (int d = 0; d < 3; ++d) {
      worst = std::max(worst, std::abs(pts[3 * i + d] - x[d]));
      worst = std::max(worst, std::abs(pre[3 * i + d] - u[d]));
    }
  }
  // The static state is visibly deformed (not the undeformed mesh) ...
  EXPECT_TRUE(
      fsi::testing::report_at_least("prestressed mode VTK", "max static displacement / L", umax / kL, 1e-2));
  // ... and the case's Newton run is the same deterministic computation as this one, so
  // the points agree to the round-off of x − X (ε |x| ~ 2e-15; VTK values round-trip).
  EXPECT_TRUE(fsi::testing::report_at_most("prestressed mode VTK",
                                           "max |VTK point - (X + u_static)|, |prestress_displacement - u|",
                                           worst / kL, 1e-12));
}
