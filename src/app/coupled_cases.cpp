#include "app/coupled_cases.hpp"

#include "coupling/plunge_case.hpp"

namespace fsi::app {

CaseType fsi_plunge_case_type() {
  CaseType t;
  t.name = "fsi_plunge";
  t.description =
      "implicitly coupled flexible wing in plunge: CR shell (HHT-alpha) + preconditioned FV fluid (BDF2 dual "
      "time, RBF grid deformation), sub-iterated with constant/Aitken/IQN-ILS relaxation; kG sweeps";
  t.declare = [](CaseSchema& s) { coupling::declare_fsi_plunge_case(s); };
  t.supports_restart = true;
  t.run = [](const CaseFile& c, io::OutputDir& out, const RunOptions& o) {
    (void)coupling::run_fsi_plunge_case(c, out, o.restart);
  };
  return t;
}

}  // namespace fsi::app
