#include "structure/shell_model.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/rotation.hpp"
#include "structure/cr_shell.hpp"
#include "structure/opt_dkt.hpp"

namespace fsi::structure {

const char* dof_name(int dof) {
  static const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return dof >= 0 && dof < kDofsPerNode ? names[dof] : "?";
}

namespace {
/// Co-rotational wrapper (seed eqs. 6-13, cr_shell) around OPT-DKT (opt_dkt).
class CrOptDktElement final : public ModelElement {
 public:
  CrOptDktElement(const std::array<Vec3, 3>& X, const ShellSection& section)
      : cr_(X, std::make_unique<OptDkt>(CrShellTriangle::initial_frame(X).xy, section)) {}
  void force_and_tangent(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& r, Vec18& f,
                         Mat18& k) const override {
    cr_.force_and_tangent(x, r, f, k);
  }
  StressResultants resultants(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& r) const override {
    return cr_.resultants(x, r);
  }

 private:
  CrShellTriangle cr_;
};
}  // namespace

std::unique_ptr<ModelElement> make_cr_opt_dkt(const std::array<Vec3, 3>& X, const ShellSection& section) {
  return std::make_unique<CrOptDktElement>(X, section);
}

namespace {

template <typename Map>
std::string group_names(const Map& m) {
  std::string s;
  for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k;
  return s.empty() ? "(none)" : s;
}

std::vector<std::unique_ptr<ModelElement>> build_elements(const io::TriMesh& mesh,
                                                          const ShellSection& section) {
  std::vector<std::unique_ptr<ModelElement>> elements;
  elements.reserve(mesh.triangles.size());
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto& t = mesh.triangles[e];
    const std::array<Vec3, 3> X{mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]};
    // A zero-area triangle has no local frame: reject before the element sees it.
    const double a2 = (X[1] - X[0]).cross(X[2] - X[0]).norm();
    const double l2 =
        std::max({(X[1] - X[0]).squaredNorm(), (X[2] - X[1]).squaredNorm(), (X[0] - X[2]).squaredNorm()});
    if (!(a2 > 1e-12 * l2))  // 2A/ℓ² below 1e-12: degenerate to round-off of the coordinates
      throw InputError(
          fmt::format("{}: element {} (nodes {}, {}, {}) is degenerate (area {:.3g}, longest side {:.3g})",
                      mesh.source, io::triangle_tag(mesh, e), io::node_tag(mesh, t[0]),
                      io::node_tag(mesh, t[1]), io::node_tag(mesh, t[2]), 0.5 * a2, std::sqrt(l2)));
    try {
      elements.push_back(make_cr_opt_dkt(X, section));
    } catch (const InputError& err) {
      throw InputError(fmt::format("{}: element {}: {}", mesh.source, io::triangle_tag(mesh, e), err.what()));
    }
  }
  return elements;
}

}  // namespace

ShellModel::ShellModel(io::TriMesh mesh, std::shared_ptr<const ShellSection> section)
    : ShellModel(std::move(mesh), section, {}) {}

ShellModel::ShellModel(io::TriMesh mesh, std::shared_ptr<const ShellSection> section,
                       std::vector<std::unique_ptr<ModelElement>> elements)
    : mesh_(std::move(mesh)), section_(std::move(section)), elements_(std::move(elements)) {
  const int n = num_nodes();
  for (std::size_t e = 0; e < mesh_.triangles.size(); ++e)
    for (int a : mesh_.triangles[e])
      if (a < 0 || a >= n)
        throw InputError(fmt::format("{}: element {} refers to node {} but the mesh has {} nodes",
                                     mesh_.source, e + 1, a + 1, n));
  if (mesh_.triangles.empty()) throw InputError(fmt::format("{}: the mesh has no triangles", mesh_.source));
  if (elements_.empty()) {
    if (!section_) throw std::invalid_argument("ShellModel: a section is needed to build the elements");
    elements_ = build_elements(mesh_, *section_);
  }
  if (elements_.size() != mesh_.triangles.size())
    throw std::invalid_argument("ShellModel: one element per mesh triangle is needed");
  // a node that no triangle uses has no stiffness at all
  std::vector<char> used(n, 0);
  for (const auto& t : mesh_.triangles)
    for (int a : t) used[a] = 1;
  for (int i = 0; i < n; ++i)
    if (!used[i])
      throw InputError(fmt::format("{}: node {} belongs to no triangle (it would have no stiffness)",
                                   mesh_.source, i + 1));
  fixed_.assign(static_cast<std::size_t>(n) * kDofsPerNode, 0);
  prescribed_.assign(fixed_.size(), 0.0);
  eq_.assign(fixed_.size(), -1);
  reset();
}

ShellModel::ShellModel(ShellModel&&) noexcept = default;
ShellModel::~ShellModel() = default;

const std::vector<int>& ShellModel::node_group(const std::string& name) const {
  auto it = mesh_.node_groups.find(name);
  if (it == mesh_.node_groups.end())
    throw InputError(fmt::format("{}: no node group '{}'; node groups in the mesh: {}", mesh_.source, name,
                                 group_names(mesh_.node_groups)));
  return it->second;
}

const std::vector<std::array<int, 2>>& ShellModel::edge_group(const std::string& name) const {
  auto it = mesh_.edge_groups.find(name);
  if (it == mesh_.edge_groups.end())
    throw InputError(fmt::format("{}: no edge group '{}'; edge groups in the mesh: {}", mesh_.source, name,
                                 group_names(mesh_.edge_groups)));
  return it->second;
}

std::vector<int> ShellModel::element_group(const std::string& name) const {
  auto it = mesh_.element_groups.find(name);
  if (it != mesh_.element_groups.end()) return it->second;
  if (name == "surface" || name == "all") {
    std::vector<int> all(num_elements());
    for (int e = 0; e < num_elements(); ++e) all[e] = e;
    return all;
  }
  throw InputError(
      fmt::format("{}: no element group '{}'; element groups in the mesh: {} (\"all\" means every element)",
                  mesh_.source, name, group_names(mesh_.element_groups)));
}

std::vector<int> ShellModel::nodes_of_group(const std::string& name) const {
  if (auto it = mesh_.node_groups.find(name); it != mesh_.node_groups.end()) return it->second;
  std::set<int> s;
  if (auto it = mesh_.edge_groups.find(name); it != mesh_.edge_groups.end()) {
    for (const auto& ed : it->second) s.insert(ed.begin(), ed.end());
  } else if (auto it2 = mesh_.element_groups.find(name); it2 != mesh_.element_groups.end()) {
    for (int e : it2->second) s.insert(mesh_.triangles[e].begin(), mesh_.triangles[e].end());
  } else if (name == "all") {
    for (int i = 0; i < num_nodes(); ++i) s.insert(i);
  } else {
    std::set<std::string> names;
    for (const auto& [k, v] : mesh_.node_groups) names.insert(k);
    for (const auto& [k, v] : mesh_.edge_groups) names.insert(k);
    for (const auto& [k, v] : mesh_.element_groups) names.insert(k);
    std::string list;
    for (const auto& k : names) list += (list.empty() ? "" : ", ") + k;
    throw InputError(fmt::format("{}: no group '{}'; groups in the mesh: {}", mesh_.source, name,
                                 list.empty() ? "(none)" : list));
  }
  return {s.begin(), s.end()};
}

void ShellModel::fix(int node, int dof, double value) {
  if (finalized_) throw std::logic_error("ShellModel::fix after finalize()");
  if (node < 0 || node >= num_nodes() || dof < 0 || dof >= kDofsPerNode)
    throw std::out_of_range("ShellModel::fix: node or dof out of range");
  if (!std::isfinite(value))
    throw InputError(
        fmt::format("{}: prescribed {} at node {} is not finite", mesh_.source, dof_name(dof), node + 1));
  const std::size_t k = static_cast<std::size_t>(node) * kDofsPerNode + dof;
  if (fixed_[k] && prescribed_[k] != value)
    throw InputError(fmt::format("{}: node {} has two different prescribed values for {} ({:g} and {:g})",
                                 mesh_.source, node + 1, dof_name(dof), prescribed_[k], value));
  fixed_[k] = 1;
  prescribed_[k] = value;
}

bool ShellModel::is_fixed(int node, int dof) const {
  return fixed_[static_cast<std::size_t>(node) * kDofsPerNode + dof] != 0;
}

bool ShellModel::has_nonzero_prescribed() const {
  return std::any_of(prescribed_.begin(), prescribed_.end(), [](double v) { return v != 0.0; });
}

void ShellModel::finalize() {
  neq_ = 0;
  for (std::size_t k = 0; k < fixed_.size(); ++k) eq_[k] = fixed_[k] ? -1 : neq_++;
  if (neq_ == 0)
    throw InputError(
        fmt::format("{}: every degree of freedom is constrained; nothing to solve", mesh_.source));
  std::vector<std::vector<int>> dofs(mesh_.triangles.size());
  for (std::size_t e = 0; e < mesh_.triangles.size(); ++e) {
    dofs[e].reserve(18);
    for (int a : mesh_.triangles[e])
      for (int d = 0; d < kDofsPerNode; ++d) dofs[e].push_back(equation(a, d));
  }
  assembler_ = SparseAssembler(dofs, neq_);
  finalized_ = true;
  log::debug("{}: {} nodes, {} elements, {} equations, {} non-zeros, {} colours", mesh_.source, num_nodes(),
             num_elements(), neq_, assembler_.matrix().nonZeros(), assembler_.num_colours());
}

Vec3 ShellModel::rotation_vector(int node) const {
  return rotation::log_map(r_[node]);
}

// Positions relative to X of the element's first node, (X_a − X_1) + u_a: the CR
// element uses only differences of positions, and this keeps their round-off at
// ε·(element size) instead of ε·|x| (absolute coordinates). With |x| ≫ h the latter
// was the residual floor of Newton: |r| ~ ε |x| E t per DOF, measured growing in
// proportion to the distance of the mesh from the origin.
void ShellModel::element_state(int e, std::array<Vec3, 3>& x, std::array<Mat3, 3>& r) const {
  const auto& t = mesh_.triangles[e];
  const Vec3& origin = mesh_.nodes[t[0]];
  for (int a = 0; a < 3; ++a) {
    x[a] = (mesh_.nodes[t[a]] - origin) + u_[t[a]];
    r[a] = r_[t[a]];
  }
}

void ShellModel::apply_increment(const VecX& du) {
  if (du.size() != neq_) throw std::invalid_argument("ShellModel::apply_increment: wrong size");
  if (!du.allFinite())
    throw NumericalError(fmt::format("{}: Newton increment is not finite (NaN or Inf)", mesh_.source));
  for (int i = 0; i < num_nodes(); ++i) {
    Vec3 phi = Vec3::Zero();
    bool rot = false;
    for (int d = 0; d < 3; ++d) {
      const int g = equation(i, d);
      if (g >= 0) {
        u_[i][d] += du[g];
        x_[i][d] = mesh_.nodes[i][d] + u_[i][d];
      }
      const int h = equation(i, d + 3);
      if (h >= 0) {
        phi[d] = du[h];
        rot = true;
      }
    }
    if (rot) r_[i] = rotation::exp_map(phi) * r_[i];  // seed eq. 4: spatial (left) update
  }
}

void ShellModel::set_load_factor(double lambda) {
  for (int i = 0; i < num_nodes(); ++i) {
    Vec3 phi = Vec3::Zero();
    bool rot = false;
    for (int d = 0; d < 3; ++d) {
      const std::size_t k = static_cast<std::size_t>(i) * kDofsPerNode + d;
      if (fixed_[k]) {
        u_[i][d] = lambda * prescribed_[k];
        x_[i][d] = mesh_.nodes[i][d] + u_[i][d];
      }
      if (fixed_[k + 3] && prescribed_[k + 3] != 0.0) {
        phi[d] = (lambda - lambda_) * prescribed_[k + 3];
        rot = true;
      }
    }
    if (rot) r_[i] = rotation::exp_map(phi) * r_[i];
  }
  lambda_ = lambda;
}

void ShellModel::commit() {
  x_committed_ = x_;
  u_committed_ = u_;
  r_committed_ = r_;
  lambda_committed_ = lambda_;
}

void ShellModel::revert() {
  x_ = x_committed_;
  u_ = u_committed_;
  r_ = r_committed_;
  lambda_ = lambda_committed_;
}

void ShellModel::reset() {
  x_ = mesh_.nodes;
  u_.assign(mesh_.nodes.size(), Vec3::Zero());
  r_.assign(mesh_.nodes.size(), Mat3::Identity());
  lambda_ = 0.0;
  commit();
}

void ShellModel::for_each_element(const std::function<void(int)>& body, bool parallel) const {
  if (!finalized_) throw std::logic_error("ShellModel: finalize() before assembling");
  assembler_.for_each_element(body, parallel);
}

void ShellModel::assemble_internal(VecX& f, bool tangent) {
  if (!finalized_) throw std::logic_error("ShellModel: finalize() before assembling");
  f.setZero(neq_);
  if (tangent) assembler_.zero();
  assembler_.for_each_element([&](int e) {
    std::array<Vec3, 3> x;
    std::array<Mat3, 3> r;
    element_state(e, x, r);
    Vec18 fe;
    Mat18 ke;
    elements_[e]->force_and_tangent(x, r, fe, ke);
    if (!fe.allFinite() || (tangent && !ke.allFinite()))
      throw NumericalError(
          fmt::format("{}: element {} returned a non-finite internal force or tangent (NaN/Inf): "
                      "the element is probably inverted or the step is too large",
                      mesh_.source, e + 1));
    assembler_.add_vector(e, fe, f);
    if (tangent) assembler_.add_matrix(e, ke);
  });
}

VecX ShellModel::internal_force_full() const {
  VecX f = VecX::Zero(static_cast<Eigen::Index>(num_nodes()) * kDofsPerNode);
  for (int e = 0; e < num_elements(); ++e) {  // serial: nodes are shared across elements
    std::array<Vec3, 3> x;
    std::array<Mat3, 3> r;
    element_state(e, x, r);
    Vec18 fe;
    Mat18 ke;
    elements_[e]->force_and_tangent(x, r, fe, ke);
    const auto& t = mesh_.triangles[e];
    for (int a = 0; a < 3; ++a) f.segment<6>(6 * t[a]) += fe.segment<6>(6 * a);
  }
  return f;
}

VecX ShellModel::reduce(const VecX& full) const {
  VecX out = VecX::Zero(neq_);
  for (std::size_t k = 0; k < eq_.size(); ++k)
    if (eq_[k] >= 0) out[eq_[k]] = full[static_cast<Eigen::Index>(k)];
  return out;
}

StressResultants ShellModel::resultants(int e) const {
  std::array<Vec3, 3> x;
  std::array<Mat3, 3> r;
  element_state(e, x, r);
  return elements_[e]->resultants(x, r);
}

}  // namespace fsi::structure
