// Tests of core/sparse_cholesky: solves against a dense reference, the symbolic-analysis cache,
// and in-place row delete/add against a fresh factorization of the modified matrix.
#include "core/numerics/sparse_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "core/geometry/laplacian.h"
#include "core/mesh/primitives.h"

namespace sk {
namespace {

// SPD test matrix with mesh sparsity: uniform Laplacian of a grid plus a small diagonal shift.
Eigen::SparseMatrix<double> grid_matrix(int nx, int ny, double shift) {
  Mesh grid = make_quad_grid(nx, ny);
  Eigen::SparseMatrix<double> K =
      build_laplacian(*grid.topology, grid.positions, LaplacianKind::uniform).stiffness;
  Eigen::SparseMatrix<double> I(K.rows(), K.cols());
  I.setIdentity();
  Eigen::SparseMatrix<double> A = K + shift * I;
  A.makeCompressed();
  return A;
}

double relative_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

TEST(SparseCholesky, SolvesSeveralColumnsLikeDenseLdlt) {
  for (const CholeskyOptions options : {CholeskyOptions{true, true, false},
                                        CholeskyOptions{false, true, false},
                                        CholeskyOptions{true, false, true}}) {
    Eigen::SparseMatrix<double> A = grid_matrix(12, 9, 0.1);
    SparseCholesky chol(options);
    ASSERT_TRUE(chol.factor(A)) << chol.failure();
    Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), 3);
    Eigen::MatrixXd reference = Eigen::MatrixXd(A).ldlt().solve(B);
    EXPECT_LE(relative_error(chol.solve(B), reference), 1e-12);
    EXPECT_LE(relative_error(chol.solve(2 * B), 2 * reference), 1e-12);  // reused workspace
  }
}

// From 20k rows a simplicial factor solves its columns on two threads: each column must match a
// one-column solve (one thread), and the residual must be at solver precision.
TEST(SparseCholesky, LargeSimplicialSolvesMatchOneColumnAtATime) {
  Eigen::SparseMatrix<double> A = grid_matrix(160, 140, 0.1);  // 22,701 rows
  SparseCholesky chol(CholeskyOptions{false, true, false});
  ASSERT_TRUE(chol.factor(A)) << chol.failure();
  for (int columns : {2, 3, 5}) {
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), columns);
    const Eigen::MatrixXd X = chol.solve(B);
    for (int c = 0; c < columns; ++c)
      EXPECT_LE(relative_error(X.col(c), chol.solve(B.col(c))), 1e-14) << c;
    EXPECT_LE((A * X - B).norm() / B.norm(), 1e-12);
  }
}

// In-place blocked solves (simplicial LDLᵀ, and the supernodal fallback) against the CHOLMOD
// solve, with column counts that are not a multiple of the block and one or two threads.
TEST(SparseCholesky, InPlaceSolvesMatchSolve) {
  const Eigen::SparseMatrix<double> A = grid_matrix(60, 50, 0.1);
  for (bool supernodal : {false, true}) {
    SparseCholesky chol(CholeskyOptions{supernodal, true, false});
    ASSERT_TRUE(chol.factor(A)) << chol.failure();
    for (int columns : {1, 16, 37})
      for (int threads : {1, 2}) {
        const Eigen::MatrixXd B = Eigen::MatrixXd::Random(A.rows(), columns);
        Eigen::MatrixXd X = B;
        chol.solve_in_place(X, threads);
        EXPECT_LE(relative_error(X, chol.solve(B)), 1e-13) << columns << " " << threads;
        EXPECT_LE((A * X - B).norm() / B.norm(), 1e-12);
      }
  }
}

// A principal submatrix factored with its parent's ordering restricted to it matches a dense
// solve.
TEST(SparseCholesky, GivenOrderingOfASubmatrix) {
  const Eigen::SparseMatrix<double> A = grid_matrix(30, 20, 0.1);
  SparseCholesky parent(CholeskyOptions{false, true, false});
  ASSERT_TRUE(parent.factor(A));
  std::vector<int> subset;
  for (int i = 0; i < A.rows(); ++i)
    if (i % 7 != 3) subset.push_back(i);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
  Eigen::MatrixXd sub_dense(subset.size(), subset.size());
  for (size_t i = 0; i < subset.size(); ++i)
    for (size_t j = 0; j < subset.size(); ++j) sub_dense(i, j) = dense(subset[i], subset[j]);
  const Eigen::SparseMatrix<double> sub = sub_dense.sparseView();
  const std::vector<int> ordering =
      restrict_ordering(parent.ordering(), subset, static_cast<int>(A.rows()));
  ASSERT_EQ(ordering.size(), subset.size());
  SparseCholesky chol(CholeskyOptions{false, true, false});
  ASSERT_TRUE(chol.factor(sub, ordering)) << chol.failure();
  EXPECT_EQ(chol.analyses(), 1);
  EXPECT_EQ(chol.ordering().size(), subset.size());
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(sub.rows(), 3);
  EXPECT_LE(relative_error(chol.solve(B), sub_dense.ldlt().solve(B)), 1e-12);
  // A plain factor() of the same matrix analyses afresh with AMD.
  ASSERT_TRUE(chol.factor(sub));
  EXPECT_EQ(chol.analyses(), 2);
}

TEST(SparseCholesky, ReusesAnalysisOnlyForTheSamePattern) {
  Eigen::SparseMatrix<double> A = grid_matrix(6, 6, 0.5);
  SparseCholesky chol;
  ASSERT_TRUE(chol.factor(A));
  ASSERT_TRUE(chol.factor(2.0 * A));
  EXPECT_EQ(chol.analyses(), 1);
  // Same size and nonzero count, different pattern: must be analysed afresh to stay correct.
  Eigen::SparseMatrix<double> B = A;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
      const int n = static_cast<int>(A.rows());
      t.emplace_back((it.row() + 1) % n, (it.col() + 1) % n, it.value());  // cyclic relabel
    }
  B.setFromTriplets(t.begin(), t.end());
  ASSERT_EQ(B.nonZeros(), A.nonZeros());
  ASSERT_TRUE(chol.factor(B));
  EXPECT_EQ(chol.analyses(), 2);
  Eigen::VectorXd b = Eigen::VectorXd::Random(B.rows());
  EXPECT_LE(relative_error(chol.solve(b), Eigen::MatrixXd(B).ldlt().solve(b)), 1e-12);
}

TEST(SparseCholesky, RejectsIndefiniteMatrices) {
  Eigen::SparseMatrix<double> A = grid_matrix(4, 4, -0.5);
  SparseCholesky chol;
  EXPECT_FALSE(chol.factor(A));
  EXPECT_NE(chol.failure().find("not positive definite"), std::string::npos);
  EXPECT_THROW(chol.solve(Eigen::VectorXd::Ones(A.rows())), std::logic_error);
}

// Matrix A with rows/columns outside `active` replaced by the identity (pattern kept).
Eigen::MatrixXd embedded(const Eigen::MatrixXd& A, const std::vector<char>& active) {
  Eigen::MatrixXd E = A;
  for (int i = 0; i < A.rows(); ++i)
    if (!active[i]) {
      E.row(i).setZero();
      E.col(i).setZero();
      E(i, i) = 1;
    }
  return E;
}

TEST(SparseCholesky, RowDeleteAndAddMatchAFreshFactorization) {
  const Eigen::SparseMatrix<double> A = grid_matrix(10, 10, 0.01);
  const Eigen::MatrixXd dense = A;
  const int n = static_cast<int>(A.rows());
  SparseCholesky chol(CholeskyOptions{true, true});
  ASSERT_TRUE(chol.factor(A));
  chol.make_modifiable();
  std::vector<char> active(n, 1);
  std::mt19937 rng(3);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
  for (int step = 0; step < 120; ++step) {
    const int k = static_cast<int>(rng() % n);
    if (active[k]) {
      ASSERT_TRUE(chol.delete_row(k)) << chol.failure();
      active[k] = 0;
    } else {
      active[k] = 1;
      std::vector<int> rows;
      std::vector<double> values;
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
        if (active[it.row()]) {
          rows.push_back(static_cast<int>(it.row()));
          values.push_back(it.value());
        }
      ASSERT_TRUE(chol.add_row(k, rows, values)) << chol.failure();
    }
    if (step % 10 == 9) {
      const Eigen::MatrixXd reference = embedded(dense, active).ldlt().solve(B);
      ASSERT_LE(relative_error(chol.solve(B), reference), 1e-10) << "step " << step;
    }
  }
}

TEST(SparseCholesky, RowModificationNeedsModifiableFactor) {
  SparseCholesky chol;
  ASSERT_TRUE(chol.factor(grid_matrix(3, 3, 1.0)));
  EXPECT_THROW(chol.delete_row(0), std::logic_error);
}

}  // namespace
}  // namespace sk
