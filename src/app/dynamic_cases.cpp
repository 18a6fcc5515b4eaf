#include "app/dynamic_cases.hpp"

#include "structure/dynamic_case.hpp"

namespace fsi::app {

CaseType shell_dynamic_case_type() {
  CaseType t;
  t.name = "shell_dynamic";
  t.description =
      "nonlinear shell dynamics (CR OPT-DKT, CR inertia, HHT-alpha) under prescribed plunge support "
      "motion; "
      "kG sweeps, checkpoint/restart";
  t.declare = [](CaseSchema& s) { structure::declare_dynamic_case(s); };
  t.supports_restart = true;
  t.run = [](const CaseFile& c, io::OutputDir& out, const RunOptions& o) {
    structure::run_dynamic_case(c, out, o.restart);
  };
  return t;
}

CaseType shell_modal_case_type() {
  CaseType t;
  t.name = "shell_modal";
  t.description = "natural frequencies and mode shapes of a shell about its undeformed state";
  t.declare = [](CaseSchema& s) { structure::declare_modal_case(s); };
  t.run = [](const CaseFile& c, io::OutputDir& out, const RunOptions&) { structure::run_modal_case(c, out); };
  return t;
}

}  // namespace fsi::app
