// FlowField: construction fills every slot (ghosts included), set_from_function
// evaluates at the cell centres of real cells only, and find_inadmissible names
// the first real cell (block, i, j, k) whose state is not finite or has p ≤ 0 or
// T ≤ 0, never a ghost cell. for_each_block visits every block once, large blocks
// serially and small ones shared among threads, and hands an exception to the caller.
#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fluid/flow_field.hpp"
#include "fluid/grid_generators.hpp"
#include "unsteady_test_support.hpp"

using namespace fsi::fluid;

namespace {

MultiblockGrid grid() {
  BumpChannelSpec b;
  b.ni = 6;
  b.nj = 4;
  return bump_channel(b);
}

const Vec5 kState = (Vec5() << 2.5, 0.3, -0.1, 0.05, 1.2).finished();

}  // namespace

TEST(FlowField, ConstructorFillsEverySlotIncludingGhosts) {
  const MultiblockGrid g = grid();
  const FlowField f(g, kState);
  ASSERT_EQ(f.block_count(), g.block_count());
  for (int b = 0; b < f.block_count(); ++b) {
    const Field& x = f.block(b);
    EXPECT_EQ(x.nvar(), 5);
    for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(x.layout().size()); ++c)
      EXPECT_EQ(cell_q(x, c), kState) << "slot " << c;
  }
}

TEST(FlowField, SetFromFunctionUsesCellCentresOfRealCellsOnly) {
  const MultiblockGrid g = grid();
  FlowField f(g, kState);
  // A linear function of the centre: the values must equal it at the centres (exact copies).
  const auto fn = [](const fsi::Vec3& x) { return Vec5(1 + x[0], x[1], x[2], 2 * x[0] - x[1], 3.0); };
  f.set_from_function(g, fn);
  const auto& blk = g.block(0);
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i)
        EXPECT_EQ(cell_q(f.block(0), blk.layout().index(i, j, k)), fn(blk.centre(i, j, k)));
  // Ghosts are left as they were.
  EXPECT_EQ(cell_q(f.block(0), blk.layout().index(-1, 0, 0)), kState);
  EXPECT_EQ(cell_q(f.block(0), blk.layout().index(blk.ni(), blk.nj() - 1, 0)), kState);
}

TEST(FlowField, FindInadmissibleNamesTheFirstRealCell) {
  const MultiblockGrid g = grid();
  FlowField f(g, kState);
  EXPECT_FALSE(f.find_inadmissible(g).has_value());
  // A bad ghost is not reported (ghosts are filled by the boundary conditions, not solved).
  cell_q(f.block(0), g.block(0).layout().index(-1, 0, 0))[kP] = -1.0;
  EXPECT_FALSE(f.find_inadmissible(g).has_value());
  const auto& lay = g.block(0).layout();
  for (const auto& [var, value] :
       {std::pair{kP, 0.0}, std::pair{kT, -0.5}, std::pair{kU, std::numeric_limits<double>::quiet_NaN()}}) {
    FlowField h(g, kState);
    cell_q(h.block(0), lay.index(4, 2, 0))[var] = value;
    cell_q(h.block(0), lay.index(1, 3, 0))[var] = value;  // later in (k, j, i) order
    const auto loc = h.find_inadmissible(g);
    ASSERT_TRUE(loc.has_value());
    EXPECT_EQ(loc->block, 0);
    EXPECT_EQ(loc->i, 4);
    EXPECT_EQ(loc->j, 2);
    EXPECT_EQ(loc->k, 0);
    EXPECT_EQ(loc->text(), "block '" + g.block(0).name() + "' (#0) cell (4, 2, 0)");
  }
}

// A box of 6 small blocks (8 x 24 x 24 = 4,608 cells each, below parallel_worthwhile)
// and a single-block box of 40 x 24 x 24 (above it).
TEST(FlowField, ForEachBlockVisitsEveryBlockOnceAndReturnsTheFirstError) {
  BoxSpec s;
  s.ni = 48;
  s.nj = s.nk = 24;
  const auto small = test::split_box(s, 6);
  s.ni = 40;
  const auto large = test::split_box(s, 1);
  ASSERT_FALSE(parallel_worthwhile(small->block(0).layout()));
  ASSERT_TRUE(parallel_worthwhile(large->block(0).layout()));
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(2);
  for (const MultiblockGrid* g : {small.get(), large.get()}) {
    std::vector<std::atomic<int>> visits(static_cast<std::size_t>(g->block_count()));
    std::atomic<int> in_parallel{0};
    for_each_block(*g, [&](int b) {
      visits[static_cast<std::size_t>(b)] += 1;
      if (omp_in_parallel()) in_parallel += 1;
    });
    for (int b = 0; b < g->block_count(); ++b)
      EXPECT_EQ(visits[static_cast<std::size_t>(b)], 1) << "block " << b;
    // the small blocks ran inside the shared region, the large block outside it (where its
    // own loops take the threads)
    EXPECT_EQ(in_parallel, g == small.get() ? g->block_count() : 0);
  }
  // An exception in one small block's call reaches the caller (not std::terminate).
  EXPECT_THROW(for_each_block(*small,
                              [](int b) {
                                if (b == 3) throw std::runtime_error("block 3");
                              }),
               std::runtime_error);
  omp_set_num_threads(threads_before);
}
