// Fixed-pattern sparse assembly against a dense assembly of the same element
// matrices, with eliminated DOFs, serial and parallel (colouring) refills.
#include "structure/sparse_assembler.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi::structure;

struct RandomMesh {
  std::vector<std::vector<int>> dofs;
  std::vector<Eigen::MatrixXd> ke;
  int n = 0;
};

// Chain of 3-node "elements" over nodes with 6 DOFs each, some DOFs eliminated (−1).
RandomMesh make_mesh(int nodes, int elements, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> pick(0, nodes - 1);
  std::vector<int> eq(6 * nodes);
  RandomMesh m;
  for (int k = 0; k < 6 * nodes; ++k) eq[k] = (k % 7 == 3) ? -1 : m.n++;
  for (int e = 0; e < elements; ++e) {
    std::set<int> nn;
    while (nn.size() < 3) nn.insert(pick(gen));
    std::vector<int> d;
    for (int a : nn)
      for (int c = 0; c < 6; ++c) d.push_back(eq[6 * a + c]);
    m.dofs.push_back(d);
    m.ke.push_back(Eigen::MatrixXd::Random(18, 18));
  }
  return m;
}

Eigen::MatrixXd dense_assembly(const RandomMesh& m) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(m.n, m.n);
  for (std::size_t e = 0; e < m.dofs.size(); ++e)
    for (int i = 0; i < 18; ++i)
      for (int j = 0; j < 18; ++j)
        if (m.dofs[e][i] >= 0 && m.dofs[e][j] >= 0) k(m.dofs[e][i], m.dofs[e][j]) += m.ke[e](i, j);
  return k;
}

TEST(SparseAssembler, MatchesDenseAssemblySerialAndParallel) {
  const RandomMesh m = make_mesh(60, 400, 7);
  SparseAssembler a(m.dofs, m.n);
  a.set_min_parallel_colour(1);  // exercise the OpenMP path even for small colours
  const Eigen::MatrixXd ref = dense_assembly(m);
  for (bool parallel : {false, true}) {
    for (int pass = 0; pass < 2; ++pass) {  // a refill must give the same values again
      a.zero();
      Eigen::VectorXd f = Eigen::VectorXd::Zero(m.n);
      a.for_each_element(
          [&](int e) {
            a.add_matrix(e, m.ke[e]);
            a.add_vector(e, m.ke[e].col(0), f);
          },
          parallel);
      const double err = (Eigen::MatrixXd(a.matrix()) - ref).norm() / ref.norm();
      // the sums differ from the dense ones only in the order of additions: ~ε·(elements per DOF)
      EXPECT_TRUE(fsi::testing::report_at_most("sparse assembler vs dense", "rel. difference", err, 1e-14));
      Eigen::VectorXd fref = Eigen::VectorXd::Zero(m.n);
      for (std::size_t e = 0; e < m.dofs.size(); ++e)
        for (int i = 0; i < 18; ++i)
          if (m.dofs[e][i] >= 0) fref[m.dofs[e][i]] += m.ke[e](i, 0);
      EXPECT_LE((f - fref).norm(), 1e-13 * fref.norm());  // same bound, vector assembly
    }
  }
  // the pattern holds exactly the structurally non-zero entries
  int dense_nnz = 0;
  {
    Eigen::MatrixXi touched = Eigen::MatrixXi::Zero(m.n, m.n);
    for (const auto& d : m.dofs)
      for (int i : d)
        for (int j : d)
          if (i >= 0 && j >= 0) touched(i, j) = 1;
    dense_nnz = touched.sum();
  }
  EXPECT_EQ(a.matrix().nonZeros(), dense_nnz);
}

TEST(SparseAssembler, ColoursShareNoEquation) {
  const RandomMesh m = make_mesh(40, 200, 3);
  SparseAssembler a(m.dofs, m.n);
  EXPECT_GE(a.num_colours(), 2);
  a.set_min_parallel_colour(1);  // force OpenMP on every colour
  int seen = 0;
  a.for_each_element([&](int) { ++seen; }, false);
  EXPECT_EQ(seen, 200);
  // Direct check through a concurrent refill: parallel and serial assemblies agree bit for bit
  // only if no two elements of a colour write the same slot (a race would lose additions).
  Eigen::VectorXd f1 = Eigen::VectorXd::Zero(m.n), f2 = Eigen::VectorXd::Zero(m.n);
  for (int rep = 0; rep < 3; ++rep) {
    f2.setZero();
    a.for_each_element([&](int e) { a.add_vector(e, Eigen::VectorXd::Ones(18), f2); }, true);
    if (rep == 0) a.for_each_element([&](int e) { a.add_vector(e, Eigen::VectorXd::Ones(18), f1); }, false);
    EXPECT_EQ((f1 - f2).cwiseAbs().maxCoeff(), 0.0);  // integer-valued sums: exact
  }
}

// With every colour below the parallel threshold the elements go in element order
// (one pass, for cache locality), whatever `parallel` and the thread count: each
// element once, the assembled matrix that of the colour-by-colour pass up to the order
// of additions, and the same bit for bit on 1 and 2 threads.
TEST(SparseAssembler, SmallColoursRunInElementOrderAtAnyThreadCount) {
  const RandomMesh m = make_mesh(60, 400, 7);
  SparseAssembler a(m.dofs, m.n);
  ASSERT_GE(a.num_colours(), 2);
  std::vector<int> order;
  a.for_each_element([&](int e) { order.push_back(e); }, true);  // default threshold 256 > every colour
  std::vector<int> natural(400);
  for (int e = 0; e < 400; ++e) natural[e] = e;
  EXPECT_EQ(order, natural);
  auto assemble = [&](bool parallel) {
    a.zero();
    a.for_each_element([&](int e) { a.add_matrix(e, m.ke[e]); }, parallel);
    return Eigen::MatrixXd(a.matrix());
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Eigen::MatrixXd one = assemble(true);
  omp_set_num_threads(2);
  const Eigen::MatrixXd two = assemble(true);
  omp_set_num_threads(threads);
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);
  a.set_min_parallel_colour(1);  // now every colour is a team's: colour by colour
  const Eigen::MatrixXd coloured = assemble(true);
  // the same sums in another order: ~ε·(elements per DOF), as against the dense assembly
  EXPECT_TRUE(fsi::testing::report_at_most("element order vs colour order", "rel. difference",
                                           (one - coloured).norm() / coloured.norm(), 1e-14));
}

TEST(SparseAssembler, RejectsOutOfRangeEquation) {
  EXPECT_THROW(SparseAssembler({{0, 5}}, 3), std::invalid_argument);
}

// Failure injection into the element loop (an OpenMP region): an element that
// throws (as a NaN-state check in an element does) must reach the caller with
// its own exception, on the serial and the threaded path, not std::terminate.
TEST(SparseAssembler, ElementFailureInsideTheParallelLoopReachesTheCaller) {
  const RandomMesh m = make_mesh(60, 400, 7);
  SparseAssembler a(m.dofs, m.n);
  a.set_min_parallel_colour(1);
  for (bool parallel : {false, true}) {
    try {
      a.for_each_element(
          [&](int e) {
            if (e == 123) throw fsi::NumericalError("element 123: non-finite force");
          },
          parallel);
      ADD_FAILURE() << "the failure of element 123 was lost";
    } catch (const fsi::NumericalError& e) {
      EXPECT_STREQ(e.what(), "element 123: non-finite force");
    }
  }
}

}  // namespace
