#pragma once
// Helpers shared by the dual-time tests: grids split into blocks along i, the
// convected isentropic vortex (exact Euler solution at every time), field norms.

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "fluid/flow_conditions.hpp"
#include "fluid/flow_field.hpp"
#include "fluid/grid_generators.hpp"

namespace fsi::fluid::test {

/// The box of `spec` (its nodes from box_nodes) as `blocks` blocks split along i
/// (equal cell counts), connected by interfaces; the other faces get the spec's
/// patch types (periodic pairs in j and k allowed; a periodic pair in i connects the
/// first block's i_min to the last block's i_max).
inline std::unique_ptr<MultiblockGrid> split_box(const BoxSpec& spec, int blocks) {
  const auto x = box_nodes(spec);
  const int ni = spec.ni / blocks;
  auto g = std::make_unique<MultiblockGrid>();
  const auto at = [&](int i, int j, int k) {
    return x[static_cast<std::size_t>(i + (spec.ni + 1) * (j + (spec.nj + 1) * k))];
  };
  for (int b = 0; b < blocks; ++b) {
    std::vector<Vec3> nodes;
    for (int k = 0; k <= spec.nk; ++k)
      for (int j = 0; j <= spec.nj; ++j)
        for (int i = 0; i <= ni; ++i) nodes.push_back(at(b * ni + i, j, k));
    g->add_block(StructuredBlock(spec.name + std::to_string(b), ni, spec.nj, spec.nk, nodes));
  }
  for (int b = 0; b + 1 < blocks; ++b) g->connect(b, Face::i_max, {}, b + 1, Face::i_min, {}, "cut");
  const Vec3 len(spec.lx, spec.ly, spec.lz);
  for (int d = 0; d < 3; ++d) {
    if (!spec.periodic[static_cast<std::size_t>(d)]) continue;
    const Vec3 t = len[d] * Vec3::Unit(d);
    if (d == 0)
      g->connect_periodic(0, Face::i_min, {}, blocks - 1, Face::i_max, {}, t, "periodic_i");
    else
      for (int b = 0; b < blocks; ++b)
        g->connect_periodic(b, make_face(d, false), {}, b, make_face(d, true), {}, t, "periodic");
  }
  for (int b = 0; b < blocks; ++b)
    for (Face f : kAllFaces) {
      const int d = face_direction(f);
      if (spec.periodic[static_cast<std::size_t>(d)]) continue;
      if (d == 0 && ((f == Face::i_max && b + 1 < blocks) || (f == Face::i_min && b > 0))) continue;
      g->add_boundary(b, f, spec.patch_types[static_cast<std::size_t>(f)]);
    }
  g->finalize();
  return g;
}

/// Isentropic vortex convected by the free stream (Yee, Sandham & Djomehri 1999,
/// J. Comput. Phys. 150:199-238; the SU2 verification case): centre x_c + u∞ t,
/// Gaussian radius R, strength ε, f = 1 − r²/R²,
///   δu = −|u∞| ε (y − y_c) e^{f/2} / (2πR),  δv = +|u∞| ε (x − x_c) e^{f/2} / (2πR),
///   T/T∞ = 1 − ε²(γ − 1) M² e^f / (8π²),  p/p∞ = (T/T∞)^{γ/(γ−1)} (isentropic).
/// The velocity is in the (x, y) plane; exact for the Euler equations at every time.
struct IsentropicVortex {
  FreeStream fs;
  double mach = 0.5;
  Vec3 centre = Vec3::Zero();
  double radius = 0.25;
  double strength = 1.0;
  /// Periodic box of lengths (lx, ly) centred at the origin: the image nearest to x is used.
  double lx = 0.0, ly = 0.0;
  /// U∞ of the strength (1 = |u∞| in the scaling of flow_conditions.hpp); kept fixed when
  /// the same vortex is seen from a moving frame.
  double speed = 1.0;

  Vec5 operator()(const Vec3& x, double t) const {
    const double gm1 = fs.gas.gamma - 1.0;
    const double u = speed;
    Vec3 c = centre + fs.velocity * t;
    double dx = x.x() - c.x(), dy = x.y() - c.y();
    if (lx > 0.0) dx -= lx * std::round(dx / lx);
    if (ly > 0.0) dy -= ly * std::round(dy / ly);
    const double f = 1.0 - (dx * dx + dy * dy) / (radius * radius);
    const double e = std::exp(0.5 * f);
    const double a = u * strength * e / (2.0 * std::numbers::pi * radius);
    const double tr =
        1.0 - strength * strength * gm1 * mach * mach * e * e / (8.0 * std::numbers::pi * std::numbers::pi);
    Vec5 q;
    q << fs.pressure * std::pow(tr, fs.gas.gamma / gm1), fs.velocity.x() - a * dy, fs.velocity.y() + a * dx,
        fs.velocity.z(), fs.temperature * tr;
    return q;
  }
};

/// max over real cells of |a − b| per variable, divided by `scale` per variable.
inline double max_difference(const MultiblockGrid& g, const FlowField& a, const FlowField& b,
                             const Vec5& scale) {
  double worst = 0.0;
  for (int bl = 0; bl < g.block_count(); ++bl) {
    const auto& blk = g.block(bl);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const auto c = blk.layout().index(i, j, k);
          worst = std::max(
              worst,
              (cell_q(a.block(bl), c) - cell_q(b.block(bl), c)).cwiseAbs().cwiseQuotient(scale).maxCoeff());
        }
  }
  return worst;
}

/// Scale of the primitive variables of a free stream (p∞, |u∞|, |u∞|, |u∞|, T∞).
inline Vec5 free_stream_scale(const FreeStream& fs) {
  const double u = fs.velocity.norm();
  Vec5 s;
  s << fs.pressure, u, u, u, fs.temperature;
  return s;
}

}  // namespace fsi::fluid::test
