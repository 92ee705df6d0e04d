#pragma once

#include <Eigen/Core>

namespace pcl {
namespace kinematics {

/** \brief Singular value decomposition a = U * diag (singular_values) * V^T of a 3x3 matrix
  * with U and V proper rotations (determinant +1).
  *
  * To keep both factors rotations, the third singular value carries the sign of det (a):
  * |s0| >= |s1| >= |s2|, s0, s1 >= 0 and s2 < 0 exactly when a is a reflection. This is the
  * "signed" SVD of McAdams et al. (2011), which makes the reflection fix of the Kabsch /
  * ARAP rotation fit implicit.
  */
struct SignedSvd3
{
  /** \brief Left singular vectors (a rotation). */
  Eigen::Matrix3d u;
  /** \brief Right singular vectors (a rotation). */
  Eigen::Matrix3d v;
  /** \brief Singular values, sorted by decreasing magnitude, the last one signed. */
  Eigen::Vector3d singular_values;
};

/** \brief Signed SVD of a 3x3 matrix, see SignedSvd3.
  *
  * Computed by cyclic Jacobi sweeps on the symmetric a * a^T (its eigenvectors are U),
  * then a Givens QR of a^T * U (= V * Sigma), as McAdams et al. (2011) do but with exact
  * rotations in double precision. \a u_guess (an orthonormal matrix, determinant +1) is a
  * starting estimate of U: when it is close, one sweep or none suffices. The sweeps stop
  * when V U^T is exact to about 1e-12 (relative); within (nearly) repeated singular values
  * U and V are any valid choice and may follow the guess, V U^T does not.
  * \param[in] a the matrix
  * \param[in] u_guess a rotation close to the expected U, or the identity
  */
SignedSvd3
computeSignedSvd3 (const Eigen::Matrix3d& a,
                   const Eigen::Matrix3d& u_guess = Eigen::Matrix3d::Identity ());

/** \brief The rotation R that maximises trace (R * covariance), i.e. that minimises
  * sum_k w_k |b_k - R a_k|^2 for covariance = sum_k w_k a_k b_k^T (Kabsch / Umeyama, the
  * local step of ARAP, Sorkine & Alexa 2007).
  *
  * With covariance = U Sigma V^T, R = V U^T; when that would be a reflection, the sign of
  * the column of U of the smallest singular value is flipped (the usual reflection fix,
  * implicit in the signed SVD). A zero covariance gives the identity.
  * \param[in] covariance sum_k w_k a_k b_k^T
  * \param[in] u_guess a rotation close to the expected U (see computeSignedSvd3)
  */
Eigen::Matrix3d
fitRotation (const Eigen::Matrix3d& covariance,
             const Eigen::Matrix3d& u_guess = Eigen::Matrix3d::Identity ());

/** \brief Improves \a rotation in place to the rotation fitRotation (\a covariance) returns, by
  * Newton's method on SO(3) (Cayley steps, quadratic convergence), and says whether it got
  * there.
  *
  * Meant for iterations where the covariance changes little (the ARAP local step after the
  * first iteration): from a guess within a few degrees it needs two or three cheap steps
  * instead of a full SVD. It succeeds only when the Hessian of trace (R * covariance) is
  * safely negative definite along the way, which makes the limit the unique maximum (a
  * saddle or a rank-deficient covariance fails), and the error predicted after the last
  * step is below 1e-10 rad.
  * \param[in] covariance sum_k w_k a_k b_k^T, as for fitRotation
  * \param[in,out] rotation the guess; on success the maximiser, otherwise unspecified
  * \return true on success; on false call fitRotation instead
  */
bool
refineRotation (const Eigen::Matrix3d& covariance, Eigen::Matrix3d& rotation);

}  // namespace kinematics
}  // namespace pcl
