#include "core/case_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace fsi {

struct CaseNode::Context {
  std::shared_ptr<toml::table> root;
  std::shared_ptr<const CaseSchema> schema;  // a copy: a CaseFile never dangles
  std::filesystem::path file;
  std::filesystem::path base_dir;
};

namespace {

/// Shortest text that reads back to the same double (0.7, not 0.69999999999999996).
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string node_text(const toml::node& n) {
  std::string t;
  if (auto s = n.as_string()) {
    t = '"' + s->get() + '"';
  } else if (auto f = n.as_floating_point()) {
    t = shortest(f->get());
  } else if (auto a = n.as_array(); a && !a->is_array_of_tables()) {
    t = "[";
    for (std::size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + node_text((*a)[i]);
    t += "]";
  } else {
    std::ostringstream os;
    os << toml::toml_formatter{n, toml::format_flags::none};
    t = os.str();
  }
  if (t.size() > 60) t = t.substr(0, 57) + "...";
  return t;
}

/// The TOML type of a value, in the words KeyType uses ("integer", "real", ...).
std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "real";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    default:
      return "date/time";
  }
}

/// "<file>: line L, column C: malformed TOML: <toml++ text>" plus the line itself
/// and, where toml++'s text is cryptic, what is probably wrong.
std::string malformed_message(const std::string& text, const std::string& name, const toml::parse_error& e) {
  const auto line_no = e.source().begin.line;
  std::string line;
  std::istringstream in(text);
  for (toml::source_index l = 1; std::getline(in, line) && l < line_no; ++l) {
  }
  const std::string what(e.description());
  std::string hint;
  if (what.find("string") != std::string::npos &&
      (what.find("control character") != std::string::npos || what.find("end-of-file") != std::string::npos))
    hint =
        "; hint: a string is probably missing its closing quote (a quoted string must end on the "
        "line it starts; text over several lines needs triple quotes)";
  if (line.size() > 80) line = line.substr(0, 77) + "...";
  return fmt::format("{}: line {}, column {}: malformed TOML: {}{}\n  line {}: {}", name, line_no,
                     e.source().begin.column, what, hint, line_no, line);
}

std::string where(const toml::node& n) {
  const auto& src = n.source();
  if (src.begin.line == 0) return "";
  return fmt::format(" (line {})", src.begin.line);
}

class Validator {
 public:
  Validator(const CaseSchema& schema, std::string file) : schema_(schema), file_(std::move(file)) {}

  void table(const toml::table& t, const std::string& schema_prefix, const std::string& display_prefix) {
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      const std::string spath = schema_prefix + key;
      const std::string dpath = display_prefix + key;
      if (node.is_table()) {
        if (schema_.children(spath).empty()) unknown(spath, dpath, node);
        table(*node.as_table(), spath + ".", dpath + ".");
        continue;
      }
      // arrays of tables are declared under their own name with type table_array
      const KeySpec* spec = schema_.find(spath);
      if (!spec) unknown(spath, dpath, node);
      check(*spec, node, dpath);
      if (spec->type == KeyType::table_array) {
        const auto& arr = *node.as_array();
        for (std::size_t i = 0; i < arr.size(); ++i)
          table(*arr[i].as_table(), spath + "[].", fmt::format("{}[{}].", dpath, i + 1));
      }
    }
    // required keys at this level
    for (const auto& spec : schema_.keys()) {
      if (!spec.required) continue;
      if (spec.path.compare(0, schema_prefix.size(), schema_prefix) != 0) continue;
      const std::string rest = spec.path.substr(schema_prefix.size());
      // nested required keys are checked when their table is visited; a missing
      // table is reported by the accessor that reads the key
      if (rest.find('.') != std::string::npos) continue;
      if (!t.contains(rest))
        throw InputError(fmt::format("{}: required key '{}{}' is missing ({}{})", file_, display_prefix, rest,
                                     spec.description, spec.unit.empty() ? "" : ", unit " + spec.unit));
    }
  }

 private:
  [[noreturn]] void unknown(const std::string& spath, const std::string& dpath, const toml::node& node) {
    const auto dot = spath.rfind('.');
    std::string parent = dot == std::string::npos ? "" : spath.substr(0, dot);
    auto allowed = schema_.children(parent);
    throw InputError(fmt::format("{}{}: unknown key '{}'; allowed {}: {}", file_, where(node), dpath,
                                 parent.empty() ? "top-level keys" : "keys in [" + parent + "]",
                                 allowed.empty() ? "none" : fmt::format("{}", fmt::join(allowed, ", "))));
  }

  [[noreturn]] void wrong_type(const KeySpec& spec, const toml::node& node, const std::string& dpath) {
    bad(spec, node, dpath,
        fmt::format("wrong type ({}, expected {})", type_name(node), to_string(spec.type)));
  }

  [[noreturn]] void bad(const KeySpec& spec, const toml::node& node, const std::string& dpath,
                        const std::string& why) {
    throw InputError(fmt::format("{}{}: key '{}' = {}: {}; allowed: {}{}", file_, where(node), dpath,
                                 node_text(node), why, spec.allowed_text(),
                                 spec.unit.empty() ? "" : " (unit " + spec.unit + ")"));
  }

  void number_bounds(const KeySpec& spec, const toml::node& node, const std::string& dpath, double v) {
    if (!std::isfinite(v)) bad(spec, node, dpath, "not a finite number");
    if (spec.min && (v < *spec.min || (spec.min_exclusive && v == *spec.min)))
      bad(spec, node, dpath, "out of range");
    if (spec.max && (v > *spec.max || (spec.max_exclusive && v == *spec.max)))
      bad(spec, node, dpath, "out of range");
  }

  void check(const KeySpec& spec, const toml::node& node, const std::string& dpath) {
    switch (spec.type) {
      case KeyType::real:
        if (!node.is_number()) wrong_type(spec, node, dpath);
        number_bounds(spec, node, dpath, node.value<double>().value());
        break;
      case KeyType::integer:
        if (!node.is_integer()) wrong_type(spec, node, dpath);
        number_bounds(spec, node, dpath, static_cast<double>(node.value<long>().value()));
        break;
      case KeyType::boolean:
        if (!node.is_boolean()) wrong_type(spec, node, dpath);
        break;
      case KeyType::string: {
        if (!node.is_string()) wrong_type(spec, node, dpath);
        const std::string v = node.value<std::string>().value();
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end())
          bad(spec, node, dpath, "not an allowed value");
        if (spec.file_name && !is_file_name_token(v)) bad(spec, node, dpath, "not a plain file name");
        break;
      }
      case KeyType::real_array: {
        const auto* arr = node.as_array();
        if (!arr) bad(spec, node, dpath, "expected an array of reals");
        if (spec.array_size && arr->size() != *spec.array_size)
          bad(spec, node, dpath, fmt::format("expected {} entries, got {}", *spec.array_size, arr->size()));
        for (const auto& e : *arr) {
          if (!e.is_number()) bad(spec, node, dpath, "expected an array of reals");
          number_bounds(spec, node, dpath, e.value<double>().value());
        }
        break;
      }
      case KeyType::string_array: {
        const auto* arr = node.as_array();
        if (!arr) bad(spec, node, dpath, "expected an array of strings");
        for (const auto& e : *arr) {
          if (!e.is_string()) bad(spec, node, dpath, "expected an array of strings");
          if (!spec.choices.empty()) {
            const std::string v = e.value<std::string>().value();
            if (std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end())
              bad(spec, node, dpath, fmt::format("entry \"{}\" is not an allowed value", v));
          }
        }
        break;
      }
      case KeyType::table_array:
        if (!node.is_array_of_tables()) bad(spec, node, dpath, "expected [[" + spec.path + "]] tables");
        break;
    }
  }

  const CaseSchema& schema_;
  std::string file_;
};

/// Looks up a dotted key ("a.b.c") below a table.
const toml::node* lookup(const toml::table* t, const std::string& key) {
  if (!t) return nullptr;
  return t->at_path(key).node();
}

}  // namespace

CaseNode::CaseNode(std::shared_ptr<const Context> ctx, const toml::table* table, std::string schema_prefix,
                   std::string display_prefix)
    : ctx_(std::move(ctx)),
      table_(table),
      schema_prefix_(std::move(schema_prefix)),
      display_prefix_(std::move(display_prefix)) {}

const std::filesystem::path& CaseNode::file() const {
  return ctx_->file;
}

std::string CaseNode::display_path(const std::string& key) const {
  return display_prefix_ + key;
}

const KeySpec& CaseNode::spec(const std::string& key) const {
  const KeySpec* s = ctx_->schema->find(schema_prefix_ + key);
  if (!s) throw std::logic_error("case key '" + schema_prefix_ + key + "' read but never declared");
  return *s;
}

bool CaseNode::has(const std::string& key) const {
  (void)spec(key);
  return lookup(table_, key) != nullptr;
}

std::string CaseNode::value_text(const std::string& key) const {
  const toml::node* n = lookup(table_, key);
  return n ? node_text(*n) : std::string("(absent)");
}

void CaseNode::fail(const std::string& key, const std::string& message) const {
  const toml::node* n = lookup(table_, key);
  throw InputError(fmt::format("{}{}: key '{}' = {}: {}", ctx_->file.string(), n ? where(*n) : "",
                               display_path(key), value_text(key), message));
}

void CaseNode::require(const std::string& key, const std::string& because) const {
  if (lookup(table_, key)) return;
  const KeySpec& s = spec(key);
  throw InputError(fmt::format("{}: key '{}' is required {} ({}{})", ctx_->file.string(), display_path(key),
                               because, s.description, s.unit.empty() ? "" : ", unit " + s.unit));
}

namespace {
template <typename T>
T default_or_throw(const KeySpec& s, const std::string& file, const std::string& dpath) {
  if (const T* v = std::get_if<T>(&s.default_value)) return *v;
  throw InputError(fmt::format("{}: key '{}' is required ({}{})", file, dpath, s.description,
                               s.unit.empty() ? "" : ", unit " + s.unit));
}
}  // namespace

double CaseNode::real(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) return n->value<double>().value();
  return default_or_throw<double>(s, ctx_->file.string(), display_path(key));
}

long CaseNode::integer(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) return n->value<long>().value();
  return default_or_throw<long>(s, ctx_->file.string(), display_path(key));
}

bool CaseNode::boolean(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) return n->value<bool>().value();
  return default_or_throw<bool>(s, ctx_->file.string(), display_path(key));
}

std::string CaseNode::string(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) return n->value<std::string>().value();
  return default_or_throw<std::string>(s, ctx_->file.string(), display_path(key));
}

std::vector<double> CaseNode::reals(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) {
    std::vector<double> out;
    for (const auto& e : *n->as_array()) out.push_back(e.value<double>().value());
    return out;
  }
  return default_or_throw<std::vector<double>>(s, ctx_->file.string(), display_path(key));
}

std::vector<std::string> CaseNode::strings(const std::string& key) const {
  const KeySpec& s = spec(key);
  if (const toml::node* n = lookup(table_, key)) {
    std::vector<std::string> out;
    for (const auto& e : *n->as_array()) out.push_back(e.value<std::string>().value());
    return out;
  }
  return default_or_throw<std::vector<std::string>>(s, ctx_->file.string(), display_path(key));
}

std::vector<CaseNode> CaseNode::tables(const std::string& key) const {
  (void)spec(key);
  std::vector<CaseNode> out;
  const toml::node* n = lookup(table_, key);
  if (!n) return out;
  const auto& arr = *n->as_array();
  for (std::size_t i = 0; i < arr.size(); ++i)
    out.push_back(CaseNode(ctx_, arr[i].as_table(), schema_prefix_ + key + "[].",
                           fmt::format("{}{}[{}].", display_prefix_, key, i + 1)));
  return out;
}

std::filesystem::path CaseNode::path(const std::string& key) const {
  std::filesystem::path p = string(key);
  if (p.is_relative()) p = ctx_->base_dir / p;
  return p.lexically_normal();
}

CaseFile CaseFile::parse(const std::string& text, const std::string& name, const CaseSchema& schema,
                         const std::filesystem::path& base_dir) {
  auto ctx = std::make_shared<Context>();
  ctx->schema = std::make_shared<const CaseSchema>(schema);
  ctx->file = name;
  ctx->base_dir = base_dir;
  try {
    ctx->root = std::make_shared<toml::table>(toml::parse(text, name));
  } catch (const toml::parse_error& e) {
    throw InputError(malformed_message(text, name, e));
  }
  Validator(schema, name).table(*ctx->root, "", "");
  const toml::table* root = ctx->root.get();
  return CaseFile(std::move(ctx), root, "", "");
}

CaseFile CaseFile::load(const std::filesystem::path& file, const CaseSchema& schema) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open case file", file.string()));
  std::stringstream buf;
  buf << in.rdbuf();
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return parse(buf.str(), file.string(), schema, dir);
}

std::string CaseFile::choice_before_schema(const std::string& text, const std::string& name,
                                           const std::string& key, const std::vector<std::string>& choices) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(malformed_message(text, name, e));
  }
  const std::string allowed = fmt::format("one of: {}", fmt::join(choices, ", "));
  const toml::node* n = root.at_path(key).node();
  if (!n) throw InputError(fmt::format("{}: missing required key '{}'; allowed: {}", name, key, allowed));
  if (!n->is_string())
    throw InputError(fmt::format("{}{}: key '{}' = {}: wrong type ({}, expected string); allowed: {}", name,
                                 where(*n), key, node_text(*n), type_name(*n), allowed));
  const std::string v = n->value<std::string>().value();
  if (std::find(choices.begin(), choices.end(), v) == choices.end())
    throw InputError(fmt::format("{}{}: key '{}' = {}: not an allowed value; allowed: {}", name, where(*n),
                                 key, node_text(*n), allowed));
  return v;
}

}  // namespace fsi
