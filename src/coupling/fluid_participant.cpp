#include "coupling/fluid_participant.hpp"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <unordered_map>

#include "core/error.hpp"

namespace fsi::coupling {

FluidParticipant::FluidParticipant(fluid::DualTimeSolver& solver, const fluid::Residual& residual,
                                   std::span<const Vec3> plate_nodes,
                                   std::span<const std::array<int, 3>> plate_triangles,
                                   FluidParticipantOptions options)
    : solver_(solver),
      residual_(residual),
      options_(std::move(options)),
      loads_(solver.grid(), options_.wall_patches) {
  const fluid::MultiblockGrid& grid = solver.grid();
  if (loads_.faces().empty()) throw InputError("fluid participant: the wall patches have no faces");
  loads_.set_reference_pressure(options_.reference_pressure);
  // Wall nodes: the four corners of every wall face, each node once. Grid nodes at the
  // same position (the closed trailing edge and the collapsed tip of a C-H wing grid
  // have an upper and a lower node there) are one surface point: they move together
  // and their loads add (exactly coincident coordinates; nearly coincident ones are
  // left to the point-set check of the interpolations, which names them).
  std::unordered_map<long long, int> index;
  std::map<std::array<double, 3>, int> by_position;
  const auto node_of = [&](int b, const std::array<int, 3>& n) {
    const auto& blk = grid.block(b);
    const std::ptrdiff_t id = n[0] + static_cast<std::ptrdiff_t>(blk.ni() + 1) *
                                         (n[1] + static_cast<std::ptrdiff_t>(blk.nj() + 1) * n[2]);
    const long long key = (static_cast<long long>(b) << 40) + id;
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const Vec3 x = blk.real_nodes()[static_cast<std::size_t>(id)];
    auto [pos, added] = by_position.try_emplace({x.x(), x.y(), x.z()}, static_cast<int>(surface_.size()));
    if (added) surface_.push_back(x);
    surface_nodes_.push_back({b, id, pos->second});
    index.emplace(key, pos->second);
    return pos->second;
  };
  for (const fluid::WallFace& f : loads_.faces()) {
    const auto& lay = grid.block(f.block).layout();
    const auto ijk = lay.ijk(f.slot);
    const int t1 = (f.direction + 1) % 3, t2 = (f.direction + 2) % 3;
    std::array<int, 4> corners{};
    int c = 0;
    for (int b2 = 0; b2 < 2; ++b2)
      for (int b1 = 0; b1 < 2; ++b1) {
        std::array<int, 3> n = ijk;
        n[static_cast<std::size_t>(t1)] += b1;
        n[static_cast<std::size_t>(t2)] += b2;
        corners[static_cast<std::size_t>(c++)] = node_of(f.block, n);
      }
    face_corners_.push_back(corners);
  }
  std::vector<Vec3> volume;
  for (int b = 0; b < grid.block_count(); ++b) {
    block_offset_.push_back(volume.size());
    const auto x = grid.block(b).real_nodes();
    volume.insert(volume.end(), x.begin(), x.end());
  }
  deformation_ = std::make_unique<MeshDeformation>(surface_, volume, options_.deformation);
  map_ = std::make_unique<InterfaceMap>(plate_nodes, plate_triangles, surface_, options_.map);
  work_ = solver.solution();
  r_ = solver.solution();
}

FluidParticipant::~FluidParticipant() = default;

VecX FluidParticipant::solve(const VecX& x) {
  const int np = map_->plate_node_count();
  if (x.size() != 6 * np)
    throw InputError(fmt::format(
        "fluid participant: {} interface values for {} plate nodes (need 6 per node)", x.size(), np));
  std::vector<Vec3> u(static_cast<std::size_t>(np)), theta(static_cast<std::size_t>(np));
  for (int a = 0; a < np; ++a) {
    u[static_cast<std::size_t>(a)] = x.segment<3>(6 * a);
    theta[static_cast<std::size_t>(a)] = x.segment<3>(6 * a + 3);
  }
  // Plate → wing surface → volume grid at t_{n+1}.
  auto clock = std::chrono::steady_clock::now();
  const auto lap = [&clock](double& part) {
    const auto now = std::chrono::steady_clock::now();
    part += std::chrono::duration<double>(now - clock).count();
    clock = now;
  };
  const std::vector<Vec3> ds = map_->surface_displacements(u, theta);
  lap(timings_.mapping);
  const RigidMotion rigid = options_.rigid ? options_.rigid(solver_.trial_time()) : RigidMotion{};
  const std::vector<Vec3> volume = deformation_->deform(ds, rigid);
  const fluid::MultiblockGrid& grid = solver_.grid();
  std::vector<std::vector<Vec3>> nodes(static_cast<std::size_t>(grid.block_count()));
  for (int b = 0; b < grid.block_count(); ++b) {
    const std::size_t first = block_offset_[static_cast<std::size_t>(b)];
    const std::size_t last =
        b + 1 < grid.block_count() ? block_offset_[static_cast<std::size_t>(b) + 1] : volume.size();
    nodes[static_cast<std::size_t>(b)].assign(volume.begin() + static_cast<std::ptrdiff_t>(first),
                                              volume.begin() + static_cast<std::ptrdiff_t>(last));
  }
  solver_.set_trial_grid(nodes);  // throws NumericalError for an inverted cell
  lap(timings_.deformation);
  solver_.reset_timings();
  report_ = solver_.iterate();
  lap(timings_.flow);
  const fluid::DualTimeTimings& st = solver_.timings();
  timings_.flow_residual += st.residual + st.jacobian_residual;
  timings_.flow_preconditioner += st.local_time_step + st.preconditioner_factor + st.preconditioner_apply;
  // Wall loads of the converged trial on the moved faces.
  work_ = solver_.trial();
  solver_.unsteady_residual(work_, r_);
  loads_.update_geometry(grid);
  loads_.from_residual(residual_, work_);
  const Mat3 rt = rigid.rotation.transpose();
  std::vector<Vec3> f_nodes(surface_.size(), Vec3::Zero());
  total_force_.setZero();
  for (std::size_t f = 0; f < loads_.faces().size(); ++f) {
    const Vec3 force = loads_.tractions()[f] * loads_.faces()[f].area;
    total_force_ += force;
    const Vec3 body = rt * force;
    for (int c : face_corners_[f]) f_nodes[static_cast<std::size_t>(c)] += 0.25 * body;
  }
  totals_ = loads_.totals(options_.moment_point, loads_.face_velocities(solver_.motion()));
  lap(timings_.loads);
  const PlateLoads pl = map_->plate_loads(f_nodes, theta);
  VecX out(6 * np);
  for (int a = 0; a < np; ++a) {
    out.segment<3>(6 * a) = pl.force[static_cast<std::size_t>(a)];
    out.segment<3>(6 * a + 3) = pl.moment[static_cast<std::size_t>(a)];
  }
  lap(timings_.mapping);
  return out;
}

void FluidParticipant::commit() {
  solver_.commit();
}

}  // namespace fsi::coupling
