#include "fluid/surface_loads.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

void validate(const LoadReference& r) {
  const auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || !(v > 0.0))
      throw InputError(fmt::format("surface loads: reference {} = {} must be finite and > 0", name, v));
  };
  positive(r.density, "density");
  positive(r.speed, "speed");
  positive(r.area, "area");
  positive(r.length, "length");
  // 1e-12: the directions are given as exact unit vectors (axes) or normalised in double
  // precision, so anything further off is an input mistake, not round-off.
  for (const auto& [v, name] :
       {std::pair{r.drag_direction, "drag direction"}, {r.lift_direction, "lift direction"}})
    if (!v.allFinite() || std::abs(v.norm() - 1.0) > 1e-12)
      throw InputError(
          fmt::format("surface loads: the {} ({}, {}, {}) must be a unit vector", name, v[0], v[1], v[2]));
  if (std::abs(r.drag_direction.dot(r.lift_direction)) > 1e-12)
    throw InputError("surface loads: the drag and lift directions must be orthogonal");
}

LoadCoefficients coefficients(const LoadTotals& t, const LoadReference& r) {
  validate(r);
  const double q = 0.5 * r.density * r.speed * r.speed * r.area;
  LoadCoefficients c;
  c.drag = t.force.dot(r.drag_direction) / q;
  c.thrust = -c.drag;
  c.lift = t.force.dot(r.lift_direction) / q;
  c.side = t.force.dot(r.lift_direction.cross(r.drag_direction)) / q;
  c.moment = t.moment / (q * r.length);
  c.power = t.power / (q * r.speed);
  c.efficiency = c.power > 0.0 ? c.thrust / c.power : 0.0;
  return c;
}

SurfaceLoads::SurfaceLoads(const MultiblockGrid& grid, const std::vector<std::string>& names) {
  if (!grid.finalized()) throw InputError("SurfaceLoads: the grid must be finalized");
  const auto& patches = grid.patches();
  std::string walls;
  for (const auto& p : patches)
    if (p.type == "wall" && walls.find("'" + p.name + "'") == std::string::npos)
      walls += (walls.empty() ? "'" : ", '") + p.name + "'";
  std::vector<bool> use(patches.size(), names.empty());
  for (const auto& name : names) {
    bool found = false;
    for (std::size_t p = 0; p < patches.size(); ++p) {
      if (patches[p].name != name) continue;
      if (patches[p].type != "wall")
        throw InputError(
            fmt::format("surface loads: patch '{}' is of type '{}', not a wall (wall patches: {})", name,
                        patches[p].type, walls.empty() ? "none" : walls));
      use[p] = found = true;
    }
    if (!found)
      throw InputError(fmt::format("surface loads: no patch is named '{}' (wall patches: {})", name,
                                   walls.empty() ? "none" : walls));
  }
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (!use[p] || patches[p].type != "wall") continue;
    const BoundaryPatch& bp = patches[p];
    const auto& blk = grid.block(bp.block);
    const int d = face_direction(bp.face);
    const bool is_max = face_is_max(bp.face);
    const int normal = is_max ? blk.layout().n(d) : 0;
    for (int t1 = bp.range.lo[1]; t1 < bp.range.hi[1]; ++t1)
      for (int t0 = bp.range.lo[0]; t0 < bp.range.hi[0]; ++t0) {
        const auto ijk = MultiblockGrid::face_ijk(bp.face, normal, t0, t1);
        WallFace f;
        f.patch = static_cast<int>(p);
        f.block = bp.block;
        f.direction = d;
        f.slot = blk.layout().index(ijk);
        f.is_max = is_max;
        faces_.push_back(f);
      }
  }
  update_geometry(grid);
  tractions_.assign(faces_.size(), Vec3::Zero());
}

void SurfaceLoads::update_geometry(const MultiblockGrid& grid) {
  for (WallFace& f : faces_) {
    const auto& blk = grid.block(f.block);
    const auto ijk = blk.layout().ijk(f.slot);
    const Vec3 s = (f.is_max ? 1.0 : -1.0) * blk.face_vector(f.direction, ijk[0], ijk[1], ijk[2]);
    f.area = s.norm();
    f.normal = f.area > 0.0 ? Vec3(s / f.area) : Vec3::Zero();
    f.centre = blk.face_centre(f.direction, ijk[0], ijk[1], ijk[2]);
  }
}

void SurfaceLoads::set_reference_pressure(double pressure) {
  if (!std::isfinite(pressure))
    throw InputError(fmt::format("surface loads: reference pressure {} must be finite", pressure));
  reference_pressure_ = pressure;
}

void SurfaceLoads::from_residual(const Residual& residual, const FlowField& q) {
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const WallFace& w = faces_[f];
    if (!(w.area > 0.0)) {
      tractions_[f].setZero();
      continue;
    }
    // (F − F_v)·S with S towards increasing index; out of the fluid on a max face.
    const Vec5 flux = residual.face_flux(q, w.block, w.direction, w.slot);
    const Vec3 momentum(flux[1], flux[2], flux[3]);
    tractions_[f] = (w.is_max ? 1.0 : -1.0) * momentum / w.area - reference_pressure_ * w.normal;
  }
}

void SurfaceLoads::from_fields(const std::function<double(const Vec3&)>& pressure,
                               const std::function<Mat3(const Vec3&)>& stress) {
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const WallFace& w = faces_[f];
    Vec3 t = (pressure(w.centre) - reference_pressure_) * w.normal;
    if (stress) t -= stress(w.centre) * w.normal;
    tractions_[f] = t;
  }
}

LoadTotals SurfaceLoads::totals(const Vec3& x0, std::span<const Vec3> wall_velocity) const {
  if (!wall_velocity.empty() && wall_velocity.size() != faces_.size())
    throw InputError(fmt::format("surface loads: {} wall velocities given for {} wall faces",
                                 wall_velocity.size(), faces_.size()));
  LoadTotals t;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Vec3 df = tractions_[f] * faces_[f].area;
    t.force += df;
    t.moment += (faces_[f].centre - x0).cross(df);
    t.area += faces_[f].area;
    if (!wall_velocity.empty()) t.power -= df.dot(wall_velocity[f]);
  }
  return t;
}

std::vector<Vec3> SurfaceLoads::face_velocities(const GridMotion& motion) const {
  // A patch's velocities come in its face order, and the faces of one patch are listed
  // in that order here (the constructor walks each patch once).
  const auto& patches = motion.grid().patches();
  std::vector<std::vector<Vec3>> per_patch(patches.size());
  std::vector<std::size_t> used(patches.size(), 0);
  std::vector<Vec3> v;
  v.reserve(faces_.size());
  for (const WallFace& f : faces_) {
    const auto p = static_cast<std::size_t>(f.patch);
    if (per_patch[p].empty()) per_patch[p] = motion.patch_face_velocities(patches[p]);
    v.push_back(per_patch[p].at(used[p]++));
  }
  return v;
}

}  // namespace fsi::fluid
