#include "coupling/iqn_ils.hpp"

#include <fmt/format.h>

#include <Eigen/Jacobi>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace fsi::coupling {

void IqnIlsOptions::validate() const {
  if (!(initial_omega > 0.0 && initial_omega <= 1.0))
    throw InputError(
        fmt::format("IQN-ILS: initial_omega = {} is not allowed; it must lie in (0, 1]", initial_omega));
  if (reused_steps < 0)
    throw InputError(fmt::format("IQN-ILS: reused_steps = {} is not allowed; it must be >= 0", reused_steps));
  if (!(filter >= 0.0 && filter < 1.0))
    throw InputError(fmt::format("IQN-ILS: filter = {} is not allowed; it must lie in [0, 1)", filter));
  if (max_columns < 1)
    throw InputError(fmt::format("IQN-ILS: max_columns = {} is not allowed; it must be >= 1", max_columns));
  for (int b : block_sizes)
    if (b < 1) throw InputError(fmt::format("IQN-ILS: block size {} is not allowed; each must be >= 1", b));
}

IqnIls::IqnIls(const IqnIlsOptions& options, const ConvergenceMeasure& measure)
    : Accelerator(measure), options_(options) {
  options_.validate();
}

VecX IqnIls::scale(const VecX& v) const {
  return weights_.size() == v.size() ? VecX(weights_.cwiseProduct(v)) : v;
}

void IqnIls::on_begin_step() {}

AcceleratorState IqnIls::save() const {
  AcceleratorState s;
  const auto n = v_.empty() ? 0 : v_.front().dr.size();
  s.arrays.push_back({"iqn_ils",
                      {static_cast<double>(step_), static_cast<double>(filtered_),
                       static_cast<double>(v_.size()), static_cast<double>(n)}});
  std::vector<double> dr, dx, steps;
  for (std::size_t j = 0; j < v_.size(); ++j) {
    dr.insert(dr.end(), v_[j].dr.data(), v_[j].dr.data() + n);
    dx.insert(dx.end(), v_[j].dx_tilde.data(), v_[j].dx_tilde.data() + n);
    steps.push_back(step_of_[j]);
  }
  s.arrays.push_back({"iqn_ils.dr", dr});
  s.arrays.push_back({"iqn_ils.dx_tilde", dx});
  s.arrays.push_back({"iqn_ils.steps", steps});
  s.arrays.push_back(
      {"iqn_ils.weights", std::vector<double>(weights_.data(), weights_.data() + weights_.size())});
  return s;
}

void IqnIls::restore(const AcceleratorState& s) {
  const auto& meta = s.get("iqn_ils", 4);
  const auto m = static_cast<long>(meta[2]), n = static_cast<long>(meta[3]);
  if (m < 0 || n < 0 || meta[2] != static_cast<double>(m) || meta[3] != static_cast<double>(n))
    throw InputError("IQN-ILS state: column count or size is not a non-negative integer");
  const auto& dr = s.get("iqn_ils.dr", m * n);
  const auto& dx = s.get("iqn_ils.dx_tilde", m * n);
  const auto& steps = s.get("iqn_ils.steps", m);
  const auto& w = s.get("iqn_ils.weights");
  v_.clear();
  step_of_.clear();
  for (long j = 0; j < m; ++j) {
    Column c{Eigen::Map<const VecX>(dr.data() + j * n, n), Eigen::Map<const VecX>(dx.data() + j * n, n)};
    v_.push_back(std::move(c));
    step_of_.push_back(static_cast<int>(steps[static_cast<std::size_t>(j)]));
  }
  weights_ = Eigen::Map<const VecX>(w.data(), static_cast<Eigen::Index>(w.size()));
  step_ = static_cast<int>(meta[0]);
  filtered_ = static_cast<int>(meta[1]);
  q_.resize(n, 0);
  r_.resize(0, 0);
}

void IqnIls::on_end_step() {
  ++step_;
  // Keep the columns of the last q completed steps.
  while (!v_.empty() && step_of_.back() < step_ - options_.reused_steps)
    delete_column(static_cast<int>(v_.size()) - 1);
}

void IqnIls::insert_front(const Column& c) {
  const VecX v = scale(c.dr);
  const Eigen::Index n = v.size(), m = q_.cols();
  // Orthogonalise against Q twice (classical Gram-Schmidt with one
  // re-orthogonalisation: "twice is enough", Giraud et al. 2005, Numer. Math. 101:87).
  VecX z = v, w = VecX::Zero(m);
  for (int pass = 0; pass < 2 && m > 0; ++pass) {
    const VecX s = q_.transpose() * z;
    z -= q_ * s;
    w += s;
  }
  double rho = z.norm();
  if (!(rho > 1e-14 * v.norm())) {
    // Dependent on the existing columns: complete Q by a unit vector orthogonal
    // to it (R gets a zero, which the filter then removes).
    rho = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      z = VecX::Unit(n, i);
      for (int pass = 0; pass < 2 && m > 0; ++pass) z -= q_ * (q_.transpose() * z);
      if (z.norm() > 0.5) break;
    }
  }
  z.normalize();
  // [v A] = [Q z] [[w, R], [ρ, 0]]: column 0 full below a strictly upper
  // triangular block; Givens rotations of rows (i−1, i), bottom up, zero it.
  MatX qp(n, m + 1), rp = MatX::Zero(m + 1, m + 1);
  qp.leftCols(m) = q_;
  qp.col(m) = z;
  rp.block(0, 0, m, 1) = w;
  rp.block(0, 1, m, m) = r_;
  rp(m, 0) = rho;
  for (Eigen::Index i = m; i >= 1; --i) {
    Eigen::JacobiRotation<double> g;
    g.makeGivens(rp(i - 1, 0), rp(i, 0));
    rp.applyOnTheLeft(i - 1, i, g.adjoint());
    qp.applyOnTheRight(i - 1, i, g);
  }
  q_ = std::move(qp);
  r_ = std::move(rp);
  v_.push_front(c);
}

void IqnIls::delete_column(int j) {
  const Eigen::Index m = r_.cols();
  MatX rd(m, m - 1);
  rd.leftCols(j) = r_.leftCols(j);
  rd.rightCols(m - 1 - j) = r_.rightCols(m - 1 - j);
  // Upper Hessenberg from column j: rotate rows (i, i+1) to zero (i+1, i).
  for (Eigen::Index i = j; i < m - 1; ++i) {
    Eigen::JacobiRotation<double> g;
    g.makeGivens(rd(i, i), rd(i + 1, i));
    rd.applyOnTheLeft(i, i + 1, g.adjoint());
    q_.applyOnTheRight(i, i + 1, g);
  }
  r_ = rd.topRows(m - 1);
  q_ = MatX(q_.leftCols(m - 1));
  v_.erase(v_.begin() + j);
  step_of_.erase(step_of_.begin() + j);
}

void IqnIls::apply_filter() {
  // QR1 filter: delete the first column whose diagonal is small against ‖R‖.
  for (bool again = true; again && !v_.empty();) {
    again = false;
    const double limit = options_.filter * r_.norm();
    for (Eigen::Index i = 0; i < r_.cols(); ++i)
      if (std::abs(r_(i, i)) < limit || r_(i, i) == 0.0) {
        delete_column(static_cast<int>(i));
        ++filtered_;
        again = true;
        break;
      }
  }
}

void IqnIls::rebuild_qr(Eigen::Index n) {
  std::deque<Column> columns = std::move(v_);
  std::deque<int> steps = std::move(step_of_);
  v_.clear();
  step_of_.clear();
  q_.resize(n, 0);
  r_.resize(0, 0);
  for (std::size_t i = columns.size(); i-- > 0;) {
    insert_front(columns[i]);
    step_of_.push_front(steps[i]);
  }
  apply_filter();
}

VecX IqnIls::update(const VecX& x, const VecX& x_tilde, const VecX& r, int k) {
  const Eigen::Index n = x.size();
  if (!v_.empty() && v_.front().dr.size() != n)
    throw std::logic_error(
        fmt::format("IQN-ILS: interface size changed from {} to {}", v_.front().dr.size(), n));
  if (k == 0) {
    // Block scaling from the first output of the step; the stored columns are
    // unscaled, so the factorisation is rebuilt with the new weights.
    if (!options_.block_sizes.empty()) {
      const int total = std::accumulate(options_.block_sizes.begin(), options_.block_sizes.end(), 0);
      if (total != n)
        throw InputError(fmt::format(
            "IQN-ILS: the block sizes add up to {} but the interface vector has {} entries", total, n));
      if (weights_.size() != n) weights_ = VecX::Ones(n);
      Eigen::Index offset = 0;
      for (int b : options_.block_sizes) {
        const double norm = x_tilde.segment(offset, b).norm();
        if (norm > 0.0) weights_.segment(offset, b).setConstant(1.0 / norm);
        offset += b;
      }
    }
    rebuild_qr(n);
  } else {
    Column c{r - previous_r_, x_tilde - previous_x_tilde_};
    // An unchanged residual (e.g. a zero initial state returned twice) would
    // add a zero column: skip it.
    if (scale(c.dr).norm() > options_.filter * (scale(r).norm() + scale(previous_r_).norm())) {
      if (static_cast<Eigen::Index>(v_.size()) >= std::min<Eigen::Index>(options_.max_columns, n))
        delete_column(static_cast<int>(v_.size()) - 1);
      insert_front(c);
      step_of_.push_front(step_);
      apply_filter();
    }
  }
  previous_r_ = r;
  previous_x_tilde_ = x_tilde;
  if (v_.empty()) return x + options_.initial_omega * r;
  // min ‖V c + r‖ ⇒ R c = −Qᵀ r (scaled), and x_{k+1} = x̃_k + W c (unscaled W).
  const VecX coeff = -r_.triangularView<Eigen::Upper>().solve(q_.transpose() * scale(r));
  VecX out = x_tilde;
  for (std::size_t j = 0; j < v_.size(); ++j) out += coeff(static_cast<Eigen::Index>(j)) * v_[j].dx_tilde;
  return out;
}

}  // namespace fsi::coupling
