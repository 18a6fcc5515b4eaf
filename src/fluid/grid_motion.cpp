#include "fluid/grid_motion.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "fluid/flow_field.hpp"

namespace fsi::fluid {

// ------------------------------------------------------------- motions ----

NodeMap plunge_motion(const Vec3& direction, double amplitude, double frequency, double phase) {
  if (!direction.allFinite() || !(direction.norm() > 0.0) || !std::isfinite(amplitude) ||
      !std::isfinite(frequency) || !std::isfinite(phase))
    throw InputError(
        fmt::format("plunge motion: need a non-zero finite direction and finite amplitude, "
                    "frequency and phase (got amplitude {}, frequency {}, phase {})",
                    amplitude, frequency, phase));
  const Vec3 d = direction.normalized();
  return [d, amplitude, frequency, phase](const Vec3& x, double t) -> Vec3 {
    return x + d * (amplitude * (std::sin(2.0 * std::numbers::pi * frequency * t + phase) - std::sin(phase)));
  };
}

NodeMap pitch_motion(const Vec3& pivot, const Vec3& axis, double amplitude, double frequency, double phase) {
  if (!pivot.allFinite() || !axis.allFinite() || !(axis.norm() > 0.0) || !std::isfinite(amplitude) ||
      !std::isfinite(frequency) || !std::isfinite(phase))
    throw InputError(
        fmt::format("pitch motion: need a finite pivot, a non-zero finite axis and finite "
                    "amplitude, frequency and phase (got amplitude {}, frequency {}, phase {})",
                    amplitude, frequency, phase));
  const Vec3 a = axis.normalized();
  return [pivot, a, amplitude, frequency, phase](const Vec3& x, double t) -> Vec3 {
    const double alpha =
        amplitude * (std::sin(2.0 * std::numbers::pi * frequency * t + phase) - std::sin(phase));
    return pivot + Eigen::AngleAxisd(alpha, a) * (x - pivot);
  };
}

NodeMap translation_motion(const Vec3& velocity) {
  if (!velocity.allFinite()) throw InputError("translation motion: the velocity must be finite");
  return [velocity](const Vec3& x, double t) -> Vec3 { return x + velocity * t; };
}

NodeMap compose_motions(NodeMap inner, NodeMap outer) {
  if (!inner || !outer) throw InputError("compose_motions: both motions must be set");
  return [inner = std::move(inner), outer = std::move(outer)](const Vec3& x, double t) -> Vec3 {
    return outer(inner(x, t), t);
  };
}

// ------------------------------------------------------- swept volumes ----

// Thomas & Lombard (1979): the volume swept by a face is the hexahedron between its old
// and new positions, here with the cell-volume formula of compute_metrics,
// V = ⅓ Σ_f x̄_f·S_f (outward faces; exact for the trilinear hexahedron). The lateral
// face of the loop edge a → b is (a_old, b_old, b_new, a_new); the neighbouring face's
// swept hexahedron has the same quad with the opposite loop, so lateral terms cancel
// in every cell's sum and V^{new} − V^{old} = Σ ±δV_f.
double swept_volume(const std::array<Vec3, 4>& a, const std::array<Vec3, 4>& b) {
  const Vec3 o = a[0];  // reference point: avoids cancellation far from the origin
  const auto term = [&o](const Vec3& q0, const Vec3& q1, const Vec3& q2, const Vec3& q3) {
    const Vec3 xbar = 0.25 * ((q0 - o) + (q1 - o) + (q2 - o) + (q3 - o));
    return xbar.dot(quad_vector(q0, q1, q2, q3));
  };
  double v = term(b[0], b[1], b[2], b[3]) - term(a[0], a[1], a[2], a[3]);
  for (std::size_t e = 0; e < 4; ++e) {
    const std::size_t f = (e + 1) % 4;
    v += term(a[e], a[f], b[f], b[e]);
  }
  return v / 3.0;
}

namespace {

// Linear index of real node (i, j, k) in the real-node order (i fastest).
struct RealNodeIndex {
  int ni, nj;
  std::size_t operator()(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(ni + 1) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(nj + 1) * static_cast<std::size_t>(k));
  }
};

// The four nodes of the direction-d face (i, j, k) in the loop order of
// StructuredBlock::face_nodes (S towards +d).
std::array<Vec3, 4> real_face_nodes(const std::vector<Vec3>& x, const RealNodeIndex& at, int d, int i, int j,
                                    int k) {
  std::array<int, 3> p{i, j, k}, pa = p, pb = p, pab = p;
  pa[static_cast<std::size_t>((d + 1) % 3)] += 1;
  pb[static_cast<std::size_t>((d + 2) % 3)] += 1;
  pab[static_cast<std::size_t>((d + 1) % 3)] += 1;
  pab[static_cast<std::size_t>((d + 2) % 3)] += 1;
  return {x[at(p[0], p[1], p[2])], x[at(pa[0], pa[1], pa[2])], x[at(pab[0], pab[1], pab[2])],
          x[at(pb[0], pb[1], pb[2])]};
}

// BDF coefficients: d/dt y ≈ (a2 y^{n+1} − a1 y^n + a0 y^{n−1})/Δt.
struct Bdf {
  double a2, a1, a0;
};
Bdf bdf(BdfOrder order) {
  return order == BdfOrder::bdf2 ? Bdf{1.5, 2.0, 0.5} : Bdf{1.0, 1.0, 0.0};
}

}  // namespace

// ---------------------------------------------------------- GridMotion ----

GridMotion::GridMotion(MultiblockGrid& grid) : grid_(grid) {
  if (!grid.finalized())
    throw InputError("GridMotion: the grid must be finalized (MultiblockGrid::finalize)");
  for (const auto& blk : grid.blocks()) {
    reference_.push_back(blk.real_nodes());
    vol_n_.push_back(blk.volumes());
    FaceMotion fm;
    for (std::size_t d = 0; d < 3; ++d) {
      fm.swept_new[d].assign(blk.layout().size(), 0.0);
      fm.swept_old[d].assign(blk.layout().size(), 0.0);
      fm.volume_flux[d].assign(blk.layout().size(), 0.0);
      fm.speed[d].assign(blk.layout().size(), 0.0);
    }
    faces_.push_back(std::move(fm));
  }
  nodes_nm1_ = nodes_n_ = nodes_np1_ = reference_;
  vol_nm1_ = vol_n_;
}

void GridMotion::check_nodes(const std::vector<std::vector<Vec3>>& nodes, const char* what) const {
  if (nodes.size() != static_cast<std::size_t>(grid_.block_count()))
    throw InputError(fmt::format("grid motion ({}): node positions for {} blocks given, the grid has {}",
                                 what, nodes.size(), grid_.block_count()));
  for (int b = 0; b < grid_.block_count(); ++b) {
    const auto& blk = grid_.block(b);
    const auto& x = nodes[static_cast<std::size_t>(b)];
    if (x.size() != reference_[static_cast<std::size_t>(b)].size())
      throw InputError(fmt::format("grid motion ({}): block '{}' has {} real nodes, {} positions given", what,
                                   blk.name(), reference_[static_cast<std::size_t>(b)].size(), x.size()));
    for (std::size_t q = 0; q < x.size(); ++q)
      if (!x[q].allFinite())
        throw InputError(fmt::format("grid motion ({}): block '{}' node {} has a non-finite position", what,
                                     blk.name(), q));
  }
}

void GridMotion::apply_nodes(const std::vector<std::vector<Vec3>>& nodes) {
  for (int b = 0; b < grid_.block_count(); ++b)
    grid_.block(b).set_real_nodes(nodes[static_cast<std::size_t>(b)]);
  grid_.update_metrics();
}

void GridMotion::set_trial_nodes(const std::vector<std::vector<Vec3>>& nodes, double dt, BdfOrder order) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError(fmt::format("grid motion: time step dt = {} must be finite and > 0", dt));
  check_nodes(nodes, "trial positions");
  try {
    apply_nodes(nodes);
  } catch (const InputError& e) {  // an inverted real cell (compute_metrics names block and cell)
    apply_nodes(nodes_n_);         // the grid keeps x^n
    throw NumericalError(
        fmt::format("grid motion at physical step {} inverts a cell: {}", steps_ + 1, e.what()));
  }
  nodes_np1_ = nodes;
  compute_face_motion(dt, order);
}

void GridMotion::set_trial_at_rest(double dt, BdfOrder order) {
  set_trial_nodes(nodes_n_, dt, order);
}

void GridMotion::compute_swept(const std::vector<std::vector<Vec3>>& from,
                               const std::vector<std::vector<Vec3>>& to, bool into_new) {
  for (int b = 0; b < grid_.block_count(); ++b) {
    const auto& blk = grid_.block(b);
    const auto& lay = blk.layout();
    const RealNodeIndex at{blk.ni(), blk.nj()};
    const auto& xa = from[static_cast<std::size_t>(b)];
    const auto& xb = to[static_cast<std::size_t>(b)];
    auto& fm = faces_[static_cast<std::size_t>(b)];
    for (int d = 0; d < 3; ++d) {
      auto& out =
          into_new ? fm.swept_new[static_cast<std::size_t>(d)] : fm.swept_old[static_cast<std::size_t>(d)];
      std::array<int, 3> hi = lay.counts();
      hi[static_cast<std::size_t>(d)] += 1;
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
      for (int k = 0; k < hi[2]; ++k)
        for (int j = 0; j < hi[1]; ++j)
          for (int i = 0; i < hi[0]; ++i)
            out[static_cast<std::size_t>(lay.index(i, j, k))] =
                swept_volume(real_face_nodes(xa, at, d, i, j, k), real_face_nodes(xb, at, d, i, j, k));
    }
  }
}

void GridMotion::update_moving() {
  moving_ = nodes_np1_ != nodes_n_ || nodes_n_ != nodes_nm1_;
}

// Thomas & Lombard (1979) GCL in the BDF form of the time derivative: the face volume
// flux is the BDF combination of the swept volumes, so Σ_f ±(w|S|)_f equals the BDF
// derivative of the cell volume exactly.
void GridMotion::compute_face_motion(double dt, BdfOrder order) {
  dt_ = dt;
  order_ = order;
  update_moving();
  compute_swept(nodes_n_, nodes_np1_, true);
  const Bdf c = bdf(order);
  for (int b = 0; b < grid_.block_count(); ++b) {
    auto& blk = grid_.block(b);
    auto& fm = faces_[static_cast<std::size_t>(b)];
    for (std::size_t d = 0; d < 3; ++d) {
      const auto& sv = blk.face_vectors(static_cast<int>(d));
      auto& flux = fm.volume_flux[d];
      auto& speed = fm.speed[d];
      for (std::size_t q = 0; q < flux.size(); ++q) {
        flux[q] = (c.a2 * fm.swept_new[d][q] - c.a0 * fm.swept_old[d][q]) / dt;
        const double area = sv[q].norm();
        speed[q] = area > 0.0 ? flux[q] / area : 0.0;
      }
      blk.swept_volumes(static_cast<int>(d)) = fm.swept_new[d];  // the block's GCL hook
    }
  }
}

void GridMotion::commit() {
  nodes_nm1_ = std::move(nodes_n_);
  nodes_n_ = nodes_np1_;
  vol_nm1_ = std::move(vol_n_);
  vol_n_.clear();
  for (const auto& blk : grid_.blocks()) vol_n_.push_back(blk.volumes());
  for (auto& fm : faces_) fm.swept_old = fm.swept_new;
  ++steps_;
  compute_face_motion(dt_, BdfOrder::bdf2);  // trial at rest: x^{n+1} = x^n (grid already there)
}

void GridMotion::restore(const std::vector<std::vector<Vec3>>& nodes_n,
                         const std::vector<std::vector<Vec3>>& nodes_nm1, int committed_steps) {
  check_nodes(nodes_n, "restart level n");
  check_nodes(nodes_nm1, "restart level n-1");
  if (committed_steps < 0)
    throw InputError(fmt::format("grid motion restart: step {} must be >= 0", committed_steps));
  apply_nodes(nodes_nm1);
  vol_nm1_.clear();
  for (const auto& blk : grid_.blocks()) vol_nm1_.push_back(blk.volumes());
  apply_nodes(nodes_n);
  vol_n_.clear();
  for (const auto& blk : grid_.blocks()) vol_n_.push_back(blk.volumes());
  nodes_nm1_ = nodes_nm1;
  nodes_n_ = nodes_n;
  nodes_np1_ = nodes_n;
  compute_swept(nodes_nm1_, nodes_n_, false);
  steps_ = committed_steps;
  compute_face_motion(dt_, BdfOrder::bdf2);
}

std::vector<std::vector<Vec3>> GridMotion::nodes_from_map(const NodeMap& map, double t) const {
  if (!map) throw InputError("grid motion: no motion given");
  std::vector<std::vector<Vec3>> out = reference_;
  for (auto& blk : out)
    for (auto& x : blk) x = map(x, t);
  return out;
}

std::vector<std::array<std::vector<double>, 3>> GridMotion::face_speeds() const {
  std::vector<std::array<std::vector<double>, 3>> out;
  out.reserve(faces_.size());
  for (const auto& fm : faces_) out.push_back(fm.speed);
  return out;
}

std::vector<Vec3> GridMotion::patch_face_velocities(const BoundaryPatch& patch) const {
  const auto& blk = grid_.block(patch.block);
  const int d = face_direction(patch.face);
  const int normal = face_is_max(patch.face) ? blk.layout().n(d) : 0;
  const RealNodeIndex at{blk.ni(), blk.nj()};
  const Bdf c = bdf(order_);
  const auto& x2 = nodes_np1_[static_cast<std::size_t>(patch.block)];
  const auto& x1 = nodes_n_[static_cast<std::size_t>(patch.block)];
  const auto& x0 = nodes_nm1_[static_cast<std::size_t>(patch.block)];
  const auto& fm = faces_[static_cast<std::size_t>(patch.block)];
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(patch.range.size(0) * patch.range.size(1)));
  for (int t1 = patch.range.lo[1]; t1 < patch.range.hi[1]; ++t1)
    for (int t0 = patch.range.lo[0]; t0 < patch.range.hi[0]; ++t0) {
      const auto f = MultiblockGrid::face_ijk(patch.face, normal, t0, t1);
      const auto q2 = real_face_nodes(x2, at, d, f[0], f[1], f[2]);
      const auto q1 = real_face_nodes(x1, at, d, f[0], f[1], f[2]);
      const auto q0 = real_face_nodes(x0, at, d, f[0], f[1], f[2]);
      Vec3 v = Vec3::Zero();  // mean of the BDF node velocities
      for (std::size_t m = 0; m < 4; ++m) v += (c.a2 * q2[m] - c.a1 * q1[m] + c.a0 * q0[m]) / dt_;
      v *= 0.25;
      const auto slot = static_cast<std::size_t>(blk.layout().index(f));
      const Vec3& s = blk.face_vectors(d)[slot];
      const double area = s.norm();
      if (area > 0.0) {  // normal component from the GCL: v·n̂ = w_f exactly
        const Vec3 n = s / area;
        v += (fm.speed[static_cast<std::size_t>(d)][slot] - v.dot(n)) * n;
      }
      out.push_back(v);
    }
  return out;
}

}  // namespace fsi::fluid
