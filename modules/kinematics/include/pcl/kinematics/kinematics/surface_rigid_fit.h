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
  * \param[in] frame_step only every frame_step-th frame is refined; the others keep \a start
  */
std::vector<RigidMotion>
refineAreaMotionsOnInput (const AlignedInterval& interval, const std::vector<int>& vertices,
                          std::vector<RigidMotion> start, const std::vector<SurfaceProjection>& projections,
                          int iterations, double max_shift, int frame_step = 1);

/** \brief How much better two rigid areas fit the input surfaces each with its own motions than
  * both with one (beyond the paper): sqrt(max(0, e_one^2 - e_own^2)), where e_own is the root
  * mean square distance to the input surfaces (AlignedInterval::input, every \a frame_step-th
  * frame but the reference) of the two areas' reference vertices moved by their own motions,
  * and e_one that of both moved by one: areaMotions () of the union refined by
  * refineAreaMotionsOnInput (). The noise of the input adds alike to both squares; what is
  * left is the misfit that the articulation between the areas causes when it is ignored.
  * Across a real joint it grows with the bend and the parts' lengths; between two pieces of one
  * segment that Step II's noise cut apart it is near zero however far the aligned pieces seem
  * to turn.
  * \param[in] first, second the two areas' reference vertices
  * \param[in] first_motions, second_motions their refined motions (refineAreaMotionsOnInput ())
  * \param[in] projections as for refineAreaMotionsOnInput ()
  * \param[in] iterations, max_shift as for refineRigidMotionOnSurface ()
  * \param[in] frame_step every how many frames are read (the fit of the union is the cost)
  * \return 0 where the interval has no input or \a projections does not match it
  */
double
separateFitGain (const AlignedInterval& interval, const std::vector<int>& first,
                 const std::vector<RigidMotion>& first_motions, const std::vector<int>& second,
                 const std::vector<RigidMotion>& second_motions, const std::vector<SurfaceProjection>& projections,
                 int iterations, double max_shift, int frame_step = 1);

}  // namespace kinematics
}  // namespace pcl
