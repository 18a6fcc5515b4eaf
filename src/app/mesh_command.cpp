#include "app/mesh_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "fluid/grid_quality.hpp"
#include "fluid/plot3d.hpp"
#include "fluid/wing_grid.hpp"
#include "io/gmsh_writer.hpp"
#include "io/vtk_writer.hpp"

namespace fsi::app {

namespace {

void add_common(CLI::App* kind, std::string& output, std::string& diagonal) {
  kind->add_option("-o,--output", output, "output file: .msh (gmsh 4.1 ASCII) or .vtu (ParaView)")
      ->required();
  kind->add_option("--diagonal", diagonal, "cell diagonals: right (/), left (\\) or cross (alternating)")
      ->check(CLI::IsMember({"right", "left", "cross"}))
      ->capture_default_str();
}

}  // namespace

MeshCommand::MeshCommand(CLI::App& cli) {
  mesh_ = cli.add_subcommand(
      "mesh",
      "write a built-in mesh: a structured triangle mesh with named groups (.msh or .vtu), "
      "or the wing's structured fluid grid (Plot3D)");
  mesh_->require_subcommand(1);

  plate_ = mesh_->add_subcommand("plate",
                                 "rectangle [0,lx] x [0,ly] in z = 0; groups xmin xmax ymin ymax, "
                                 "corner_00 corner_10 corner_01 corner_11, all, surface");
  plate_->add_option("--lx", plate_p_.lx, "length along x")->capture_default_str();
  plate_->add_option("--ly", plate_p_.ly, "length along y")->capture_default_str();
  plate_->add_option("--nx", plate_p_.nx, "cells along x")->capture_default_str();
  plate_->add_option("--ny", plate_p_.ny, "cells along y")->capture_default_str();
  add_common(plate_, output_, diagonal_);

  cylinder_ = mesh_->add_subcommand("cylinder",
                                    "cylindrical panel, normal outward; groups axial_min axial_max "
                                    "theta_min theta_max, corner_<theta><axial>, all, surface");
  cylinder_->add_option("--radius", cyl_p_.radius, "radius")->capture_default_str();
  cylinder_->add_option("--length", cyl_p_.length, "length along the axis")->capture_default_str();
  cylinder_->add_option("--axial-start", cyl_p_.axial_start, "axial coordinate of the axial_min edge")
      ->capture_default_str();
  cylinder_
      ->add_option("--theta-min", cyl_p_.theta_min_deg,
                   "start angle [deg] from the axis after the cylinder "
                   "axis in x->y->z order (axis z: from x)")
      ->capture_default_str();
  cylinder_->add_option("--theta-max", cyl_p_.theta_max_deg, "end angle [deg]")->capture_default_str();
  cylinder_->add_option("--n-axial", cyl_p_.n_axial, "cells along the axis")->capture_default_str();
  cylinder_->add_option("--n-circ", cyl_p_.n_circ, "cells around")->capture_default_str();
  cylinder_->add_option("--axis", axis_, "cylinder axis: x, y or z")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  add_common(cylinder_, output_, diagonal_);

  hemisphere_ = mesh_->add_subcommand("hemisphere",
                                      "spherical cap about the origin, pole +z, with a polar hole, "
                                      "normal outward; groups hole equator meridian_0 meridian_1, "
                                      "hole_0 hole_1 equator_0 equator_1, all, surface");
  hemisphere_->add_option("--radius", sphere_p_.radius, "radius")->capture_default_str();
  hemisphere_->add_option("--hole", sphere_p_.hole_deg, "polar angle of the hole edge [deg]")
      ->capture_default_str();
  hemisphere_->add_option("--polar-max", sphere_p_.polar_max_deg, "polar angle of the equator edge [deg]")
      ->capture_default_str();
  hemisphere_->add_option("--lambda-min", sphere_p_.lambda_min_deg, "start azimuth from +x [deg]")
      ->capture_default_str();
  hemisphere_->add_option("--lambda-max", sphere_p_.lambda_max_deg, "end azimuth [deg]")
      ->capture_default_str();
  hemisphere_->add_option("--n-polar", sphere_p_.n_polar, "cells from hole to equator")
      ->capture_default_str();
  hemisphere_->add_option("--n-azimuth", sphere_p_.n_azimuth, "cells around")->capture_default_str();
  add_common(hemisphere_, output_, diagonal_);

  annulus_ = mesh_->add_subcommand("annulus",
                                   "annular plate in z = 0 slit along +x; groups slit_0 slit_1 inner "
                                   "outer, slit_<0|1>_<inner|outer>, all, surface");
  annulus_->add_option("--inner-radius", annulus_p_.inner_radius, "inner radius")->capture_default_str();
  annulus_->add_option("--outer-radius", annulus_p_.outer_radius, "outer radius")->capture_default_str();
  annulus_->add_option("--n-radial", annulus_p_.n_radial, "cells across")->capture_default_str();
  annulus_->add_option("--n-circ", annulus_p_.n_circ, "cells around")->capture_default_str();
  add_common(annulus_, output_, diagonal_);

  wing_ =
      mesh_->add_subcommand("wing",
                            "structured C-H grid of the Heathcote NACA0012 wing (chord 0.1 m, semi-span "
                            "0.3 m) as Plot3D, with FILE.grid.toml (the case-file [grid] section with its "
                            "patches: wing_upper, wing_lower, wake, tip_sheet, root, farfield, ...)");
  wing_->add_option("--level", wing_level_, "resolution level: coarse, medium or seed")
      ->capture_default_str();
  wing_->add_option("--format", plot3d_format_, "Plot3D encoding: binary (Fortran unformatted) or ascii")
      ->check(CLI::IsMember({"binary", "ascii"}))
      ->capture_default_str();
  wing_->add_flag("--single", single_precision_, "binary: real*4 coordinates (default real*8)");
  wing_->add_flag("--big-endian", big_endian_, "binary: big-endian byte order (default little)");
  wing_->add_option("-o,--output", output_, "Plot3D grid file (e.g. wing.x)")->required();
}

int MeshCommand::run_wing() const {
  namespace fs = std::filesystem;
  const fluid::WingGridSpec spec = fluid::wing_level(wing_level_);  // InputError names the level
  const fluid::MultiblockGrid g = fluid::wing_grid(spec);
  const fs::path out = output_;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  fluid::Plot3dWriteOptions o;
  o.encoding = plot3d_format_ == "ascii" ? fluid::Plot3dEncoding::ascii : fluid::Plot3dEncoding::binary;
  o.single_precision = single_precision_;
  o.byte_order = big_endian_ ? fluid::ByteOrder::big : fluid::ByteOrder::little;
  fluid::write_plot3d(out, fluid::plot3d_blocks(g), o);
  const fs::path section = out.string() + ".grid.toml";
  {
    std::ofstream f(section);
    f << "# fsi mesh wing --level " << wing_level_ << ": paste into a fluid case file\n"
      << fluid::plot3d_case_grid_section(g, out.filename().string());
    if (!f) throw InputError(fmt::format("mesh wing: cannot write '{}'", section.string()));
  }
  const auto ix = fluid::wing_grid_indices(spec);
  log::info("{}: wing level '{}', {} x {} x {} = {} cells, {} wing surface nodes", out.string(), wing_level_,
            ix.ni, ix.nj, ix.nk, g.cell_count(), (ix.i_te_lower - ix.i_te_upper + 1) * (ix.k_tip + 1));
  log::info("{}", fluid::quality_report(fluid::grid_quality(g)));
  log::info("{}",
            fluid::wall_spacing_report(
                fluid::wall_spacing(g, fluid::wing_surface_patches(), 3e4, spec.chord, Vec3::UnitX()), 3e4));
  log::info("patches and connections: {}", section.string());
  return 0;
}

int MeshCommand::run() const {
  namespace fs = std::filesystem;
  if (wing_->parsed()) return run_wing();
  const io::Diagonal diag = io::parse_diagonal(diagonal_);
  io::TriMesh m;
  if (plate_->parsed()) {
    auto p = plate_p_;
    p.diagonal = diag;
    m = io::make_plate(p);
  } else if (cylinder_->parsed()) {
    auto p = cyl_p_;
    p.diagonal = diag;
    p.axis = axis_.empty() ? '?' : axis_[0];
    m = io::make_cylinder_panel(p);
  } else if (hemisphere_->parsed()) {
    auto p = sphere_p_;
    p.diagonal = diag;
    m = io::make_spherical_cap(p);
  } else {
    auto p = annulus_p_;
    p.diagonal = diag;
    m = io::make_slit_annulus(p);
  }
  const fs::path out = output_;
  const std::string ext = out.extension().string();
  if (ext != ".msh" && ext != ".vtu")
    throw InputError(
        fmt::format("mesh: --output '{}': unknown extension '{}'; allowed: .msh, .vtu", output_, ext));
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  if (ext == ".msh")
    io::write_gmsh(m, out);
  else
    io::write_vtu(out, m);
  std::string groups;
  for (const auto& [name, nodes] : m.node_groups) groups += fmt::format(" {}({})", name, nodes.size());
  log::info("{}: {} nodes, {} triangles ({})", out.string(), m.nodes.size(), m.triangles.size(), m.source);
  log::info("node groups:{}", groups);
  return 0;
}

}  // namespace fsi::app
