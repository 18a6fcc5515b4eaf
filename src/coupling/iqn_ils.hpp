#pragma once
// Interface quasi-Newton with an approximation of the inverse Jacobian from a
// least-squares model (IQN-ILS; Degroote, Bathe & Vierendeels 2009, Comput.
// Struct. 87:793, eqs. 19-22).
//
// Columns (newest first) V = [Δr …], W = [Δx̃ …] with Δr = r_k − r_{k−1},
// Δx̃ = x̃_k − x̃_{k−1}; c solves min ‖V c + r_k‖ and x_{k+1} = x̃_k + W c.
// Without columns (the first iteration of the first step, or no reuse) the
// step is a constant relaxation x_{k+1} = x_k + ω₀ r_k.
//
// - V = Q R is kept as a thin QR factorisation, updated by Givens rotations
//   when a column is inserted in front (Golub & Van Loan 2013, §6.5.2), and
//   deleted columns are removed by Givens rotations as well.
// - Filter (Haelterman et al. 2016, Comput. Struct. 171:9, "QR1"): a column
//   with |R_ii| < ε_f ‖R‖_F (nearly dependent on the newer ones) is deleted.
// - Reuse: the columns of the last q completed time steps are kept.
// - Scaling: when x holds several fields (displacements and forces), each
//   block is scaled by 1/‖x̃_block‖ of the first iteration of the step (the
//   "value" preconditioner of preCICE, Mehl et al. 2016, Comput. Fluids
//   141:42), so the least-squares problem weighs the fields alike; V, W are
//   stored unscaled and the QR rebuilt when the scaling changes.

#include <deque>
#include <vector>

#include "coupling/acceleration.hpp"

namespace fsi::coupling {

struct IqnIlsOptions {
  double initial_omega = 0.1;    // relaxation while no columns exist (0 < ω₀ ≤ 1)
  int reused_steps = 8;          // q: past time steps whose columns are kept (≥ 0)
  double filter = 1e-10;         // ε_f of the QR1 filter (≥ 0)
  int max_columns = 100;         // cap on the columns (the oldest go first)
  std::vector<int> block_sizes;  // sizes of the fields in x (empty: one block, no scaling)
  /// InputError naming the option and value when out of range.
  void validate() const;
};

class IqnIls final : public Accelerator {
 public:
  IqnIls(const IqnIlsOptions& options, const ConvergenceMeasure& measure);
  /// Columns currently in the least-squares model (after filtering).
  int columns() const { return static_cast<int>(v_.size()); }
  /// Columns deleted by the filter so far (diagnostics).
  int filtered_columns() const { return filtered_; }
  /// Columns (unscaled), their steps, the step counter and the weights: the QR
  /// factorisation is rebuilt from them at the first iteration of every step anyway.
  AcceleratorState save() const override;
  void restore(const AcceleratorState& s) override;

 private:
  struct Column {
    VecX dr, dx_tilde;
  };
  void on_begin_step() override;
  void on_end_step() override;
  VecX update(const VecX& x, const VecX& x_tilde, const VecX& r, int k) override;

  VecX scale(const VecX& v) const;
  void rebuild_qr(Eigen::Index n);  // n: interface size
  void insert_front(const Column& c);
  void delete_column(int j);
  void apply_filter();

  IqnIlsOptions options_;
  std::deque<Column> v_;     // newest first; v_[j] ↔ column j of Q R
  std::deque<int> step_of_;  // time-step index of each column
  MatX q_, r_;               // thin QR of the scaled V
  VecX weights_;             // per-entry scaling
  VecX previous_r_, previous_x_tilde_;
  int step_ = 0, filtered_ = 0;
};

}  // namespace fsi::coupling
