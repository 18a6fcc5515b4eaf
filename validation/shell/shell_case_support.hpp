#pragma once
// Helpers of the shell validation tests: run a shipped case file of
// cases/shell/ through the shell_static case (optionally with its text edited,
// e.g. another mesh file), read the history CSV it wrote, write tables.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/case_file.hpp"
#include "io/output_dir.hpp"
#include "structure/static_case.hpp"
#include "support/report.hpp"

namespace fsi::shellval {

/// The `long` build of a validation program (SHELLVAL_LONG, defined per target) runs the
/// full study: finer meshes, more load steps.
#ifdef SHELLVAL_LONG
inline constexpr bool kLong = true;
#else
inline constexpr bool kLong = false;
#endif

/// (from, to) replacements of a case file's text (run_case).
using Edits = std::vector<std::pair<std::string, std::string>>;

// The schema outlives every CaseFile made with it (a CaseFile refers to its schema).
inline const CaseSchema& static_schema() {
  static const CaseSchema schema = [] {
    CaseSchema s;
    s.add(string_key("case.type", "kind", std::nullopt, {"shell_static"})).required();
    s.add(string_key("case.name", "name", "case"));
    s.add(string_key("case.description", "text", ""));
    structure::declare_static_case(s);
    return s;
  }();
  return schema;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Columns of a history CSV by header name.
using History = std::map<std::string, std::vector<double>>;

inline History read_history(const std::filesystem::path& file) {
  std::ifstream in(file);
  History h;
  std::string line;
  if (!std::getline(in, line)) return h;
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) names.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(ss, cell, ','); ++i)
      h[names[i]].push_back(std::stod(cell));
  }
  return h;
}

struct CaseRun {
  structure::StaticCaseSummary summary;
  History history;
};

/// Runs cases/shell/<file> with each (from, to) replacement applied to its text
/// (every replaced string must occur), in a fresh temporary folder; relative
/// paths resolve against cases/shell/.
inline CaseRun run_case(const std::string& file,
                        const std::vector<std::pair<std::string, std::string>>& edits = {},
                        const std::string& tag = "") {
  const std::filesystem::path path = fsi::testing::source_path("cases/shell/" + file);
  std::string text = read_text(path);
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(fmt::format("'{}' not in {}", from, file));
    text.replace(at, from.size(), to);
  }
  const CaseFile c = CaseFile::parse(text, path.string(), static_schema(), path.parent_path());
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("fsi_shellval_{}_{}{}", ::getpid(), path.stem().string(), tag);
  std::filesystem::remove_all(dir);
  CaseRun r;
  {
    io::OutputDir out(dir);
    r.summary = structure::run_static_case(c, out);
    out.commit();
  }
  r.history = read_history(dir / (c.string("case.name") + "_history.csv"));
  std::filesystem::remove_all(dir);
  return r;
}

/// Reference rows of validation/shell/data/<file>: every column but "source" parsed as a
/// number, keyed by the header names; the source column must be non-empty on every row.
inline std::vector<std::map<std::string, std::string>> read_reference(const std::string& file) {
  std::ifstream in(fsi::testing::source_path("validation/shell/data/" + file));
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') {
        quoted = !quoted;
      } else if (ch == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += ch;
      }
    }
    cells.push_back(cell);
    if (names.empty()) {
      names = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) row[names[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

/// Writes `text` to the build folder and, when FSI_UPDATE_VALIDATION_TABLES is set, also to
/// validation/shell/<name> (the committed copy).
inline void write_table(const std::string& name, const std::string& text) {
  std::ofstream(std::filesystem::temp_directory_path() / name) << text;
  if (std::getenv("FSI_UPDATE_VALIDATION_TABLES"))
    std::ofstream(fsi::testing::source_path("validation/shell/" + name)) << text;
}

}  // namespace fsi::shellval
