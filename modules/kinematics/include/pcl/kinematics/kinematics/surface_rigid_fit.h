#pragma once

#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <vector>

namespace pcl {
namespace kinematics {

/** \brief Refines a part's rigid motion onto the input surface it should lie on (beyond the
  * paper): point-to-plane ICP of the part's reference vertices, moved by \a start, against
  * \a target (closest points by \a projection, built on \a target; the plane of each is the
  * normal of the target vertex nearest to it), \a iterations Gauss-Newton steps.
  *
  * Step II lets a limb slide along its own axis (its geodesic coordinates change as joints
  * bend), so the least-squares motion of a part between aligned frames carries that slide, and
  * a joint's pivot with it. The part itself is rigid: its shape, tapering and ending in the
  * bulges of its joints, fixes where it lies on the input surface far better.
  * \return the refined motion, or \a start when the fit moves the part's centroid farther than
  * \a max_shift from where \a start puts it (a part too small or too smooth to pin down).
  */
RigidMotion
refineRigidMotionOnSurface (const Vertices& reference, const std::vector<int>& part, const RigidMotion& start,
                            const TriangleMesh& target, const SurfaceProjection& projection, int iterations,
                            double max_shift);

/** \brief An area's motions of every frame of an interval (\a start, e.g. areaMotions ()) refined
  * by refineRigidMotionOnSurface () against the input frames (AlignedInterval::input), except at
  * the reference frame; \a start unchanged where the interval was not deformed by Step II or
  * has no input.
  * \param[in] projections one SurfaceProjection per frame of the interval, on its input mesh
  */
std::vector<RigidMotion>
refineAreaMotionsOnInput (const AlignedInterval& interval, const std::vector<int>& vertices,
                          std::vector<RigidMotion> start, const std::vector<SurfaceProjection>& projections,
                          int iterations, double max_shift);

}  // namespace kinematics
}  // namespace pcl
