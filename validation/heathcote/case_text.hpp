#pragma once
// Editing a case file's text before parsing it (the Heathcote tests run reduced
// variants of the shipped case files: fewer kG, periods, a coarser mesh).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/case_schema.hpp"
#include "structure/dynamic_case.hpp"

namespace fsi::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Position of the first `key =` line of `[section]`, or npos (with a test failure).
inline std::size_t find_value_line(const std::string& text, const std::string& section,
                                   const std::string& key) {
  const auto sec = text.find("[" + section + "]\n");
  const auto pos = sec == std::string::npos ? sec : text.find("\n" + key + " =", sec);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "no " << section << "." << key << " line";
    return pos;
  }
  return pos + 1;
}

/// Replaces the line `key = ...` of [section] (its comment too) by `key = value`.
inline void set_value(std::string& text, const std::string& section, const std::string& key,
                      const std::string& value) {
  const auto pos = find_value_line(text, section, key);
  if (pos == std::string::npos) return;
  text.replace(pos, text.find('\n', pos) - pos, key + " = " + value);
}

/// The number on the line `key = number` of [section].
inline double get_value(const std::string& text, const std::string& section, const std::string& key) {
  const auto pos = find_value_line(text, section, key);
  return pos == std::string::npos ? 0.0 : std::stod(text.substr(pos + key.size() + 2));
}

/// The schema `fsi run` uses for a shell_dynamic case file.
inline CaseSchema shell_dynamic_schema() {
  CaseSchema s;
  s.add(string_key("case.type", "kind", std::nullopt, {"shell_dynamic"})).required();
  s.add(string_key("case.name", "name", "case"));
  s.add(string_key("case.description", "text", ""));
  structure::declare_dynamic_case(s);
  return s;
}

}  // namespace fsi::testing
