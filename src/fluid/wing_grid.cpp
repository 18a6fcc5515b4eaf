#include "fluid/wing_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"

namespace fsi::fluid {

namespace {
constexpr double kPi = std::numbers::pi;

// Near-wall correction of a grid line: the straight ray S → O turned towards the
// normal within a distance of about ℓ = kNormalReach × the local surface spacing:
//   x(η) = S + η (O − S) + (1 − η) ℓ (n − u) φ(η R/ℓ),  φ(t) = t e^(−t),  u = (O − S)/R,
// so dx/dη(0) = R n (first height = η₁ R along the normal) and x(1) = O. Confining the
// turn to ℓ keeps neighbouring lines from crossing where the spacing is fine and the
// normal jumps (the trailing edge, where the airfoil meets the wake).
constexpr double kNormalReach = 4.0;

void check_spec(const WingGridSpec& s) {
  const auto positive = [](const char* key, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(fmt::format("wing grid: {} = {} must be a finite value > 0", key, v));
  };
  positive("chord", s.chord);
  positive("semi_span", s.semi_span);
  positive("first_height", s.first_height);
  if (!(s.farfield >= 1.0) || !std::isfinite(s.farfield))
    throw InputError(fmt::format("wing grid: farfield = {} chords must be >= 1", s.farfield));
  if (!(s.tip_length >= 0.0) || !(s.tip_length < s.semi_span))
    throw InputError(
        fmt::format("wing grid: tip_length = {} must be in [0, semi_span = {})", s.tip_length, s.semi_span));
  if (s.n_surface < 4 || s.n_surface % 2 != 0)
    throw InputError(fmt::format("wing grid: n_surface = {} must be even and >= 4", s.n_surface));
  const auto count = [](const char* key, int n, int lo) {
    if (n < lo || n > 100000)
      throw InputError(fmt::format("wing grid: {} = {} must be in [{}, 100000]", key, n, lo));
  };
  count("n_wake", s.n_wake, 1);
  count("n_normal", s.n_normal, 2);
  count("n_span", s.n_span, 1);
  count("n_tip", s.n_tip, 1);
  count("n_outboard", s.n_outboard, 1);
  const double cells =
      static_cast<double>(s.n_surface + 2 * s.n_wake) * s.n_normal * (s.n_span + s.n_tip + s.n_outboard);
  if (cells > 5e7)
    throw InputError(
        fmt::format("wing grid: {:.3g} cells is more than the 5e7 this generator builds", cells));
  if (!(s.first_height < 0.1 * s.chord))
    throw InputError(
        fmt::format("wing grid: first_height = {} must be < 0.1 chord = {}", s.first_height, 0.1 * s.chord));
}

double tip_length(const WingGridSpec& s) {
  return s.tip_length > 0.0 ? s.tip_length : 0.06 * s.chord;
}

// Spanwise node coordinates: root → start of tip (geometric, last cell the tip
// spacing), tip (uniform), tip → span far field (geometric from the tip spacing).
std::vector<double> span_nodes(const WingGridSpec& s) {
  const double lt = tip_length(s);
  const double yr = s.semi_span - lt;
  const double h = lt / s.n_tip;
  std::vector<double> y;
  if (h * s.n_span < yr) {
    const auto d = geometric_distribution(s.n_span, yr, h);  // from the tip inwards
    for (int q = s.n_span; q >= 0; --q) y.push_back(yr - d[static_cast<std::size_t>(q)]);
  } else {
    for (int q = 0; q <= s.n_span; ++q) y.push_back(yr * q / s.n_span);
  }
  y.front() = 0.0;
  for (int q = 1; q <= s.n_tip; ++q) y.push_back(yr + lt * q / s.n_tip);
  y.back() = s.semi_span;
  const auto d = geometric_distribution(s.n_outboard, s.farfield * s.chord, h);
  for (int q = 1; q <= s.n_outboard; ++q) y.push_back(s.semi_span + d[static_cast<std::size_t>(q)]);
  return y;
}

// One section: surface node positions (x, z) of the full-thickness section,
// outward normals and far-field nodes, in i order.
struct Section {
  std::vector<double> x, z;    // surface (z: full thickness; scaled per span station)
  std::vector<double> nx, nz;  // unit outward normals of the full-thickness section
  std::vector<double> ox, oz;  // far-field nodes
  std::vector<double> reach;   // ℓ of the near-wall correction
};

// The far-field nodes placed above the wake (spacing of the wake, fine at the
// trailing edge) and on the circle (uniform in angle) meet with a spacing jump of
// two orders of magnitude at x = c. Smooth their arc-length coordinate σ along the
// C (Jacobi passes, ends fixed) so the outer spacing varies gradually.
void smooth_farfield(Section& sec, double c, double R) {
  const std::size_t n = sec.ox.size();
  const double top = R, arc = std::numbers::pi * R;
  const auto sigma = [&](double x, double z) {
    if (x >= c && z > 0) return top - (x - c);        // upper line, 0 at x = c + R
    if (x >= c && z < 0) return top + arc + (x - c);  // lower line
    const double phi = std::atan2(z, x - c);          // (π/2, 3π/2) on the circle
    return top + R * ((phi < 0 ? phi + 2 * std::numbers::pi : phi) - 0.5 * std::numbers::pi);
  };
  std::vector<double> sg(n), old;
  for (std::size_t i = 0; i < n; ++i) sg[i] = sigma(sec.ox[i], sec.oz[i]);
  for (std::size_t pass = 0; pass < n; ++pass) {
    old = sg;
    for (std::size_t i = 1; i + 1 < n; ++i) sg[i] = 0.5 * old[i] + 0.25 * (old[i - 1] + old[i + 1]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double v = sg[i];
    if (v <= top) {
      sec.ox[i] = c + (top - v);
      sec.oz[i] = R;
    } else if (v >= top + arc) {
      sec.ox[i] = c + (v - top - arc);
      sec.oz[i] = -R;
    } else {
      const double phi = 0.5 * std::numbers::pi + (v - top) / R;
      sec.ox[i] = c + R * std::cos(phi);
      sec.oz[i] = R * std::sin(phi);
    }
  }
}

Section make_section(const WingGridSpec& s, const WingGridIndices& ix) {
  const double c = s.chord;
  const double R = (s.farfield + 1.0) * c;
  const int ns = s.n_surface / 2;
  const std::size_t n = static_cast<std::size_t>(ix.ni) + 1;
  Section sec;
  sec.x.resize(n);
  sec.z.resize(n);
  sec.ox.resize(n);
  sec.oz.resize(n);
  // Upper surface, TE → LE: node m from the LE at θ = π m / ns.
  for (int m = 0; m <= ns; ++m) {
    const double xc = 0.5 * (1.0 - std::cos(kPi * m / ns));
    const double zt = c * naca0012_half_thickness(xc);
    const double phi = 0.5 * kPi * (2.0 - static_cast<double>(m) / ns);  // LE: π, TE: π/2 (upper)
    const auto iu = static_cast<std::size_t>(ix.i_le - m);
    const auto il = static_cast<std::size_t>(ix.i_le + m);
    sec.x[iu] = sec.x[il] = c * xc;
    sec.z[iu] = zt;
    sec.z[il] = -zt;
    sec.ox[iu] = sec.ox[il] = c + R * std::cos(phi);
    sec.oz[iu] = R * std::sin(phi);
    sec.oz[il] = -R * std::sin(phi);
  }
  // Exact closure at the trailing edge and leading edge.
  sec.z[static_cast<std::size_t>(ix.i_te_upper)] = sec.z[static_cast<std::size_t>(ix.i_te_lower)] = 0.0;
  sec.oz[static_cast<std::size_t>(ix.i_le)] = 0.0;
  sec.ox[static_cast<std::size_t>(ix.i_te_upper)] = sec.ox[static_cast<std::size_t>(ix.i_te_lower)] = c;
  // Wake: first cell = trailing-edge spacing, out to x_out = c + R.
  const double h_te = c * 0.5 * (1.0 - std::cos(kPi / ns));
  const auto w = geometric_distribution(s.n_wake, R, std::min(h_te, 0.5 * R / s.n_wake));
  for (int q = 0; q <= s.n_wake; ++q) {
    const auto iu = static_cast<std::size_t>(ix.i_te_upper - q);
    const auto il = static_cast<std::size_t>(ix.i_te_lower + q);
    sec.x[iu] = sec.x[il] = c + w[static_cast<std::size_t>(q)];
    sec.z[iu] = sec.z[il] = 0.0;
    sec.ox[iu] = sec.ox[il] = c + w[static_cast<std::size_t>(q)];
    sec.oz[iu] = R;
    sec.oz[il] = -R;
  }
  // Normals: the tangent dS/di by central differences (one-sided at the ends),
  // rotated to the outside: n = (t_z, −t_x)/|t| (i runs clockwise seen from +y).
  sec.nx.resize(n);
  sec.nz.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? i : i + 1;
    const double tx = sec.x[b] - sec.x[a], tz = sec.z[b] - sec.z[a];
    const double len = std::hypot(tx, tz);
    sec.nx[i] = tz / len;
    sec.nz[i] = -tx / len;
  }
  smooth_farfield(sec, c, R);
  sec.reach.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? i : i + 1;
    const double h = std::hypot(sec.x[b] - sec.x[a], sec.z[b] - sec.z[a]) / static_cast<double>(b - a);
    sec.reach[i] = kNormalReach * h;
  }
  return sec;
}
}  // namespace

const std::vector<std::string>& wing_levels() {
  static const std::vector<std::string> levels = {"tiny", "coarse", "medium", "seed"};
  return levels;
}

WingGridSpec wing_level(std::string_view level) {
  WingGridSpec s;
  s.name = fmt::format("wing_{}", level);
  if (level == "tiny") {  // 32 x 12 x 10 = 3,840 cells: coupled-case tests only (not resolved)
    s.n_surface = 24;
    s.n_wake = 4;
    s.n_normal = 12;
    s.n_span = 5;
    s.n_tip = 2;
    s.n_outboard = 3;
    s.farfield = 15.0;
    s.first_height = 2e-3 * s.chord;
    return s;
  }
  if (level == "coarse") return s;  // 80 x 28 x 22 = 49,280 cells
  if (level == "medium") {          // 112 x 44 x 34 = 167,552 cells
    s.n_surface = 80;
    s.n_wake = 16;
    s.n_normal = 44;
    s.n_span = 18;
    s.n_tip = 6;
    s.n_outboard = 10;
    return s;
  }
  if (level == "seed") {  // 150 x 59 x 44 = 389,400 cells (seed §4.1)
    s.n_surface = 110;
    s.n_wake = 20;
    s.n_normal = 59;
    s.n_span = 26;
    s.n_tip = 6;
    s.n_outboard = 12;
    return s;
  }
  throw InputError(
      fmt::format("wing grid level '{}' does not exist; allowed: {}", level, fmt::join(wing_levels(), ", ")));
}

double naca0012_half_thickness(double x) {
  // Abbott & von Doenhoff (1959) eq. 6.2 with t = 0.12; x⁴ coefficient −0.1036
  // (closed trailing edge, see the header).
  const double t = 0.12;
  return 5.0 * t * (0.2969 * std::sqrt(x) + x * (-0.1260 + x * (-0.3516 + x * (0.2843 + x * (-0.1036)))));
}

double wing_thickness_factor(const WingGridSpec& s, double y) {
  const double lt = tip_length(s);
  const double zeta = (y - (s.semi_span - lt)) / lt;
  if (zeta <= 0.0) return 1.0;
  if (zeta >= 1.0) return 0.0;
  return std::sqrt(1.0 - zeta * zeta);
}

WingGridIndices wing_grid_indices(const WingGridSpec& s) {
  WingGridIndices ix;
  ix.ni = s.n_surface + 2 * s.n_wake;
  ix.nj = s.n_normal;
  ix.nk = s.n_span + s.n_tip + s.n_outboard;
  ix.i_te_upper = s.n_wake;
  ix.i_le = s.n_wake + s.n_surface / 2;
  ix.i_te_lower = s.n_wake + s.n_surface;
  ix.k_tip_start = s.n_span;
  ix.k_tip = s.n_span + s.n_tip;
  return ix;
}

const std::vector<std::string>& wing_surface_patches() {
  static const std::vector<std::string> names = {"wing_upper", "wing_lower"};
  return names;
}

namespace {

// Nodes of the C-grid at the span stations y (thickness factor per station).
std::vector<Vec3> c_grid_nodes(const WingGridSpec& s, const WingGridIndices& ix, const std::vector<double>& y,
                               const std::function<double(int, double)>& thickness) {
  const Section sec = make_section(s, ix);
  const double R = (s.farfield + 1.0) * s.chord;
  const auto eta = geometric_distribution(s.n_normal, 1.0, s.first_height / R);
  const int nk = static_cast<int>(y.size()) - 1;
  std::vector<Vec3> nodes;
  nodes.reserve(static_cast<std::size_t>(ix.ni + 1) * static_cast<std::size_t>(ix.nj + 1) *
                static_cast<std::size_t>(nk + 1));
  for (int k = 0; k <= nk; ++k) {
    const double yk = y[static_cast<std::size_t>(k)];
    const double f = thickness(k, yk);
    for (int j = 0; j <= ix.nj; ++j) {
      const double e = eta[static_cast<std::size_t>(j)];
      for (int i = 0; i <= ix.ni; ++i) {
        const auto q = static_cast<std::size_t>(i);
        const double sx = sec.x[q], sz = f * sec.z[q];
        const double l = sec.reach[q];
        const double t = e * R / l;
        const double w = (1 - e) * l * t * std::exp(-t);
        const double x = sx + e * (sec.ox[q] - sx) + w * (sec.nx[q] - (sec.ox[q] - sx) / R);
        const double z = sz + e * (sec.oz[q] - sz) + w * (sec.nz[q] - (sec.oz[q] - sz) / R);
        nodes.emplace_back(x, yk, j == 0 ? sz : z);
      }
    }
  }
  return nodes;
}

}  // namespace

MultiblockGrid wing_section_grid(const WingGridSpec& spec, double depth) {
  if (!(depth > 0.0) || !std::isfinite(depth))
    throw InputError(fmt::format("wing section grid: depth = {} must be a finite value > 0", depth));
  WingGridSpec s = spec;
  s.semi_span = std::max(s.semi_span, 2.0 * tip_length(s));  // the span keys do not apply here
  check_spec(s);
  WingGridIndices ix = wing_grid_indices(s);
  ix.nk = 1;
  const auto nodes = c_grid_nodes(s, ix, {0.0, depth}, [](int, double) { return 1.0; });
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name + "_section", ix.ni, ix.nj, 1, nodes));
  g.add_boundary(0, Face::j_min, "wall", "wing_upper", PatchRange{{ix.i_te_upper, 0}, {ix.i_le, 1}});
  g.add_boundary(0, Face::j_min, "wall", "wing_lower", PatchRange{{ix.i_le, 0}, {ix.i_te_lower, 1}});
  g.connect(0, Face::j_min, PatchRange{{0, 0}, {ix.i_te_upper, 1}}, 0, Face::j_min,
            PatchRange{{ix.i_te_lower, 0}, {ix.ni, 1}}, "wake");
  g.add_boundary(0, Face::j_max, "farfield", "farfield");
  g.add_boundary(0, Face::i_min, "farfield", "downstream");
  g.add_boundary(0, Face::i_max, "farfield", "downstream");
  g.add_boundary(0, Face::k_min, "symmetry", "root");
  g.add_boundary(0, Face::k_max, "symmetry", "span_end");
  g.finalize();
  return g;
}

MultiblockGrid wing_grid(const WingGridSpec& s) {
  check_spec(s);
  const WingGridIndices ix = wing_grid_indices(s);
  // Exactly flat at and beyond the tip node (the sheet), exactly 1 inboard.
  const auto nodes = c_grid_nodes(s, ix, span_nodes(s), [&](int k, double yk) {
    return k >= ix.k_tip ? 0.0 : wing_thickness_factor(s, yk);
  });
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name, ix.ni, ix.nj, ix.nk, nodes));
  g.add_boundary(0, Face::j_min, "wall", "wing_upper", PatchRange{{ix.i_te_upper, 0}, {ix.i_le, ix.k_tip}});
  g.add_boundary(0, Face::j_min, "wall", "wing_lower", PatchRange{{ix.i_le, 0}, {ix.i_te_lower, ix.k_tip}});
  g.connect(0, Face::j_min, PatchRange{{0, 0}, {ix.i_te_upper, ix.nk}}, 0, Face::j_min,
            PatchRange{{ix.i_te_lower, 0}, {ix.ni, ix.nk}}, "wake");
  g.connect(0, Face::j_min, PatchRange{{ix.i_te_upper, ix.k_tip}, {ix.i_le, ix.nk}}, 0, Face::j_min,
            PatchRange{{ix.i_le, ix.k_tip}, {ix.i_te_lower, ix.nk}}, "tip_sheet");
  g.add_boundary(0, Face::j_max, "farfield", "farfield");
  g.add_boundary(0, Face::i_min, "farfield", "downstream");
  g.add_boundary(0, Face::i_max, "farfield", "downstream");
  g.add_boundary(0, Face::k_min, "symmetry", "root");
  g.add_boundary(0, Face::k_max, "farfield", "span_farfield");
  g.finalize();
  return g;
}

}  // namespace fsi::fluid
