#pragma once
// Triangle surface mesh as read from a file or generated: the data every shell
// model is built from. Plain data; readers fill it, solvers only read it.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace fsi::io {

struct TriMesh {
  std::vector<Vec3> nodes;                    // node coordinates (0-based index)
  std::vector<std::array<int, 3>> triangles;  // node indices, counter-clockwise about the normal
  std::vector<long> node_tags;                // original node ids of the source file (same length as nodes)
  std::vector<long> triangle_tags;  // element tags of the source file (same length as triangles), or empty
  /// Named groups (gmsh physical groups or mesher-defined): node sets for
  /// supports and point loads, edges for line loads, elements for pressure.
  std::map<std::string, std::vector<int>> node_groups;
  std::map<std::string, std::vector<std::array<int, 2>>> edge_groups;
  std::map<std::string, std::vector<int>> element_groups;
  std::string source;  // file name or generator description, for messages
};

/// Node `i` and triangle `e` as the source file names them (its tag), else the
/// 1-based position: for messages.
inline long node_tag(const TriMesh& m, std::size_t i) {
  return i < m.node_tags.size() ? m.node_tags[i] : static_cast<long>(i) + 1;
}
inline long triangle_tag(const TriMesh& m, std::size_t e) {
  return e < m.triangle_tags.size() ? m.triangle_tags[e] : static_cast<long>(e) + 1;
}

}  // namespace fsi::io
