#include "structure/cr_shell.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fsi::structure {
namespace {

// Relative mismatch of the local element's area and the frame's above which
// the local element was evidently built from other coordinates (both come from
// the same xy, so an honest pair agrees to round-off, ~1e-15).
constexpr double kAreaMismatch = 1e-8;

struct Kinematics {
  Mat3 Rr;
  std::array<Vec3, 3> a;      // current local coordinates
  std::array<Vec3, 3> theta;  // θ̄_i
  Vec18 p;                    // p_l
};

Kinematics kinematics(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R, const InitialFrame& init,
                      FrameRule rule) {
  Kinematics k;
  k.Rr = element_frame(x, init, rule);           // seed eqs. 7-9
  k.a = local_coordinates(x, k.Rr);              // a_i = R_rᵀ(x_i − x_c)
  const auto u = local_translations(k.a, init);  // seed eq. 6
  for (int i = 0; i < 3; ++i) {
    k.theta[i] = local_rotation(R[i], k.Rr, init.R0);  // R_L = R_rᵀ R_G R_0
    k.p.segment<3>(6 * i) = u[i];
    k.p.segment<3>(6 * i + 3) = k.theta[i];
  }
  return k;
}

}  // namespace

CrShellTriangle::CrShellTriangle(const std::array<Vec3, 3>& X, std::unique_ptr<LocalElement> local,
                                 FrameRule rule)
    : init_(make_initial_frame(X)), local_(std::move(local)), rule_(rule) {
  if (!local_) throw InputError("cr_shell: no local element given (null pointer)");
  const double al = local_->area();
  if (!(std::abs(al - init_.area) <= kAreaMismatch * init_.area)) {
    throw InputError(
        fmt::format("cr_shell: the local element's area {} differs from the triangle's {}; build it from "
                    "CrShellTriangle::initial_frame(X).xy",
                    al, init_.area));
  }
}

Mat3 CrShellTriangle::frame(const std::array<Vec3, 3>& x) const {
  return element_frame(x, init_, rule_);
}

Vec18 CrShellTriangle::local_displacements(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R) const {
  return kinematics(x, R, init_, rule_).p;
}

StressResultants CrShellTriangle::resultants(const std::array<Vec3, 3>& x,
                                             const std::array<Mat3, 3>& R) const {
  return local_->resultants(local_displacements(x, R));
}

void CrShellTriangle::force_and_tangent(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R, Vec18& f,
                                        Mat18& K) const {
  evaluate(x, R, f, &K, TangentForm::consistent);
}

Vec18 CrShellTriangle::internal_force(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R) const {
  Vec18 f;
  evaluate(x, R, f, nullptr, TangentForm::consistent);
  return f;
}

Mat18 CrShellTriangle::tangent_variant(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R,
                                       TangentForm form) const {
  Vec18 f;
  Mat18 K;
  evaluate(x, R, f, &K, form);
  return K;
}

// Derivation of the tangent (all local components; e = Eᵀ δp_g, δq = P e,
// δa_i = translation rows of δq, v = Aᵀ f_a):
//   δf_g = δE n + E δ(Pᵀ) f_a + E Pᵀ δf_a.
//   δE n:      δR_r n_i = Spin(δω) R_r n_i = −R_r Spin(n_i) δω̂, δω̂ = Gᵀ e    → −F₂ Gᵀ e
//   Pᵀ δf_a:   δθ̄_i = T_s⁻¹ δφ̄_i and δ(T_s⁻ᵀ m) = T_s⁻ᵀ δm + ∂(T_s⁻ᵀ m)/∂θ̄ T_s⁻¹ δφ̄ → Pᵀ K_a P e
//   δ(Pᵀ) f_a = −δG v − G δAᵀ f_a,  δAᵀ f_a = Σ δa_i × f_ui = −Σ Spin(f_ui) δa_i.
//     With Gᵀ A = I and Pᵀ G = 0: −δG v = −(I − Pᵀ) δG v − Pᵀ δG v and
//     (I − Pᵀ) δG v = G Aᵀ δG v = −G δAᵀ G v = G Σ Spin(G_i v) δa_i, so
//     δ(Pᵀ) f_a = G Σ Spin(f_ui − G_i v) δa_i − Pᵀ δG v = −G F₁ᵀ P e − Pᵀ δG v
//     (n_ui = f_ui − mean − G_i v; the mean drops out as Σ δa_i = 0).
//   The last term vanishes: G's normal column entries span every zero-sum
//   vector of the three z rows and its in-plane column is a fixed vector times
//   a scalar, so δG = G C and Pᵀ δG = 0. Hence K̂ = Pᵀ K_a P − G F₁ᵀ P − F₂ Gᵀ.
void CrShellTriangle::evaluate(const std::array<Vec3, 3>& x, const std::array<Mat3, 3>& R, Vec18& f, Mat18* K,
                               TangentForm form) const {
  const Kinematics k = kinematics(x, R, init_, rule_);
  Vec18 fl;
  Mat18 kl;
  local_->force_and_tangent(k.p, fl, kl);  // f_l, K_l (local element)

  // B_a = diag(I, T_s⁻¹(θ̄_i)) (Battini & Pacoste 2002); f_a = B_aᵀ f_l.
  std::array<Mat3, 3> tinv;
  Vec18 fa = fl;
  for (int i = 0; i < 3; ++i) {
    tinv[i] = rotation::tangent_inverse(k.theta[i]);
    fa.segment<3>(6 * i + 3) = tinv[i].transpose() * fl.segment<3>(6 * i + 3);
  }

  // v = Aᵀ f_a = Σ (a_i × f_ui + f_ri): out-of-balance moment about the centroid.
  Vec3 v = Vec3::Zero();
  Vec3 fmean = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    v += k.a[i].cross(fa.segment<3>(6 * i)) + fa.segment<3>(6 * i + 3);
    fmean += fa.segment<3>(6 * i) / 3.0;
  }
  const Mat18x3 G = spin_matrix(k.a, init_, rule_);

  // n = Pᵀ f_a = f_a − Tᵀ f_a − G Aᵀ f_a (seed eq. 13: B = E Pᵀ).
  Vec18 n = fa;
  n.noalias() -= G * v;
  for (int i = 0; i < 3; ++i) n.segment<3>(6 * i) -= fmean;

  // f_g = E n (seed eq. 11, with f_G = Bᵀ f_L in the seed's notation).
  for (int i = 0; i < 6; ++i) f.segment<3>(3 * i) = k.Rr * n.segment<3>(3 * i);
  if (!f.allFinite())
    throw NumericalError("cr_shell: internal force is not finite (local element or state NaN)");
  if (!K) return;

  // The thin fixed-size products below (3×3 · 3×18, 18×18 · 18×3, 18×3 · 3×18) are
  // lazyProduct (coefficient-based): Eigen otherwise sends any product with rows +
  // cols + depth > 20 to its blocked GEMM, whose packing made it ~16% of a shell
  // evaluation in perf (issue 9).
  // K_a = B_aᵀ K_l B_a + K_h (Battini & Pacoste 2002; K_h per node). B_a is
  // block diagonal, so only the rotation rows/columns of K_l are transformed.
  Mat18 ka = kl;
  for (int i = 0; i < 3; ++i) {
    ka.middleRows<3>(6 * i + 3) =
        tinv[i].transpose().lazyProduct(ka.middleRows<3>(6 * i + 3).eval());  // B_aᵀ K_l
    if (form != TangentForm::ba_one_side)
      ka.middleCols<3>(6 * i + 3) =
          ka.middleCols<3>(6 * i + 3).eval().lazyProduct(tinv[i]);  // (B_aᵀ K_l) B_a
  }
  if (form != TangentForm::without_kh) {
    for (int i = 0; i < 3; ++i) {
      const Mat3 kh = rotation::tangent_inverse_transpose_derivative(k.theta[i], fl.segment<3>(6 * i + 3));
      ka.block<3, 3>(6 * i + 3, 6 * i + 3) +=
          form == TangentForm::kh_without_ts_inverse ? kh : Mat3(kh * tinv[i]);
    }
  }

  // Pᵀ K_a P (seed eq. 12, first term) with P = I − T − A Gᵀ applied as a
  // rank-6 update on each side instead of two dense 18×18 products.
  const Mat18x3 A = rotation_modes(k.a);
  const auto right = [&]<int Rows>(const Eigen::Matrix<double, Rows, 18>& m) {  // m P
    Eigen::Matrix<double, Rows, 18> r = m;
    Eigen::Matrix<double, Rows, 3> mean = Eigen::Matrix<double, Rows, 3>::Zero();
    for (int j = 0; j < 3; ++j) mean += m.template middleCols<3>(6 * j) / 3.0;
    for (int j = 0; j < 3; ++j) r.template middleCols<3>(6 * j) -= mean;  // − m T
    r.noalias() -= m.lazyProduct(A).eval().lazyProduct(G.transpose());    // − m A Gᵀ
    return r;
  };
  const Mat18 kap = right(ka);
  Mat18 khat = right(Mat18(kap.transpose())).transpose();  // Pᵀ (K_a P)

  // − F₂ Gᵀ: rotation of the frame carrying n (seed eq. 12, second term).
  Mat18x3 f2;
  for (int b = 0; b < 6; ++b) f2.block<3, 3>(3 * b, 0) = rotation::spin(n.segment<3>(3 * b));
  khat.noalias() -= f2.lazyProduct(G.transpose());

  // − G F₁ᵀ P: variation of the projector (A and G depend on a_i).
  Mat18x3 f1 = Mat18x3::Zero();
  for (int i = 0; i < 3; ++i) f1.block<3, 3>(6 * i, 0) = rotation::spin(n.segment<3>(6 * i));
  khat.noalias() -= G.lazyProduct(right(Eigen::Matrix<double, 3, 18>(f1.transpose())));

  // K_g = E K̂ Eᵀ, E = diag(R_r, …, R_r).
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      K->block<3, 3>(3 * r, 3 * c) = k.Rr * khat.block<3, 3>(3 * r, 3 * c) * k.Rr.transpose();
  if (!K->allFinite()) throw NumericalError("cr_shell: tangent stiffness is not finite");
}

}  // namespace fsi::structure
