#pragma once

#include <Eigen/Core>

namespace pcl {
namespace kinematics {

/** \brief Eq. (2): the correlation coefficient Cov(H1, H2) / (sigma(H1) sigma(H2)) of two mu
  * histograms with the same bins. 1 for identical shapes; it drops sharply where the global
  * topology changes between two frames.
  *
  * Two constant histograms have no variance: they correlate 1 when equal, 0 otherwise.
  * \throws KinematicsException when the bin counts differ or are zero.
  */
double
histogramCorrelation (const Eigen::VectorXd& h1, const Eigen::VectorXd& h2);

}  // namespace kinematics
}  // namespace pcl
