#pragma once

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {
namespace evaluation {

/** \brief Sentinel of solveAssignment(): the row was left without a column. */
constexpr int kUnassigned = -1;

/** \brief The minimum-cost one-to-one assignment of rows to columns (the Hungarian method,
  * O(n^2 m) for an n x m matrix with n <= m, shortest augmenting paths with potentials).
  *
  * Rectangular matrices are allowed: exactly min(rows, cols) pairs are formed, and when there
  * are more rows than columns the surplus rows stay unassigned.
  * \param[in] cost cost(r, c) of pairing row r with column c; every entry must be finite
  * \return for every row, its column, or kUnassigned
  * \throws KinematicsException when an entry is NaN or infinite
  */
std::vector<int>
solveAssignment (const Eigen::MatrixXd& cost);

/** \brief Total cost of \a assignment (as returned by solveAssignment()) under \a cost. */
double
assignmentCost (const Eigen::MatrixXd& cost, const std::vector<int>& assignment);

}  // namespace evaluation
}  // namespace kinematics
}  // namespace pcl
