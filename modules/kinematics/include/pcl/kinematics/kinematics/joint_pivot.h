#pragma once

#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief The point that the rigid parts meeting at a joint all carry along: the x, in the
  * reference frame, that minimises sum_f sum_{p<q} |P_f x - Q_f x|^2, where P_f and Q_f move
  * parts p and q from the reference frame to frame f (the least-squares centre of rotation of
  * O'Brien et al. 2000). Beyond the paper, which places a joint at the centroid of its non-rigid
  * area: that centroid lies wherever the ring happens to cut the limb, off the centre of
  * rotation when the ring is oblique or the flesh bulges.
  *
  * A hinge fixes the point only up to its axis, and a joint that did not move does not fix it at
  * all. In the eigenbasis of the normal equations, a direction whose curvature is below
  * \a min_relative_curvature times the strongest one is left where \a prior (the area's
  * centroid) puts it: along a hinge's axis the curvature is zero but for the noise of the
  * fitted motions, which would otherwise place the pivot anywhere along the axis
  * (doc/kinematics.md has what this did to the joint errors).
  * \param[in] parts parts[p][f]: the motion of part p from the reference frame to frame f; all
  *            parts have the same number of frames
  * \param[in] prior where the joint is when the motions say nothing
  * \param[in] min_relative_curvature directions determined less well than this fraction of
  *            the best-determined one take the prior (0: none unless exactly flat; 1: all but
  *            the best)
  * \return the pivot in reference-frame coordinates (\a prior with fewer than two parts)
  */
Eigen::Vector3d
fitJointPivot (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& prior,
               double min_relative_curvature = 0.5);

/** \brief How well one pivot serves the parts: the root mean square, over the frames and the
  * pairs of parts, of |P_f x - Q_f x| (zero for an exact ball joint at \a x; 0 with fewer than
  * two parts).
  */
double
pivotResidual (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& x);

/** \brief Where the pivot \a x is in frame \a f: the mean of its images under every part's motion. */
Eigen::Vector3d
pivotInFrame (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& x, int f);

}  // namespace kinematics
}  // namespace pcl
