#pragma once
// The kinds of case `fsi run` knows. Each kind declares its case-file keys
// (for validation and `fsi describe`) and runs a validated case.

#include <functional>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/case_schema.hpp"
#include "io/output_dir.hpp"

namespace fsi::app {

struct RunOptions {
  bool restart = false;  // continue from the latest checkpoint in the output folder
};

struct CaseType {
  std::string name;         // value of `case.type`
  std::string description;  // one line for --help and describe
  std::function<void(CaseSchema&)> declare;
  bool supports_restart = false;  // `fsi run --restart` continues from a checkpoint
  /// Runs the case. Must finish all input checks before writing into `out`.
  std::function<void(const CaseFile&, io::OutputDir& out, const RunOptions&)> run;
};

/// Every registered kind, in a fixed order.
const std::vector<CaseType>& case_types();
/// Keys common to every case ([case], [output] basics).
void declare_common_keys(CaseSchema& schema, const std::vector<std::string>& type_names);
/// Full schema of one kind (common keys + its own).
CaseSchema schema_for(const CaseType& type);

}  // namespace fsi::app
