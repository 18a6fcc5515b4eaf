#pragma once
// `fsi mesh <kind> [options] -o FILE.msh`: writes a built-in structured mesh
// (plate, cylinder, hemisphere, annulus; see io/surface_mesher.hpp) with its
// named groups as gmsh 4.1 (.msh) or, for viewing, VTK (.vtu); and
// `fsi mesh wing --level L -o FILE`: the structured NACA0012 wing grid
// (fluid/wing_grid.hpp) as Plot3D (ASCII or Fortran binary) plus FILE.grid.toml,
// the case-file [grid] section that reads it back with its patches, and the
// grid-quality report.

#include <CLI/CLI.hpp>

#include <string>

#include "io/surface_mesher.hpp"

namespace fsi::app {

class MeshCommand {
 public:
  /// Registers the `mesh` subcommand and its kinds on `cli`.
  explicit MeshCommand(CLI::App& cli);
  /// Whether `mesh` was given on the command line (after parsing).
  bool selected() const { return mesh_->parsed(); }
  /// Generates and writes the mesh; returns the exit code. Throws fsi::InputError.
  int run() const;

 private:
  CLI::App* mesh_;
  int run_wing() const;

  CLI::App *plate_, *cylinder_, *hemisphere_, *annulus_, *wing_;
  std::string wing_level_ = "coarse";
  std::string plot3d_format_ = "binary";
  bool single_precision_ = false;
  bool big_endian_ = false;
  std::string output_;
  std::string diagonal_ = "right";
  io::PlateParams plate_p_;
  io::CylinderParams cyl_p_;
  std::string axis_ = "z";
  io::SphereParams sphere_p_;
  io::AnnulusParams annulus_p_;
};

}  // namespace fsi::app
