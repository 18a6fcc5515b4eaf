#pragma once
// A parsed and validated TOML case file. Loading checks every key against a
// CaseSchema (unknown key, wrong type, out-of-range value, missing required
// key) and throws InputError naming the file, the key, the value and what is
// allowed. Accessors return the value or the declared default.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/case_schema.hpp"

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace fsi {

class CaseNode;

/// A table inside a case file: the root, or one entry of an array of tables.
class CaseNode {
 public:
  bool has(const std::string& key) const;
  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;
  /// Entries of an array of tables ("bc" → each `[[bc]]`), empty if absent.
  std::vector<CaseNode> tables(const std::string& key) const;
  /// A path-valued string, resolved relative to the case file's folder.
  std::filesystem::path path(const std::string& key) const;

  /// Throws InputError: "<file>: key '<key>' = <value>: <what is allowed>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Throws InputError if `key` is absent (for conditionally required keys).
  void require(const std::string& key, const std::string& because) const;

  /// "bc[2].group" for messages.
  std::string display_path(const std::string& key) const;
  const std::filesystem::path& file() const;

 protected:
  struct Context;
  CaseNode(std::shared_ptr<const Context> ctx, const toml::table* table, std::string schema_prefix,
           std::string display_prefix);
  const KeySpec& spec(const std::string& key) const;
  std::string value_text(const std::string& key) const;

  std::shared_ptr<const Context> ctx_;
  const toml::table* table_ = nullptr;
  std::string schema_prefix_;   // "bc[]." or ""
  std::string display_prefix_;  // "bc[2]." or ""
};

class CaseFile : public CaseNode {
 public:
  /// Parses and validates; throws InputError on any problem. The schema is
  /// copied, so the CaseFile does not depend on its lifetime.
  static CaseFile load(const std::filesystem::path& file, const CaseSchema& schema);
  /// Same from text (`name` stands for the file in messages; paths resolve against `base_dir`).
  static CaseFile parse(const std::string& text, const std::string& name, const CaseSchema& schema,
                        const std::filesystem::path& base_dir = ".");
  /// Reads one string key that picks the schema (e.g. `case.type`) before the full
  /// validation; InputError for malformed TOML, a missing key, a value of the
  /// wrong type or one not in `choices`.
  static std::string choice_before_schema(const std::string& text, const std::string& name,
                                          const std::string& key, const std::vector<std::string>& choices);

 private:
  using CaseNode::CaseNode;
};

}  // namespace fsi
