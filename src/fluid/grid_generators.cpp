#include "fluid/grid_generators.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.hpp"

namespace fsi::fluid {

namespace {
constexpr double kPi = std::numbers::pi;

void check_counts(const std::string& what, std::initializer_list<std::pair<const char*, int>> counts) {
  for (const auto& [key, n] : counts)
    if (n < 1) throw InputError(fmt::format("{} grid: {} = {} must be >= 1", what, key, n));
}
void check_positive(const std::string& what, std::initializer_list<std::pair<const char*, double>> values) {
  for (const auto& [key, v] : values)
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(fmt::format("{} grid: {} = {} must be a finite value > 0", what, key, v));
}

// k faces: a symmetry/other patch pair or a periodic pair with translation (0, 0, depth).
void add_side_faces(MultiblockGrid& g, const std::string& type, double depth) {
  if (type == "periodic") {
    g.connect_periodic(0, Face::k_min, {}, 0, Face::k_max, {}, Vec3(0.0, 0.0, depth), "span");
  } else {
    g.add_boundary(0, Face::k_min, type, "side_min");
    g.add_boundary(0, Face::k_max, type, "side_max");
  }
}
}  // namespace

double tanh_cluster(double eta, double beta) {
  if (beta <= 1e-6) return eta;
  return 1.0 - std::tanh(beta * (1.0 - eta)) / std::tanh(beta);
}

std::vector<double> geometric_distribution(int n, double length, double first) {
  if (n < 1) throw InputError(fmt::format("geometric distribution: {} cells, must be >= 1", n));
  if (!(first > 0.0) || !(first < length) || !std::isfinite(length))
    throw InputError(
        fmt::format("geometric distribution: first cell {} must lie in (0, length = {})", first, length));
  // Σ_{q<n} r^q = length/first; monotone in r, bisection on r ∈ (0, 1e3].
  const double target = length / first;
  const auto sum = [n](double r) {
    double s = 0.0, p = 1.0;
    for (int q = 0; q < n; ++q, p *= r) s += p;
    return s;
  };
  double lo = 1e-9, hi = 1.0;
  while (sum(hi) < target) {
    hi *= 2.0;
    if (hi > 1e6)
      throw InputError(fmt::format("geometric distribution: first cell {} too small for {} cells", first, n));
  }
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < target ? lo : hi) = mid;
  }
  const double r = 0.5 * (lo + hi);
  std::vector<double> y(static_cast<std::size_t>(n) + 1, 0.0);
  double h = first;
  for (std::size_t q = 1; q <= static_cast<std::size_t>(n); ++q, h *= r) y[q] = y[q - 1] + h;
  // Scale away the bisection residue so the last node is exactly `length`.
  const double scale = length / y.back();
  for (auto& v : y) v *= scale;
  y.back() = length;
  return y;
}

// ------------------------------------------------------------------- box ----

std::vector<Vec3> box_nodes(const BoxSpec& s) {
  check_counts("box", {{"ni", s.ni}, {"nj", s.nj}, {"nk", s.nk}});
  check_positive("box", {{"lx", s.lx}, {"ly", s.ly}, {"lz", s.lz}});
  if (!(s.distortion >= 0.0) || !(s.jitter >= 0.0) || s.jitter >= 0.5)
    throw InputError(fmt::format("box grid: distortion = {} must be >= 0 and jitter = {} in [0, 0.5)",
                                 s.distortion, s.jitter));
  std::mt19937 gen(s.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double hx = s.lx / s.ni, hy = s.ly / s.nj, hz = s.lz / s.nk;
  std::vector<Vec3> nodes;
  nodes.reserve(static_cast<std::size_t>(s.ni + 1) * static_cast<std::size_t>(s.nj + 1) *
                static_cast<std::size_t>(s.nk + 1));
  for (int k = 0; k <= s.nk; ++k)
    for (int j = 0; j <= s.nj; ++j)
      for (int i = 0; i <= s.ni; ++i) {
        const double xi = static_cast<double>(i) / s.ni;
        const double eta = static_cast<double>(j) / s.nj;
        const double zeta = static_cast<double>(k) / s.nk;
        const double a = s.distortion;
        Vec3 x(s.lx * (xi + a * std::sin(kPi * xi) * std::cos(2 * kPi * eta) * std::cos(2 * kPi * zeta)),
               s.ly * (eta + a * std::sin(kPi * eta) * std::cos(2 * kPi * zeta) * std::cos(2 * kPi * xi)),
               s.lz * (zeta + a * std::sin(kPi * zeta) * std::cos(2 * kPi * xi) * std::cos(2 * kPi * eta)));
        // Exact boundary planes: sin(π) is not exactly zero in floating point.
        if (i == 0) x.x() = 0.0;
        if (i == s.ni) x.x() = s.lx;
        if (j == 0) x.y() = 0.0;
        if (j == s.nj) x.y() = s.ly;
        if (k == 0) x.z() = 0.0;
        if (k == s.nk) x.z() = s.lz;
        if (s.jitter > 0.0) {
          // Draw for every node so that the pattern does not depend on which nodes are
          // interior; only nodes off every boundary move (keeps faces flat and periodic).
          const Vec3 r(u(gen), u(gen), u(gen));
          if (i > 0 && i < s.ni && j > 0 && j < s.nj && k > 0 && k < s.nk)
            x += s.jitter * Vec3(hx * r.x(), hy * r.y(), hz * r.z());
        }
        nodes.push_back(s.origin + x);
      }
  return nodes;
}

MultiblockGrid cartesian_box(const BoxSpec& s) {
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name, s.ni, s.nj, s.nk, box_nodes(s)));
  const std::array<double, 3> len{s.lx, s.ly, s.lz};
  for (int d = 0; d < 3; ++d) {
    const Face lo = make_face(d, false), hi = make_face(d, true);
    if (s.periodic[static_cast<std::size_t>(d)]) {
      Vec3 t = Vec3::Zero();
      t[d] = len[static_cast<std::size_t>(d)];
      g.connect_periodic(0, lo, {}, 0, hi, {}, t, fmt::format("periodic_{}", "ijk"[d]));
    } else {
      g.add_boundary(0, lo, s.patch_types[static_cast<std::size_t>(lo)], std::string(face_name(lo)));
      g.add_boundary(0, hi, s.patch_types[static_cast<std::size_t>(hi)], std::string(face_name(hi)));
    }
  }
  g.finalize();
  return g;
}

// ------------------------------------------------------------ flat plate ----

MultiblockGrid flat_plate(const FlatPlateSpec& s) {
  check_counts("flat plate",
               {{"ni_upstream", s.ni_upstream}, {"ni_plate", s.ni_plate}, {"nj", s.nj}, {"nk", s.nk}});
  check_positive(
      "flat plate",
      {{"plate_length", s.plate_length}, {"upstream", s.upstream}, {"height", s.height}, {"depth", s.depth}});
  const int ni = s.ni_upstream + s.ni_plate;
  std::vector<double> x(static_cast<std::size_t>(ni) + 1);
  for (int i = 0; i <= s.ni_upstream; ++i)  // clustered towards x = 0 from upstream
    x[static_cast<std::size_t>(i)] =
        -s.upstream * tanh_cluster(1.0 - static_cast<double>(i) / s.ni_upstream, s.streamwise_stretching);
  for (int i = 0; i <= s.ni_plate; ++i)
    x[static_cast<std::size_t>(s.ni_upstream + i)] =
        s.plate_length * tanh_cluster(static_cast<double>(i) / s.ni_plate, s.streamwise_stretching);
  x[static_cast<std::size_t>(s.ni_upstream)] = 0.0;
  std::vector<double> y;
  if (s.first_height > 0.0) {
    y = geometric_distribution(s.nj, s.height, s.first_height);
  } else {
    for (int j = 0; j <= s.nj; ++j)
      y.push_back(s.height * tanh_cluster(static_cast<double>(j) / s.nj, s.wall_stretching));
  }
  std::vector<Vec3> nodes;
  for (int k = 0; k <= s.nk; ++k)
    for (int j = 0; j <= s.nj; ++j)
      for (int i = 0; i <= ni; ++i)
        nodes.emplace_back(x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(j)],
                           s.depth * k / s.nk);
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name, ni, s.nj, s.nk, nodes));
  g.add_boundary(0, Face::i_min, s.inflow_type, "inflow");
  g.add_boundary(0, Face::i_max, s.outflow_type, "outflow");
  g.add_boundary(0, Face::j_min, "symmetry", "upstream", PatchRange{{0, 0}, {s.ni_upstream, s.nk}});
  g.add_boundary(0, Face::j_min, "wall", "plate", PatchRange{{s.ni_upstream, 0}, {ni, s.nk}});
  g.add_boundary(0, Face::j_max, s.top_type, "top");
  add_side_faces(g, s.side_type, s.depth);
  g.finalize();
  return g;
}

// ------------------------------------------------------------------ bump ----

double bump_wall_height(const BumpChannelSpec& s, double x) {
  if (x <= s.bump_start || x >= s.bump_start + s.bump_length) return 0.0;
  const double v = std::sin(kPi * (x - s.bump_start) / s.bump_length);
  return s.bump_height * v * v;
}

MultiblockGrid bump_channel(const BumpChannelSpec& s) {
  check_counts("bump channel", {{"ni", s.ni}, {"nj", s.nj}, {"nk", s.nk}});
  check_positive(
      "bump channel",
      {{"length", s.length}, {"height", s.height}, {"bump_length", s.bump_length}, {"depth", s.depth}});
  if (!(s.bump_height >= 0.0) || !(s.bump_height < s.height))
    throw InputError(fmt::format("bump channel grid: bump_height = {} must lie in [0, height = {})",
                                 s.bump_height, s.height));
  std::vector<Vec3> nodes;
  for (int k = 0; k <= s.nk; ++k)
    for (int j = 0; j <= s.nj; ++j)
      for (int i = 0; i <= s.ni; ++i) {
        const double x = s.length * i / s.ni;
        const double yw = bump_wall_height(s, x);
        const double eta = tanh_cluster(static_cast<double>(j) / s.nj, s.wall_stretching);
        nodes.emplace_back(x, j == s.nj ? s.height : yw + (s.height - yw) * eta, s.depth * k / s.nk);
      }
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name, s.ni, s.nj, s.nk, nodes));
  g.add_boundary(0, Face::i_min, s.inflow_type, "inflow");
  g.add_boundary(0, Face::i_max, s.outflow_type, "outflow");
  g.add_boundary(0, Face::j_min, s.lower_type, "lower_wall");
  g.add_boundary(0, Face::j_max, s.upper_type, "upper_wall");
  add_side_faces(g, s.side_type, s.depth);
  g.finalize();
  return g;
}

// -------------------------------------------------------- cylinder O-grid ----

MultiblockGrid cylinder_o_grid(const CylinderOGridSpec& s) {
  check_counts("cylinder O-grid", {{"nj", s.nj}});
  if (s.ni < 4) throw InputError(fmt::format("cylinder O-grid: ni = {} must be >= 4", s.ni));
  check_positive("cylinder O-grid",
                 {{"radius", s.radius}, {"farfield_radius", s.farfield_radius}, {"depth", s.depth}});
  if (!(s.farfield_radius >= 60.0 * s.radius))
    throw InputError(fmt::format("cylinder O-grid: farfield_radius = {} must be >= 30 diameters = {}",
                                 s.farfield_radius, 60.0 * s.radius));
  const std::vector<double> dr = geometric_distribution(s.nj, s.farfield_radius - s.radius, s.first_height);
  std::vector<Vec3> nodes;
  nodes.reserve(static_cast<std::size_t>(s.ni + 1) * static_cast<std::size_t>(s.nj + 1) * 2);
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= s.nj; ++j) {
      const double r = s.radius + dr[static_cast<std::size_t>(j)];
      for (int i = 0; i <= s.ni; ++i) {
        // The last node line repeats the first exactly (cos 2π, sin 2π are not exact).
        const double theta = 2.0 * kPi * static_cast<double>(i == s.ni ? 0 : i) / s.ni;
        nodes.emplace_back(r * std::cos(theta), -r * std::sin(theta), s.depth * k);
      }
    }
  MultiblockGrid g;
  g.add_block(StructuredBlock(s.name, s.ni, s.nj, 1, nodes));
  g.add_boundary(0, Face::j_min, "wall", "cylinder");
  g.add_boundary(0, Face::j_max, "farfield", "farfield");
  add_side_faces(g, "symmetry", s.depth);
  g.connect(0, Face::i_min, {}, 0, Face::i_max, {}, "cut");
  g.finalize();
  return g;
}

}  // namespace fsi::fluid
