#include "app/case_registry.hpp"

#include "app/coupled_cases.hpp"
#include "app/dynamic_cases.hpp"
#include "app/fluid_cases.hpp"
#include "app/structure_cases.hpp"

namespace fsi::app {

void declare_common_keys(CaseSchema& s, const std::vector<std::string>& type_names) {
  s.add(string_key("case.type", "kind of analysis", std::nullopt, type_names)).required();
  s.add(string_key("case.name", "short name used in output file names", "case")).file_name();
  s.add(string_key("case.description", "free text, copied to the run log", ""));
}

const std::vector<CaseType>& case_types() {
  static const std::vector<CaseType> types = [] {
    std::vector<CaseType> t;
    // Each floor registers its case kinds here (structure, fluid, coupling).
    t.push_back(shell_static_case_type());
    t.push_back(shell_dynamic_case_type());
    t.push_back(shell_modal_case_type());
    t.push_back(fluid_steady_case_type());
    t.push_back(fluid_unsteady_case_type());
    t.push_back(fsi_plunge_case_type());
    return t;
  }();
  return types;
}

CaseSchema schema_for(const CaseType& type) {
  CaseSchema s;
  std::vector<std::string> names;
  for (const auto& t : case_types()) names.push_back(t.name);
  declare_common_keys(s, names);
  type.declare(s);
  return s;
}

}  // namespace fsi::app
