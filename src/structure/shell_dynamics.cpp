#include "structure/shell_dynamics.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "structure/loads.hpp"
#include "structure/shell_model.hpp"

namespace fsi::structure {

namespace {

constexpr int kConfigPerNode = 12;

Mat3 rotation_of(const VecX& q, int node) {
  return Eigen::Map<const Mat3>(q.data() + static_cast<Eigen::Index>(node) * kConfigPerNode + 3);
}

// The translational part of q is the displacement u = x − X (not the position):
// differences of nearby displacements keep their precision far from the origin.
Vec3 displacement_of(const VecX& q, int node) {
  return q.segment<3>(static_cast<Eigen::Index>(node) * kConfigPerNode);
}

}  // namespace

double LoadHistory::operator()(double t) const {
  switch (type) {
    case Type::constant:
      return 1.0;
    case Type::step:
      return t >= 0.0 ? 1.0 : 0.0;
    case Type::ramp:
      return t <= 0.0 ? 0.0 : std::min(t / ramp_time, 1.0);
    case Type::sine:
      return std::sin(2.0 * std::numbers::pi * frequency * t + phase);
  }
  return 1.0;
}

void validate(const LoadHistory& h, const std::string& where) {
  if (h.type == LoadHistory::Type::ramp && !(h.ramp_time > 0.0 && std::isfinite(h.ramp_time)))
    throw InputError(fmt::format("{}: ramp_time = {} is not allowed; a ramp needs a finite ramp_time > 0 [s]",
                                 where, h.ramp_time));
  if (h.type == LoadHistory::Type::sine && !(h.frequency > 0.0 && std::isfinite(h.frequency)))
    throw InputError(fmt::format(
        "{}: frequency = {} is not allowed; a sine needs a finite frequency > 0 [Hz]", where, h.frequency));
  if (!std::isfinite(h.phase))
    throw InputError(fmt::format("{}: phase = {} is not allowed; it must be finite", where, h.phase));
}

ShellDynamics::ShellDynamics(ShellModel& model, std::shared_ptr<const BaseMotion> motion,
                             const ShellDynamicsOptions& options, const LoadSet* loads)
    : model_(model),
      motion_(motion ? std::move(motion) : std::make_shared<NoMotion>()),
      options_(options),
      solver_(SparseSolver::Kind::lu, "dynamic tangent") {
  if (!model_.finalized())
    throw InputError("shell dynamics: the model must be finalized (constraints numbered) first");
  if (model_.has_nonzero_prescribed())
    throw InputError(
        "shell dynamics: prescribed non-zero [[bc]] values are not supported; prescribe the support motion "
        "with [motion] instead");
  if (!(options_.drilling_inertia >= 0.0) || !std::isfinite(options_.drilling_inertia))
    throw InputError(fmt::format("shell dynamics: drilling_inertia = {} is not allowed; it must be >= 0",
                                 options_.drilling_inertia));
  if (motion_->type() == "flap")
    throw InputError(
        "shell dynamics: motion type \"flap\" is not available yet: its moving-frame load (seed eqs. "
        "25-26) omits the centripetal and Coriolis terms of the rotating support frame, and the absolute "
        "frame cannot prescribe a rotation to check it against; use \"plunge\" or \"none\"");
  validate(options_.load_history, "shell dynamics: load history");
  validate(options_.factor_reuse, "shell dynamics: factor reuse");
  f_ext_ = VecX::Zero(model_.num_equations());
  if (loads) {
    if (loads->has_follower())
      throw InputError(
          "shell dynamics: follower pressure is not supported in dynamic cases; use dead loads (follower = "
          "false)");
    f_ext_ = model_.reduce(loads->reference_full());
  }
  const auto& mesh = model_.mesh();
  inertia_.reserve(mesh.triangles.size());
  normal0_.reserve(mesh.triangles.size());
  for (const auto& tri : mesh.triangles) {
    const std::array<Vec3, 3> X{mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]};
    inertia_.emplace_back(X, model_.section(), options_.inertia);
    normal0_.push_back(inertia_.back().initial().R0.col(2));
  }
  k_asm_ = model_.assembler();
  m_asm_ = model_.assembler();
  c_asm_ = model_.assembler();
}

int ShellDynamics::num_unknowns() const {
  return model_.num_equations();
}

VecX ShellDynamics::reference_configuration() const {
  const int nn = model_.num_nodes();
  VecX q(static_cast<Eigen::Index>(nn) * kConfigPerNode);
  for (int i = 0; i < nn; ++i) {
    q.segment<3>(i * kConfigPerNode).setZero();
    Eigen::Map<Mat3>(q.data() + i * kConfigPerNode + 3) = Mat3::Identity();
  }
  return q;
}

VecX ShellDynamics::configuration_of_model() const {
  VecX q = reference_configuration();
  for (int i = 0; i < model_.num_nodes(); ++i) {
    q.segment<3>(static_cast<Eigen::Index>(i) * kConfigPerNode) = model_.displacement(i);
    Eigen::Map<Mat3>(q.data() + static_cast<Eigen::Index>(i) * kConfigPerNode + 3) = model_.rotations()[i];
  }
  return q;
}

VecX ShellDynamics::retract(const VecX& q, const VecX& delta) const {
  VecX out = q;
  for (int i = 0; i < model_.num_nodes(); ++i) {
    Vec3 phi = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      const int eu = model_.equation(i, d);
      if (eu >= 0) out[i * kConfigPerNode + d] += delta[eu];
      const int er = model_.equation(i, 3 + d);
      if (er >= 0) phi[d] = delta[er];
    }
    if (phi.squaredNorm() > 0.0)
      Eigen::Map<Mat3>(out.data() + i * kConfigPerNode + 3) = rotation::exp_map(phi) * rotation_of(q, i);
  }
  return out;
}

VecX ShellDynamics::difference(const VecX& q_new, const VecX& q_old, SparseMatrix* jacobian) const {
  const int n = num_unknowns();
  VecX d = VecX::Zero(n);
  std::vector<Eigen::Triplet<double>> trip;
  if (jacobian) trip.reserve(static_cast<std::size_t>(n) * 3);
  for (int i = 0; i < model_.num_nodes(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const int eu = model_.equation(i, c);
      if (eu < 0) continue;
      d[eu] = q_new[i * kConfigPerNode + c] - q_old[i * kConfigPerNode + c];
      if (jacobian) trip.emplace_back(eu, eu, 1.0);
    }
    int er[3];
    bool any = false;
    for (int c = 0; c < 3; ++c) {
      er[c] = model_.equation(i, 3 + c);
      any = any || er[c] >= 0;
    }
    if (!any) continue;
    // Step's incremental rotation vector d = log(R_new R_oldᵀ); δd = T_s⁻¹(d) δΔ (hht.hpp).
    const Vec3 th = rotation::log_map(rotation_of(q_new, i) * rotation_of(q_old, i).transpose());
    const Mat3 ti = rotation::tangent_inverse(th);
    for (int r = 0; r < 3; ++r) {
      if (er[r] < 0) continue;
      d[er[r]] = th[r];
      if (jacobian)
        for (int c = 0; c < 3; ++c)
          if (er[c] >= 0) trip.emplace_back(er[r], er[c], ti(r, c));
    }
  }
  if (jacobian) {
    jacobian->resize(n, n);
    jacobian->setFromTriplets(trip.begin(), trip.end());
  }
  return d;
}

void ShellDynamics::unpack(const VecX& q, const VecX* v, const VecX* a, double t,
                           std::vector<NodeKinematics>& s) const {
  const int nn = model_.num_nodes();
  s.resize(nn);
  const bool absolute = options_.frame == MotionFrame::absolute;
  const Vec3 up = absolute ? motion_->displacement(t) : Vec3::Zero();
  const Vec3 vp = absolute ? motion_->velocity(t) : Vec3::Zero();
  const Vec3 ap = absolute ? motion_->acceleration(t) : Vec3::Zero();
  for (int i = 0; i < nn; ++i) {
    NodeKinematics& k = s[i];
    k.u = displacement_of(q, i);
    k.r = rotation_of(q, i);
    for (int c = 0; c < 3; ++c) {
      const int eu = model_.equation(i, c);
      if (eu >= 0) {
        k.v[c] = v ? (*v)[eu] : 0.0;
        k.a[c] = a ? (*a)[eu] : 0.0;
      } else {
        // Constrained: at rest in the support frame; following the support in the absolute frame.
        k.u[c] = up[c];
        k.v[c] = vp[c];
        k.a[c] = ap[c];
      }
      const int er = model_.equation(i, 3 + c);
      k.w[c] = (er >= 0 && v) ? (*v)[er] : 0.0;
      k.alpha[c] = (er >= 0 && a) ? (*a)[er] : 0.0;
    }
    k.x = model_.mesh().nodes[i] + k.u;
  }
}

ElementKinematics ShellDynamics::element_kinematics(int e, const std::vector<NodeKinematics>& s) const {
  const auto& tri = model_.mesh().triangles[e];
  ElementKinematics k;
  for (int j = 0; j < 3; ++j) {
    const NodeKinematics& n = s[tri[j]];
    k.x[j] = n.x;
    k.velocity[j] = n.v;
    k.acceleration[j] = n.a;
    k.angular_velocity[j] = n.w;
    k.angular_acceleration[j] = n.alpha;
  }
  return k;
}

// seed eqs. 19-26 (Cho, Lee, Shin & Lee 2019): f_Km = f_k + M a_m, M, C_k, with the
// CR OPT-DKT internal force and tangent (seed eqs. 6-13) of the model's elements.
void ShellDynamics::evaluate(const VecX& q, const VecX& v, const VecX& a, double t, bool tangents,
                             DynamicEvaluation& out) {
  const int n = num_unknowns();
  if (!q.allFinite() || !v.allFinite() || !a.allFinite())
    throw NumericalError(fmt::format("shell dynamics: non-finite state at t = {}", t));
  unpack(q, &v, &a, t, scratch_);
  const auto& s = scratch_;
  VecX f_int = VecX::Zero(n), f_in = VecX::Zero(n);
  if (tangents) {
    k_asm_.zero();
    m_asm_.zero();
    c_asm_.zero();
  }
  const bool moving = options_.frame == MotionFrame::moving && motion_->type() != "none";
  const bool lumped = options_.inertia.distribution == MassDistribution::lumped;
  const double kappa = options_.drilling_inertia * model_.section().rotary_inertia_per_area();
  const auto& mesh = model_.mesh();
  k_asm_.for_each_element([&](int e) {
    const auto& tri = mesh.triangles[e];
    // Positions relative to the element's first node, x_a − X_1 = (X_a − X_1) + u_a
    // (as ShellModel::element_state): the element is invariant to a common
    // translation, and the round-off stays ~ε h instead of ~ε |x| (issue 8 item 12).
    std::array<Vec3, 3> x;
    std::array<Mat3, 3> r;
    for (int j = 0; j < 3; ++j) {
      x[j] = (mesh.nodes[tri[j]] - mesh.nodes[tri[0]]) + s[tri[j]].u;
      r[j] = s[tri[j]].r;
    }
    Vec18 fi;
    Mat18 ki;
    model_.element(e).force_and_tangent(x, r, fi, ki);
    ElementKinematics kin = element_kinematics(e, s);
    kin.x = x;  // the inertia depends on positions through the element frame only
    Vec18 fk;
    Mat18 me, ce;
    inertia_[e].evaluate(kin, fk, me, ce);
    if (kappa > 0.0) {
      const Mat3 nn = normal0_[e] * normal0_[e].transpose();
      const double area = inertia_[e].area();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double w = lumped ? (i == j ? area / 3.0 : 0.0) : area * shape_product_integral(i, j);
          if (w == 0.0) continue;
          me.block<3, 3>(6 * i + 3, 6 * j + 3) += kappa * w * nn;
          fk.segment<3>(6 * i + 3) += kappa * w * nn * kin.angular_acceleration[j];
        }
    }
    if (moving) {
      const std::array<Vec3, 3> X{mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]};
      fk += me * element_frame_acceleration(*motion_, X, t);  // seed eqs. 24-26, sign: see header
    }
    if (!fi.allFinite() || !fk.allFinite())
      throw NumericalError(
          fmt::format("shell dynamics: element {} returned a non-finite force at t = {}", e + 1, t));
    k_asm_.add_vector(e, fi, f_int);
    k_asm_.add_vector(e, fk, f_in);
    if (tangents) {
      k_asm_.add_matrix(e, ki);
      m_asm_.add_matrix(e, me);
      c_asm_.add_matrix(e, ce);
    }
  });
  out.static_residual = f_int - options_.load_history(t) * f_ext_;
  if (!node_force_.empty()) {
    // Absolute axes → support frame (moving frame): f_rel = R_p(t)ᵀ f_abs.
    const Mat3 rt = options_.frame == MotionFrame::moving
                        ? Mat3(rotation::exp_map(motion_->rotation(t)).transpose())
                        : Mat3::Identity();
    for (int i = 0; i < model_.num_nodes(); ++i) {
      const Vec3 f = rt * node_force_[i];
      const Vec3 m = node_moment_.empty() ? Vec3::Zero() : Vec3(rt * node_moment_[i]);
      for (int c = 0; c < 3; ++c) {
        if (const int eu = model_.equation(i, c); eu >= 0) out.static_residual[eu] -= f[c];
        if (const int er = model_.equation(i, 3 + c); er >= 0) out.static_residual[er] -= m[c];
      }
    }
  }
  out.inertia_force = std::move(f_in);
  if (tangents) {
    out.stiffness = k_asm_.matrix();
    out.mass = m_asm_.matrix();
    if (options_.inertia.model == InertiaModel::corotational)
      out.gyroscopic = c_asm_.matrix();
    else
      out.gyroscopic.resize(0, 0);
    out.inertia_stiffness.resize(0, 0);
  }
}

void ShellDynamics::set_external_force(const std::vector<Vec3>& forces, const std::vector<Vec3>& moments) {
  const auto nn = static_cast<std::size_t>(model_.num_nodes());
  if (forces.size() != nn || (!moments.empty() && moments.size() != nn))
    throw InputError(fmt::format(
        "shell dynamics: external nodal loads need one force (and, if any, one moment) per node: got {} "
        "forces and {} moments for {} nodes",
        forces.size(), moments.size(), nn));
  for (std::size_t i = 0; i < nn; ++i)
    if (!forces[i].allFinite() || (!moments.empty() && !moments[i].allFinite()))
      throw InputError(fmt::format("shell dynamics: external nodal load at node {} is not finite", i + 1));
  node_force_ = forces;
  node_moment_ = moments;
}

std::vector<Vec3> ShellDynamics::absolute_velocities(const VecX& q, const VecX& v, double t) const {
  std::vector<NodeKinematics> s;
  unpack(q, &v, nullptr, t, s);
  if (options_.frame == MotionFrame::absolute) {
    std::vector<Vec3> out(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) out[i] = s[i].v;
    return out;
  }
  // ẋ_abs = R_p ẋ + ω_p × R_p (x − pivot) + u̇_p, from x_abs = pivot + R_p (x − pivot) + u_p.
  const Mat3 rp = rotation::exp_map(motion_->rotation(t));
  const Vec3 w = motion_->angular_velocity(t), vp = motion_->velocity(t), pivot = motion_->pivot();
  std::vector<Vec3> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = rp * s[i].v + w.cross(rp * (s[i].x - pivot)) + vp;
  return out;
}

VecX ShellDynamics::solve(const SparseMatrix& a, const VecX& b) {
  if (options_.reuse_factorization) return solver_.solve_reusing(a, b, options_.factor_reuse);
  solver_.factorize(a);
  return solver_.solve(b);
}

VecX ShellDynamics::initial_acceleration(const VecX& q0, const VecX& v0, double t0) {
  const int n = num_unknowns();
  DynamicEvaluation ev;
  evaluate(q0, v0, VecX::Zero(n), t0, true, ev);
  SparseMatrix m = ev.mass;
  const double dmax = m.diagonal().cwiseAbs().maxCoeff();
  if (!(dmax > 0.0)) throw NumericalError("shell dynamics: the mass matrix is zero (density 0?)");
  for (int i = 0; i < n; ++i)
    if (std::abs(m.coeff(i, i)) < 1e-10 * dmax) m.coeffRef(i, i) += dmax;
  const VecX rhs = -(ev.inertia_force + ev.static_residual);
  SparseSolver lu(SparseSolver::Kind::lu, "mass matrix (initial acceleration)");
  lu.factorize(m);
  return lu.solve(rhs);
}

VecX ShellDynamics::rigid_velocity(const Vec3& v0, const Vec3& omega, const Vec3& centre) const {
  VecX v = VecX::Zero(num_unknowns());
  for (int i = 0; i < model_.num_nodes(); ++i) {
    const Vec3 u = v0 + omega.cross(model_.mesh().nodes[i] - centre);
    for (int c = 0; c < 3; ++c) {
      if (model_.equation(i, c) >= 0) v[model_.equation(i, c)] = u[c];
      if (model_.equation(i, 3 + c) >= 0) v[model_.equation(i, 3 + c)] = omega[c];
    }
  }
  return v;
}

void ShellDynamics::absolute_state(const VecX& q, double t, std::vector<Vec3>& x,
                                   std::vector<Mat3>& r) const {
  std::vector<NodeKinematics> s;
  unpack(q, nullptr, nullptr, t, s);
  const int nn = model_.num_nodes();
  x.resize(nn);
  r.resize(nn);
  const bool moving = options_.frame == MotionFrame::moving;
  const Mat3 rp = rotation::exp_map(motion_->rotation(t));
  const Vec3 pivot = motion_->pivot(), up = motion_->displacement(t);
  for (int i = 0; i < nn; ++i) {
    if (moving) {
      x[i] = pivot + rp * (s[i].x - pivot) + up;
      r[i] = rp * s[i].r;
    } else {
      x[i] = s[i].x;
      r[i] = s[i].r;
    }
  }
}

std::vector<Vec3> ShellDynamics::absolute_displacements(const VecX& q, double t) const {
  std::vector<NodeKinematics> s;
  unpack(q, nullptr, nullptr, t, s);
  const int nn = model_.num_nodes();
  std::vector<Vec3> u(nn);
  if (options_.frame == MotionFrame::absolute) {
    for (int i = 0; i < nn; ++i) u[i] = s[i].u;
    return u;
  }
  // x_abs − X = R_p u + (R_p − I)(X − pivot) + u_p, without forming x_abs − X.
  const Mat3 rp = rotation::exp_map(motion_->rotation(t));
  const Mat3 rp_minus_i = rp - Mat3::Identity();
  const Vec3 pivot = motion_->pivot(), up = motion_->displacement(t);
  for (int i = 0; i < nn; ++i) u[i] = rp * s[i].u + rp_minus_i * (model_.mesh().nodes[i] - pivot) + up;
  return u;
}

std::vector<Vec3> ShellDynamics::relative_displacements(const VecX& q) const {
  std::vector<Vec3> u(model_.num_nodes());
  for (int i = 0; i < model_.num_nodes(); ++i) u[i] = displacement_of(q, i);
  return u;
}

// seed eqs. 14-15 (kinetic energy), plus the optional drilling inertia.
double ShellDynamics::kinetic_energy(const VecX& q, const VecX& v, double t) const {
  std::vector<NodeKinematics> s;
  unpack(q, &v, nullptr, t, s);
  const bool lumped = options_.inertia.distribution == MassDistribution::lumped;
  const double kappa = options_.drilling_inertia * model_.section().rotary_inertia_per_area();
  double k = 0.0;
  for (int e = 0; e < model_.num_elements(); ++e) {
    const ElementKinematics kin = element_kinematics(e, s);
    k += inertia_[e].kinetic_energy(kin);
    if (kappa > 0.0)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double w = lumped ? (i == j ? inertia_[e].area() / 3.0 : 0.0)
                                  : inertia_[e].area() * shape_product_integral(i, j);
          k += 0.5 * kappa * w * kin.angular_velocity[i].dot(normal0_[e]) *
               kin.angular_velocity[j].dot(normal0_[e]);
        }
  }
  return k;
}

void ShellDynamics::momentum(const VecX& q, const VecX& v, double t, Vec3& linear, Vec3& angular) const {
  std::vector<NodeKinematics> s;
  unpack(q, &v, nullptr, t, s);
  const bool lumped = options_.inertia.distribution == MassDistribution::lumped;
  const double m_rho = model_.section().mass_per_area();
  linear.setZero();
  angular.setZero();
  for (int e = 0; e < model_.num_elements(); ++e) {
    const ElementKinematics kin = element_kinematics(e, s);
    const double area = inertia_[e].area();
    const Mat3 J = inertia_[e].rotary_inertia(kin.x);
    for (int i = 0; i < 3; ++i) {
      linear += m_rho * area / 3.0 * kin.velocity[i];
      angular += area / 3.0 * (J * kin.angular_velocity[i]);
      for (int j = 0; j < 3; ++j) {
        const double w = lumped ? (i == j ? 1.0 / 3.0 : 0.0) : shape_product_integral(i, j);
        angular += m_rho * area * w * kin.x[i].cross(kin.velocity[j]);
      }
    }
  }
}

void ShellDynamics::matrices(const VecX& q, SparseMatrix& stiffness, SparseMatrix& mass) {
  const int n = num_unknowns();
  DynamicEvaluation ev;
  evaluate(q, VecX::Zero(n), VecX::Zero(n), 0.0, true, ev);
  stiffness = ev.stiffness;
  mass = ev.mass;
}

}  // namespace fsi::structure
