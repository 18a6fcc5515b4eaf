#include "fluid/boundary_conditions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

BcKind bc_kind_from_patch_type(const std::string& type) {
  if (type == "wall") return BcKind::wall;
  if (type == "symmetry") return BcKind::symmetry;
  if (type == "farfield") return BcKind::farfield;
  if (type == "inflow") return BcKind::inflow;
  if (type == "outflow") return BcKind::outflow;
  if (type == "interface" || type == "periodic") return BcKind::connection;
  throw InputError(
      fmt::format("unknown boundary type '{}': allowed are wall, symmetry, farfield, inflow, "
                  "outflow, interface, periodic",
                  type));
}

BoundaryConditions::BoundaryConditions(const MultiblockGrid& grid, const FreeStream& fs,
                                       const PreconditionerOptions& preconditioner)
    : gas_(fs.gas), precon_(preconditioner) {
  for (const auto& p : grid.patches()) {
    PatchCondition c;
    c.kind = bc_kind_from_patch_type(p.type);
    // Euler equations: a wall is a slip wall (no-slip ghosts would add Roe dissipation
    // of the tangential velocity jump, a spurious shear layer).
    if (c.kind == BcKind::wall && !(fs.gas.viscosity > 0.0)) c.kind = BcKind::symmetry;
    c.farfield_state = fs.primitive;
    c.wall_temperature = fs.temperature;
    c.inflow_velocity = fs.velocity;
    c.inflow_temperature = fs.temperature;
    c.inflow_direction = fs.velocity.normalized();
    c.total_temperature = fs.temperature + fs.velocity.squaredNorm() / (2.0 * gas_.cp());
    c.total_pressure =
        fs.pressure * std::pow(c.total_temperature / fs.temperature, gas_.gamma / (gas_.gamma - 1.0));
    c.outflow_pressure = fs.pressure;
    conditions_.push_back(c);
    dirichlet_cache_.emplace_back();
    face_velocity_.emplace_back();
    names_.push_back(p.name);
  }
}

void BoundaryConditions::set_face_velocities(const MultiblockGrid& grid, int p, std::vector<Vec3> v) {
  if (p < 0 || p >= static_cast<int>(conditions_.size()))
    throw InputError(
        fmt::format("set_face_velocities: patch {} does not exist ({} patches)", p, conditions_.size()));
  const auto& patch = grid.patches().at(static_cast<std::size_t>(p));
  const auto need =
      static_cast<std::size_t>(patch.range.size(0)) * static_cast<std::size_t>(patch.range.size(1));
  if (!v.empty() && v.size() != need)
    throw InputError(fmt::format("set_face_velocities: patch {} ('{}') has {} faces, {} velocities given", p,
                                 patch.name, need, v.size()));
  face_velocity_[static_cast<std::size_t>(p)] = std::move(v);
}

void BoundaryConditions::clear_face_velocities() {
  for (auto& v : face_velocity_) v.clear();
}

int BoundaryConditions::set_by_name(const std::string& name, const PatchCondition& c) {
  int count = 0;
  for (std::size_t p = 0; p < conditions_.size(); ++p)
    if (names_[p] == name) {
      conditions_[p] = c;
      dirichlet_cache_[p].clear();
      ++count;
    }
  return count;
}

void BoundaryConditions::set_all_dirichlet(const StateFunction& exact) {
  for (auto& c : conditions_) {
    if (c.kind == BcKind::connection) continue;
    c.kind = BcKind::dirichlet;
    c.exact = exact;
  }
  for (auto& v : dirichlet_cache_) v.clear();
}

namespace {

// Cells of a patch: interior layer l and ghost layer l (l = 0, 1) at tangential (t0, t1).
struct SlabIndex {
  const StructuredBlock& blk;
  Face face;
  int d;
  bool is_max;
  int n;
  std::array<int, 3> ijk(int normal, int t0, int t1) const {
    return MultiblockGrid::face_ijk(face, normal, t0, t1);
  }
  int interior(int l) const {
    const int ll = std::min(l, n - 1);
    return is_max ? n - 1 - ll : ll;
  }
  int ghost(int l) const { return is_max ? n + l : -1 - l; }
  int face_index() const { return is_max ? n : 0; }
  /// Outward unit normal (zero for a collapsed face).
  Vec3 normal(int t0, int t1) const {
    const Vec3 s = blk.face_vector(d, ijk(face_index(), t0, t1)[0], ijk(face_index(), t0, t1)[1],
                                   ijk(face_index(), t0, t1)[2]);
    const double a = s.norm();
    if (!(a > 0.0)) return Vec3::Zero();
    return (is_max ? 1.0 : -1.0) * s / a;
  }
};

SlabIndex slab(const MultiblockGrid& grid, const BoundaryPatch& p) {
  const auto& blk = grid.block(p.block);
  const int d = face_direction(p.face);
  return SlabIndex{blk, p.face, d, face_is_max(p.face), blk.layout().n(d)};
}

Vec5 mirror_velocity(Vec5 q, const Vec3& n) {
  const Vec3 u = q.segment<3>(kU);
  q.segment<3>(kU) = u - 2.0 * u.dot(n) * n;
  return q;
}

}  // namespace

// Moving walls (face_velocity given): u_w = v_f of the face, so the face value of u is
// the grid velocity and no mass crosses the wall (v_f·n̂ = w_f, grid_motion.hpp).
// The wall pressure keeps ∂p/∂n = 0. In the wall frame the normal momentum balance
// gives ∂p/∂n = −ρ a_w·n̂ (a_w the wall acceleration), so the ghost pressure misses
// ρ a_w h with h the distance between the first cell centre and its ghost. For a plunge
// z0 sin ωt, a_w ≤ z0ω²; non-dimensionally Δp/(½ρU²) ≤ 2 (z0/c)(ωc/U)² (h/c). At the
// Heathcote conditions (z0/c = 0.175, k = ωc/(2U) ≤ 1.82, i.e. ωc/U ≤ 3.64) and a wall
// cell h/c ≤ 2e-3, this is ≤ 9e-3 of the dynamic pressure on the first cell, the size
// of the O(h) error of the zero-gradient condition itself and far below the plunge's
// C_p amplitude; and it does not depend on the Mach number (the low-Mach
// preconditioning changes the pseudo-time path, not the steady balance). It is not
// included; test_grid_motion checks the estimate against the plunge kinematics.
Vec5 BoundaryConditions::ghost_state(const PatchCondition& c, const Vec5& qi, const Vec3& n,
                                     const Vec3* face_velocity) const {
  Vec5 g = qi;
  switch (c.kind) {
    case BcKind::wall:
      g.segment<3>(kU) = 2.0 * (face_velocity ? *face_velocity : c.wall_velocity) - qi.segment<3>(kU);
      if (c.isothermal) {
        g[kT] = 2.0 * c.wall_temperature - qi[kT];
        if (!(g[kT] > 0.0)) g[kT] = c.wall_temperature;  // keep the ghost admissible on coarse grids
      }
      return g;
    case BcKind::symmetry:
      if (face_velocity) {  // mirror the velocity relative to the moving plane
        const Vec3 rel = qi.segment<3>(kU) - *face_velocity;
        g.segment<3>(kU) = *face_velocity + rel - 2.0 * rel.dot(n) * n;
        return g;
      }
      return mirror_velocity(qi, n);
    case BcKind::farfield: {
      if (n.squaredNorm() == 0.0) return c.farfield_state;
      // Characteristic far field with the preconditioned eigen-system (Weiss & Smith 1995),
      // eigenvalues relative to the moving face (V = u·n − w_f).
      const double ur = reference_velocity(qi, gas_, precon_);
      const double w = face_velocity ? face_velocity->dot(n) : 0.0;
      const auto es = preconditioned_eigensystem(qi, n, ur, gas_, w);
      const Vec5 dq = c.farfield_state - qi;
      for (int k = 0; k < 5; ++k)
        if (es.eigenvalues[k] < 0.0) g += es.right.col(k) * es.left.row(k).dot(dq);
      return g;
    }
    case BcKind::inflow:
      if (c.inflow_total) {
        const double p = std::min(qi[kP], c.total_pressure);
        const double t =
            c.total_temperature * std::pow(p / c.total_pressure, (gas_.gamma - 1.0) / gas_.gamma);
        const double speed = std::sqrt(std::max(0.0, 2.0 * gas_.cp() * (c.total_temperature - t)));
        g[kP] = p;
        g.segment<3>(kU) = speed * c.inflow_direction.normalized();
        g[kT] = t;
      } else {
        g.segment<3>(kU) = 2.0 * c.inflow_velocity - qi.segment<3>(kU);
        g[kT] = 2.0 * c.inflow_temperature - qi[kT];
        if (!(g[kT] > 0.0)) g[kT] = c.inflow_temperature;
      }
      return g;
    case BcKind::outflow:
      g[kP] = 2.0 * c.outflow_pressure - qi[kP];
      if (!(g[kP] > 0.0)) g[kP] = c.outflow_pressure;
      return g;
    case BcKind::dirichlet:
    case BcKind::connection:
      return g;
  }
  return g;
}

void BoundaryConditions::apply_patch(const MultiblockGrid& grid, int p, FlowField& q) const {
  const auto& patch = grid.patches()[static_cast<std::size_t>(p)];
  const auto& c = conditions_[static_cast<std::size_t>(p)];
  if (c.kind == BcKind::connection) return;
  const SlabIndex s = slab(grid, patch);
  Field& f = q.block(patch.block);
  const auto& lay = s.blk.layout();
  if (c.kind == BcKind::dirichlet) {
    // Extended over the tangential ghost range so that edge ghosts are exact too.
    const auto td = tangential_directions(patch.face);
    const int lo0 = std::max(patch.range.lo[0] - kGhost, -kGhost), hi0 = patch.range.hi[0] + kGhost;
    const int lo1 = std::max(patch.range.lo[1] - kGhost, -kGhost), hi1 = patch.range.hi[1] + kGhost;
    const int n0 = lay.n(td[0]) + kGhost, n1 = lay.n(td[1]) + kGhost;
    // The exact states are evaluated once per patch and cached (the function is fixed).
    auto& cache = dirichlet_cache_[static_cast<std::size_t>(p)];
    const bool fill = cache.empty();
    std::size_t m = 0;
    for (int t1 = lo1; t1 < std::min(hi1, n1); ++t1)
      for (int t0 = lo0; t0 < std::min(hi0, n0); ++t0)
        for (int l = 0; l < kGhost; ++l, ++m) {
          const auto g = s.ijk(s.ghost(l), t0, t1);
          if (fill) cache.push_back(c.exact(s.blk.centre(g[0], g[1], g[2])));
          cell_q(f, lay.index(g)) = cache[m];
        }
    return;
  }
  const auto& fv = face_velocity_[static_cast<std::size_t>(p)];
  const int n0 = patch.range.size(0);
  for (int t1 = patch.range.lo[1]; t1 < patch.range.hi[1]; ++t1)
    for (int t0 = patch.range.lo[0]; t0 < patch.range.hi[0]; ++t0) {
      const Vec3 n = s.normal(t0, t1);
      const Vec3* v =
          fv.empty()
              ? nullptr
              : &fv[static_cast<std::size_t>((t0 - patch.range.lo[0]) + n0 * (t1 - patch.range.lo[1]))];
      for (int l = 0; l < kGhost; ++l) {
        const Vec5 qi = cell_q(f, lay.index(s.ijk(s.interior(l), t0, t1)));
        cell_q(f, lay.index(s.ijk(s.ghost(l), t0, t1))) = ghost_state(c, qi, n, v);
      }
    }
}

void BoundaryConditions::apply(const MultiblockGrid& grid, FlowField& q) const {
  const int np = static_cast<int>(grid.patches().size());
  for (int p = 0; p < np; ++p) apply_patch(grid, p, q);
  grid.exchange(q.blocks(), false, kU);  // velocity rotated across rotated periodic pairs
  fill_edge_ghosts(grid, q);
  // Edge ghosts next to a connection from the donor (its real cells, or its boundary
  // ghosts filled above): the viscous auxiliary cells at block edges then see the
  // values a single block would have (a two-block split gives the single-block residual).
  if (!grid.connections().empty()) grid.exchange(q.blocks(), true);
  for (int p = 0; p < np; ++p)
    if (conditions_[static_cast<std::size_t>(p)].kind == BcKind::dirichlet) apply_patch(grid, p, q);
}

Mat5 BoundaryConditions::ghost_jacobian(int p, const Vec5& qi, const Vec3& n, double face_speed) const {
  const auto& c = conditions_.at(static_cast<std::size_t>(p));
  Mat5 b = Mat5::Zero();
  switch (c.kind) {
    case BcKind::wall:
      b.diagonal() << 1.0, -1.0, -1.0, -1.0, c.isothermal ? -1.0 : 1.0;
      return b;
    case BcKind::symmetry:
      b(kP, kP) = 1.0;
      b(kT, kT) = 1.0;
      b.block<3, 3>(kU, kU) = Mat3::Identity() - 2.0 * n * n.transpose();
      return b;
    case BcKind::farfield: {
      if (n.squaredNorm() == 0.0) return b;
      const double ur = reference_velocity(qi, gas_, precon_);
      const auto es = preconditioned_eigensystem(qi, n, ur, gas_, face_speed);
      b = Mat5::Identity();
      for (int k = 0; k < 5; ++k)
        if (es.eigenvalues[k] < 0.0) b -= es.right.col(k) * es.left.row(k);
      return b;
    }
    case BcKind::inflow:
      b(kP, kP) = 1.0;
      if (!c.inflow_total) {
        b(kU, kU) = b(kV, kV) = b(kW, kW) = -1.0;
        b(kT, kT) = -1.0;
      }
      return b;
    case BcKind::outflow:
      b = Mat5::Identity();
      b(kP, kP) = -1.0;
      return b;
    case BcKind::dirichlet:
    case BcKind::connection:
      return b;
  }
  return b;
}

void fill_edge_ghosts(const MultiblockGrid& grid, FlowField& q) {
  for (int bi = 0; bi < grid.block_count(); ++bi) {
    const auto& blk = grid.block(bi);
    const auto& lay = blk.layout();
    Field& f = q.block(bi);
    const std::array<int, 3> n = lay.counts();
    for (int d1 = 0; d1 < 3; ++d1)
      for (int d2 = d1 + 1; d2 < 3; ++d2) {
        const int d3 = 3 - d1 - d2;
        for (int a : {-2, -1, n[d1], n[d1] + 1})
          for (int b : {-2, -1, n[d2], n[d2] + 1})
            for (int t = 0; t < n[d3]; ++t) {
              const int a0 = a < 0 ? 0 : n[d1] - 1;
              const int b0 = b < 0 ? 0 : n[d2] - 1;
              auto at = [&](int x1, int x2) {
                std::array<int, 3> ijk{};
                ijk[d1] = x1;
                ijk[d2] = x2;
                ijk[d3] = t;
                return lay.index(ijk);
              };
              const Vec5 qa = cell_q(f, at(a, b0)), qb = cell_q(f, at(a0, b)), q0 = cell_q(f, at(a0, b0));
              Vec5 e = qa + qb - q0;
              if (!(e[kP] > 0.0) || !(e[kT] > 0.0)) e = 0.5 * (qa + qb);
              cell_q(f, at(a, b)) = e;
            }
      }
  }
}

}  // namespace fsi::fluid
