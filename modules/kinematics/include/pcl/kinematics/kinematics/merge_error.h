#pragma once

#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Self-error of an annulus between two frames (eq. 9): the residual of its own best
  * rigid motion \a own_motion (fitted on \a annulus), summed over its vertices.
  */
double
selfError (const Vertices& from, const Vertices& to, const std::vector<int>& annulus,
           const RigidMotion& own_motion);

/** \brief Cast-error of an annulus between two frames (eq. 10): the residual of its own
  * vertices moved by \a cluster_motion, the rigid motion of the adjacent sub-surface.
  */
double
castError (const Vertices& from, const Vertices& to, const std::vector<int>& annulus,
           const RigidMotion& cluster_motion);

/** \brief Merge-error (eq. 11), cast / self, with \a floor added to both terms.
  *
  * The floor stands for the residual that is no evidence of non-rigidity (the capture's
  * noise): without it a perfectly rigid, noise-free annulus (self = cast = 0) divides zero by
  * zero, and an annulus whose self-error is a rounding error gets an arbitrary ratio. With it,
  * residuals far below the floor give 1 (merge), and residuals far above it give the paper's
  * ratio unchanged. KinematicConeEstimator passes the annulus' vertex count times a per-vertex
  * floor (setNoiseFloor, a fraction of the reference mesh's bounding-box diagonal).
  */
double
mergeError (double cast_error, double self_error, double floor);

/** \brief The merge-error averaged over the frame pairs of an interval (eq. 12); 1 (nothing
  * speaks against merging) when there is no frame pair.
  */
double
averagedMergeError (const std::vector<double>& merge_errors);

}  // namespace kinematics
}  // namespace pcl
