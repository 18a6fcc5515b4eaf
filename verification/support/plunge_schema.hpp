#pragma once
// The schema `fsi run` uses for an fsi_plunge case file (the common [case] keys and
// the case type's own), for tests that parse such files. Header-only; link fsi_coupling.
#include "core/case_schema.hpp"
#include "coupling/plunge_case.hpp"

namespace fsi::testing {

inline CaseSchema fsi_plunge_schema() {
  CaseSchema s;
  s.add(string_key("case.type", "kind", std::nullopt, {"fsi_plunge"})).required();
  s.add(string_key("case.name", "name", "case"));
  s.add(string_key("case.description", "text", ""));
  coupling::declare_fsi_plunge_case(s);
  return s;
}

}  // namespace fsi::testing
