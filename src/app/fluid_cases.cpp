#include "app/fluid_cases.hpp"

#include "fluid/fluid_case.hpp"
#include "fluid/unsteady_case.hpp"

namespace fsi::app {

CaseType fluid_steady_case_type() {
  CaseType t;
  t.name = "fluid_steady";
  t.description = "steady preconditioned Navier-Stokes (Roe/MUSCL, AF-ADI) on a structured multi-block grid";
  t.declare = [](CaseSchema& s) { fluid::declare_fluid_steady_case(s); };
  t.run = [](const CaseFile& c, io::OutputDir& out, const RunOptions&) {
    fluid::run_fluid_steady_case(c, out);
  };
  return t;
}

CaseType fluid_unsteady_case_type() {
  CaseType t;
  t.name = "fluid_unsteady";
  t.description =
      "time-accurate preconditioned Navier-Stokes (BDF2 dual time, AF-ADI) on fixed, moving or deforming "
      "grids, "
      "surface loads, checkpoint/restart";
  t.declare = [](CaseSchema& s) { fluid::declare_fluid_unsteady_case(s); };
  t.run = [](const CaseFile& c, io::OutputDir& out, const RunOptions& o) {
    (void)fluid::run_fluid_unsteady_case(c, out, o.restart);
  };
  return t;
}

}  // namespace fsi::app
