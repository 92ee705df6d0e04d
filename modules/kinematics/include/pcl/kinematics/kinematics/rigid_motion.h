#pragma once

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief A rigid motion x -> rotation * x + translation (the D = {R, T} of section 6.1.2.1). */
struct RigidMotion
{
  /** \brief Proper rotation (determinant +1). */
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity ();
  /** \brief Translation applied after the rotation. */
  Eigen::Vector3d translation = Eigen::Vector3d::Zero ();

  /** \brief The moved point. */
  Eigen::Vector3d
  apply (const Eigen::Vector3d& x) const { return rotation * x + translation; }
};

/** \brief The first and second moments of point pairs (x in one frame, y in the next) that the
  * closed-form rigid fit needs. They add up, so the fit of a union of vertex sets (a cluster of
  * annuli) comes from the sum of its parts' moments without visiting the vertices again.
  */
struct PointPairMoments
{
  /** \brief Number of pairs. */
  int count = 0;
  /** \brief Sum of the x. */
  Eigen::Vector3d sum_from = Eigen::Vector3d::Zero ();
  /** \brief Sum of the y. */
  Eigen::Vector3d sum_to = Eigen::Vector3d::Zero ();
  /** \brief Sum of x * y^T. */
  Eigen::Matrix3d sum_from_to = Eigen::Matrix3d::Zero ();

  /** \brief Adds one pair. */
  void
  add (const Eigen::Vector3d& x, const Eigen::Vector3d& y)
  {
    ++count;
    sum_from += x;
    sum_to += y;
    sum_from_to.noalias () += x * y.transpose ();
  }

  /** \brief Adds all pairs of \a other. */
  PointPairMoments&
  operator+= (const PointPairMoments& other)
  {
    count += other.count;
    sum_from += other.sum_from;
    sum_to += other.sum_to;
    sum_from_to += other.sum_from_to;
    return *this;
  }
};

/** \brief How the rigid motion of a vertex set between two frames is fitted. */
enum class RigidFitMethod
{
  /** Closed form least squares (Kabsch / Umeyama without scale): minimises the sum of squared
    * residuals. Exact on rigid data, one 3x3 SVD per fit. */
  LeastSquares,
  /** The paper's criterion, eq. (9): minimises the sum of residual norms (robust to a few
    * outlying vertices), with Ceres, started from the least-squares answer. */
  SumOfNorms
};

/** \brief Moments of the pairs (from.row (v), to.row (v)) for v in \a indices. */
PointPairMoments
pairMoments (const Vertices& from, const Vertices& to, const std::vector<int>& indices);

/** \brief Closed-form least-squares rigid motion (Kabsch / Umeyama) from accumulated moments:
  * the one implementation of the least-squares fit in this module. An empty set gives the
  * identity, a single pair a pure translation; a reflection is never returned.
  */
RigidMotion
fitRigidMotion (const PointPairMoments& moments);

/** \brief Least-squares rigid motion taking from.row (v) to to.row (v) for v in \a indices. */
RigidMotion
fitRigidMotion (const Vertices& from, const Vertices& to, const std::vector<int>& indices);

/** \brief Rigid motion minimising the sum of residual norms (eq. 9) with Ceres, starting from
  * \a start (normally the least-squares fit). Returns \a start when it cannot improve on it.
  */
RigidMotion
fitRigidMotionSumOfNorms (const Vertices& from, const Vertices& to, const std::vector<int>& indices,
                          const RigidMotion& start);

/** \brief Rigid motion by \a method (SumOfNorms starts from the least-squares fit). */
RigidMotion
fitRigidMotion (const Vertices& from, const Vertices& to, const std::vector<int>& indices,
                RigidFitMethod method);

/** \brief Sum over v in \a indices of || motion (from.row (v)) - to.row (v) ||: the residual
  * "e" of eqs. (9) and (10).
  */
double
sumOfResidualNorms (const RigidMotion& motion, const Vertices& from, const Vertices& to,
                    const std::vector<int>& indices);

/** \brief The least-squares rigid motion of \a vertices from the interval's reference frame to
  * each of its frames: result[i] moves the reference mesh to frame interval.begin + i.
  */
std::vector<RigidMotion>
areaMotions (const AlignedInterval& interval, const std::vector<int>& vertices);

/** \brief How far two parts turn against each other over a sequence: the \a fraction quantile
  * over the frames f of the angle of a[f]^-1 b[f] (radians). A quantile, not the largest, so
  * that one badly aligned frame does not make a joint.
  */
double
relativeTurn (const std::vector<RigidMotion>& a, const std::vector<RigidMotion>& b, double fraction = 0.9);

}  // namespace kinematics
}  // namespace pcl
