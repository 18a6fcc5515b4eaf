#pragma once
// Declarative description of every case-file key: its type, default, unit and
// allowed values. Each solver module declares its keys once; the same schema
// validates case files (unknown key, wrong type, out of range) and prints the
// reference (`fsi describe`).
//
// Paths use dots for tables and "[]" for entries of arrays of tables:
//   "material.E", "bc[].group", "load[].value".

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fsi {

inline constexpr std::size_t kMaxFileNameLength = 64;

/// True when `s` is a plain file-name token (see CaseSchema::file_name).
bool is_file_name_token(const std::string& s);

enum class KeyType { real, integer, boolean, string, real_array, string_array, table_array };

std::string to_string(KeyType type);

using KeyValue = std::variant<std::monostate, double, long, bool, std::string, std::vector<double>,
                              std::vector<std::string>>;

struct KeySpec {
  std::string path;
  KeyType type = KeyType::real;
  std::string description;
  std::string unit;           // "" when dimensionless or not a quantity
  KeyValue default_value;     // monostate: no default
  bool required = false;      // must be present (only meaningful without a default)
  std::optional<double> min;  // numeric bounds (also applied to every array entry)
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;       // allowed strings (empty: any)
  std::optional<std::size_t> array_size;  // exact length of a real_array
  bool file_name = false;                 // string used in output paths: a plain file-name token

  /// "> 0", "in [-1/3, 0]", "one of: a, b" ... for messages and `describe`.
  std::string allowed_text() const;
  std::string default_text() const;
};

/// Builder helpers so declarations read like a table.
KeySpec real_key(std::string path, std::string description, std::string unit, std::optional<double> def);
KeySpec integer_key(std::string path, std::string description, std::optional<long> def);
KeySpec bool_key(std::string path, std::string description, bool def);
KeySpec string_key(std::string path, std::string description, std::optional<std::string> def,
                   std::vector<std::string> choices = {});
KeySpec real_array_key(std::string path, std::string description, std::string unit,
                       std::optional<std::size_t> size, std::optional<std::vector<double>> def = {});
KeySpec string_array_key(std::string path, std::string description,
                         std::optional<std::vector<std::string>> def = {});
KeySpec table_array_key(std::string path, std::string description);

class CaseSchema {
 public:
  /// Adds a key; re-declaring the same path with the same type is a no-op, so
  /// modules may share keys. A conflicting re-declaration throws std::logic_error.
  CaseSchema& add(KeySpec spec);
  /// Fluent bounds on the most recently added key.
  CaseSchema& positive();                        // > 0
  CaseSchema& non_negative();                    // >= 0
  CaseSchema& range(double lo, double hi);       // [lo, hi]
  CaseSchema& open_range(double lo, double hi);  // (lo, hi)
  CaseSchema& required();
  /// The string becomes part of output file names: letters, digits, '_', '-', '.',
  /// 1..kMaxFileNameLength characters, not "." or "..".
  CaseSchema& file_name();

  const KeySpec* find(const std::string& path) const;
  const std::vector<KeySpec>& keys() const { return keys_; }
  /// Direct children of a table path ("" for the root), for "allowed keys" hints.
  std::vector<std::string> children(const std::string& table_path) const;

 private:
  std::vector<KeySpec> keys_;
};

}  // namespace fsi
