#pragma once
// A SymMatrix as an Eigen matrix, and its eigenvalues: what the descent along
// −M⁻¹∇T and the check of a stored metric need.

#include "eikon/engine/sym_matrix.hpp"

#include <Eigen/Dense>

namespace eikon::fml::detail {

template <int N>
Eigen::Matrix<double, N, N> toEigen(const engine::SymMatrix<N>& m) {
  Eigen::Matrix<double, N, N> a;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) a(i, j) = m(i, j);
  }
  return a;
}

/// Eigenvalues in increasing order.
template <int N>
Eigen::Matrix<double, N, 1> eigenvalues(const engine::SymMatrix<N>& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>>(toEigen(m), Eigen::EigenvaluesOnly).eigenvalues();
}

}  // namespace eikon::fml::detail
