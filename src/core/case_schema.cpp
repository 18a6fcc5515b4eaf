#include "core/case_schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

namespace fsi {

std::string to_string(KeyType type) {
  switch (type) {
    case KeyType::real:
      return "real";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "boolean";
    case KeyType::string:
      return "string";
    case KeyType::real_array:
      return "array of reals";
    case KeyType::string_array:
      return "array of strings";
    case KeyType::table_array:
      return "array of tables";
  }
  return "?";
}

namespace {
std::string number(double v) {
  return fmt::format("{:g}", v);
}
}  // namespace

bool is_file_name_token(const std::string& s) {
  if (s.empty() || s.size() > kMaxFileNameLength || s == "." || s == "..") return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string KeySpec::allowed_text() const {
  if (file_name)
    return fmt::format(
        "a plain file name: letters, digits, '_', '-', '.'; 1 to {} characters; not '.' or '..'",
        kMaxFileNameLength);
  if (!choices.empty()) return fmt::format("one of: {}", fmt::join(choices, ", "));
  std::string text;
  if (min && max) {
    text = fmt::format("in {}{}, {}{}", min_exclusive ? "(" : "[", number(*min), number(*max),
                       max_exclusive ? ")" : "]");
  } else if (min) {
    text = fmt::format("{} {}", min_exclusive ? ">" : ">=", number(*min));
  } else if (max) {
    text = fmt::format("{} {}", max_exclusive ? "<" : "<=", number(*max));
  }
  if (array_size) text += fmt::format("{}{} entries", text.empty() ? "" : ", ", *array_size);
  return text.empty() ? "any " + to_string(type) : text;
}

std::string KeySpec::default_text() const {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return number(v); }
    std::string operator()(long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const std::vector<double>& v) const {
      std::vector<std::string> parts;
      for (double x : v) parts.push_back(number(x));
      return fmt::format("[{}]", fmt::join(parts, ", "));
    }
    std::string operator()(const std::vector<std::string>& v) const {
      return fmt::format("[{}]", fmt::join(v, ", "));
    }
  };
  return std::visit(Visitor{}, default_value);
}

KeySpec real_key(std::string path, std::string description, std::string unit, std::optional<double> def) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::real;
  s.description = std::move(description);
  s.unit = std::move(unit);
  if (def) s.default_value = *def;
  return s;
}
KeySpec integer_key(std::string path, std::string description, std::optional<long> def) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::integer;
  s.description = std::move(description);
  if (def) s.default_value = *def;
  return s;
}
KeySpec bool_key(std::string path, std::string description, bool def) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::boolean;
  s.description = std::move(description);
  s.default_value = def;
  return s;
}
KeySpec string_key(std::string path, std::string description, std::optional<std::string> def,
                   std::vector<std::string> choices) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::string;
  s.description = std::move(description);
  if (def) s.default_value = *def;
  s.choices = std::move(choices);
  return s;
}
KeySpec real_array_key(std::string path, std::string description, std::string unit,
                       std::optional<std::size_t> size, std::optional<std::vector<double>> def) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::real_array;
  s.description = std::move(description);
  s.unit = std::move(unit);
  s.array_size = size;
  if (def) s.default_value = *def;
  return s;
}
KeySpec string_array_key(std::string path, std::string description,
                         std::optional<std::vector<std::string>> def) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::string_array;
  s.description = std::move(description);
  if (def) s.default_value = *def;
  return s;
}
KeySpec table_array_key(std::string path, std::string description) {
  KeySpec s;
  s.path = std::move(path);
  s.type = KeyType::table_array;
  s.description = std::move(description);
  return s;
}

CaseSchema& CaseSchema::add(KeySpec spec) {
  auto it = std::find_if(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.path == spec.path; });
  if (it != keys_.end()) {
    if (it->type != spec.type)
      throw std::logic_error("case key '" + spec.path + "' declared twice with different types");
    // Move the shared key to the end so fluent modifiers apply to it.
    KeySpec existing = *it;
    keys_.erase(it);
    keys_.push_back(existing);
    return *this;
  }
  keys_.push_back(std::move(spec));
  return *this;
}

CaseSchema& CaseSchema::positive() {
  keys_.back().min = 0.0;
  keys_.back().min_exclusive = true;
  return *this;
}
CaseSchema& CaseSchema::non_negative() {
  keys_.back().min = 0.0;
  keys_.back().min_exclusive = false;
  return *this;
}
CaseSchema& CaseSchema::range(double lo, double hi) {
  keys_.back().min = lo;
  keys_.back().max = hi;
  keys_.back().min_exclusive = keys_.back().max_exclusive = false;
  return *this;
}
CaseSchema& CaseSchema::open_range(double lo, double hi) {
  keys_.back().min = lo;
  keys_.back().max = hi;
  keys_.back().min_exclusive = keys_.back().max_exclusive = true;
  return *this;
}
CaseSchema& CaseSchema::required() {
  keys_.back().required = true;
  return *this;
}

CaseSchema& CaseSchema::file_name() {
  keys_.back().file_name = true;
  return *this;
}

const KeySpec* CaseSchema::find(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

std::vector<std::string> CaseSchema::children(const std::string& table_path) const {
  std::vector<std::string> out;
  const std::string prefix = table_path.empty() ? "" : table_path + ".";
  for (const auto& k : keys_) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = k.path.substr(prefix.size());
    rest = rest.substr(0, rest.find('.'));
    if (rest.size() > 2 && rest.ends_with("[]")) rest.resize(rest.size() - 2);
    if (std::find(out.begin(), out.end(), rest) == out.end()) out.push_back(rest);
  }
  return out;
}

}  // namespace fsi
