#include "io/gmsh_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::io {

namespace {

namespace fs = std::filesystem;

/// Whitespace-separated tokens with the line each starts on; a token that
/// starts with '"' runs to the closing '"' (physical names may hold spaces).
class Tokens {
 public:
  Tokens(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  int line() {
    skip_space();
    return line_;
  }
  std::string next(const char* what, const std::string& section) {
    if (at_end())
      throw InputError(
          fmt::format("{}: line {}: unexpected end of file in {} section (expected {}); the file is "
                      "truncated",
                      file_, last_line_, section, what));
    const int l = line_;
    std::string t = next_raw();
    if (!t.empty() && t[0] == '$')
      throw InputError(
          fmt::format("{}: line {}: {} section ends early: expected {}, found '{}'; the section is "
                      "truncated or its counts are wrong",
                      file_, l, section, what, t));
    last_line_ = l;
    return t;
  }
  long integer(const char* what, const std::string& section) {
    const std::string t = next(what, section);
    long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      throw InputError(fmt::format("{}: line {}: {} section: expected an integer ({}), found '{}'", file_,
                                   last_line_, section, what, t));
    return v;
  }
  double real(const char* what, const std::string& section) {
    const std::string t = next(what, section);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size())
      throw InputError(fmt::format("{}: line {}: {} section: expected a number ({}), found '{}'", file_,
                                   last_line_, section, what, t));
    return v;
  }
  /// Consumes every remaining token on the line `l`.
  void skip_line(int l) {
    while (!at_end() && line() == l) next_raw();
  }
  /// Line of the last token returned by next/integer/real.
  int last_line() const { return last_line_; }
  const std::string& file() const { return file_; }

  std::string next_raw() {
    skip_space();
    if (pos_ < text_.size()) last_line_ = line_;
    const std::size_t start = pos_;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '"') ++pos_;
      return text_.substr(start, pos_ - start);
    }
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int last_line_ = 1;
};

/// Number of nodes of a gmsh element type (0: unknown type).
int nodes_of_type(long type) {
  static const std::map<long, int> n = {{1, 2},   {2, 3},   {3, 4},   {4, 4},   {5, 8},   {6, 6},   {7, 5},
                                        {8, 3},   {9, 6},   {10, 9},  {11, 10}, {12, 27}, {13, 18}, {14, 14},
                                        {15, 1},  {16, 8},  {17, 20}, {18, 15}, {19, 13}, {20, 9},  {21, 10},
                                        {22, 12}, {23, 15}, {24, 15}, {25, 21}, {26, 4},  {27, 5},  {28, 6},
                                        {29, 20}, {30, 35}, {31, 56}, {92, 64}, {93, 125}};
  const auto it = n.find(type);
  return it == n.end() ? 0 : it->second;
}

const char* type_name(long type) {
  switch (type) {
    case 3:
      return "4-node quadrangle";
    case 4:
      return "4-node tetrahedron";
    case 5:
      return "8-node hexahedron";
    case 6:
      return "6-node prism";
    case 7:
      return "5-node pyramid";
    case 8:
      return "3-node second-order line";
    case 9:
      return "6-node second-order triangle";
    case 10:
      return "9-node second-order quadrangle";
    case 16:
      return "8-node second-order quadrangle";
    default:
      return "element";
  }
}

struct Element {
  long tag;
  int line;
  std::vector<long> nodes;  // node tags
};

struct Reader {
  Reader(std::string text, const std::string& name) : tok(std::move(text), name), file(name) {}
  Tokens tok;
  std::string file;
  std::map<std::pair<int, long>, std::string> names;              // (dim, physical tag) -> name
  std::map<std::pair<int, long>, std::vector<long>> entity_phys;  // (dim, entity tag) -> physical tags
  bool have_format = false;
  bool have_nodes = false;
  bool have_elements = false;
  int elements_line = 0;                             // line of the $Elements header
  std::unordered_map<long, std::size_t> node_index;  // node tag -> index in all_nodes
  std::vector<Vec3> all_nodes;
  std::vector<long> all_tags;
  std::vector<int> node_line;  // line each node tag was defined on
  // Elements with their physical tags, per dimension.
  std::vector<std::pair<Element, std::vector<long>>> points, lines, triangles;
  std::map<long, long> skipped;  // element type -> count

  void expect_end(const std::string& section) {
    const int l = tok.line();
    const std::string t = tok.at_end() ? std::string() : tok.next_raw();
    if (t != "$End" + section.substr(1)) {
      if (t.empty())  // report the last line that holds data
        throw InputError(
            fmt::format("{}: line {}: unexpected end of file after this line: {} section has no $End{}; the "
                        "file is truncated",
                        file, tok.last_line(), section, section.substr(1)));
      throw InputError(
          fmt::format("{}: line {}: {} section: expected $End{}, found '{}'; the section holds more "
                      "data than its counts say",
                      file, l, section, section.substr(1), t));
    }
  }

  void mesh_format() {
    const std::string s = "$MeshFormat";
    const std::string version = tok.next("version", s);
    const int l = tok.last_line();
    const long type = tok.integer("file-type", s);
    tok.integer("data-size", s);
    if (version != "4.1")
      throw InputError(
          fmt::format("{}: line {}: gmsh format version {} is not supported; only 4.1 ASCII is read. "
                      "Re-save with `gmsh -save -format msh41 FILE.geo` or Mesh.MshFileVersion = 4.1",
                      file, l, version));
    if (type != 0)
      throw InputError(
          fmt::format("{}: line {}: binary gmsh file (file-type {}) is not supported; only ASCII "
                      "(file-type 0) is read. Re-save with Mesh.Binary = 0",
                      file, l, type));
    expect_end(s);
    have_format = true;
  }

  void physical_names() {
    const std::string s = "$PhysicalNames";
    const long n = tok.integer("number of physical names", s);
    for (long i = 0; i < n; ++i) {
      const int dim = static_cast<int>(tok.integer("dimension", s));
      const long tag = tok.integer("physical tag", s);
      std::string name = tok.next("quoted name", s);
      if (name.size() < 2 || name.front() != '"' || name.back() != '"')
        throw InputError(
            fmt::format("{}: line {}: $PhysicalNames: expected a name in double quotes, found {}", file,
                        tok.last_line(), name));
      names[{dim, tag}] = name.substr(1, name.size() - 2);
    }
    expect_end(s);
  }

  void entities() {
    const std::string s = "$Entities";
    long count[4];
    for (long& c : count) c = tok.integer("number of entities", s);
    for (int dim = 0; dim < 4; ++dim) {
      for (long i = 0; i < count[dim]; ++i) {
        const long tag = tok.integer("entity tag", s);
        const int ncoord = dim == 0 ? 3 : 6;
        for (int k = 0; k < ncoord; ++k) tok.real("entity coordinates", s);
        const long nphys = tok.integer("number of physical tags", s);
        if (nphys < 0)
          throw InputError(fmt::format("{}: line {}: $Entities: negative number of physical tags {}", file,
                                       tok.last_line(), nphys));
        std::vector<long> phys;
        for (long k = 0; k < nphys; ++k) phys.push_back(tok.integer("physical tag", s));
        if (dim > 0) {
          const long nbound = tok.integer("number of bounding entities", s);
          for (long k = 0; k < nbound; ++k) tok.integer("bounding entity tag", s);
        }
        entity_phys[{dim, tag}] = std::move(phys);
      }
    }
    expect_end(s);
  }

  void nodes() {
    const std::string s = "$Nodes";
    const long nblocks = tok.integer("number of entity blocks", s);
    const long nnodes = tok.integer("number of nodes", s);
    tok.integer("minimum node tag", s);
    tok.integer("maximum node tag", s);
    long total = 0;
    for (long b = 0; b < nblocks; ++b) {
      const long dim = tok.integer("entity dimension", s);
      tok.integer("entity tag", s);
      const long parametric = tok.integer("parametric flag", s);
      const long n = tok.integer("number of nodes in block", s);
      std::vector<std::pair<long, int>> tags;
      for (long i = 0; i < n; ++i) {
        const long t = tok.integer("node tag", s);
        tags.emplace_back(t, tok.last_line());
      }
      for (long i = 0; i < n; ++i) {
        Vec3 x;
        for (int k = 0; k < 3; ++k) {
          x[k] = tok.real("node coordinate", s);
          if (!std::isfinite(x[k]))
            throw InputError(
                fmt::format("{}: line {}: $Nodes: node {}: coordinate {} = {} is not a finite number", file,
                            tok.last_line(), tags[i].first, "xyz"[k], x[k]));
        }
        if (parametric == 1)
          for (long k = 0; k < dim; ++k) tok.real("parametric coordinate", s);
        const auto [t, line] = tags[i];
        if (const auto it = node_index.find(t); it != node_index.end())
          throw InputError(
              fmt::format("{}: line {}: $Nodes: duplicate node tag {} (first defined on line {})", file, line,
                          t, node_line[it->second]));
        node_index[t] = all_nodes.size();
        all_nodes.push_back(x);
        all_tags.push_back(t);
        node_line.push_back(line);
      }
      total += n;
    }
    if (total != nnodes)
      throw InputError(fmt::format("{}: line {}: $Nodes: header says {} nodes, the blocks hold {}", file,
                                   tok.line(), nnodes, total));
    expect_end(s);
    have_nodes = true;
  }

  void elements() {
    const std::string s = "$Elements";
    const long nblocks = tok.integer("number of entity blocks", s);
    const long nelem = tok.integer("number of elements", s);
    tok.integer("minimum element tag", s);
    tok.integer("maximum element tag", s);
    long total = 0;
    for (long b = 0; b < nblocks; ++b) {
      const int dim = static_cast<int>(tok.integer("entity dimension", s));
      const long entity = tok.integer("entity tag", s);
      const long type = tok.integer("element type", s);
      const int block_line = tok.last_line();
      const long n = tok.integer("number of elements in block", s);
      std::vector<long> phys;
      if (const auto it = entity_phys.find({dim, entity}); it != entity_phys.end()) phys = it->second;
      const int nn = nodes_of_type(type);
      const bool keep = type == 1 || type == 2 || type == 15;
      if (!keep) {
        if (skipped[type] == 0)
          log::warn(
              "{}: line {}: skipping elements of type {} ({}); only triangles (2), lines (1) and points "
              "(15) are read",
              file, block_line, type, type_name(type));
        skipped[type] += n;
      }
      for (long i = 0; i < n; ++i) {
        Element e;
        e.tag = tok.integer("element tag", s);
        e.line = tok.last_line();
        if (nn == 0) {  // unknown type: gmsh writes one element per line
          tok.skip_line(e.line);
          continue;
        }
        for (int k = 0; k < nn; ++k) e.nodes.push_back(tok.integer("element node tag", s));
        if (!keep) continue;
        for (const long t : e.nodes)
          if (!node_index.count(t))
            throw InputError(
                fmt::format("{}: line {}: element {} refers to node {}, which $Nodes does not define", file,
                            e.line, e.tag, t));
        auto& list = type == 2 ? triangles : type == 1 ? lines : points;
        list.emplace_back(std::move(e), phys);
      }
      total += n;
    }
    if (total != nelem)
      throw InputError(fmt::format("{}: line {}: $Elements: header says {} elements, the blocks hold {}",
                                   file, tok.line(), nelem, total));
    expect_end(s);
    have_elements = true;
  }

  void skip_section(const std::string& section) {
    const std::string end = "$End" + section.substr(1);
    const int l = tok.line();
    while (!tok.at_end())
      if (tok.next_raw() == end) return;
    throw InputError(
        fmt::format("{}: line {}: section {} has no {}; the file is truncated", file, l, section, end));
  }

  std::string group_name(int dim, long tag) const {
    const auto it = names.find({dim, tag});
    return it == names.end() ? std::to_string(tag) : it->second;
  }

  TriMesh build() {
    if (!have_format) throw InputError(fmt::format("{}: no $MeshFormat section; not a gmsh .msh file", file));
    if (!have_nodes) throw InputError(fmt::format("{}: no $Nodes section", file));
    if (!have_elements) throw InputError(fmt::format("{}: no $Elements section", file));
    if (triangles.empty()) {
      std::vector<std::string> held;
      const auto count = [](std::size_t n, const char* one) {
        return fmt::format("{} {}{}", n, one, n == 1 ? "" : "s");
      };
      if (!lines.empty()) held.push_back(count(lines.size(), "line") + " (type 1)");
      if (!points.empty()) held.push_back(count(points.size(), "point") + " (type 15)");
      for (const auto& [type, n] : skipped)
        held.push_back(fmt::format("{} of type {} ({}, not read)", n, type, type_name(type)));
      std::string what = "no elements";
      for (std::size_t k = 0; k < held.size(); ++k)
        what = (k == 0 ? "" : what + (k + 1 == held.size() ? " and " : ", ")) + held[k];
      throw InputError(fmt::format(
          "{}: line {}: the $Elements section holds {} but no 3-node triangles; a shell mesh needs 3-node "
          "triangles (type 2): re-mesh the surface with triangles (gmsh: Mesh.RecombineAll = 0, "
          "Mesh.ElementOrder = 1)",
          file, elements_line, what));
    }
    std::stable_sort(triangles.begin(), triangles.end(),
                     [](const auto& a, const auto& b) { return a.first.tag < b.first.tag; });
    for (std::size_t i = 1; i < triangles.size(); ++i)
      if (triangles[i].first.tag == triangles[i - 1].first.tag)
        throw InputError(fmt::format("{}: line {}: duplicate triangle tag {} (also on line {})", file,
                                     triangles[i].first.line, triangles[i].first.tag,
                                     triangles[i - 1].first.line));

    // Keep the nodes the triangles use, in the order of the file.
    std::vector<int> used(all_nodes.size(), 0);
    for (const auto& [e, phys] : triangles)
      for (const long t : e.nodes) used[node_index.at(t)] = 1;
    std::vector<int> new_index(all_nodes.size(), -1);
    TriMesh m;
    m.source = file;
    for (std::size_t i = 0; i < all_nodes.size(); ++i)
      if (used[i]) {
        new_index[i] = static_cast<int>(m.nodes.size());
        m.nodes.push_back(all_nodes[i]);
        m.node_tags.push_back(all_tags[i]);
      }
    if (m.nodes.size() < all_nodes.size())
      log::warn("{}: {} of {} nodes belong to no triangle and are dropped", file,
                all_nodes.size() - m.nodes.size(), all_nodes.size());

    auto index_of = [&](const Element& e, long tag, const std::string& group) {
      const int k = new_index[node_index.at(tag)];
      if (k < 0)
        throw InputError(
            fmt::format("{}: line {}: physical group '{}' holds node {} (element {}), which belongs to "
                        "no triangle; a shell model has no degrees of freedom there",
                        file, e.line, group, tag, e.tag));
      return k;
    };

    std::map<std::string, std::set<int>> node_sets;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const auto& [e, phys] = triangles[i];
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) t[k] = new_index[node_index.at(e.nodes[k])];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        throw InputError(fmt::format("{}: line {}: triangle {} repeats a node ({} {} {})", file, e.line,
                                     e.tag, e.nodes[0], e.nodes[1], e.nodes[2]));
      m.triangles.push_back(t);
      m.triangle_tags.push_back(e.tag);
      for (const long p : phys) {
        const std::string g = group_name(2, p);
        m.element_groups[g].push_back(static_cast<int>(i));
        node_sets[g].insert(t.begin(), t.end());
      }
    }
    for (const auto& [e, phys] : lines)
      for (const long p : phys) {
        const std::string g = group_name(1, p);
        const std::array<int, 2> edge{index_of(e, e.nodes[0], g), index_of(e, e.nodes[1], g)};
        m.edge_groups[g].push_back(edge);
        node_sets[g].insert(edge.begin(), edge.end());
      }
    for (const auto& [e, phys] : points)
      for (const long p : phys) {
        const std::string g = group_name(0, p);
        node_sets[g].insert(index_of(e, e.nodes[0], g));
      }
    for (auto& [g, set] : node_sets) m.node_groups[g] = std::vector<int>(set.begin(), set.end());
    // A named physical group with no elements is most likely a mistake in the .geo file.
    for (const auto& [key, name] : names)
      if (!node_sets.count(name))
        log::warn("{}: physical group '{}' (dimension {}, tag {}) has no elements of a type that is read",
                  file, name, key.first, key.second);
    log::debug("{}: {} nodes, {} triangles, {} node groups, {} edge groups, {} element groups", file,
               m.nodes.size(), m.triangles.size(), m.node_groups.size(), m.edge_groups.size(),
               m.element_groups.size());
    return m;
  }
};

}  // namespace

TriMesh read_gmsh(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!fs::exists(file) || !in)
    throw InputError(fmt::format("{}: mesh file not found or not readable", name));
  std::stringstream ss;
  ss << in.rdbuf();
  Reader r(ss.str(), name);
  while (!r.tok.at_end()) {
    const int l = r.tok.line();
    const std::string section = r.tok.next_raw();
    if (section.empty() || section[0] != '$')
      throw InputError(
          fmt::format("{}: line {}: expected a section header such as $Nodes, found '{}'", name, l, section));
    if (!r.have_format && section != "$MeshFormat")
      throw InputError(fmt::format(
          "{}: line {}: the file does not start with $MeshFormat; not a gmsh .msh file", name, l));
    if (section == "$MeshFormat")
      r.mesh_format();
    else if (section == "$PhysicalNames")
      r.physical_names();
    else if (section == "$Entities")
      r.entities();
    else if (section == "$Nodes")
      r.nodes();
    else if (section == "$Elements") {
      if (!r.have_nodes) throw InputError(fmt::format("{}: line {}: $Elements comes before $Nodes", name, l));
      r.elements_line = l;
      r.elements();
    } else {
      r.skip_section(section);
    }
  }
  return r.build();
}

}  // namespace fsi::io
