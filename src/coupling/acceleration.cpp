#include "coupling/acceleration.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "coupling/iqn_ils.hpp"

namespace fsi::coupling {

void ConvergenceMeasure::validate() const {
  if (!std::isfinite(absolute) || absolute < 0.0 || !std::isfinite(relative) || relative < 0.0 ||
      (absolute == 0.0 && relative == 0.0))
    throw InputError(
        fmt::format("coupling convergence: absolute = {}, relative = {} are not allowed; both must be "
                    "finite and >= 0, and at least one > 0",
                    absolute, relative));
}

bool ConvergenceMeasure::satisfied(double residual_norm, double output_norm) const {
  return (absolute > 0.0 && residual_norm <= absolute) ||
         (relative > 0.0 && residual_norm <= relative * output_norm);
}

Accelerator::Accelerator(const ConvergenceMeasure& measure) : measure_(measure) {
  measure_.validate();
}

void Accelerator::begin_step() {
  if (in_step_) throw std::logic_error("Accelerator::begin_step: the previous step was not ended");
  in_step_ = true;
  converged_ = false;
  iterations_ = 0;
  on_begin_step();
}

VecX Accelerator::accelerate(const VecX& x, const VecX& x_tilde) {
  if (!in_step_) throw std::logic_error("Accelerator::accelerate: called outside begin_step()/end_step()");
  if (x.size() != x_tilde.size() || x.size() == 0)
    throw std::logic_error(
        fmt::format("Accelerator::accelerate: input has {} entries, output {}", x.size(), x_tilde.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x(i)) || !std::isfinite(x_tilde(i)))
      throw NumericalError(
          fmt::format("coupling sub-iteration {}: interface entry {} is not finite (input {}, solver "
                      "output {}); the coupled solvers diverged",
                      iterations_ + 1, i, x(i), x_tilde(i)));
  const VecX r = x_tilde - x;
  residual_norm_ = r.norm();
  const double out_norm = x_tilde.norm();
  relative_residual_ = out_norm > 0.0 ? residual_norm_ / out_norm : (residual_norm_ > 0.0 ? INFINITY : 0.0);
  converged_ = measure_.satisfied(residual_norm_, out_norm);
  const int k = iterations_++;
  return update(x, x_tilde, r, k);
}

void Accelerator::end_step() {
  if (!in_step_) throw std::logic_error("Accelerator::end_step: no step begun");
  in_step_ = false;
  on_end_step();
}

ConstantRelaxation::ConstantRelaxation(double omega, const ConvergenceMeasure& measure)
    : Accelerator(measure), omega_(omega) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError(fmt::format("constant relaxation: omega = {} is not allowed; it must be > 0", omega));
}

VecX ConstantRelaxation::update(const VecX& x, const VecX&, const VecX& r, int) {
  return x + omega_ * r;
}

AitkenRelaxation::AitkenRelaxation(double omega_max, const ConvergenceMeasure& measure)
    : Accelerator(measure), omega_max_(omega_max), omega_(omega_max) {
  if (!(omega_max > 0.0) || !std::isfinite(omega_max))
    throw InputError(
        fmt::format("Aitken relaxation: omega_max = {} is not allowed; it must be > 0", omega_max));
}

const std::vector<double>& AcceleratorState::get(const std::string& name, long size) const {
  for (const auto& [n, v] : arrays)
    if (n == name) {
      if (size >= 0 && static_cast<long>(v.size()) != size)
        throw InputError(
            fmt::format("accelerator state: '{}' holds {} values, expected {}", name, v.size(), size));
      return v;
    }
  throw InputError(fmt::format("accelerator state: no array '{}' (a state of another method?)", name));
}

AcceleratorState AitkenRelaxation::save() const {
  AcceleratorState s;
  s.arrays.push_back({"aitken", {omega_, started_ ? 1.0 : 0.0}});
  return s;
}

void AitkenRelaxation::restore(const AcceleratorState& s) {
  const auto& v = s.get("aitken", 2);
  omega_ = v[0];
  started_ = v[1] != 0.0;
}

void AitkenRelaxation::on_begin_step() {
  // Küttler & Wall (2008) §4.2: start from the last factor, bounded by ω_max.
  omega_ = started_ ? std::copysign(std::min(omega_max_, std::abs(omega_)), omega_) : omega_max_;
}

VecX AitkenRelaxation::update(const VecX& x, const VecX&, const VecX& r, int k) {
  if (k > 0) {
    const VecX dr = r - previous_r_;
    const double denom = dr.squaredNorm();
    // Küttler & Wall (2008), Aitken Δ² in vector form; an unchanged residual (denominator 0) keeps ω.
    if (denom > 0.0) omega_ = -omega_ * previous_r_.dot(dr) / denom;
  }
  previous_r_ = r;
  started_ = true;
  return x + omega_ * r;
}

std::unique_ptr<Accelerator> make_accelerator(std::string_view name, double omega,
                                              const ConvergenceMeasure& measure) {
  if (name == "constant") return std::make_unique<ConstantRelaxation>(omega, measure);
  if (name == "aitken") return std::make_unique<AitkenRelaxation>(omega, measure);
  if (name == "iqn_ils") {
    IqnIlsOptions o;
    o.initial_omega = omega;
    return std::make_unique<IqnIls>(o, measure);
  }
  throw InputError(
      fmt::format("coupling accelerator '{}' is unknown; allowed: constant, aitken, iqn_ils", name));
}

}  // namespace fsi::coupling
