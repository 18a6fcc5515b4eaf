#include "fluid/multiblock_grid.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::fluid {

namespace {
const char* dir_letter(int d) {
  return d == 0 ? "i" : (d == 1 ? "j" : "k");
}

// Index of node/cell along the face normal: the boundary node index and the
// outward sign.
int boundary_node(const StructuredBlock& b, Face f) {
  return face_is_max(f) ? b.layout().n(face_direction(f)) : 0;
}
int outward(Face f) {
  return face_is_max(f) ? 1 : -1;
}
}  // namespace

const std::vector<std::string>& MultiblockGrid::patch_types() {
  static const std::vector<std::string> types = {"wall",    "farfield", "symmetry", "inflow",
                                                 "outflow", "periodic", "interface"};
  return types;
}

std::array<int, 3> MultiblockGrid::face_ijk(Face face, int normal, int t0, int t1) {
  const auto t = tangential_directions(face);
  std::array<int, 3> p{};
  p[static_cast<std::size_t>(face_direction(face))] = normal;
  p[static_cast<std::size_t>(t[0])] = t0;
  p[static_cast<std::size_t>(t[1])] = t1;
  return p;
}

int MultiblockGrid::add_block(StructuredBlock block) {
  blocks_.push_back(std::move(block));
  finalized_ = false;
  return static_cast<int>(blocks_.size()) - 1;
}

std::string MultiblockGrid::describe(int patch) const {
  const auto& p = patches_[static_cast<std::size_t>(patch)];
  const auto t = tangential_directions(p.face);
  return fmt::format("block '{}' (#{}) face {} cells {} [{}, {}) {} [{}, {})", block(p.block).name(), p.block,
                     face_name(p.face), dir_letter(t[0]), p.range.lo[0], p.range.hi[0], dir_letter(t[1]),
                     p.range.lo[1], p.range.hi[1]);
}

int MultiblockGrid::add_patch(int block_index, Face face, std::optional<PatchRange> range,
                              const std::string& type, const std::string& name) {
  if (block_index < 0 || block_index >= block_count())
    throw InputError(fmt::format("patch '{}' ({}): block index {} does not exist (grid has {} blocks)", name,
                                 type, block_index, block_count()));
  const auto& b = block(block_index);
  const auto t = tangential_directions(face);
  const int n0 = b.layout().n(t[0]);
  const int n1 = b.layout().n(t[1]);
  PatchRange r = range.value_or(PatchRange{{0, 0}, {n0, n1}});
  if (r.lo[0] < 0 || r.lo[1] < 0 || r.hi[0] > n0 || r.hi[1] > n1 || r.lo[0] >= r.hi[0] || r.lo[1] >= r.hi[1])
    throw InputError(
        fmt::format("patch '{}' ({}) on block '{}' face {}: cell range {} [{}, {}) {} [{}, {}) is empty or "
                    "outside the face "
                    "({} [0, {}) {} [0, {}))",
                    name, type, b.name(), face_name(face), dir_letter(t[0]), r.lo[0], r.hi[0],
                    dir_letter(t[1]), r.lo[1], r.hi[1], dir_letter(t[0]), n0, dir_letter(t[1]), n1));
  for (std::size_t q = 0; q < patches_.size(); ++q) {
    const auto& o = patches_[q];
    if (o.block != block_index || o.face != face) continue;
    const bool overlap = r.lo[0] < o.range.hi[0] && o.range.lo[0] < r.hi[0] && r.lo[1] < o.range.hi[1] &&
                         o.range.lo[1] < r.hi[1];
    if (overlap)
      throw InputError(
          fmt::format("patch '{}' ({}) on block '{}' face {} cells {} [{}, {}) {} [{}, {}) overlaps "
                      "patch '{}' ({}) = {}",
                      name, type, b.name(), face_name(face), dir_letter(t[0]), r.lo[0], r.hi[0],
                      dir_letter(t[1]), r.lo[1], r.hi[1], o.name, o.type, describe(static_cast<int>(q))));
  }
  patches_.push_back(BoundaryPatch{block_index, face, r, type, name, -1});
  finalized_ = false;
  return static_cast<int>(patches_.size()) - 1;
}

int MultiblockGrid::add_boundary(int block_index, Face face, const std::string& type, const std::string& name,
                                 std::optional<PatchRange> range) {
  const auto& types = patch_types();
  if (std::find(types.begin(), types.end(), type) == types.end())
    throw InputError(fmt::format("patch '{}' on block #{} face {}: type '{}' is unknown; allowed: {}", name,
                                 block_index, face_name(face), type, fmt::join(types, ", ")));
  if (type == "interface" || type == "periodic")
    throw InputError(
        fmt::format("patch '{}' on block #{} face {}: type '{}' needs a partner patch; make it with "
                    "connect() or connect_periodic()",
                    name, block_index, face_name(face), type));
  return add_patch(block_index, face, range, type, name);
}

PeriodicTransform PeriodicTransform::rotation_about(const Vec3& axis, double angle_rad, const Vec3& origin) {
  if (!(axis.norm() > 0) || !std::isfinite(angle_rad))
    throw InputError(
        fmt::format("periodic rotation: axis ({}, {}, {}) must be non-zero and the angle {} finite", axis.x(),
                    axis.y(), axis.z(), angle_rad));
  PeriodicTransform t;
  t.rotation = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
  t.origin = origin;
  return t;
}

PeriodicTransform PeriodicTransform::shift(const Vec3& translation) {
  PeriodicTransform t;
  t.translation = translation;
  return t;
}

int MultiblockGrid::connect(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b,
                            Face face_b, std::optional<PatchRange> range_b, const std::string& name,
                            double rel_tol) {
  return make_connection(block_a, face_a, range_a, block_b, face_b, range_b, false, PeriodicTransform{}, name,
                         rel_tol);
}

int MultiblockGrid::connect_periodic(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b,
                                     Face face_b, std::optional<PatchRange> range_b, const Vec3& translation,
                                     const std::string& name, double rel_tol) {
  return make_connection(block_a, face_a, range_a, block_b, face_b, range_b, true,
                         PeriodicTransform::shift(translation), name, rel_tol);
}

int MultiblockGrid::connect_periodic(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b,
                                     Face face_b, std::optional<PatchRange> range_b,
                                     const PeriodicTransform& transform, const std::string& name,
                                     double rel_tol) {
  return make_connection(block_a, face_a, range_a, block_b, face_b, range_b, true, transform, name, rel_tol);
}

int MultiblockGrid::make_connection(int block_a, Face face_a, std::optional<PatchRange> range_a, int block_b,
                                    Face face_b, std::optional<PatchRange> range_b, bool periodic,
                                    const PeriodicTransform& transform, const std::string& name,
                                    double rel_tol) {
  const Vec3& translation = transform.translation;
  const std::string type = periodic ? "periodic" : "interface";
  const std::size_t saved = patches_.size();
  const int pa = add_patch(block_a, face_a, range_a, type, name);
  int pb = -1;
  try {
    pb = add_patch(block_b, face_b, range_b, type, name);
  } catch (...) {
    patches_.resize(saved);
    throw;
  }
  const auto fail = [&](const std::string& why) {
    const std::string msg =
        fmt::format("{} '{}' between {} and {}: {}", type, name, describe(pa), describe(pb), why);
    patches_.resize(saved);
    throw InputError(msg);
  };
  const auto& A = patches_[static_cast<std::size_t>(pa)];
  const auto& B = patches_[static_cast<std::size_t>(pb)];
  const StructuredBlock& ba = block(A.block);
  const StructuredBlock& bb = block(B.block);
  const std::array<int, 2> na{A.range.size(0), A.range.size(1)};
  const std::array<int, 2> nb{B.range.size(0), B.range.size(1)};

  std::vector<std::array<int, 2>> perms;
  if (na[0] == nb[0] && na[1] == nb[1]) perms.push_back({0, 1});
  if (na[0] == nb[1] && na[1] == nb[0]) perms.push_back({1, 0});
  if (perms.empty())
    fail(fmt::format("sizes differ ({} x {} cells against {} x {})", na[0], na[1], nb[0], nb[1]));

  // Length scale of the patch: mean node spacing on face a (normal spacing if the face
  // is collapsed to a point).
  const int ba_n = boundary_node(ba, A.face);
  double hsum = 0.0;
  long hcount = 0;
  for (int s1 = 0; s1 <= na[1]; ++s1)
    for (int s0 = 0; s0 <= na[0]; ++s0) {
      const auto p = face_ijk(A.face, ba_n, A.range.lo[0] + s0, A.range.lo[1] + s1);
      const Vec3& x = ba.node(p[0], p[1], p[2]);
      if (s0 < na[0]) {
        const auto q = face_ijk(A.face, ba_n, A.range.lo[0] + s0 + 1, A.range.lo[1] + s1);
        hsum += (ba.node(q[0], q[1], q[2]) - x).norm();
        ++hcount;
      }
      if (s1 < na[1]) {
        const auto q = face_ijk(A.face, ba_n, A.range.lo[0] + s0, A.range.lo[1] + s1 + 1);
        hsum += (ba.node(q[0], q[1], q[2]) - x).norm();
        ++hcount;
      }
      const auto q = face_ijk(A.face, ba_n - outward(A.face), A.range.lo[0] + s0, A.range.lo[1] + s1);
      hsum += 1e-3 * (ba.node(q[0], q[1], q[2]) - x).norm();  // only matters if the face is a point
    }
  const double h = hsum / static_cast<double>(std::max(hcount, 1L));
  const double tol = rel_tol * h;

  const int bb_n = boundary_node(bb, B.face);
  Connection best;
  double best_err = std::numeric_limits<double>::infinity();
  for (const auto& perm : perms)
    for (int sg = 0; sg < 4; ++sg) {
      Connection c;
      c.patch_a = pa;
      c.patch_b = pb;
      c.perm = perm;
      c.sign = {(sg & 1) ? -1 : 1, (sg & 2) ? -1 : 1};
      c.periodic = periodic;
      c.translation = translation;
      c.transform = transform;
      double err = 0.0;
      for (int s1 = 0; s1 <= na[1] && err <= best_err; ++s1)
        for (int s0 = 0; s0 <= na[0]; ++s0) {
          const std::array<int, 2> s{s0, s1};
          std::array<int, 2> r{};
          for (std::size_t t = 0; t < 2; ++t)
            r[static_cast<std::size_t>(perm[t])] = c.sign[t] > 0 ? s[t] : na[t] - s[t];
          const auto p = face_ijk(A.face, ba_n, A.range.lo[0] + s0, A.range.lo[1] + s1);
          const auto q = face_ijk(B.face, bb_n, B.range.lo[0] + r[0], B.range.lo[1] + r[1]);
          err = std::max(err, (transform.to_b(ba.node(p[0], p[1], p[2])) - bb.node(q[0], q[1], q[2])).norm());
        }
      if (err < best_err) {
        best_err = err;
        best = c;
      }
    }
  if (!(best_err <= tol))
    fail(fmt::format(
        "nodes do not match in any index orientation (smallest max. distance {:.6g}, allowed {:.3g} = "
        "{:.1g} x mean spacing {:.6g}{})",
        best_err, tol, rel_tol, h,
        periodic ? fmt::format(", translation ({}, {}, {}){}", translation.x(), translation.y(),
                               translation.z(), transform.rotates() ? ", with a rotation" : "")
                 : std::string()));
  best.max_mismatch = best_err;
  connections_.push_back(best);
  const int ci = static_cast<int>(connections_.size()) - 1;
  patches_[static_cast<std::size_t>(pa)].connection = ci;
  patches_[static_cast<std::size_t>(pb)].connection = ci;
  log::debug("{} '{}': {} <-> {}, perm ({}, {}), sign ({}, {}), mismatch {:.3g}", type, name, describe(pa),
             describe(pb), best.perm[0], best.perm[1], best.sign[0], best.sign[1], best_err);
  return ci;
}

void MultiblockGrid::copy_connection_nodes(const Connection& c, bool a_receives, int m) {
  const auto& A = patches_[static_cast<std::size_t>(c.patch_a)];
  const auto& B = patches_[static_cast<std::size_t>(c.patch_b)];
  const std::array<int, 2> na{A.range.size(0), A.range.size(1)};
  const auto& R = a_receives ? A : B;
  const auto& D = a_receives ? B : A;
  StructuredBlock& br = block(R.block);
  const StructuredBlock& bd = block(D.block);
  const int rb = boundary_node(br, R.face), rs = outward(R.face);
  const int db = boundary_node(bd, D.face), ds = outward(D.face);
  for (int s1 = 0; s1 <= na[1]; ++s1)
    for (int s0 = 0; s0 <= na[0]; ++s0) {
      // s: node offsets on patch a; r: the matching offsets on patch b.
      const std::array<int, 2> s{s0, s1};
      std::array<int, 2> r{};
      for (std::size_t t = 0; t < 2; ++t)
        r[static_cast<std::size_t>(c.perm[t])] = c.sign[t] > 0 ? s[t] : na[t] - s[t];
      const auto& sr = a_receives ? s : r;
      const auto& sd = a_receives ? r : s;
      const auto p = face_ijk(R.face, rb + rs * m, R.range.lo[0] + sr[0], R.range.lo[1] + sr[1]);
      const auto q = face_ijk(D.face, db - ds * m, D.range.lo[0] + sd[0], D.range.lo[1] + sd[1]);
      const Vec3& x = bd.node(q[0], q[1], q[2]);
      br.node(p[0], p[1], p[2]) = a_receives ? c.transform.to_a(x) : c.transform.to_b(x);
    }
}

void MultiblockGrid::fill_ghost_nodes() {
  for (auto& b : blocks_) b.fill_face_ghost_nodes();
  // Layer by layer so that a donor thinner than kGhost cells reads ghost nodes
  // filled in the previous layer (e.g. a periodic direction with one cell).
  for (int m = 1; m <= kGhost; ++m)
    for (const auto& c : connections_) {
      copy_connection_nodes(c, true, m);
      copy_connection_nodes(c, false, m);
    }
  for (auto& b : blocks_) b.fill_edge_ghost_nodes();
}

void MultiblockGrid::finalize() {
  if (blocks_.empty()) throw InputError("multi-block grid has no blocks");
  for (int bi = 0; bi < block_count(); ++bi) {
    const auto& b = block(bi);
    for (Face f : kAllFaces) {
      const auto t = tangential_directions(f);
      const int n0 = b.layout().n(t[0]);
      const int n1 = b.layout().n(t[1]);
      std::vector<char> covered(static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1), 0);
      for (const auto& p : patches_) {
        if (p.block != bi || p.face != f) continue;
        for (int c1 = p.range.lo[1]; c1 < p.range.hi[1]; ++c1)
          for (int c0 = p.range.lo[0]; c0 < p.range.hi[0]; ++c0)
            covered[static_cast<std::size_t>(c0) +
                    static_cast<std::size_t>(n0) * static_cast<std::size_t>(c1)] = 1;
      }
      for (int c1 = 0; c1 < n1; ++c1)
        for (int c0 = 0; c0 < n0; ++c0)
          if (!covered[static_cast<std::size_t>(c0) +
                       static_cast<std::size_t>(n0) * static_cast<std::size_t>(c1)])
            throw InputError(
                fmt::format("block '{}' (#{}) face {}: cell {} = {}, {} = {} is on no boundary patch; "
                            "every boundary face needs a type ({}) or a connection",
                            b.name(), bi, face_name(f), dir_letter(t[0]), c0, dir_letter(t[1]), c1,
                            fmt::join(patch_types(), ", ")));
    }
  }
  update_metrics();
  finalized_ = true;
}

void MultiblockGrid::update_metrics() {
  fill_ghost_nodes();
  for (auto& b : blocks_) b.compute_metrics();
}

void MultiblockGrid::exchange(std::vector<Field>& fields, bool include_edges, int vector_first) const {
  if (fields.size() != blocks_.size())
    throw InputError(fmt::format("exchange: {} fields given for {} blocks", fields.size(), blocks_.size()));
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    if (!(fields[b].layout() == blocks_[b].layout()) || fields[b].nvar() != fields[0].nvar())
      throw InputError(
          fmt::format("exchange: field {} does not have the layout of block '{}' or has {} variables "
                      "instead of {}",
                      b, blocks_[b].name(), fields[b].nvar(), fields[0].nvar()));
  const int nvar = fields.empty() ? 0 : fields[0].nvar();
  if (vector_first >= 0 && vector_first + 3 > nvar)
    throw InputError(fmt::format("exchange: vector components {}..{} outside the field's {} variables",
                                 vector_first, vector_first + 2, nvar));
  for (int m = 1; m <= kGhost; ++m)
    for (const auto& c : connections_)
      for (int side = 0; side < 2; ++side) {
        const bool a_receives = side == 0;
        const bool rotate = vector_first >= 0 && c.periodic && c.transform.rotates();
        const auto& A = patches_[static_cast<std::size_t>(c.patch_a)];
        const auto& B = patches_[static_cast<std::size_t>(c.patch_b)];
        const std::array<int, 2> na{A.range.size(0), A.range.size(1)};
        const auto& R = a_receives ? A : B;
        const auto& D = a_receives ? B : A;
        const auto& lr = block(R.block).layout();
        const auto& ld = block(D.block).layout();
        Field& fr = fields[static_cast<std::size_t>(R.block)];
        const Field& fd = fields[static_cast<std::size_t>(D.block)];
        const auto tr = tangential_directions(R.face);
        const auto td = tangential_directions(D.face);
        // Ghost layer m of the receiver and interior layer m of the donor.
        const int rn = face_is_max(R.face) ? lr.n(face_direction(R.face)) - 1 + m : -m;
        const int dn = face_is_max(D.face) ? ld.n(face_direction(D.face)) - m : m - 1;
        // Receiver offsets u (its own tangential order); with include_edges the range
        // grows by kGhost where the patch reaches the edge of its face.
        std::array<int, 2> ulo{0, 0}, uhi{R.range.size(0), R.range.size(1)};
        if (include_edges)
          for (std::size_t t = 0; t < 2; ++t) {
            if (R.range.lo[t] == 0) ulo[t] = -kGhost;
            if (R.range.hi[t] == lr.n(tr[t])) uhi[t] += kGhost;
          }
        for (int u1 = ulo[1]; u1 < uhi[1]; ++u1)
          for (int u0 = ulo[0]; u0 < uhi[0]; ++u0) {
            const std::array<int, 2> u{u0, u1};
            std::array<int, 2> v{};  // donor offsets
            for (std::size_t t = 0; t < 2; ++t) {
              const auto pt = static_cast<std::size_t>(c.perm[t]);
              if (a_receives)
                v[pt] = c.sign[t] > 0 ? u[t] : na[t] - 1 - u[t];
              else
                v[t] = c.sign[t] > 0 ? u[pt] : na[t] - 1 - u[pt];
            }
            const int d0 = D.range.lo[0] + v[0], d1 = D.range.lo[1] + v[1];
            if (d0 < -kGhost || d1 < -kGhost || d0 >= ld.n(td[0]) + kGhost || d1 >= ld.n(td[1]) + kGhost)
              continue;
            const auto p = face_ijk(R.face, rn, R.range.lo[0] + u0, R.range.lo[1] + u1);
            const auto q = face_ijk(D.face, dn, d0, d1);
            double* dst = fr.cell(p[0], p[1], p[2]);
            const double* src = fd.cell(q[0], q[1], q[2]);
            std::copy(src, src + nvar, dst);
            if (rotate) {
              const auto vf = static_cast<std::ptrdiff_t>(vector_first);
              const Vec3 val(src[vf], src[vf + 1], src[vf + 2]);
              const Vec3 w = a_receives ? Vec3(c.transform.rotation.transpose() * val)
                                        : Vec3(c.transform.rotation * val);
              for (int e = 0; e < 3; ++e) dst[vf + e] = w[e];
            }
          }
      }
}

std::vector<Field> MultiblockGrid::make_fields(int nvar, double init) const {
  std::vector<Field> out;
  out.reserve(blocks_.size());
  for (const auto& b : blocks_) out.push_back(b.make_field(nvar, init));
  return out;
}

std::size_t MultiblockGrid::cell_count() const {
  std::size_t n = 0;
  for (const auto& b : blocks_) n += b.layout().cell_count();
  return n;
}

}  // namespace fsi::fluid
