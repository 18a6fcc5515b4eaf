#include "fluid/explicit_rk.hpp"

#include <fmt/format.h>
#include <Eigen/LU>

#include "core/error.hpp"
#include "core/parallel_errors.hpp"

namespace fsi::fluid {

ExplicitRk::ExplicitRk(Residual& residual, const BoundaryConditions& bcs, int stages)
    : residual_(residual), bcs_(bcs), stages_(stages) {
  if (stages < 1 || stages > 6)
    throw InputError(fmt::format("explicit RK: stages = {}: allowed 1..6", stages));
}

void ExplicitRk::update(const FlowField& q0, FlowField& q, const FlowField& r, const std::vector<Field>& dt,
                        double alpha) {
  const auto& grid = residual_.grid();
  const auto& gas = residual_.gas();
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& blk = grid.block(b);
    const auto& lay = blk.layout();
    const Field& ur = residual_.reference_velocity()[static_cast<std::size_t>(b)];
    ParallelErrors errors;
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        errors.run([&] {
          for (int i = 0; i < blk.ni(); ++i) {
            const std::ptrdiff_t c = lay.index(i, j, k);
            const Vec5 qc = cell_q(q.block(b), c);
            const Mat5 g = preconditioning_matrix(qc, ur.cell(c)[0], gas);  // seed eq. 1
            const double f = alpha * dt[static_cast<std::size_t>(b)].cell(c)[0] /
                             blk.volumes()[static_cast<std::size_t>(c)];
            cell_q(q.block(b), c) =
                cell_q(q0.block(b), c) - f * g.partialPivLu().solve(Vec5(cell_q(r.block(b), c)));
          }
        });
    errors.rethrow();  // preconditioning_matrix refuses a non-finite or non-positive U_r
  }
}

void ExplicitRk::step(FlowField& q, FlowField& r, const std::vector<Field>& dt) {
  q0_ = q;
  for (int m = 0; m < stages_; ++m) {
    const double alpha = 1.0 / static_cast<double>(stages_ - m);
    if (m > 0) {
      bcs_.apply(residual_.grid(), q);
      residual_.evaluate(q, r);
    }
    update(q0_, q, r, dt, alpha);
  }
  bcs_.apply(residual_.grid(), q);
}

}  // namespace fsi::fluid
