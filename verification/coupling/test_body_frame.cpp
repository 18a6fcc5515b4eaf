// The body-frame adapter of the structure (body_frame.hpp): a structure state that is
// exactly the rigid motion is zero in the body frame; body-frame loads reach the
// structure rotated into absolute axes; and on the plunging cantilever strip (the
// shell with its support moving, seed §3.3) the clamped root is at rest in the body
// frame while the tip shows the elastic lag.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "coupling/acceleration.hpp"
#include "coupling/body_frame.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/shell_participant.hpp"
#include "io/surface_mesher.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/shell_model.hpp"
#include "support/cantilever_strip.hpp"
#include "support/report.hpp"

using namespace fsi;
using namespace fsi::coupling;

namespace {

RigidMotion some_motion(double t) {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(0.3 * t, Vec3(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  m.translation = Vec3(0.1, -0.05, 0.2) * t;
  m.centre = Vec3(0.3, 0.1, 0.0);
  return m;
}

// A structure that returns the rigid motion itself (and records the loads it got).
class RigidStructure final : public CouplingParticipant {
 public:
  RigidStructure(std::vector<Vec3> x, double dt) : x_(std::move(x)), dt_(dt) {}
  VecX solve(const VecX& loads) override {
    received = loads;
    const RigidMotion m = some_motion(t_ + dt_);
    const Eigen::AngleAxisd aa(m.rotation);
    VecX out(6 * static_cast<Eigen::Index>(x_.size()));
    for (std::size_t a = 0; a < x_.size(); ++a) {
      out.segment<3>(6 * static_cast<Eigen::Index>(a)) = m.apply(x_[a]) - x_[a];
      out.segment<3>(6 * static_cast<Eigen::Index>(a) + 3) = aa.angle() * aa.axis();
    }
    return out;
  }
  void commit() override { t_ += dt_; }
  VecX received;

 private:
  std::vector<Vec3> x_;
  double dt_, t_ = 0.0;
};

}  // namespace

TEST(BodyFrame, RigidMotionIsZeroInTheBodyFrameAndLoadsAreRotated) {
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 2, 0.3)};
  RigidStructure rigid(x, 0.5);
  BodyFrameStructure body(rigid, x, some_motion, 0.0, 0.5);
  VecX loads = VecX::Zero(18);
  loads.segment<3>(6) = Vec3(1, 2, 3);
  loads.segment<3>(9) = Vec3(-1, 0, 4);
  for (int n = 0; n < 3; ++n) {
    const VecX state = body.solve(loads);
    // Rotation-matrix ↔ angle-axis and the composed rotations: a few ε of O(1) entries.
    EXPECT_LT(state.lpNorm<Eigen::Infinity>(), 1e-14) << "step " << n;
    const Mat3 r = some_motion(body.time() + 0.5).rotation;
    EXPECT_LT((rigid.received.segment<3>(6) - r * Vec3(1, 2, 3)).norm(), 1e-14);
    EXPECT_LT((rigid.received.segment<3>(9) - r * Vec3(-1, 0, 4)).norm(), 1e-14);
    body.commit();
  }
  EXPECT_THROW(BodyFrameStructure(rigid, x, some_motion, 0.0, 0.0), InputError);
  EXPECT_THROW(body.to_body(VecX::Zero(5), RigidMotion{}), InputError);
}

TEST(BodyFrame, PlungingCantileverRootIsAtRestAndTheTipLags) {
  const io::TriMesh mesh = fsi::testing::cantilever_strip_mesh();
  structure::ShellModel m = fsi::testing::cantilever_strip();
  const double z0 = 0.01, omega = 2.0 * std::numbers::pi * 5.0, dt = 1e-3;  // 5 Hz, below the ~9 Hz mode
  auto plunge = std::make_shared<structure::PlungeMotion>(z0, omega, 0.0, Vec3::UnitZ());
  structure::HhtOptions ho = fsi::testing::cantilever_strip_hht();
  ho.alpha = -0.05;
  ho.relative_tolerance = 1e-10;
  structure::ShellTimeStepper shell(m, plunge, {}, ho);
  shell.start();
  ShellParticipant absolute(shell, dt);
  const auto rigid = [&](double t) {
    RigidMotion r;
    r.translation = plunge->displacement(t);
    return r;
  };
  BodyFrameStructure body(absolute, mesh.nodes, rigid, 0.0, dt);
  const VecX zero = VecX::Zero(6 * absolute.node_count());
  double root = 0.0, tip = 0.0;
  const int tip_node = m.node_group("corner_11").front();
  for (int n = 0; n < 100; ++n) {
    const VecX s = body.solve(zero);
    body.commit();
    for (int a : m.node_group("xmin")) root = std::max(root, s.segment<3>(6 * a).norm());
    tip = std::max(tip, std::abs(s[6 * tip_node + 2]));
  }
  // The clamped root moves with the support: zero in the body frame up to the rounding
  // of u_abs − z(t) (|z| ≤ 1e-2: 1e-17).
  EXPECT_TRUE(fsi::testing::report_at_most("body frame: clamped root", "max |u_body|", root, 1e-15));
  // The tip is driven by the support's acceleration z0 ω² = 9.9 m/s²: an elastic
  // deflection of the order of z0 (ω below the first mode), not zero.
  EXPECT_GT(tip, 1e-4);
  fsi::testing::report("body frame: plunging strip", "max |w_tip,body| (m)", tip, 0.0, true);
}

// Issue 12 item 4: the fluid load and the inertial load of the moving support each enter
// the shell once. The fluid is replaced by a known load (a constant body-frame force on
// every node, as a uniform pressure would give), driven through the whole coupled path
// (CoupledStepper → BodyFrameStructure → ShellParticipant); the same plunging strip
// integrated directly with that load as a nodal force must give the same tip history.
// A load entering twice, or the frame's inertial load added again by the coupling,
// would change the tip response by O(1).
TEST(BodyFrame, AnalyticFluidLoadEntersTheShellOnce) {
  const io::TriMesh mesh = fsi::testing::cantilever_strip_mesh();
  const double z0 = 0.01, omega = 2.0 * std::numbers::pi * 5.0, dt = 1e-3;
  auto plunge = std::make_shared<structure::PlungeMotion>(z0, omega, 0.0, Vec3::UnitZ());
  structure::HhtOptions ho = fsi::testing::cantilever_strip_hht();
  ho.alpha = -0.05;
  const Vec3 f_node(0.0, 0.0, 0.02);  // N per node, body frame = absolute for a plunge
  const auto rigid = [&](double t) {
    RigidMotion r;
    r.translation = plunge->displacement(t);
    return r;
  };
  class KnownLoad final : public CouplingParticipant {
   public:
    explicit KnownLoad(VecX f) : f_(std::move(f)) {}
    VecX solve(const VecX&) override { return f_; }
    void commit() override {}

   private:
    VecX f_;
  };
  structure::ShellModel m_coupled = fsi::testing::cantilever_strip();
  structure::ShellModel m_direct = fsi::testing::cantilever_strip();
  const int nodes = m_coupled.num_nodes();
  VecX loads = VecX::Zero(6 * nodes);
  for (int a = 0; a < nodes; ++a) loads.segment<3>(6 * a) = f_node;
  structure::ShellTimeStepper coupled_shell(m_coupled, plunge, {}, ho);
  coupled_shell.start();
  ShellParticipant absolute(coupled_shell, dt);
  BodyFrameStructure body(absolute, mesh.nodes, rigid, 0.0, dt);
  KnownLoad fluid(loads);
  ConvergenceMeasure cm;
  cm.relative = 1e-12;
  ConstantRelaxation plain(1.0, cm);
  CoupledStepper stepper(fluid, body, plain, CoupledStepOptions{}, VecX::Zero(6 * nodes));

  structure::ShellTimeStepper direct(m_direct, plunge, {}, ho);
  direct.start();
  direct.set_external_force(std::vector<Vec3>(static_cast<std::size_t>(nodes), f_node));
  structure::ShellTimeStepper unloaded(m_direct, plunge, {}, ho);
  unloaded.start();
  const int tip = m_coupled.node_group("corner_11").front();
  double diff = 0.0, scale = 0.0, load_effect = 0.0;
  for (int n = 0; n < 60; ++n) {
    (void)stepper.advance();
    direct.advance(dt);
    direct.commit();
    unloaded.advance(dt);
    unloaded.commit();
    const double wc = coupled_shell.displacements()[static_cast<std::size_t>(tip)].z();
    const double wd = direct.displacements()[static_cast<std::size_t>(tip)].z();
    const double wu = unloaded.displacements()[static_cast<std::size_t>(tip)].z();
    diff = std::max(diff, std::abs(wc - wd));
    scale = std::max(scale, std::abs(wd));
    load_effect = std::max(load_effect, std::abs(wd - wu));
  }
  // Same equations, Newton converged to the HHT tolerance (relative 1e-12) along two
  // paths (the coupled one redoes each step once more from the previous trial).
  EXPECT_TRUE(fsi::testing::report_at_most("body frame: known load, coupled vs direct",
                                           "max |dw_tip| / max |w_tip|", diff / scale, 1e-9));
  // The load matters: the comparison would catch it entering twice or not at all.
  EXPECT_GT(load_effect, 1e3 * diff);
  fsi::testing::report("body frame: known load", "max |w_tip(load) - w_tip(no load)| (m)", load_effect, 0.0,
                       true);
}
