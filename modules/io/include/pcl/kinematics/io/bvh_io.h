#pragma once

#include <pcl/kinematics/common/skeleton.h>

#include <string>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Settings of formatBvh () and writeBvh (). */
struct BvhOptions
{
  /** \brief Seconds per frame, BVH's "Frame Time". A mesh sequence has no clock of its own,
    * so 1/30 s unless the capture's rate is known.
    */
  double frame_time = 1.0 / 30.0;
};

/** \brief The skeleton as Biovision hierarchy (BVH) motion capture text, which Blender,
  * MotionBuilder, Maya and most game engines import as an animated armature (beyond the paper:
  * the rig an animator asks of captured motion).
  *
  * The rest pose is the first frame in which every joint is known. A joint of one child turns
  * its bone; a joint of several children (the root, a chest) gets one zero-length joint per
  * child, named `<joint>_to_<child>`, so that every bone turns on its own and the motion is
  * reproduced exactly: forward kinematics of the file gives every known joint position of
  * every frame, to the precision printed, when the bone lengths are fixed (Step III's
  * skeleton.json). Tips (joints without children) are the End Sites of their bones. The root
  * carries the position channels (root OFFSET 0, the positions absolute), every joint the
  * rotation channels `Zrotation Xrotation Yrotation` in degrees. A joint of one bone turns it by
  * the least rotation from its rest direction, both seen from the parent, so that the bone's
  * twist, which joint positions cannot tell, follows the body's; a joint of several bones (the
  * root, a chest) turns by the rotation that best turns them all (its zero-length joints then
  * turn each bone the rest of the way). The angles are unwrapped over the frames so that the
  * animation curves are continuous. A bone with an end unknown in a frame keeps its rotation
  * relative to its parent from the neighbouring frame nearer the rest pose, and an unknown
  * root its last known position (the rest pose's before the first).
  * \throws KinematicsException when the skeleton is invalid (Skeleton::validate ()), has no
  *         frame with every joint known, or \a options.frame_time is not positive.
  */
std::string
formatBvh (const Skeleton& skeleton, const BvhOptions& options = {});

/** \brief Writes formatBvh () of \a skeleton to \a path; the file appears whole or not at all.
  * \throws KinematicsException as formatBvh (), or naming the file when it cannot be written.
  */
void
writeBvh (const std::string& path, const Skeleton& skeleton, const BvhOptions& options = {});

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
